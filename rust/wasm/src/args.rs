//! The pure-Rust halves of `GaitModel`'s methods that translate JavaScript arguments (tested
//! natively): whole numbers checked before conversion, batch evaluation into one interleaved
//! buffer, one vector's whole inference, the `sample` and `mode` pair as a `Base`, an
//! individual's export file.
//!
//! Every integer parameter arrives as the JavaScript number (an f64): wasm-bindgen's own
//! conversion to `usize`/`i32` would wrap 2^32 + 5 to 5 and truncate 2.5 to 2 without a word.

use eigengait_core::error::number;
use eigengait_core::export::{ExportOptions, Prepared};
use eigengait_core::fuzzy::{Inference, Rules};
use eigengait_core::model::Model;
use eigengait_core::reconstruct::Base;
use eigengait_core::{Error, Result};
use std::ops::RangeInclusive;

/// `v` as a whole number within `range`, or an error naming `name` and the range.
pub fn whole(name: &str, v: f64, range: RangeInclusive<usize>) -> Result<usize> {
    let (lo, hi) = (*range.start(), *range.end());
    if v.fract() == 0.0 && v >= lo as f64 && v <= hi as f64 {
        return Ok(v as usize);
    }
    Err(Error::param(name, format!("must be a whole number in {lo}..={hi} (got {})", number(v))))
}

/// `dims` of a basis: 0..=k.
pub fn basis_dims(model: &Model, dims: f64) -> Result<usize> {
    whole("dims", dims, 0..=model.component_count())
}

/// The evaluations one `Generator.step` may judge: 1 up to 2^32 - 1.
pub fn step_evaluations(v: f64) -> Result<usize> {
    whole("maxEvaluations", v, 1..=u32::MAX as usize)
}

/// Equations 6-9 on `scores` (count x dims): [y0, s0, y1, s1, ...], s = -1 without a winner.
pub fn evaluate(model: &Model, scores: &[f64], alpha: f64, dims: f64) -> Result<Vec<f64>> {
    let dims = whole("dims", dims, 1..=model.component_count())?;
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
pub fn inference(model: &Model, scores: &[f64], alpha: f64, dims: f64) -> Result<Inference> {
    let dims = whole("dims", dims, 1..=model.component_count())?;
    Rules::from_model(model, dims, alpha)?.infer(scores)
}

/// `sample` and `mode` as the JavaScript API passes them: "sample" (sample in 0..m), "mean"
/// (sample ignored), or "winner" (the individual's winning sample, -1 for none: the mean).
/// `sample` must be a whole number in -1..m in every mode.
pub fn base(model: &Model, sample: f64, mode: &str) -> Result<Base> {
    let m = model.sample_count();
    if !(sample.fract() == 0.0 && sample >= -1.0 && sample < m as f64) {
        return Err(Error::param(
            "sample",
            format!("must be a whole number in -1..{m} (got {})", number(sample)),
        ));
    }
    let j = (sample >= 0.0).then_some(sample as usize);
    let bad_sample = |want: &str| {
        Error::param(
            "sample",
            format!("must be {want} in mode \"{mode}\" (got {})", number(sample)),
        )
    };
    match mode {
        "sample" => j.map(Base::Sample).ok_or_else(|| bad_sample(&format!("in 0..{m}"))),
        "mean" => Ok(Base::Mean),
        "winner" => Ok(j.map_or(Base::Mean, Base::Sample)),
        other => Err(Error::param(
            "mode",
            format!(
                "must be \"sample\", \"mean\" or \"winner\" (got \"{}\")",
                eigengait_core::error::quote(other)
            ),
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
