//! Building the model from a data folder: trials -> canonical motions -> cycles -> features -> PCA.
//!
//! Every subject has its own skeleton; the model has one, the trial-wise mean. Each cycle is
//! moved onto it with the subject's stride and footprints kept (`cycles::plant`), so that the
//! model's skeleton plants its feet where the subject did when it replays the cycle.

use super::{unpack, Layout, Model, Ranges, Sample, Stored, Weights};
use crate::cycles::plant::{self, Planted};
use crate::cycles::{self, Cycle};
use crate::dataset::{self, Trial};
use crate::features::{self, FeatureKind, Transform, FRAMES, PER_FRAME};
use crate::motion::CMU_UNITS_TO_METRES;
use crate::skeleton::{self, Skeleton, JOINT_COUNT, LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE};
use crate::{bounds, pca, Error, Result};
use std::path::Path;

/// A trial that gave no sample, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct LeftOut {
    pub source: String,
    pub reason: String,
}

/// One cycle of a trial on its own subject's skeleton.
#[derive(Debug, Clone)]
pub struct SampleCycle {
    pub sample: Sample,
    pub skeleton: Skeleton,
    pub cycle: Cycle,
    /// The subject's feet as captured over the cycle (`cycles::plant`).
    pub feet: cycles::FootPaths,
}

#[derive(Debug, Clone)]
pub struct Built {
    pub model: Model,
    pub trials: Vec<Trial>,
    pub left_out: Vec<LeftOut>,
}

/// The cycles of every trial under `dir` (one per trial, or all with `all_cycles`). A file that
/// cannot be read is an error; a trial without a clean cycle is left out with the reason.
///
/// # Errors
/// What `dataset::list`, `Trial::load` and `skeleton::retarget` return for a file that
/// cannot be read or retargeted.
pub fn collect(
    dir: &Path,
    all_cycles: bool,
) -> Result<(Vec<Trial>, Vec<SampleCycle>, Vec<LeftOut>)> {
    let trials = dataset::list(dir)?;
    let mut cycles = Vec::new();
    let mut left_out = Vec::new();
    for t in &trials {
        let motion = skeleton::retarget(&t.load()?, CMU_UNITS_TO_METRES).map_err(|e| {
            // The bones of an ASF/AMC trial are in its skeleton file: name that one too.
            match (&t.skeleton, e) {
                (Some(asf), Error::Data(m)) => {
                    Error::Data(format!("{m} (skeleton {})", asf.display()))
                }
                (_, e) => e,
            }
        })?;
        match cycles::extract(&motion, all_cycles) {
            Ok(found) => cycles.extend(found.into_iter().map(|f| SampleCycle {
                sample: Sample {
                    source: t.source.clone(),
                    subject: t.subject.clone(),
                    trial: t.trial.clone(),
                    label: t.label,
                    start_frame: f.start_frame,
                    end_frame: f.end_frame,
                    wrapped: f.wrapped,
                },
                skeleton: motion.skeleton.clone(),
                cycle: f.cycle,
                feet: f.feet,
            })),
            Err(e) => left_out.push(LeftOut { source: t.source.clone(), reason: e.to_string() }),
        }
    }
    Ok((trials, cycles, left_out))
}

/// The time-domain model of every trial under `dir`, with the trials read and those left out.
///
/// # Errors
/// As `collect`, then `fit`.
pub fn build(dir: &Path, all_cycles: bool) -> Result<Built> {
    build_features(dir, all_cycles, FeatureKind::Time)
}

/// The model of the trials under `dir` on `features` (checked before anything is read).
///
/// # Errors
/// `Error::Param` for feature parameters out of range, then as `collect` and `fit`.
pub fn build_features(dir: &Path, all_cycles: bool, features: FeatureKind) -> Result<Built> {
    features.validate()?;
    let (trials, cycles, left_out) = collect(dir, all_cycles)?;
    let model = fit_features(&cycles, features)?;
    Ok(Built { model, trials, left_out })
}

/// The time-domain model of these cycles, with the standard weights.
///
/// # Errors
/// `Error::Data` when there are too few cycles for the PCA (3) or their skeletons cannot
/// be averaged.
pub fn fit(cycles: &[SampleCycle]) -> Result<Model> {
    fit_features(cycles, FeatureKind::Time)
}

