//! Text scanning shared by the motion readers (BVH, ASF, AMC): whitespace-separated words tagged
//! with their 1-based line number, and number parsing that names the file, line and field on failure.

use crate::error::{quote, Error, Result};
use std::iter::Enumerate;
use std::str::{Lines, SplitWhitespace};

/// Whitespace-separated words of a text, each with its 1-based line number. The readers switch
/// from word mode to line mode (`into_lines`) where a format becomes line-oriented (BVH MOTION).
pub(crate) struct Words<'a> {
    lines: Enumerate<Lines<'a>>,
    words: SplitWhitespace<'a>,
    line: usize,
    peeked: Option<(usize, &'a str)>,
}

impl<'a> Words<'a> {
    pub(crate) fn new(text: &'a str) -> Self {
        Words {
            lines: text.lines().enumerate(),
            words: "".split_whitespace(),
            line: 0,
            peeked: None,
        }
    }

    pub(crate) fn next(&mut self) -> Option<(usize, &'a str)> {
        if let Some(p) = self.peeked.take() {
            return Some(p);
        }
        loop {
            if let Some(w) = self.words.next() {
                return Some((self.line, w));
            }
            let (i, l) = self.lines.next()?;
            self.line = i + 1;
            self.words = l.split_whitespace();
        }
    }

    /// Line of the last word handed out (or 0 before the first).
    pub(crate) fn line(&self) -> usize {
        self.peeked.map_or(self.line, |p| p.0)
    }

    /// Words left on the current line, if any (for "nothing may follow X on its line" checks).
    pub(crate) fn rest_of_line(&mut self) -> Option<&'a str> {
        if let Some((_, w)) = self.peeked.take() {
            return Some(w);
        }
        self.words.next()
    }

    /// The lines after the current one, numbered, for line-oriented sections.
    pub(crate) fn into_lines(self) -> NumberedLines<'a> {
        NumberedLines { lines: self.lines, last: self.line }
    }
}

/// Non-blank lines with their 1-based numbers; `last` is the number of the last line read.
pub(crate) struct NumberedLines<'a> {
    lines: Enumerate<Lines<'a>>,
    pub(crate) last: usize,
}

impl<'a> NumberedLines<'a> {
    pub(crate) fn next_nonblank(&mut self) -> Option<(usize, &'a str)> {
        for (i, l) in self.lines.by_ref() {
            self.last = i + 1;
            if !l.trim().is_empty() {
                return Some((i + 1, l));
            }
        }
        None
    }
}

/// Parses a finite number; `what` says which field it is, for the message.
pub(crate) fn number(file: &str, line: usize, word: &str, what: &str) -> Result<f64> {
    match word.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(Error::parse(
            file,
            line,
            format!("{what}: `{}` is not a finite number", quote(word)),
        )),
        Err(_) => Err(Error::parse(
            file,
            line,
            format!("{what}: expected a number, got `{}`", quote(word)),
        )),
    }
}

/// Parses a whole count >= 0; negative or fractional values get their own message.
pub(crate) fn count(file: &str, line: usize, word: &str, what: &str) -> Result<usize> {
    match word.parse::<i64>() {
        Ok(v) if v >= 0 => usize::try_from(v)
            .map_err(|_| Error::parse(file, line, format!("{what}: {v} is too large"))),
        Ok(v) => Err(Error::parse(file, line, format!("{what} must be >= 0, got {v}"))),
        Err(_) => Err(Error::parse(
            file,
            line,
            format!("{what}: expected a whole number, got `{}`", quote(word)),
        )),
    }
}

/// The text without a leading UTF-8 byte-order mark (some Windows editors write one). Line
/// numbers are unchanged: the mark sits on line 1.
pub(crate) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// A motion or index file's bytes as text; invalid UTF-8 is a parse error naming its line.
pub fn decode(bytes: Vec<u8>, file: &str) -> Result<String> {
    String::from_utf8(bytes).map_err(|e| {
        let bytes = e.as_bytes();
        let at = e.utf8_error().valid_up_to();
        let line_start = bytes[..at].iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        let line = 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
        Error::parse(
            file,
            line,
            format!(
                "not UTF-8 text: byte 0x{:02x} at column {} (save the file as UTF-8 or ASCII)",
                bytes[at],
                at - line_start + 1
            ),
        )
    })
}

/// The file name without its folders, for `SourceMotion::source`.
pub(crate) fn file_name(path: &str) -> String {
    path.rsplit(['/', '\\']).next().unwrap_or(path).to_string()
}
