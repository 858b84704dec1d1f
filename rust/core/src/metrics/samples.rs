//! Foot sliding and the largest joint acceleration of every sample of a model against the raw
//! capture segment it was cut from: the capture on the subject's own skeleton at its own rate,
//! and the sample rebuilt with all its components on the model's skeleton, as a file written
//! from it plays, resampled to the capture's rate (`export::resample`, one cycle and the step
//! into the next loop).
//!
//! Both measures (`sliding`) count steps whose ends are near the floor, so they depend on the
//! frame rate: a step is counted only when both its ends are in the band, and a coarser clip
//! loses a part-step wherever a foot crosses the band's edge (the 64 frames of a cycle, about
//! 58 a second for a walk, count up to a tenth less than 120). Raw and rebuilt are therefore
//! measured at the same rate, the capture's.
//!
//! The raw segment is measured twice: as captured (issue 7's measure: the floor is the clip's
//! lowest foot joint) and levelled (turned so the plane through its planted feet is level,
//! `cycles::floor`, as the pipeline does before it cuts the cycle). Subjects 02, 07 and 08 were
//! captured on a floor rising 1.5-2 cm a metre along the walk: measured against one lowest
//! point, their later steps stand up to 3 cm higher, so less of each swing falls within the
//! 5 cm band and the capture looks cleaner than the same motion on a level floor.

use super::acceleration::{self, Peak};
use super::sliding::{self, Sliding};
use crate::cycles::{floor, Looped};
use crate::dataset::Trial;
use crate::export::resample::resample;
use crate::model::Model;
use crate::motion::CMU_UNITS_TO_METRES;
use crate::reconstruct::{self, Base};
use crate::skeleton::Motion;
use crate::{cycles, features, skeleton, Error, Result};
use glam::{DQuat, DVec3};
use serde::Serialize;

/// Issue 7's allowance over the raw capture used until now: x 1.25 + 1 cm.
pub fn within_raw(rebuilt: f64, raw: f64) -> bool {
    rebuilt <= raw * 1.25 + 0.01
}

/// Issue 7's bar: no more than the raw capture.
pub fn no_more_than_raw(rebuilt: f64, raw: f64) -> bool {
    rebuilt <= raw
}

#[derive(Debug, Clone, Serialize)]
pub struct SampleSliding {
    pub source: String,
    /// Frames per second both are measured at (the capture's).
    pub fps: u32,
    /// The capture as it was recorded.
    pub raw: Sliding,
    /// The capture turned onto a level floor.
    pub raw_levelled: Sliding,
    pub rebuilt: Sliding,
    /// Planted slip per cycle (`sliding::stance_slip`, metres) of the capture and of the
    /// rebuilt sample, both with the contacts found on the capture (the rebuilt's by phase).
    pub raw_stance: f64,
    pub rebuilt_stance: f64,
    /// The largest joint acceleration (`acceleration::peak`) of the capture segment and of the
    /// rebuilt loop (its seam included), at the capture's rate and at `SLOW_FPS` (the capture
    /// taking every n-th frame, the largest over where the first is taken; the loop
    /// resampled). The capture's frame of a peak at `SLOW_FPS` counts in its own rate's frames.
    pub raw_peak: [Peak; 2],
    pub rebuilt_peak: [Peak; 2],
}

/// The export's default rate, at which the peaks are also measured.
pub const SLOW_FPS: u32 = 30;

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
            let motion = skeleton::retarget(&trial.load()?, CMU_UNITS_TO_METRES)?;
            let fps = (1.0 / motion.frame_time).round().max(1.0) as u32;
            // The floor fitted as the pipeline fits it, without the blank frames: with them,
            // the frames within a floor window of a blank one (whose feet stand a metre low)
            // had no planted samples, and 07_12's slope came out 0.015 where the pipeline
            // levels 0.019.
            let (first, captured) = cycles::captured(&motion)?;
            let flags = contacts(&captured, first, motion.frames.len())?;
            let turn = floor::level_turn(&captured);
            let (raw, raw_levelled, raw_stance, raw_peak) =
                raw(&motion, &flags, turn, s.start_frame, s.end_frame);
            let contact = by_phase(&flags, s.start_frame, s.end_frame);
            let (rebuilt, rebuilt_stance, rebuilt_peak) = rebuilt(model, j, fps, &contact)?;
            Ok(SampleSliding {
                source: s.source.clone(),
                fps,
                raw,
                raw_levelled,
                rebuilt,
                raw_stance,
                rebuilt_stance,
                raw_peak,
                rebuilt_peak,
            })
        })
        .collect()
}

