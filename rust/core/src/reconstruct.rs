//! Rebuilding a motion from scores: the paper's reconstruction with the winning sample's higher components, or from the mean.
//!
//! With n = scores.len() generated scores x_i, the mean m, components c_i and sample j's
//! scores a_ij, the feature vector (natural units) is
//!   Base::Sample(j): m + sum_{i<n} x_i c_i + sum_{n<=i<k} a_ij c_i
//!   Base::Mean:      m + sum_{i<n} x_i c_i
//! so Base::Sample with all k of a sample's own scores gives that sample back, and the paper's
//! generated individuals keep the detail (higher components) of the rule that accepted them.

use crate::bounds;
use crate::features;
use crate::model::Model;
use crate::motion::{SourceFrame, SourceJoint, SourceMotion};
use crate::skeleton::Motion;
use crate::{Error, Result};
use glam::DVec3;

/// Where the components above the generated scores come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Base {
    /// Higher components from sample j (the winning sample, in the paper).
    Sample(usize),
    /// Higher components left at zero (the mean).
    Mean,
}

impl Base {
    /// An individual's own base: its winning sample's higher components, or the mean where it
    /// has no winner (Y = 0, which only the sigma sampler keeps).
    pub fn winner(sample: Option<usize>) -> Base {
        sample.map_or(Base::Mean, Base::Sample)
    }
}

/// The feature vector (d values, natural units) for `scores` on the first components.
///
/// # Errors
/// `Error::Param` when there are more scores than components, a score is not finite, or
/// `Base::Sample(j)` names no sample.
pub fn features(model: &Model, scores: &[f64], base: Base) -> Result<Vec<f32>> {
    let (m, k) = (model.sample_count(), model.component_count());
    if scores.len() > k {
        return Err(Error::param(
            "scores",
            format!("at most {k} components (got {})", scores.len()),
        ));
    }
    if let Some(i) = scores.iter().position(|s| !s.is_finite()) {
        return Err(Error::param("scores", format!("score {i} is not finite ({})", scores[i])));
    }
    let higher: &[f64] = match base {
        Base::Mean => &[],
        Base::Sample(j) if j < m => &model.sample_scores(j)[scores.len()..],
        Base::Sample(j) => {
            return Err(Error::param("sample", format!("must be in 0..{m} (got {j})")))
        }
    };
    let mut x: Vec<f64> = model.mean().iter().map(|&v| v as f64).collect();
    for (i, &a) in scores.iter().chain(higher).enumerate() {
        for (v, &c) in x.iter_mut().zip(model.component(i)) {
            *v += a * c as f64;
        }
    }
    // Finite scores can still overflow: 1e308 times a component is infinite, and the result
    // must fit the f32 it is returned in.
    if let Some(f) = x.iter().position(|v| !(-(f32::MAX as f64)..=f32::MAX as f64).contains(v)) {
        let largest = scores.iter().fold(0.0f64, |a, s| a.max(s.abs()));
        return Err(Error::param(
            "scores",
            format!(
                "feature {f} overflows ({}): scores as large as {} are far outside the model",
                crate::error::number(x[f]),
                crate::error::number(largest)
            ),
        ));
    }
    Ok(x.into_iter().map(|v| v as f32).collect())
}

/// Sample j rebuilt from its first `components` scores and the mean (no higher components):
/// the reconstruction that dropping components degrades.
///
/// # Errors
/// `Error::Param` when j is not a sample or components is not in 0..=k.
pub fn sample_from_mean(model: &Model, j: usize, components: usize) -> Result<Vec<f32>> {
    if j >= model.sample_count() {
        return Err(Error::param(
            "sample",
            format!("must be in 0..{} (got {j})", model.sample_count()),
        ));
    }
    let k = model.component_count();
    if components > k {
        return Err(Error::param("components", format!("must be in 0..={k} (got {components})")));
    }
    features(model, &model.sample_scores(j)[..components], Base::Mean)
}

/// The most loops `motion` writes.
pub const MAX_CYCLES: usize = 1000;

/// A feature vector as `cycles` loops (64 frames each) on the model's skeleton, root motion included.
///
/// # Errors
/// `Error::Param` when cycles is not in 1..=1000 or `x` is not a feature vector (see
/// `features::decode`), `Error::Data` when its cycle's duration is not > 0.
pub fn motion(model: &Model, x: &[f32], cycles: usize) -> Result<Motion> {
    if !(1..=MAX_CYCLES).contains(&cycles) {
        return Err(Error::param("cycles", format!("must be in 1..={MAX_CYCLES} (got {cycles})")));
    }
    let cycle = features::decode(x)?;
    // A frame time the motion readers would refuse makes a BVH no one can open again.
    let frames = features::FRAMES as f64;
    let (lo, hi) = (bounds::FRAME_TIME.min * frames, bounds::FRAME_TIME.max * frames);
    if !(lo..=hi).contains(&cycle.duration) {
        return Err(Error::Data(format!(
            "the cycle's duration is {} s; it must be in [{lo}, {hi}] s ({} frames of {})",
            crate::error::number(cycle.duration),
            features::FRAMES,
            bounds::FRAME_TIME
        )));
    }
    Ok(features::playback(&cycle, model.skeleton(), cycles))
}

/// A canonical motion as a SourceMotion in metres (joint names and hierarchy of the canonical
/// skeleton), for `bvh::write`.
pub fn to_source(motion: &Motion, source: &str) -> SourceMotion {
    let joints = motion
        .skeleton
        .joints
        .iter()
        .map(|j| SourceJoint {
            name: j.name.clone(),
            parent: usize::try_from(j.parent).ok(),
            offset: DVec3::from_array(j.offset),
            end_site: j.end_site.map(DVec3::from_array),
        })
        .collect();
    let frames = motion
        .frames
        .iter()
        .map(|p| SourceFrame { root_position: p.root_position, rotations: p.rotations.clone() })
        .collect();
    SourceMotion { source: source.to_string(), joints, frame_time: motion.frame_time, frames }
}

/// Mean and worst joint-position error (metres) between two feature vectors, over every joint
/// and frame of one cycle on the model's skeleton, root motion included.
///
/// # Errors
/// As `motion`.
pub fn position_error(model: &Model, a: &[f32], b: &[f32]) -> Result<(f64, f64)> {
    let (ma, mb) = (motion(model, a, 1)?, motion(model, b, 1)?);
    let (mut sum, mut worst, mut count) = (0.0, 0.0f64, 0usize);
    for (pa, pb) in ma.frames.iter().zip(&mb.frames) {
        let (wa, _) = model.skeleton().world(pa);
        let (wb, _) = model.skeleton().world(pb);
        for (x, y) in wa.iter().zip(&wb) {
            let e = (*x - *y).length();
            sum += e;
            worst = worst.max(e);
            count += 1;
        }
    }
    Ok((sum / count as f64, worst))
}

/// Joint-position error (metres) of every sample rebuilt from its first `components` scores
/// and the mean, against the sample itself: (mean over samples of each one's mean, worst
/// joint and frame of any sample).
///
/// # Errors
/// `Error::Param` when components is not in 0..=k.
pub fn error_from_mean(model: &Model, components: usize) -> Result<(f64, f64)> {
    let (mut sum, mut worst) = (0.0, 0.0f64);
    for j in 0..model.sample_count() {
        let full = features(model, &[], Base::Sample(j))?;
        let (mean, max) = position_error(model, &full, &sample_from_mean(model, j, components)?)?;
        sum += mean;
        worst = worst.max(max);
    }
    Ok((sum / model.sample_count() as f64, worst))
}
