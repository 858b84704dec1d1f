//! The root's path: straightened (no heading change from cycle to cycle) or taken out
//! altogether (in place: the character walks on the spot).

use crate::cycles::Looped;
use crate::skeleton::Pose;
use glam::{DQuat, DVec3};

/// The loop with its heading change per cycle removed. The hips' facing turned gradually
/// through the cycle; that turn is taken off frame by frame (frame i by i / n of it), so the
/// next cycle starts facing as this one did and the seam has no jump.
pub fn straighten(looped: &Looped) -> Looped {
    let n = looped.len() as f64;
    let mut out = looped.clone();
    for (i, pose) in out.frames.iter_mut().enumerate() {
        let undo = DQuat::from_rotation_y(-looped.turn * i as f64 / n);
        pose.rotations[0] = (undo * pose.rotations[0]).normalize();
    }
    out.turn = 0.0;
    out
}

/// `frames` (the loop played one cycle after the other, frame k = cycle k / n, frame k % n)
/// with the horizontal travel along the path taken out: what is left of the root's horizontal
/// motion is its sway and surge about the steady walk. A turning walk still turns (on the spot).
pub fn in_place(frames: &mut [Pose], looped: &Looped) {
    let n = looped.len();
    for (k, pose) in frames.iter_mut().enumerate() {
        let (turn, origin) = looped.transform((k / n) as i64);
        let along = origin + turn * (looped.displacement * ((k % n) as f64 / n as f64));
        pose.root_position -= DVec3::new(along.x, 0.0, along.z);
    }
}
