//! `eigengait evaluate`: the paper's equations 6-9 on score vectors read from standard input.
//!
//! Input: one JSON array of `dims` numbers a line (blank lines are skipped). Output: one
//! `{"y": .., "sample": ..|null}` a line. The first bad line stops the command with an error
//! naming its line number; the lines before it have been answered.

use super::CmdResult;
use eigengait_core::fuzzy::Rules;
use eigengait_core::model::Model;
use std::io::{BufRead, Write};
use std::path::Path;

/// serde's message about bad input, which may quote it, kept short and escaped.
pub fn clip(e: &serde_json::Error) -> String {
    eigengait_core::error::clip(&e.to_string(), eigengait_core::error::MESSAGE_CHARS)
}

/// Reads a model file, naming the path on failure.
pub fn load_model(path: &Path) -> Result<Model, Box<dyn std::error::Error>> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    Model::from_bytes(&bytes).map_err(|e| format!("{}: {e}", path.display()).into())
}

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
            .map_err(super::output::stdout_error)?;
    }
    out.flush().map_err(super::output::stdout_error)
}
