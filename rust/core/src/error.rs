//! One error type for the core: every message names what is wrong and where.

use std::fmt;

/// Where a problem in an input file was found. `line` is 1-based; 0 means "the file as a whole".
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    pub file: String,
    pub line: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.file)
        } else {
            write!(f, "{}:{}", self.file, self.line)
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// Malformed motion data (BVH, ASF, AMC): where, and what was expected.
    Parse { at: Location, message: String },
    /// A parameter outside its allowed range, e.g. `alpha must be finite and > 0 (got NaN)`.
    Param { name: String, message: String },
    /// A model file that cannot be read or does not match what this build expects.
    Model(String),
    /// Data that parsed but cannot be used (no complete gait cycle, too few samples, ...).
    Data(String),
    /// File-system problems, with the path.
    Io { path: String, message: String },
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    pub fn parse(file: &str, line: usize, message: impl Into<String>) -> Self {
        Error::Parse { at: Location { file: file.to_string(), line }, message: message.into() }
    }
    pub fn param(name: &str, message: impl Into<String>) -> Self {
        Error::Param { name: name.to_string(), message: message.into() }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Parse { at, message } => write!(f, "{at}: {message}"),
            Error::Param { name, message } => write!(f, "parameter {name}: {message}"),
            Error::Model(m) => write!(f, "model: {m}"),
            Error::Data(m) => write!(f, "data: {m}"),
            Error::Io { path, message } => write!(f, "{path}: {message}"),
        }
    }
}

impl std::error::Error for Error {}

/// How many characters of an input word a message quotes.
pub const QUOTE_CHARS: usize = 60;

/// An input word as a message may show it: at most `QUOTE_CHARS` characters (then `...` and
/// the full length), control and invisible characters escaped, so that a megabyte token or an
/// ANSI escape in a file can neither flood nor drive the user's terminal.
pub fn quote(word: &str) -> String {
    clip(word, QUOTE_CHARS)
}

/// Characters of a library's message (serde's, which may quote the input) that we pass on.
pub const MESSAGE_CHARS: usize = 240;

/// `text` cut after `chars` characters and escaped as `quote` does it.
pub fn clip(text: &str, chars: usize) -> String {
    let mut out = String::new();
    for (n, c) in text.chars().enumerate() {
        if n == chars {
            out.push_str(&format!("... ({} bytes)", text.len()));
            break;
        }
        if !is_printable(c) {
            out.extend(c.escape_unicode());
        } else {
            out.push(c);
        }
    }
    out
}

/// False for control characters and for those that show as nothing (byte-order mark,
/// zero-width and direction marks), which `quote` escapes.
pub fn is_printable(c: char) -> bool {
    !c.is_control()
        && !matches!(c, '\u{feff}' | '\u{200b}'..='\u{200f}' | '\u{2028}'..='\u{202e}' | '\u{2060}'..='\u{2064}')
}

/// A number for a message, at most about a dozen characters: six significant digits in
/// exponent form when the plain form is longer (1e308 has 309 digits).
pub fn number(v: f64) -> String {
    let plain = format!("{v}");
    if plain.len() <= 12 {
        return plain;
    }
    let trim = |s: String| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    if (1e-4..1e12).contains(&v.abs()) {
        let decimals = (5 - v.abs().log10().floor() as i32).max(0) as usize;
        return trim(format!("{v:.decimals$}"));
    }
    let e = format!("{v:.5e}");
    match e.split_once('e') {
        Some((mantissa, exponent)) if mantissa.contains('.') => {
            format!("{}e{exponent}", mantissa.trim_end_matches('0').trim_end_matches('.'))
        }
        _ => e,
    }
}
