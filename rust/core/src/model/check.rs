//! Plausibility of a loaded model: the values a damaged or hand-made file could get wrong even
//! with a valid checksum, each refused with the field, the index and the allowed range.
//!
//! The relations checked hold for every model `build` writes: sigma_i is the standard deviation
//! of the scores on component i and eigenvalue_i its square (m - 1 denominator, both stored as
//! f32, hence the relative tolerance); eigenvalues descend; weights are positive.

use super::{Model, Sample};
use crate::bounds::{self, BONE_METRES, NAME_CHARS, ROOT_HEIGHT_METRES};
use crate::error::{number, quote};
use crate::{Error, Result};

/// Relative disagreement allowed between quantities that f32 storage rounds separately.
const TOLERANCE: f64 = 1e-3;
/// Standard deviations of scores, score units (the CMU model's lie between 0.07 and 8).
const SIGMA: (f64, f64) = (1e-6, 1e6);
/// Block weights (the standard ones are 1 and 8).
const WEIGHT: (f64, f64) = (1e-6, 1e6);
/// Planted foot heights, metres: a hips height within its bound less a leg of four bones.
const PLANTED_METRES: f64 = ROOT_HEIGHT_METRES + 4.0 * BONE_METRES;
/// Rotation-vector components lie within pi; f32 storage may round pi up.
const PI_STORED: f64 = std::f64::consts::PI * (1.0 + 1e-6);

pub(crate) fn plausible(model: &Model) -> Result<()> {
    let bad = |m: String| Err(Error::Model(m));
    for (j, s) in model.samples.iter().enumerate() {
        sample(j, s)?;
    }
    let w = &model.weights;
    let weights = [
        ("root_position", w.root_position),
        ("root_rotation", w.root_rotation),
        ("joint_rotation", w.joint_rotation),
        ("scalars[0]", w.scalars[0]),
        ("scalars[1]", w.scalars[1]),
        ("scalars[2]", w.scalars[2]),
    ];
    for (name, v) in weights {
        within(&format!("weights.{name}"), v, WEIGHT)?;
    }
    let (m, k) = (model.sample_count(), model.component_count());
    for i in 0..k {
        let (sigma, eigenvalue) = (model.sigma[i], model.eigenvalues[i]);
        within(&format!("sigma[{i}]"), sigma, SIGMA)?;
        if eigenvalue < 0.0 {
            return bad(format!("eigenvalue {i} = {} is negative", number(eigenvalue)));
        }
        if !close(eigenvalue, sigma * sigma) {
            return bad(format!(
                "eigenvalue {i} = {} is not sigma[{i}]^2 = {}",
                number(eigenvalue),
                number(sigma * sigma)
            ));
        }
        if i > 0 && eigenvalue > model.eigenvalues[i - 1] * (1.0 + TOLERANCE) {
            return bad(format!(
                "eigenvalue {i} = {} exceeds eigenvalue {} = {}: they must descend",
                number(eigenvalue),
                i - 1,
                number(model.eigenvalues[i - 1])
            ));
        }
        let spread =
            ((0..m).map(|j| model.scores[j * k + i].powi(2)).sum::<f64>() / (m - 1) as f64).sqrt();
        if !close(spread, sigma) {
            return bad(format!(
                "the scores on component {i} spread {} but sigma[{i}] = {}",
                number(spread),
                number(sigma)
            ));
        }
    }
    let r = &model.ranges;
    let pi = PI_STORED;
    for (a, (lo, hi)) in r.rotation_min.iter().zip(&r.rotation_max).enumerate() {
        if !(-pi..=pi).contains(lo) || !(-pi..=pi).contains(hi) || lo > hi {
            return bad(format!(
                "ranges: rotation {a} spans [{}, {}]; it must lie within [-pi, pi], min <= max",
                number(*lo),
                number(*hi)
            ));
        }
    }
    for (name, h) in [("planted_ankle", r.planted_ankle), ("planted_toe", r.planted_toe)] {
        if !(-PLANTED_METRES..=PLANTED_METRES).contains(&h) {
            return bad(format!(
                "ranges.{name} = {} m must be within +-{PLANTED_METRES} m",
                number(h)
            ));
        }
    }
    for joint in &model.skeleton.joints {
        let far = joint
            .offset
            .iter()
            .chain(joint.end_site.iter().flatten())
            .any(|v| v.abs() > BONE_METRES);
        if far {
            return bad(format!(
                "skeleton joint {} has an offset or end site beyond {BONE_METRES} m",
                joint.name
            ));
        }
    }
    Ok(())
}

fn within(name: &str, v: f64, (lo, hi): (f64, f64)) -> Result<()> {
    if (lo..=hi).contains(&v) {
        return Ok(());
    }
    Err(Error::Model(format!("{name} = {} must be in [{}, {}]", number(v), number(lo), number(hi))))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= TOLERANCE * a.abs().max(b.abs())
}

/// Names printable and short, frames in order.
fn sample(j: usize, s: &Sample) -> Result<()> {
    for (field, name) in [("source", &s.source), ("subject", &s.subject), ("trial", &s.trial)] {
        if !bounds::is_plausible_name(name) {
            return Err(Error::Model(format!(
                "sample {j}: {field} `{}` must be 1 to {NAME_CHARS} printable characters",
                quote(name)
            )));
        }
    }
    if s.start_frame >= s.end_frame {
        return Err(Error::Model(format!(
            "sample {j} ({}): start_frame {} must come before end_frame {}",
            s.source, s.start_frame, s.end_frame
        )));
    }
    Ok(())
}
