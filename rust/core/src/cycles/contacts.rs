//! Foot contacts of a captured trial: per frame, whether each foot is planted (its ankle or toe
//! low and slow, near its own lowest height around that frame), and where contacts begin and end.

use super::{floor, FLOOR_WINDOW};
use crate::skeleton::Motion;
use crate::{Error, Result};

/// A joint counts as planted within this height (metres) above its lowest level in the trial.
pub(crate) const CONTACT_HEIGHT: f64 = 0.05;
/// ... and below this horizontal speed (m/s).
pub(crate) const CONTACT_SPEED: f64 = 0.9;
/// Contacts shorter than this (seconds) are noise; so are gaps shorter than MIN_SWING, which
/// split one contact in two where the heel has lifted and the toe is not yet low enough.
pub(crate) const MIN_CONTACT: f64 = 0.025;
pub(crate) const MIN_SWING: f64 = 0.1;

/// Per-frame contact flags of both feet and the floor height (metres).
#[derive(Debug, Clone)]
pub struct Contacts {
    /// The lowest foot joint of the trial: on a levelled motion (`floor::level`), the floor.
    pub floor: f64,
    pub left: Vec<bool>,
    pub right: Vec<bool>,
}

/// Per frame, whether each foot is in contact (its ankle or toe low and slow, near its lowest
/// height around that frame), and the floor height.
///
/// # Errors
/// `Error::Data` when the motion has too few frames for a gait cycle.
pub fn contacts(motion: &Motion) -> Result<Contacts> {
    let n = motion.frames.len();
    if n < 8 {
        return Err(Error::Data(format!("only {n} frames: too short for a gait cycle")));
    }
    let track = floor::foot_tracks(motion);
    let dt = motion.frame_time;
    // At most n: a tiny frame time from a file must not overflow f + w below.
    let w = ((FLOOR_WINDOW / dt).round() as usize).min(n);
    // planted[k][f]: joint k's lowest height near frame f.
    let planted: Vec<Vec<f64>> = (0..4)
        .map(|k| {
            (0..n)
                .map(|f| {
                    track[f.saturating_sub(w)..(f + w + 1).min(n)]
                        .iter()
                        .map(|t| t[k].y)
                        .fold(f64::INFINITY, f64::min)
                })
                .collect()
        })
        .collect();
    let floor = planted.iter().flatten().copied().fold(f64::INFINITY, f64::min);
    let near = |f: usize, k: usize| {
        let (a, b) = (f.saturating_sub(1), (f + 1).min(n - 1));
        let d = track[b][k] - track[a][k];
        let speed = (d.x * d.x + d.z * d.z).sqrt() / ((b - a) as f64 * dt);
        track[f][k].y - planted[k][f] < CONTACT_HEIGHT && speed < CONTACT_SPEED
    };
    let foot = |ankle: usize, toe: usize| {
        let raw: Vec<bool> = (0..n).map(|f| near(f, ankle) || near(f, toe)).collect();
        let frames = |t: f64| (t / dt).ceil() as usize;
        clean_runs(clean_runs(raw, false, frames(MIN_SWING)), true, frames(MIN_CONTACT))
    };
    Ok(Contacts { floor, left: foot(0, 1), right: foot(2, 3) })
}

/// Flips runs of `value` shorter than `min` frames that have both neighbours.
fn clean_runs(mut flags: Vec<bool>, value: bool, min: usize) -> Vec<bool> {
    let mut f = 0;
    while f < flags.len() {
        let start = f;
        while f < flags.len() && flags[f] == flags[start] {
            f += 1;
        }
        if flags[start] == value && start > 0 && f < flags.len() && f - start < min {
            flags[start..f].iter_mut().for_each(|x| *x = !value);
        }
    }
    flags
}

/// First frames of contacts with a known onset (a contact already under way at frame 0 is not a strike).
pub fn strikes(contact: &[bool]) -> Vec<usize> {
    (1..contact.len()).filter(|&f| contact[f] && !contact[f - 1]).collect()
}

/// Last frames of contacts that end inside the clip, plus one.
pub fn lift_offs(contact: &[bool]) -> Vec<usize> {
    (1..contact.len()).filter(|&f| !contact[f] && contact[f - 1]).collect()
}
