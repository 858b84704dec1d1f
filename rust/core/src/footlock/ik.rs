//! Two-bone IK for a leg: the thigh and shin turn so that the ankle reaches a target, the
//! knee bending in the plane it already bends in, and the foot keeps its world orientation.

use crate::skeleton::{Pose, Skeleton};
use glam::{DQuat, DVec3};

/// The three joints of a leg (canonical indices): hip (UpLeg), knee (Leg), ankle (Foot).
#[derive(Debug, Clone, Copy)]
pub struct Leg {
    pub hip: usize,
    pub knee: usize,
    pub ankle: usize,
}

/// Turns `pose`'s hip and knee so that the ankle lands on `target` (world, metres), as near as
/// the leg's length allows, and sets the ankle's local rotation so the foot's world rotation is
/// unchanged. `world`/`rot`: the pose's world positions and rotations before the change.
pub fn reach(
    skeleton: &Skeleton,
    pose: &mut Pose,
    leg: Leg,
    target: DVec3,
    world: &[DVec3],
    rot: &[DQuat],
) {
    let (h, k, a) = (world[leg.hip], world[leg.knee], world[leg.ankle]);
    let parent = rot[skeleton.parent(leg.hip).unwrap_or(0)];
    let (w1, w2, w3) = (rot[leg.hip], rot[leg.knee], rot[leg.ankle]);
    let l1 = skeleton.offset(leg.knee).length();
    let l2 = skeleton.offset(leg.ankle).length();
    let slack = 1e-6;
    let d = (target - h).length().clamp((l1 - l2).abs() + slack, l1 + l2 - slack);
    // The knee's interior angle now and as the distance needs it (law of cosines).
    let (u, v) = (h - k, a - k);
    let now = u.angle_between(v);
    let wanted = ((l1 * l1 + l2 * l2 - d * d) / (2.0 * l1 * l2)).clamp(-1.0, 1.0).acos();
    // A straight leg has no bending plane: flex about the thigh's own lateral axis (+X at rest,
    // facing +Z), negated so that a smaller angle bends the knee forward.
    let axis = u.cross(v).try_normalize().unwrap_or_else(|| -(w1 * DVec3::X));
    let bend = DQuat::from_axis_angle(axis, wanted - now);
    let w2_bent = bend * w2;
    let ankle_bent = k + w2_bent * skeleton.offset(leg.ankle);
    let swing = DQuat::from_rotation_arc(
        (ankle_bent - h).normalize(),
        (target - h).try_normalize().unwrap_or((ankle_bent - h).normalize()),
    );
    let w1_new = swing * w1;
    let w2_new = swing * w2_bent;
    pose.rotations[leg.hip] = (parent.inverse() * w1_new).normalize();
    pose.rotations[leg.knee] = (w1_new.inverse() * w2_new).normalize();
    pose.rotations[leg.ankle] = (w2_new.inverse() * w3).normalize();
}
