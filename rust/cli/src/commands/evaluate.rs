//! `eigengait evaluate` (to be written).
use super::CmdResult;
use std::path::Path;
pub fn run(_model: &Path, _alpha: f64, _dims: usize) -> CmdResult { Err("evaluate: not built yet".into()) }
