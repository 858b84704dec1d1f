//! `eigengait model build|info` and `eigengait reconstruct` (to be written).
use super::CmdResult;
use std::path::Path;
pub fn build(_data: &Path, _out: &Path, _all: bool) -> CmdResult { Err("model build: not built yet".into()) }
pub fn info(_model: &Path, _json: bool) -> CmdResult { Err("model info: not built yet".into()) }
pub fn reconstruct(_model: &Path, _sample: usize, _k: Option<usize>, _out: &Path) -> CmdResult { Err("reconstruct: not built yet".into()) }
