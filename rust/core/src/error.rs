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
