//! `eigengait generate` (to be written).
use super::CmdResult;
#[derive(clap::Args)]
pub struct GenerateArgs {}
pub fn run(_args: GenerateArgs) -> CmdResult { Err("generate: not built yet".into()) }
