//! The pure-Rust halves of `GaitModel`'s methods that translate JavaScript arguments (tested
//! natively): batch evaluation into one interleaved buffer, the `sample` and `mode` pair, an
//! individual's export file.

use eigengait_core::export::{ExportOptions, Prepared};
use eigengait_core::fuzzy::Rules;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::Mode;
use eigengait_core::{Error, Result};

/// Equations 6-9 on `scores` (count x dims): [y0, s0, y1, s1, ...], s = -1 without a winner.
pub fn evaluate(model: &Model, scores: &[f64], alpha: f64, dims: usize) -> Result<Vec<f64>> {
    let rules = Rules::from_model(model, dims, alpha)?;
    if !scores.len().is_multiple_of(dims) {
        return Err(Error::param(
            "scores",
            format!("length {} is not a multiple of dims = {dims}", scores.len()),
        ));
    }
    let mut out = Vec::with_capacity(scores.len() / dims * 2);
    for (n, x) in scores.chunks_exact(dims).enumerate() {
        let e =
            rules.evaluate(x).map_err(|e| Error::param("scores", format!("vector {n}: {e}")))?;
        out.push(e.y);
        out.push(e.sample.map_or(-1.0, |j| j as f64));
    }
    Ok(out)
}

/// `sample` and `mode` as the JavaScript API passes them.
pub fn mode(model: &Model, sample: i32, mode: &str) -> Result<(Option<usize>, Mode)> {
    let mode = match mode {
        "sample" => Mode::Sample,
        "mean" => Mode::Mean,
        other => {
            return Err(Error::param(
                "mode",
                format!("must be \"sample\" or \"mean\" (got \"{other}\")"),
            ))
        }
    };
    let m = model.sample_count();
    let sample = match (mode, usize::try_from(sample)) {
        (_, Ok(j)) if j < m => Some(j),
        (Mode::Mean, _) => None,
        _ => {
            return Err(Error::param(
                "sample",
                format!("must be in 0..{m} in mode \"sample\" (got {sample})"),
            ))
        }
    };
    Ok((sample, mode))
}

/// One individual as an export file: `options_json` as `ExportOptions::from_json` reads it
/// (validated before anything is built), `name` for the file and warnings.
pub fn export(
    model: &Model,
    scores: &[f64],
    (sample, mode): (Option<usize>, Mode),
    name: &str,
    options_json: &str,
) -> Result<(Prepared, Vec<u8>)> {
    let options = ExportOptions::from_json(options_json)?;
    let x = eigengait_core::reconstruct::features(model, scores, sample, mode)?;
    let prepared = eigengait_core::export::prepare_features(model, &x, name, &options)?;
    let bytes = eigengait_core::export::encode(&prepared)?;
    Ok((prepared, bytes))
}
