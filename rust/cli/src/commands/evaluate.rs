//! `eigengait evaluate`: the paper's equations 6-9 on score vectors read from standard input.
//!
//! Input: one JSON array of `dims` numbers a line (blank lines are skipped). Output: one
//! `{"y": .., "sample": ..|null}` a line. The first bad line stops the command with an error
//! naming its line number; the lines before it have been answered.

use super::CmdResult;
use crate::model_file::load_model;
use crate::output::clip;
use eigengait_core::fuzzy::Rules;
use std::io::{BufRead, Write};
use std::path::Path;

pub fn run(model: &Path, alpha: f64, dims: usize) -> CmdResult {
    let model = load_model(model)?;
    let rules = Rules::from_model(&model, dims, alpha)?;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    for (n, line) in std::io::stdin().lock().lines().enumerate() {
        let line = line.map_err(|e| format!("stdin line {}: {e}", n + 1))?;
        if line.trim().is_empty() {
            continue;
        }
        let x: Vec<f64> = serde_json::from_str(&line).map_err(|e| {
            format!("stdin line {}: expected a JSON array of {dims} numbers: {}", n + 1, clip(&e))
        })?;
        let e = rules.evaluate(&x).map_err(|e| format!("stdin line {}: {e}", n + 1))?;
        writeln!(out, "{}", serde_json::json!({ "y": e.y, "sample": e.sample }))
            .map_err(crate::output::stdout_error)?;
    }
    out.flush().map_err(crate::output::stdout_error)
}
