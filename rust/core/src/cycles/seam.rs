//! Closing the loop of a gait cycle: the pose where the cycle ends (the source's pose one
//! period on) is turned back, progressively over the period, onto the pose it starts from.
//!
//! Two strides of one person differ, so the source pose at the next left strike is not the
//! pose at this one: played as a loop, the cycle would jump at every seam. `Seam` holds that
//! mismatch (every joint's rotation, the root's rotation and height) and takes a share
//! `u` of it off the pose at period phase `u` (0 at the period's start, 1 at its end), so the
//! end meets the start exactly and a joint moves by at most its own mismatch.
//!
//! The share is linear in the phase (a frame f of F gets f / F). On a loop the ramp's slope is
//! the same on both sides of the seam, so every frame-to-frame step changes by the same
//! 1/F of the mismatch and every second difference (an acceleration: what the eye sees as a
//! hitch, and what `metrics::loop_jump_*` measures) stays as the data has it. A smooth step
//! (3u^2 - 2u^3) would keep the seam's steps but add accelerations of up to 6/F^2 of the
//! mismatch inside the cycle, and its flat ends buy nothing where there is no end.

use crate::skeleton::{rotation_vector, Pose};
use glam::{DQuat, DVec3};

/// The mismatch between a period's end pose and its start pose (both in one frame).
#[derive(Debug, Clone, PartialEq)]
pub struct Seam {
    /// Per joint, the rotation vector (radians) of end * start^-1: for the root in the pose's
    /// world frame, for the others in the parent's frame.
    rotations: Vec<DVec3>,
    /// Root height above the floor at the end minus at the start, metres.
    height: f64,
}

impl Seam {
    /// `end` and `start` with root heights above the floor (metres). The root's horizontal
    /// position needs no closing: the cycle's frame puts the end on the travel line, one
    /// forward displacement on (x = 0, z = displacement), where the next loop starts.
    pub fn between(end: &Pose, end_height: f64, start: &Pose, start_height: f64) -> Seam {
        let rotations = end
            .rotations
            .iter()
            .zip(&start.rotations)
            .map(|(e, s)| rotation_vector(*e * s.inverse()))
            .collect();
        Seam { rotations, height: end_height - start_height }
    }

    /// Takes the share `u` (0..=1, the period's phase) of the mismatch off `pose`.
    pub fn close(&self, pose: &mut Pose, u: f64) {
        let w = u.clamp(0.0, 1.0);
        for (q, d) in pose.rotations.iter_mut().zip(&self.rotations) {
            *q = (DQuat::from_scaled_axis(-w * *d) * *q).normalize();
        }
        pose.root_position.y -= w * self.height;
    }
}
