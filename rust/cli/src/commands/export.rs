//! `eigengait export` (to be written).
use super::CmdResult;
use std::path::Path;
pub fn run(_model: &Path, _set: &Path, _index: usize, _out: &Path) -> CmdResult { Err("export: not built yet".into()) }
