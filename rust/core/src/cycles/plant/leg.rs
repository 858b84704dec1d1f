//! Posing a retargeted leg: which way the new foot points, and the two-bone IK of hip and knee
//! that puts its ankle on the target.

use crate::cycles::smoothstep;
use crate::skeleton::{Leg, Pose, Skeleton};
use glam::{DQuat, DVec3};

/// Cosines of a subject's foot's elevation (horizontal reach over length) from which a new
/// foot turns from keeping the joints' captured heights towards pointing the captured way, and
/// by which it points the captured way (`foot_along`): about 45 and 70 degrees from flat. A
/// walking foot on the floor stays below 45 degrees until the toe pushes off.
const STEEP: f64 = 0.7;
const HANGING: f64 = 0.35;

/// The new foot's direction (unit, ankle to toe) for the subject's `captured` foot (toe less
/// ankle, each at its height over the new skeleton's planted heights) on a foot `length` long;
/// `fallback`: the direction its foot bone points, for a foot with no length.
///
/// A foot that is nearer flat than `STEEP` keeps both joints at their captured heights: the
/// toe is where the subject's was, the ankle back from it along the subject's foot seen from
/// above. That cannot follow a foot that hangs down past vertical (a run's in early swing: the
/// toe passes under the ankle): at the captured height the new ankle stands
/// sqrt(length^2 - rise^2) off the toe's vertical, never less, and where the subject's toe
/// passed under its ankle the new ankle jumped across, 6 cm in one frame (09_11's left foot).
/// So from `STEEP` towards `HANGING` the foot turns to point the way the subject's points,
/// which passes through vertical smoothly; the blend goes by how steep the subject's foot is,
/// so it is complete before the direction seen from above turns over.
pub(super) fn foot_along(captured: DVec3, length: f64, fallback: DVec3) -> DVec3 {
    let Some(pointing) = captured.try_normalize() else {
        return fallback.try_normalize().unwrap_or(DVec3::Z);
    };
    // The cosine of the foot's elevation: 1 flat, 0 vertical.
    let flat = captured.with_y(0.0).length() / captured.length();
    let w = smoothstep((STEEP - flat) / (STEEP - HANGING));
    if w >= 1.0 {
        return pointing;
    }
    let rise = captured.y.clamp(-length, length);
    let ahead = captured.with_y(0.0).normalize();
    let level = (ahead * (length * length - rise * rise).sqrt() + DVec3::Y * rise) / length;
    level.lerp(pointing, w).normalize()
}

/// Two-bone IK: turns `pose`'s hip and knee so that the ankle lands on `target` (as near as
/// the leg's length allows) and sets the ankle so that the foot's world rotation is `foot`.
/// The knee bends towards the thigh's own front (its +Z, as the rest pose faces), not in the
/// plane the pose's knee happens to bend in: a nearly straight leg's bending plane is noise,
/// and following it folded 07_12's right knee backwards for a few frames.
/// `(pos, rot)`: the pose's world positions and rotations before the change.
pub(super) fn bend(
    skeleton: &Skeleton,
    pose: &mut Pose,
    leg: Leg,
    target: DVec3,
    foot: DQuat,
    (pos, rot): (&[DVec3], &[DQuat]),
) {
    let (h, k) = (pos[leg.hip], pos[leg.knee]);
    let (l1, l2) = (skeleton.offset(leg.knee).length(), skeleton.offset(leg.ankle).length());
    let slack = 1e-6;
    let to = target - h;
    let d = to.length().clamp((l1 - l2).abs() + slack, l1 + l2 - slack);
    let axis = to.try_normalize().unwrap_or(DVec3::NEG_Y);
    let off_line = |v: DVec3| (v - axis * v.dot(axis)).try_normalize();
    let side = off_line(rot[leg.hip] * DVec3::Z).or_else(|| off_line(rot[0] * DVec3::Z));
    let side = side.unwrap_or(DVec3::Z);
    // The hip's angle between the thigh and the hip-to-ankle line (law of cosines).
    let cos = ((l1 * l1 + d * d - l2 * l2) / (2.0 * l1 * d)).clamp(-1.0, 1.0);
    let knee = h + l1 * (cos * axis + (1.0 - cos * cos).sqrt() * side);
    let ankle = h + axis * d;
    let parent = rot[skeleton.parent(leg.hip).unwrap_or(0)];
    let thigh = (DQuat::from_rotation_arc((k - h).normalize(), (knee - h).normalize())
        * rot[leg.hip])
        .normalize();
    let carried = thigh * rot[leg.hip].inverse() * rot[leg.knee];
    let shin_now = (carried * skeleton.offset(leg.ankle)).normalize();
    let shin =
        (DQuat::from_rotation_arc(shin_now, (ankle - knee).normalize()) * carried).normalize();
    pose.rotations[leg.hip] = (parent.inverse() * thigh).normalize();
    pose.rotations[leg.knee] = (thigh.inverse() * shin).normalize();
    pose.rotations[leg.ankle] = (shin.inverse() * foot).normalize();
}
