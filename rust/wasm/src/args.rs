//! The pure-Rust halves of `GaitModel`'s array methods (tested natively): pose and scalar bases,
//! batch evaluation, the argument checks they share.

use eigengait_core::features::{FRAMES, PER_FRAME};
use eigengait_core::fuzzy::Rules;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::Mode;
use eigengait_core::{Error, Result};

/// Values of the per-frame part of a feature vector.
pub const FRAME_PART: usize = FRAMES * PER_FRAME;

/// `dims` for a basis: 0..=k (0 gives only the per-sample rows, which are then the samples).
fn check_dims(model: &Model, dims: usize) -> Result<()> {
    let k = model.component_count();
    if dims > k {
        return Err(Error::param("dims", format!("must be in 0..={k} (got {dims})")));
    }
    Ok(())
}

/// The natural-unit rows of the bases as f64: m per-sample bases, the mean, `dims` components.
fn rows(model: &Model, dims: usize) -> Result<Vec<Vec<f64>>> {
    check_dims(model, dims)?;
    let (m, k) = (model.sample_count(), model.component_count());
    let mean: Vec<f64> = model.mean.iter().map(|&v| v as f64).collect();
    let mut out = Vec::with_capacity(m + 1 + dims);
    for j in 0..m {
        let mut row = mean.clone();
        let a = model.sample_scores(j);
        for (i, &a_ij) in a.iter().enumerate().take(k).skip(dims) {
            for (v, &c) in row.iter_mut().zip(model.component(i)) {
                *v += a_ij * c as f64;
            }
        }
        out.push(row);
    }
    out.push(mean);
    out.extend((0..dims).map(|i| model.component(i).iter().map(|&c| c as f64).collect()));
    Ok(out)
}

pub fn pose_basis(model: &Model, dims: usize) -> Result<Vec<f32>> {
    Ok(rows(model, dims)?.iter().flat_map(|r| r[..FRAME_PART].iter().map(|&v| v as f32)).collect())
}

pub fn scalar_basis(model: &Model, dims: usize) -> Result<Vec<f32>> {
    Ok(rows(model, dims)?.iter().flat_map(|r| r[FRAME_PART..FRAME_PART + 3].iter().map(|&v| v as f32)).collect())
}

/// Equations 6-9 on `scores` (count x dims): [y0, s0, y1, s1, ...], s = -1 without a winner.
pub fn evaluate(model: &Model, scores: &[f64], alpha: f64, dims: usize) -> Result<Vec<f64>> {
    let rules = Rules::from_model(model, dims, alpha)?;
    if !scores.len().is_multiple_of(dims) {
        return Err(Error::param("scores", format!("length {} is not a multiple of dims = {dims}", scores.len())));
    }
    let mut out = Vec::with_capacity(scores.len() / dims * 2);
    for (n, x) in scores.chunks_exact(dims).enumerate() {
        let e = rules.evaluate(x).map_err(|e| Error::param("scores", format!("vector {n}: {e}")))?;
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
        other => return Err(Error::param("mode", format!("must be \"sample\" or \"mean\" (got \"{other}\")"))),
    };
    let m = model.sample_count();
    let sample = match (mode, usize::try_from(sample)) {
        (_, Ok(j)) if j < m => Some(j),
        (Mode::Mean, _) => None,
        _ => return Err(Error::param("sample", format!("must be in 0..{m} in mode \"sample\" (got {sample})"))),
    };
    Ok((sample, mode))
}
