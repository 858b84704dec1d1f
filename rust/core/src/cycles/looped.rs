//! One gait cycle as a loop that repeats under a rigid motion of the root: the cycle's frames
//! plus the transform from one cycle to the next (a turn about +Y, then a displacement).
//!
//! Cycle c's frame k is cycle 0's frame k moved by that transform c times, so frame n (one past
//! the last) is frame 0 of the next cycle and the loop has no seam by construction.

use super::Cycle;
use crate::skeleton::Pose;
use glam::{DQuat, DVec3};

#[derive(Debug, Clone, PartialEq)]
pub struct Looped {
    /// One cycle on the canonical skeleton (metres), in the cycle's frame: root at x = z = 0 at
    /// frame 0, travel along +Z, y above the floor.
    pub frames: Vec<Pose>,
    /// Seconds per cycle.
    pub duration: f64,
    /// Root displacement from one cycle's frame 0 to the next's, in the first cycle's frame.
    pub displacement: DVec3,
    /// Heading change per cycle, radians about +Y.
    pub turn: f64,
}

impl Looped {
    /// The 64-frame cycle of the model as a loop.
    pub fn from_cycle(cycle: &Cycle) -> Looped {
        Looped {
            frames: cycle.frames.clone(),
            duration: cycle.duration,
            displacement: DVec3::new(0.0, 0.0, cycle.forward_displacement),
            turn: cycle.heading_change,
        }
    }

    pub fn len(&self) -> usize {
        self.frames.len()
    }

    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// The rigid motion from cycle 0 to cycle `c` (any sign): (turn, origin).
    pub fn transform(&self, c: i64) -> (DQuat, DVec3) {
        let step = DQuat::from_rotation_y(self.turn);
        let (mut turn, mut origin) = (DQuat::IDENTITY, DVec3::ZERO);
        if c >= 0 {
            for _ in 0..c {
                origin += turn * self.displacement;
                turn = step * turn;
            }
        } else {
            for _ in 0..-c {
                turn = step.inverse() * turn;
                origin -= turn * self.displacement;
            }
        }
        (turn, origin)
    }

    /// Frame `k` of the endless loop (k may be negative or past one cycle).
    pub fn at(&self, k: i64) -> Pose {
        let n = self.len() as i64;
        let (c, i) = (k.div_euclid(n), k.rem_euclid(n) as usize);
        moved(&self.frames[i], self.transform(c))
    }

    /// `cycles` cycles one after the other, as the file plays them.
    pub fn expand(&self, cycles: usize) -> Vec<Pose> {
        (0..(cycles * self.len()) as i64).map(|k| self.at(k)).collect()
    }

    /// Horizontal root speed along the path, metres per second.
    pub fn speed(&self) -> f64 {
        DVec3::new(self.displacement.x, 0.0, self.displacement.z).length() / self.duration
    }
}

/// A pose moved by a rigid motion of the root (turn about +Y, then origin).
pub fn moved(pose: &Pose, (turn, origin): (DQuat, DVec3)) -> Pose {
    let mut rotations = pose.rotations.clone();
    rotations[0] = (turn * rotations[0]).normalize();
    Pose { root_position: origin + turn * pose.root_position, rotations }
}