/// The model of these cycles on `features`, with the standard weights. The PCA runs on the
/// coefficients (fewer values, so faster); the joint ranges come from the cycles themselves,
/// so every kind is measured against the same data.
///
/// # Errors
/// `Error::Param` for feature parameters out of range, then as `fit`.
pub fn fit_features(cycles: &[SampleCycle], features: FeatureKind) -> Result<Model> {
    features.validate()?;
    let skeletons: Vec<Skeleton> = cycles.iter().map(|c| c.skeleton.clone()).collect();
    let skeleton = Skeleton::mean(&skeletons)?;
    let planted = Planted::mean(&cycles.iter().map(|c| c.feet.planted()).collect::<Vec<_>>());
    let time: Vec<Vec<f64>> = cycles
        .iter()
        .map(|c| {
            let (cycle, _) = plant::onto(&c.cycle, &c.feet, (&c.skeleton, &skeleton), planted);
            let x: Vec<f64> = features::encode(&cycle).iter().map(|&v| v as f64).collect();
            check_root_height(&x, &c.sample)?;
            Ok(x)
        })
        .collect::<Result<_>>()?;
    let weights = Weights::standard();
    let ranges = ranges(&time, &skeleton)?;
    let transform = Transform::new(features);
    let coefficients: Vec<Vec<f64>> = time.iter().map(|x| transform.forward(x)).collect();
    let p = pca::fit(&coefficients, &features.weights(&weights.per_feature()))?;
    let narrow = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<f32>>();
    let arrays = Stored { mean: narrow(&p.mean), components: narrow(&p.components) };
    let (stored, mean, components) = unpack(features, arrays);
    let model = Model {
        skeleton,
        samples: cycles.iter().map(|c| c.sample.clone()).collect(),
        layout: Layout::current(),
        features,
        weights,
        ranges,
        stored,
        mean,
        components,
        eigenvalues: p.eigenvalues,
        sigma: p.sigma,
        scores: p.scores,
    };
    // What the loader would refuse must not be written; the checks above name the trial for
    // the causes the readers' bounds leave open, this catches the rest.
    super::check::plausible(&model).map_err(|e| {
        Error::Data(format!("the model of these {} cycles would not load: {e}", cycles.len()))
    })?;
    Ok(model)
}

/// Hips height above the floor within `bounds::ROOT_HEIGHT_METRES` in every frame.
fn check_root_height(x: &[f64], sample: &Sample) -> Result<()> {
    let limit = bounds::ROOT_HEIGHT_METRES;
    match (0..FRAMES).map(|f| x[f * PER_FRAME + 1]).find(|y| !(-limit..=limit).contains(y)) {
        Some(y) => Err(Error::Data(format!(
            "{} (frames {}..{}): the hips are {} m above the floor; beyond {limit} m is implausible",
            sample.source,
            sample.start_frame,
            sample.end_frame,
            crate::error::number(y)
        ))),
        None => Ok(()),
    }
}

/// Rotation ranges and planted foot heights over the samples, on the model's skeleton.
fn ranges(features: &[Vec<f64>], skeleton: &Skeleton) -> Result<Ranges> {
    let mut rotation_min = vec![f64::INFINITY; 3 * JOINT_COUNT];
    let mut rotation_max = vec![f64::NEG_INFINITY; 3 * JOINT_COUNT];
    let (mut ankles, mut toes) = (Vec::new(), Vec::new());
    for x in features {
        for f in 0..FRAMES {
            for (a, v) in x[f * PER_FRAME + 3..(f + 1) * PER_FRAME].iter().enumerate() {
                rotation_min[a] = rotation_min[a].min(*v);
                rotation_max[a] = rotation_max[a].max(*v);
            }
        }
        let narrow: Vec<f32> = x.iter().map(|&v| v as f32).collect();
        for pose in &features::decode(&narrow)?.frames {
            let (pos, _) = skeleton.world(pose);
            ankles.extend([pos[LEFT_ANKLE].y, pos[RIGHT_ANKLE].y]);
            toes.extend([pos[LEFT_TOE].y, pos[RIGHT_TOE].y]);
        }
    }
    Ok(Ranges {
        rotation_min,
        rotation_max,
        planted_ankle: cycles::percentile(ankles, cycles::LOW_PERCENTILE),
        planted_toe: cycles::percentile(toes, cycles::LOW_PERCENTILE),
    })
}
