//! Animator-ready export: a gait's cycle turned into the motion a file holds, with the options
//! an animator picks (`options`). One transform for every writer (BVH here, GLB, the app's
//! export dialog, a set's zip): the loop resampled to a whole number of frames per cycle at the
//! chosen frame rate (keeping the stride or the speed), the path straightened, feet locked, the
//! root held in place, cycles repeated, a rest-pose frame put first, lengths in the chosen unit.
//! Writers only serialise.

mod file;
mod options;
mod path;
pub mod resample;
mod tpose;

pub use crate::cycles::Looped;
pub use file::encode;
pub use options::{
    ExportOptions, Format, Keep, Units, CYCLES_RANGE, DEFAULT_CYCLES, DEFAULT_FPS, FPS_RANGE,
};
pub use resample::frames_per_cycle;

use crate::cycles::Cycle;
use crate::features::FeatureKind;
use crate::model::Model;
use crate::motion::{SourceFrame, SourceJoint, SourceMotion};
use crate::skeleton::{Pose, Skeleton};
use crate::{features, footlock, Error, Result};
use glam::DVec3;

/// The most frames one exported cycle may have (a 400 s cycle at 240 fps).
const MAX_FRAMES_PER_CYCLE: f64 = 96_000.0;

/// The motion a file holds and what a manifest records about it.
#[derive(Debug, Clone, PartialEq)]
pub struct Prepared {
    /// Canonical joints and hierarchy; lengths in `options.units`; `frame_time` = 1 / fps.
    pub motion: SourceMotion,
    pub options: ExportOptions,
    /// Frames per second (= options.fps).
    pub fps: u32,
    /// Frames in `motion`, the rest-pose frame included when `options.tpose`.
    pub frames: usize,
    /// Frames per gait cycle: round(duration * fps).
    pub frames_per_cycle: usize,
    /// Seconds per cycle after resampling (frames_per_cycle / fps).
    pub cycle_duration: f64,
    /// Horizontal root speed along the path in metres per second, whatever the units; with
    /// `in_place` the speed the character would have travelled at.
    pub speed: f64,
    /// The frame after the last (frame 0 of the next cycle), same units and options: a looping
    /// clip (GLB) ends on it, so that the clip lasts `frames` / fps and the loop has no seam.
    pub closing: SourceFrame,
    /// Things the animator should know (e.g. a gait whose contacts could not be found was
    /// exported without foot lock), each naming the gait.
    pub warnings: Vec<String>,
}

/// The export of one gait cycle on `skeleton` (metres); `name` names the gait in the file's
/// source field and in warnings (e.g. "individual 480").
///
/// # Errors
/// `Error::Param` for bad options, `Error::Data` for a cycle whose duration is not > 0.
pub fn prepare(
    cycle: &Cycle,
    skeleton: &Skeleton,
    name: &str,
    options: &ExportOptions,
) -> Result<Prepared> {
    options.validate()?;
    if !(cycle.duration.is_finite() && cycle.duration > 0.0) {
        return Err(Error::Data(format!(
            "the cycle's duration is {} s; it must be > 0 ({name})",
            cycle.duration
        )));
    }
    // An enormous duration (an individual far outside the data) would ask for millions of
    // frames; a short one is given at least two (`resample::frames_per_cycle`).
    let n = (cycle.duration * options.fps as f64).round();
    if n > MAX_FRAMES_PER_CYCLE {
        return Err(Error::Data(format!(
            "the cycle's duration is {} s: {n} frames at {} fps, more than {MAX_FRAMES_PER_CYCLE} ({name})",
            cycle.duration, options.fps
        )));
    }
    let mut warnings = Vec::new();
    let source = Looped::from_cycle(cycle);
    let mut looped = resample::resample_keeping(&source, options.fps, options.keep);
    if options.straight {
        looped = path::straighten(&looped);
    }
    if options.foot_lock {
        match footlock::lock(&looped, skeleton) {
            Ok(locked) => looped = locked.looped,
            Err(e) => warnings.push(format!("{name}: exported without foot lock: {e}")),
        }
    }
    let speed = looped.speed();
    let mut frames = looped.expand(options.cycles as usize);
    // The closing frame (the next cycle's first) goes through the same steps as the others.
    frames.push(looped.at(frames.len() as i64));
    if options.in_place {
        path::in_place(&mut frames, &looped);
    }
    if options.tpose {
        let rest = tpose::rest_frame(skeleton, &frames[..frames.len() - 1]);
        frames.insert(0, rest);
    }
    let mut motion = to_source(skeleton, &frames, 1.0 / options.fps as f64, name, options.units);
    let closing = motion.frames.pop().expect("the closing frame was pushed above");
    Ok(Prepared {
        closing,
        frames: motion.frames.len(),
        motion,
        options: options.clone(),
        fps: options.fps,
        frames_per_cycle: looped.len(),
        cycle_duration: looped.duration,
        speed,
        warnings,
    })
}

/// `prepare` for a natural-unit feature vector of `model` (an individual's reconstruction).
/// A Fourier model's cycle is a continuous periodic function, so it is sampled straight at the
/// export's frames (`features::decode_frames`) and the resampling then has nothing to
/// interpolate; the other kinds are resampled from their 64 frames.
///
/// # Errors
/// As `prepare`, and `features::decode`'s for a feature vector of the wrong length.
pub fn prepare_features(
    model: &Model,
    x: &[f32],
    name: &str,
    options: &ExportOptions,
) -> Result<Prepared> {
    options.validate()?;
    prepare(&cycle_of(model, x, options.fps)?, model.skeleton(), name, options)
}

/// The cycle an export of feature vector `x` at `fps` starts from: a Fourier model's decoded
/// straight at the export's frames per cycle, any other's 64 frames.
///
/// # Errors
/// `features::decode`'s for a feature vector of the wrong length.
pub fn cycle_of(model: &Model, x: &[f32], fps: u32) -> Result<Cycle> {
    let cycle = features::decode(x)?;
    if let FeatureKind::Fourier { .. } = model.features() {
        let n = (cycle.duration * fps as f64).round();
        // Out-of-range durations are left for `prepare` to refuse with its own message.
        if cycle.duration > 0.0 && n <= MAX_FRAMES_PER_CYCLE {
            return features::decode_frames(x, frames_per_cycle(cycle.duration, fps));
        }
    }
    Ok(cycle)
}

/// Canonical poses as a SourceMotion in `units`.
fn to_source(
    skeleton: &Skeleton,
    frames: &[Pose],
    frame_time: f64,
    source: &str,
    units: Units,
) -> SourceMotion {
    let k = units.per_metre();
    let joints = skeleton
        .joints
        .iter()
        .map(|j| SourceJoint {
            name: j.name.clone(),
            parent: usize::try_from(j.parent).ok(),
            offset: DVec3::from_array(j.offset) * k,
            end_site: j.end_site.map(|e| DVec3::from_array(e) * k),
        })
        .collect();
    let frames = frames
        .iter()
        .map(|p| SourceFrame { root_position: p.root_position * k, rotations: p.rotations.clone() })
        .collect();
    SourceMotion { source: source.to_string(), joints, frame_time, frames }
}
