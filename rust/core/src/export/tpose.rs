//! The rest-pose frame that MotionBuilder-style characterisation wants first: every rotation
//! the identity (the skeleton's calibration pose, near a T-pose), standing on the motion's floor.

use crate::skeleton::{Pose, Skeleton, JOINT_COUNT};
use glam::{DQuat, DVec3};

/// The rest pose above the first frame's root, its lowest joint as low as the motion's lowest.
pub fn rest_frame(skeleton: &Skeleton, frames: &[Pose]) -> Pose {
    let lowest =
        |pose: &Pose| skeleton.world(pose).0.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
    let floor = frames.iter().map(lowest).fold(f64::INFINITY, f64::min);
    let mut rest =
        Pose { root_position: DVec3::ZERO, rotations: vec![DQuat::IDENTITY; JOINT_COUNT] };
    let under = lowest(&rest);
    let first = frames.first().map_or(DVec3::ZERO, |p| p.root_position);
    rest.root_position = DVec3::new(first.x, floor - under, first.z);
    rest
}
