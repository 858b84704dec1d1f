//! Text scanning shared by the motion readers (BVH, ASF, AMC): whitespace-separated words tagged
//! with their 1-based line number, and number parsing that names the file, line and field on failure.

use crate::error::{Error, Result};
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
        Ok(_) => Err(Error::parse(file, line, format!("{what}: `{word}` is not a finite number"))),
        Err(_) => Err(Error::parse(file, line, format!("{what}: expected a number, got `{word}`"))),
    }
}

/// Parses a whole count >= 0; negative or fractional values get their own message.
pub(crate) fn count(file: &str, line: usize, word: &str, what: &str) -> Result<usize> {
    match word.parse::<i64>() {
        Ok(v) if v >= 0 => usize::try_from(v)
            .map_err(|_| Error::parse(file, line, format!("{what}: {v} is too large"))),
        Ok(v) => Err(Error::parse(file, line, format!("{what} must be >= 0, got {v}"))),
        Err(_) => {
            Err(Error::parse(file, line, format!("{what}: expected a whole number, got `{word}`")))
        }
    }
}

/// The file name without its folders, for `SourceMotion::source`.
pub(crate) fn file_name(path: &str) -> String {
    path.rsplit(['/', '\\']).next().unwrap_or(path).to_string()
}
