//! Two-bone IK for a leg: the thigh and shin turn so that the ankle reaches a target, the
//! knee bending about its own hinge, and the foot keeps its world orientation.

use crate::skeleton::{soft, Leg, Pose, Skeleton};
use glam::{DQuat, DVec3};

/// Turns `pose`'s hip and knee so that the ankle lands on `target` (world, metres), as near as
/// the leg's length allows (soft IK: a target past SOFT_FROM of the leg's length is met a
/// little short, the leg straightening smoothly rather than snapping straight), and sets the ankle's local rotation so the foot's world rotation is
/// unchanged. `world`/`rot`: the pose's world positions and rotations before the change.
///
/// The knee bends about the thigh's lateral axis (its hinge: +X at rest), by the angle that
/// puts the ankle at the target's distance from the hip (bending forward, as a knee does);
/// then the whole leg swings about the hip onto the target. A fixed hinge keeps the knee from
/// flipping sideways where the leg is nearly straight (there the plane of hip, knee and ankle
/// is undefined).
pub fn reach(
    skeleton: &Skeleton,
    pose: &mut Pose,
    leg: Leg,
    target: DVec3,
    world: &[DVec3],
    rot: &[DQuat],
) {
    let (h, k) = (world[leg.hip], world[leg.knee]);
    let parent = rot[skeleton.parent(leg.hip).unwrap_or(0)];
    let (w1, w2, w3) = (rot[leg.hip], rot[leg.knee], rot[leg.ankle]);
    let shin = w2 * skeleton.offset(leg.ankle);
    let (l1, l2) = (skeleton.offset(leg.knee).length(), shin.length());
    let axis = (w1 * DVec3::X).normalize();
    // |p + R(theta) shin| = d, with p = knee - hip and R a turn about `axis` (Rodrigues):
    // a cos(theta) + b sin(theta) = c.
    let p = k - h;
    let along = p.dot(axis) * axis.dot(shin);
    let a = p.dot(shin) - along;
    let b = p.dot(axis.cross(shin));
    let d = soft((target - h).length(), l1 + l2);
    let c = 0.5 * (d * d - p.length_squared() - shin.length_squared()) - along;
    let r = a.hypot(b);
    // At theta = phi the shin lines up with the thigh (the straight leg); the knee flexes by a
    // turn about +X (the shin swings back), so the bent solution is phi + spread, never the
    // knee bent backwards.
    let theta = if r > 1e-12 {
        let spread = (c / r).clamp(-1.0, 1.0).acos();
        b.atan2(a) + spread
    } else {
        0.0
    };
    let w2_bent = DQuat::from_axis_angle(axis, theta) * w2;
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

/// Pitches the foot of `pose` by `theta` (radians, toe up) about the ankle and the foot's
/// lateral axis (perpendicular to the ankle-to-toe line, horizontal); the ankle stays put.
pub fn pitch(skeleton: &Skeleton, pose: &mut Pose, leg: Leg, toe: usize, theta: f64) {
    if theta == 0.0 {
        return;
    }
    let (pos, rot) = skeleton.world(pose);
    let Some(axis) = (pos[toe] - pos[leg.ankle]).cross(DVec3::Y).try_normalize() else { return };
    let foot = DQuat::from_axis_angle(axis, theta) * rot[leg.ankle];
    pose.rotations[leg.ankle] = (rot[leg.knee].inverse() * foot).normalize();
}