/// Per frame of a clip of `frames` frames, whether each foot (left, right) is in contact
/// (`cycles::contacts` on `captured`, the clip without its blank frames, which count as none;
/// `first`: the index of its first frame in the clip).
fn contacts(captured: &Motion, first: usize, frames: usize) -> Result<Vec<[bool; 2]>> {
    let c = cycles::contacts(captured)?;
    let mut flags = vec![[false; 2]; first];
    flags.extend(c.left.iter().zip(&c.right).map(|(&l, &r)| [l, r]));
    flags.resize(frames, [false; 2]);
    Ok(flags)
}

/// The capture's contacts at the cycle's start..=end frames by phase: a wrapped cycle's frames
/// past the clip are those one period earlier, as the cycle was made (`cycles::extract`).
fn by_phase(flags: &[[bool; 2]], start: usize, end: usize) -> Vec<[bool; 2]> {
    let period = end - start;
    (start..=end).map(|f| flags[if f < flags.len() { f } else { f - period }]).collect()
}

/// The capture's frames start..=end (end is the next cycle's first frame), as captured and
/// levelled, its planted slip and its peak accelerations. A wrapped cycle's end lies past the
/// clip: the clip's last period stands in for it.
/// `flags` are the clip's contacts (`contacts`); `turn` levels the clip's floor.
fn raw(
    motion: &Motion,
    flags: &[[bool; 2]],
    turn: DQuat,
    start: usize,
    end: usize,
) -> (Sliding, Sliding, f64, [Peak; 2]) {
    let period = end - start;
    let last = motion.frames.len() - 1;
    let start = start.min(last.saturating_sub(period));
    let world: Vec<Vec<DVec3>> = motion.frames[start..=(start + period).min(last)]
        .iter()
        .map(|p| motion.skeleton.world(p).0)
        .collect();
    let cycles = (world.len() - 1) as f64 / period as f64;
    let level: Vec<Vec<DVec3>> =
        world.iter().map(|w| w.iter().map(|p| turn * *p).collect()).collect();
    let contact = &flags[start..start + world.len()];
    let every = ((1.0 / motion.frame_time) / f64::from(SLOW_FPS)).round().max(1.0) as usize;
    // Every phase of the coarser rate: where its frames fall is chance, and the loop's fall
    // where the export puts them.
    let slow = (0..every)
        .map(|phase| {
            let w: Vec<Vec<DVec3>> = world.iter().skip(phase).step_by(every).cloned().collect();
            acceleration::peak(&w, motion.frame_time * every as f64)
        })
        .fold(Peak::default(), |a, b| if b.value > a.value { b } else { a });
    (
        sliding::measure(&world, motion.frame_time, cycles),
        sliding::measure(&level, motion.frame_time, cycles),
        sliding::stance_slip(&world, contact, cycles),
        [acceleration::peak(&world, motion.frame_time), slow],
    )
}

/// Sample j rebuilt with all its components, resampled to `fps`, its planted slip with
/// `contact` (one cycle of flags at the capture's rate) by phase, and its peak accelerations
/// over the endless loop at `fps` and `SLOW_FPS`.
fn rebuilt(
    model: &Model,
    j: usize,
    fps: u32,
    contact: &[[bool; 2]],
) -> Result<(Sliding, f64, [Peak; 2])> {
    let x = reconstruct::features(model, &[], Base::Sample(j))?;
    let source = Looped::from_cycle(&features::decode(&x)?);
    // The loop at a rate, with one frame either side of it (the acceleration needs both
    // neighbours of every frame; the sliding measures read frames 0..=n), and its frame time.
    let at = |fps: u32| {
        let l = resample(&source, fps);
        let n = l.len() as i64;
        let world: Vec<Vec<DVec3>> =
            (-1..=n + 1).map(|k| model.skeleton().world(&l.at(k)).0).collect();
        (world, l.duration / n as f64)
    };
    let (world, dt) = at(fps);
    let n = world.len() - 3;
    let looped = &world[1..=n + 1];
    let period = (contact.len() - 1) as f64;
    let phased: Vec<[bool; 2]> = (0..=n)
        .map(|i| contact[((i as f64 * period / n as f64).round() as usize).min(contact.len() - 1)])
        .collect();
    let (slow, slow_dt) = at(SLOW_FPS);
    Ok((
        sliding::measure(looped, dt, 1.0),
        sliding::stance_slip(looped, &phased, 1.0),
        [acceleration::peak(&world, dt), acceleration::peak(&slow, slow_dt)],
    ))
}
