//! `eigengait metrics` (to be written).
use super::CmdResult;
#[derive(clap::Args)]
pub struct MetricsArgs {}
pub fn run(_args: MetricsArgs) -> CmdResult { Err("metrics: not built yet".into()) }
