//! The floor a capture's feet stand on: a plane fitted through the planted foot joints, and the
//! motion turned so that plane is level.
//!
//! Capture floors are not always level with the capture's Y axis (08_10's left foot lands
//! 3.3 cm higher one stride later; 08_05 rises 4 cm over 2.5 s). A floor height estimated frame
//! by frame follows that slope in steps of centimetres within a cycle, moving the whole body
//! up and down under planted feet. A plane through the planted joints instead (one slope for
//! the trial, one height per joint: an ankle stands higher than a toe) is removed by one rigid
//! turn of the whole motion, which keeps every planted foot where it was and every height above
//! the floor as the subject had it.

use super::FLOOR_WINDOW;
use crate::skeleton::{Motion, LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE};
use glam::{DQuat, DVec3};

/// A joint sample counts as planted for the fit below this horizontal speed (m/s) ...
const PLANTED_SPEED: f64 = 0.3;
/// ... and within this height (metres) of its lowest level within `FLOOR_WINDOW` seconds (the
/// window `cycles::contacts` takes a joint's planted height over).
const PLANTED_HEIGHT: f64 = 0.02;
/// A fitted slope steeper than this (rise per metre) is not a floor but a bad fit: keep level.
const MAX_SLOPE: f64 = 0.1;
/// Metres of spread (RMS) below which the planted points do not fix the slope in a direction.
const RIDGE: f64 = 0.1;

/// World positions (metres) of the four foot joints (ankles and toes) in every frame.
pub fn foot_tracks(motion: &Motion) -> Vec<[DVec3; 4]> {
    let feet = [LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE];
    motion
        .frames
        .iter()
        .map(|p| {
            let (pos, _) = motion.skeleton.world(p);
            feet.map(|j| pos[j])
        })
        .collect()
}

/// The slope (dy/dx, dy/dz) of the plane through the planted foot joints of `track` (frames
/// `dt` seconds apart); zero where there are too few planted samples to fit one.
pub fn slope(track: &[[DVec3; 4]], dt: f64) -> (f64, f64) {
    let n = track.len();
    if n < 3 {
        return (0.0, 0.0);
    }
    let w = ((FLOOR_WINDOW / dt).round() as usize).clamp(1, n);
    // Centred per joint, so each joint keeps its own height and only the slope is shared.
    let (mut sxx, mut sxz, mut szz, mut sxy, mut szy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut count = 0usize;
    for k in 0..4 {
        let planted: Vec<DVec3> = (0..n)
            .filter(|&f| {
                let (a, b) = (f.saturating_sub(1), (f + 1).min(n - 1));
                let d = track[b][k] - track[a][k];
                let speed = d.x.hypot(d.z) / ((b - a).max(1) as f64 * dt);
                let low = track[f.saturating_sub(w)..(f + w + 1).min(n)]
                    .iter()
                    .map(|t| t[k].y)
                    .fold(f64::INFINITY, f64::min);
                speed < PLANTED_SPEED && track[f][k].y - low < PLANTED_HEIGHT
            })
            .map(|f| track[f][k])
            .collect();
        if planted.is_empty() {
            continue;
        }
        count += planted.len();
        let mean = planted.iter().sum::<DVec3>() / planted.len() as f64;
        for p in &planted {
            let d = *p - mean;
            sxx += d.x * d.x;
            sxz += d.x * d.z;
            szz += d.z * d.z;
            sxy += d.x * d.y;
            szy += d.z * d.y;
        }
    }
    // Planted points of a straight walk spread along its line only: across it the slope is
    // not known, and the ridge keeps it near 0 there instead of fitting noise.
    let ridge = count as f64 * RIDGE * RIDGE;
    let (sxx, szz) = (sxx + ridge, szz + ridge);
    let det = sxx * szz - sxz * sxz;
    if count < 3 || det <= 0.0 {
        return (0.0, 0.0);
    }
    bounded((sxy * szz - szy * sxz) / det, (szy * sxx - sxy * sxz) / det)
}

fn bounded(a: f64, b: f64) -> (f64, f64) {
    if a.hypot(b) > MAX_SLOPE || !a.is_finite() || !b.is_finite() {
        (0.0, 0.0)
    } else {
        (a, b)
    }
}

/// The turn that makes the plane of slope (a, b) level.
pub fn levelling((a, b): (f64, f64)) -> DQuat {
    DQuat::from_rotation_arc(DVec3::new(-a, 1.0, -b).normalize(), DVec3::Y)
}

/// The turn about the origin that makes `motion`'s feet's floor plane level.
pub fn level_turn(motion: &Motion) -> DQuat {
    levelling(slope(&foot_tracks(motion), motion.frame_time))
}

/// `motion` turned about the origin so that its feet's floor plane is level.
pub fn level(motion: &Motion) -> Motion {
    let turn = level_turn(motion);
    let mut out = motion.clone();
    for p in &mut out.frames {
        p.root_position = turn * p.root_position;
        p.rotations[0] = (turn * p.rotations[0]).normalize();
    }
    out
}
