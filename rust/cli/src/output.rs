//! Writing results: to standard output and to files, where every failure (a full disk, a
//! closed pipe) becomes a message for `main` instead of a panic; and library messages that
//! quote their input, kept short. What every command that prints or writes shares.

use crate::commands::CmdResult;
use std::error::Error;
use std::fmt;
use std::io::{ErrorKind, Write};
use std::path::Path;

/// Standard output's reader went away (`| head`): `main` then stops quietly, as Unix tools do.
#[derive(Debug)]
pub struct ClosedPipe;

impl fmt::Display for ClosedPipe {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "standard output was closed")
    }
}

impl Error for ClosedPipe {}

/// What a failed write to standard output means for the user.
pub fn stdout_error(e: std::io::Error) -> Box<dyn Error> {
    if e.kind() == ErrorKind::BrokenPipe {
        Box::new(ClosedPipe)
    } else {
        format!("standard output: {e}").into()
    }
}

/// Writes `text` to standard output and flushes it, so that a full device is reported here.
pub fn print(text: &str) -> CmdResult {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes()).and_then(|()| out.flush()).map_err(stdout_error)
}

/// `println!` through `print`, for a function returning `CmdResult`: a closed pipe or a full
/// device becomes its error (`println!` panics on them).
macro_rules! say {
    () => {
        $crate::output::print("\n")?
    };
    ($($arg:tt)*) => {
        $crate::output::print(&format!("{}\n", format_args!($($arg)*)))?
    };
}
pub(crate) use say;

/// A note on standard error; if even that cannot be written there is no one left to tell.
pub fn warn(text: &str) {
    let _ = writeln!(std::io::stderr().lock(), "{text}");
}

/// Writes a whole file, creating its folder; errors name the path.
pub fn write_file(path: &Path, bytes: &[u8]) -> CmdResult {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}

/// serde's message about bad input, which may quote it (a megabyte string), kept short and
/// escaped.
pub fn clip(e: &serde_json::Error) -> String {
    eigengait_core::error::clip(&e.to_string(), eigengait_core::error::MESSAGE_CHARS)
}
