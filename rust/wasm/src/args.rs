//! The pure-Rust halves of `GaitModel`'s methods that translate JavaScript arguments (tested
//! natively): batch evaluation into one interleaved buffer, one vector's whole inference, the
//! `sample` and `mode` pair as a `Base`, an individual's export file.

use eigengait_core::export::{ExportOptions, Prepared};
use eigengait_core::fuzzy::{Inference, Rules};
use eigengait_core::model::Model;
use eigengait_core::reconstruct::Base;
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

/// Every step of equations 6-9 for one vector of `dims` scores (the teaching views' figures).
pub fn inference(model: &Model, scores: &[f64], alpha: f64, dims: usize) -> Result<Inference> {
    Rules::from_model(model, dims, alpha)?.infer(scores)
}

/// `sample` and `mode` as the JavaScript API passes them: "sample" (sample in 0..m), "mean"
/// (sample ignored), or "winner" (the individual's winning sample, -1 for none: the mean).
pub fn base(model: &Model, sample: i32, mode: &str) -> Result<Base> {
    let m = model.sample_count();
    let j = usize::try_from(sample).ok().filter(|&j| j < m);
    let bad_sample = |want: &str| {
        Error::param("sample", format!("must be {want} in mode \"{mode}\" (got {sample})"))
    };
    match mode {
        "sample" => j.map(Base::Sample).ok_or_else(|| bad_sample(&format!("in 0..{m}"))),
        "mean" => Ok(Base::Mean),
        "winner" if sample == -1 => Ok(Base::Mean),
        "winner" => j.map(Base::Sample).ok_or_else(|| bad_sample(&format!("-1 or in 0..{m}"))),
        other => Err(Error::param(
            "mode",
            format!("must be \"sample\", \"mean\" or \"winner\" (got \"{other}\")"),
        )),
    }
}

/// One individual as an export file: `options_json` as `ExportOptions::from_json` reads it
/// (validated before anything is built), `name` for the file and warnings.
pub fn export(
    model: &Model,
    scores: &[f64],
    base: Base,
    name: &str,
    options_json: &str,
) -> Result<(Prepared, Vec<u8>)> {
    let options = ExportOptions::from_json(options_json)?;
    let x = eigengait_core::reconstruct::features(model, scores, base)?;
    let prepared = eigengait_core::export::prepare_features(model, &x, name, &options)?;
    let bytes = eigengait_core::export::encode(&prepared)?;
    Ok((prepared, bytes))
}
