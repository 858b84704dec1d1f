//! Foot sliding of every sample of a model against the raw capture segment it was cut from:
//! the capture on the subject's own skeleton at its own rate, and the sample rebuilt with all
//! its components on the model's skeleton, as a file written from it plays (one cycle, its
//! 64 frames and the step into the next loop).

use super::sliding::{self, Sliding};
use crate::dataset::Trial;
use crate::model::Model;
use crate::motion::CMU_UNITS_TO_METRES;
use crate::reconstruct::{self, Base};
use crate::{features, skeleton, Error, Result};
use serde::Serialize;

/// Issue 7's allowance over the raw capture: x 1.25 + 1 cm.
pub fn within_raw(rebuilt: f64, raw: f64) -> bool {
    rebuilt <= raw * 1.25 + 0.01
}

#[derive(Debug, Clone, Serialize)]
pub struct SampleSliding {
    pub source: String,
    pub raw: Sliding,
    pub rebuilt: Sliding,
}

/// Every sample of `model` against its trial in `trials`.
///
/// # Errors
/// `Error::Data` for a sample whose trial is missing; the readers' errors for a trial that does not read.
pub fn per_sample(trials: &[Trial], model: &Model) -> Result<Vec<SampleSliding>> {
    (0..model.sample_count())
        .map(|j| {
            let s = &model.samples()[j];
            let trial = trials.iter().find(|t| t.source == s.source).ok_or_else(|| {
                Error::Data(format!("{}: the data holds no trial of this name", s.source))
            })?;
            Ok(SampleSliding {
                source: s.source.clone(),
                raw: raw(trial, s.start_frame, s.end_frame)?,
                rebuilt: rebuilt(model, j)?,
            })
        })
        .collect()
}

/// The capture's frames start..=end (end is the next cycle's first frame). A wrapped cycle's
/// end lies past the clip: the clip's last period stands in for it.
fn raw(trial: &Trial, start: usize, end: usize) -> Result<Sliding> {
    let motion = skeleton::retarget(&trial.load()?, CMU_UNITS_TO_METRES)?;
    let period = end - start;
    let last = motion.frames.len() - 1;
    let start = start.min(last.saturating_sub(period));
    let world: Vec<_> = motion.frames[start..=(start + period).min(last)]
        .iter()
        .map(|p| motion.skeleton.world(p).0)
        .collect();
    let cycles = (world.len() - 1) as f64 / period as f64;
    Ok(sliding::measure(&world, motion.frame_time, cycles))
}

fn rebuilt(model: &Model, j: usize) -> Result<Sliding> {
    let x = reconstruct::features(model, &[], Base::Sample(j))?;
    let motion = reconstruct::motion(model, &x, 2)?;
    let world: Vec<_> =
        motion.frames[..=features::FRAMES].iter().map(|p| model.skeleton().world(p).0).collect();
    Ok(sliding::measure(&world, motion.frame_time, 1.0))
}
