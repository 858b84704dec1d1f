//! The feature vector of one gait cycle (layout in docs/CONTRACTS.md) and back.
//!
//! Rotations are rotation vectors (axis * angle, radians) of the shortest rotation, so a
//! source Euler angle wrapping at +-180 degrees makes no jump unless the rotation itself
//! nears a half turn, which no joint of a gait does.

use crate::cycles::Cycle;
use crate::skeleton::{Motion, Pose, Skeleton, JOINT_COUNT};
use crate::{Error, Result};
use glam::{DQuat, DVec3};

pub mod fourier;
mod kind;
pub mod wavelet;

pub use kind::{FeatureKind, Transform};

// Defined upstream (cycles resample to FRAMES; skeleton owns rotation math) so that those
// modules need nothing from this one; re-exported because the layout is stated in their terms.
pub use crate::cycles::FRAMES;
pub use crate::skeleton::rotation_vector;
/// Values per frame: root position, root rotation, one rotation per other joint.
pub const PER_FRAME: usize = 6 + 3 * (JOINT_COUNT - 1);
/// Where the three per-cycle scalars start.
pub const SCALARS_AT: usize = FRAMES * PER_FRAME;
/// Feature-vector length d.
pub const LEN: usize = SCALARS_AT + 3;
/// Offsets of the scalars after SCALARS_AT.
pub const FORWARD: usize = 0;
pub const DURATION: usize = 1;
pub const HEADING: usize = 2;

pub fn from_rotation_vector(v: DVec3) -> DQuat {
    DQuat::from_scaled_axis(v)
}

/// The feature vector of a cycle (natural units: metres, radians, seconds).
pub fn encode(cycle: &Cycle) -> Vec<f32> {
    let mut x = Vec::with_capacity(LEN);
    for (f, pose) in cycle.frames.iter().enumerate() {
        let mut p = pose.root_position;
        p.z -= cycle.forward_displacement * f as f64 / FRAMES as f64;
        x.extend(p.to_array().map(|v| v as f32));
        for q in &pose.rotations {
            x.extend(rotation_vector(*q).to_array().map(|v| v as f32));
        }
    }
    x.extend([cycle.forward_displacement, cycle.duration, cycle.heading_change].map(|v| v as f32));
    x
}

/// The cycle a feature vector stands for. Errors on a wrong length or non-finite values.
///
/// # Errors
/// `Error::Param` ("features") when `x` is not `LEN` values long or holds a non-finite value.
pub fn decode(x: &[f32]) -> Result<Cycle> {
    if x.len() != LEN {
        return Err(Error::param("features", format!("must hold {LEN} values (got {})", x.len())));
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(Error::param("features", format!("value {i} is not finite ({})", x[i])));
    }
    let v3 = |i: usize| DVec3::new(x[i] as f64, x[i + 1] as f64, x[i + 2] as f64);
    let forward = x[SCALARS_AT + FORWARD] as f64;
    let frames = (0..FRAMES)
        .map(|f| {
            let at = f * PER_FRAME;
            let mut root_position = v3(at);
            root_position.z += forward * f as f64 / FRAMES as f64;
            let rotations =
                (0..JOINT_COUNT).map(|j| from_rotation_vector(v3(at + 3 + 3 * j))).collect();
            Pose { root_position, rotations }
        })
        .collect();
    Ok(Cycle {
        frames,
        forward_displacement: forward,
        duration: x[SCALARS_AT + DURATION] as f64,
        heading_change: x[SCALARS_AT + HEADING] as f64,
    })
}

/// The cycle of a feature vector at `frames` frames (>= 2) instead of 64: each channel's
/// Fourier series (all 64 coefficients) evaluated between the frames. The root yaw's ramp (the
/// heading change spread over the cycle) is taken out before and put back after, as the
/// Fourier model does, so that channel is periodic. For a Fourier model with fewer than 32
/// harmonics that series is the model's own continuous cycle, so the frames are exact at any
/// frame rate; for the others it is the band-limited interpolation of the frames.
/// At 64 frames it gives `decode` back (to rounding).
///
/// # Errors
/// As `decode`, and `Error::Param` when `frames` is not in 2..=100000.
pub fn decode_frames(x: &[f32], frames: usize) -> Result<Cycle> {
    if !(2..=100_000).contains(&frames) {
        return Err(Error::param("frames", format!("must be in 2..=100000 (got {frames})")));
    }
    let mut cycle = decode(x)?;
    let series = fourier::Fourier::new();
    let heading = cycle.heading_change;
    let ramp =
        |c: usize, u: f64| if c == kind::ROOT_YAW { heading * u / FRAMES as f64 } else { 0.0 };
    let coefficients: Vec<Vec<f64>> = (0..PER_FRAME)
        .map(|c| {
            let channel: Vec<f64> =
                (0..FRAMES).map(|f| x[f * PER_FRAME + c] as f64 - ramp(c, f as f64)).collect();
            series.analyse(&channel)
        })
        .collect();
    let forward = cycle.forward_displacement;
    cycle.frames = (0..frames)
        .map(|f| {
            let u = f as f64 * FRAMES as f64 / frames as f64;
            let v: Vec<f64> = coefficients
                .iter()
                .enumerate()
                .map(|(c, a)| fourier::evaluate(a, u) + ramp(c, u))
                .collect();
            let v3 = |i: usize| DVec3::new(v[i], v[i + 1], v[i + 2]);
            let mut root_position = v3(0);
            root_position.z += forward * f as f64 / frames as f64;
            let rotations = (0..JOINT_COUNT).map(|j| from_rotation_vector(v3(3 + 3 * j))).collect();
            Pose { root_position, rotations }
        })
        .collect();
    Ok(cycle)
}

/// `cycles` loops of a cycle on `skeleton`, each starting where the last one ended and turned
/// by the heading change, so a character walks by its own root motion. The first cycle is in
/// the cycle's frame (starting at the origin, facing +Z).
pub fn playback(cycle: &Cycle, skeleton: &Skeleton, cycles: usize) -> Motion {
    let mut frames = Vec::with_capacity(cycles * FRAMES);
    let mut origin = DVec3::ZERO;
    let mut heading = DQuat::IDENTITY;
    for _ in 0..cycles {
        for pose in &cycle.frames {
            let mut rotations = pose.rotations.clone();
            rotations[0] = heading * rotations[0];
            frames.push(Pose { root_position: origin + heading * pose.root_position, rotations });
        }
        origin += heading * DVec3::new(0.0, 0.0, cycle.forward_displacement);
        heading = DQuat::from_rotation_y(cycle.heading_change) * heading;
    }
    let frame_time = cycle.duration / cycle.frames.len().max(1) as f64;
    Motion { skeleton: skeleton.clone(), frame_time, frames }
}
