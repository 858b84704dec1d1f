//! Naturalness measured: foot skating, ground penetration, joint range, loop jump.
//!
//! Every measure works on one cycle rebuilt from a feature vector on the model's skeleton
//! (forward kinematics in metres), played twice so the seam into the next loop is seen.
//! The floor is y = 0; a foot joint (ankle, toe) counts as within 5 cm of the ground when it
//! is within 5 cm of its planted height (`model::Ranges`, from the data), because the joints
//! sit above the sole. A foot skates when both its joints are that low and even the slower
//! of the two moves faster than 0.5 m/s: a planted foot rolls over its heel or its toe, so one
//! of them stands still, and a swinging toe that passes low over the floor is not skating.

pub mod acceleration;
pub mod samples;
pub mod sliding;

use crate::features::{rotation_vector, FRAMES};
use crate::model::Model;
use crate::reconstruct;
use crate::skeleton::{Motion, JOINT_COUNT, LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE};
use crate::Result;
use glam::DVec3;
use serde::Serialize;

/// A foot joint this close (metres) to its planted height is on the ground.
use crate::cycles::GROUND_BAND;
/// A foot joint on the ground moving faster than this (m/s, horizontally) skates.
pub const SKATE_SPEED: f64 = 0.5;
/// Below this (radians) a rotation component is inside the data's range (f32 rounding).
const RANGE_SLACK: f64 = 1e-5;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Metrics {
    /// Fraction of the 64 frames in which a foot joint on the ground skates.
    pub skating_fraction: f64,
    /// Horizontal distance slid by skating feet over the cycle (the slower joint's, both feet
    /// summed), centimetres.
    pub sliding_cm: f64,
    /// Worst depth of a foot joint below its planted height, or of any joint below the floor, centimetres.
    pub penetration_cm: f64,
    /// Frames in which some joint's rotation vector leaves the per-axis range seen in the data.
    pub out_of_range_frames: usize,
    /// Worst excess over that range, degrees.
    pub range_excess_deg: f64,
    /// How much the step from the last frame into the next loop's first frame differs from
    /// the step before it, worst joint: centimetres of position, degrees of local rotation.
    pub loop_jump_cm: f64,
    pub loop_jump_deg: f64,
}

/// The naturalness figures of a feature vector's motion, over two loops of its cycle.
///
/// # Errors
/// As `reconstruct::motion` on `features`.
pub fn measure(model: &Model, features: &[f32]) -> Result<Metrics> {
    let motion = reconstruct::motion(model, features, 2)?;
    let world: Vec<_> = motion.frames.iter().map(|p| model.skeleton().world(p).0).collect();
    let dt = motion.frame_time;
    let r = model.ranges();
    let feet = [[LEFT_ANKLE, LEFT_TOE], [RIGHT_ANKLE, RIGHT_TOE]];
    let planted = |j: usize| {
        if j == LEFT_ANKLE || j == RIGHT_ANKLE {
            r.planted_ankle
        } else {
            r.planted_toe
        }
    };
    let (mut skating_frames, mut sliding, mut depth) = (0, 0.0, 0.0f64);
    for f in 0..FRAMES {
        let mut skated = false;
        for foot in feet {
            let mut low = true;
            let mut slide = f64::INFINITY;
            for j in foot {
                let (p, q) = (world[f][j], world[f + 1][j]);
                slide = slide.min(((q.x - p.x).powi(2) + (q.z - p.z).powi(2)).sqrt());
                low &= p.y - planted(j) < GROUND_BAND;
                depth = depth.max(planted(j) - p.y);
            }
            if low && slide / dt > SKATE_SPEED {
                skated = true;
                sliding += slide;
            }
        }
        skating_frames += skated as usize;
        depth = depth.max(-world[f].iter().map(|p| p.y).fold(f64::INFINITY, f64::min));
    }
    let (mut out_frames, mut excess) = (0, 0.0f64);
    for pose in &motion.frames[..FRAMES] {
        let mut out = false;
        for (j, q) in pose.rotations.iter().enumerate() {
            let v = rotation_vector(*q).to_array();
            for (a, x) in v.iter().enumerate() {
                let e = (x - r.rotation_max[3 * j + a]).max(r.rotation_min[3 * j + a] - x);
                if e > RANGE_SLACK {
                    out = true;
                    excess = excess.max(e);
                }
            }
        }
        out_frames += out as usize;
    }
    // The step from the last frame into the next loop's first against the step before it.
    let (loop_jump_cm, loop_jump_deg) = second_difference(&motion, &world, FRAMES - 1);
    Ok(Metrics {
        skating_fraction: skating_frames as f64 / FRAMES as f64,
        sliding_cm: 100.0 * sliding,
        penetration_cm: 100.0 * depth.max(0.0),
        out_of_range_frames: out_frames,
        range_excess_deg: excess.to_degrees(),
        loop_jump_cm,
        loop_jump_deg,
    })
}

/// Second difference of a played-back motion at frame `f` (1 <= f < frames - 1: the step into
/// f + 1 against the step into f), worst joint: centimetres of world position (`world`: each
/// frame's joint positions in metres), degrees of local rotation. A hitch the eye sees is an
/// acceleration, which is what this measures; `measure` takes it at the loop seam.
pub fn second_difference(motion: &Motion, world: &[Vec<DVec3>], f: usize) -> (f64, f64) {
    let (a, b, c) = (f - 1, f, f + 1);
    let cm = (0..JOINT_COUNT)
        .map(|j| ((world[c][j] - world[b][j]) - (world[b][j] - world[a][j])).length())
        .fold(0.0, f64::max);
    let deg = (0..JOINT_COUNT)
        .map(|j| {
            let q = |f: usize| motion.frames[f].rotations[j];
            (q(b) * (q(a).inverse() * q(b))).angle_between(q(c))
        })
        .fold(0.0, f64::max);
    (100.0 * cm, deg.to_degrees())
}

/// The loop seam of one cycle against the frames inside it, each (cm, degrees) as
/// `second_difference` measures them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeamProfile {
    /// At frame 63 (62, 63 -> the next loop's 0) and at frame 64 (63 -> 0, 1).
    pub seam: [(f64, f64); 2],
    /// Mean and worst over frames 1..=62.
    pub inside_mean: (f64, f64),
    pub inside_worst: (f64, f64),
}

/// The seam profile of a feature vector played twice on the model's skeleton.
///
/// # Errors
/// As `reconstruct::motion` (a bad feature vector or a duration that is not > 0).
pub fn seam_profile(model: &Model, features: &[f32]) -> Result<SeamProfile> {
    let motion = reconstruct::motion(model, features, 2)?;
    let world: Vec<_> = motion.frames.iter().map(|p| model.skeleton().world(p).0).collect();
    let d: Vec<(f64, f64)> = (1..=FRAMES).map(|f| second_difference(&motion, &world, f)).collect();
    let inside = &d[..FRAMES - 2];
    let n = inside.len() as f64;
    Ok(SeamProfile {
        seam: [d[FRAMES - 2], d[FRAMES - 1]],
        inside_mean: (
            inside.iter().map(|x| x.0).sum::<f64>() / n,
            inside.iter().map(|x| x.1).sum::<f64>() / n,
        ),
        inside_worst: inside.iter().fold((0.0, 0.0), |w, x| (w.0.max(x.0), w.1.max(x.1))),
    })
}
