//! The one source representation that both motion formats (BVH, ASF/AMC) are read into.
//!
//! A `SourceMotion` is a BVH-style posed hierarchy: every joint's rest frame is aligned with
//! the world axes, `offset` is the joint's position relative to its parent in the rest pose,
//! and each frame holds the root position and one local rotation per joint. The rest pose is
//! the pose with every rotation the identity (for the CMU data: the ASF calibration pose, near
//! a T-pose). Units are the source's (CMU: ASF units; multiply by `CMU_UNITS_TO_METRES`).
//! Y is up.

use glam::{DQuat, DVec3};

/// CMU's FAQ: (1.0 / 0.45) * 2.54 / 100.
pub const CMU_UNITS_TO_METRES: f64 = (1.0 / 0.45) * 2.54 / 100.0;

#[derive(Debug, Clone, PartialEq)]
pub struct SourceJoint {
    /// BVH joint names as in the CMU MotionBuilder-friendly conversion (`Hips`, `LeftUpLeg`, ...).
    /// The ASF/AMC reader maps CMU bone names onto these.
    pub name: String,
    /// Index of the parent joint in `SourceMotion::joints`; `None` for the root (index 0).
    /// Parents always come before their children.
    pub parent: Option<usize>,
    /// Rest position relative to the parent joint, source units.
    pub offset: DVec3,
    /// End-site offset (the tip of a leaf bone), source units, if the file gives one.
    pub end_site: Option<DVec3>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SourceFrame {
    /// Root position in world space, source units.
    pub root_position: DVec3,
    /// One local rotation per joint (same order as `SourceMotion::joints`): the rotation of the
    /// joint's frame relative to its parent's frame, both world-aligned at rest.
    pub rotations: Vec<DQuat>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SourceMotion {
    /// Where it came from, e.g. `07_01.bvh` or `35_01.amc` (file name only).
    pub source: String,
    pub joints: Vec<SourceJoint>,
    /// Seconds per frame (CMU: 1/120).
    pub frame_time: f64,
    /// Motion frames only: a converter's added T-pose frame is already dropped by the reader
    /// that knows about it (see `bvh::read_cmu`).
    pub frames: Vec<SourceFrame>,
}

impl SourceMotion {
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// World-space positions of every joint at frame `f`, source units.
    pub fn world_positions(&self, f: usize) -> Vec<DVec3> {
        let frame = &self.frames[f];
        let joints = self.joints.iter().map(|j| (j.parent, j.offset));
        forward_kinematics(joints, frame.root_position, &frame.rotations).0
    }
}

/// Forward kinematics of any BVH-style hierarchy (world-aligned rest frames, parents before
/// children): `joints` gives each joint's parent and rest offset, `rotations` its local rotation.
/// Returns world positions (the offsets' units) and world rotations. The source skeleton and the
/// canonical one (`skeleton::Skeleton::world`) both pose through this.
pub fn forward_kinematics(
    joints: impl ExactSizeIterator<Item = (Option<usize>, DVec3)>,
    root_position: DVec3,
    rotations: &[DQuat],
) -> (Vec<DVec3>, Vec<DQuat>) {
    let n = joints.len();
    let mut pos = vec![DVec3::ZERO; n];
    let mut rot = vec![DQuat::IDENTITY; n];
    for (i, (parent, offset)) in joints.enumerate() {
        match parent {
            None => {
                pos[i] = root_position + offset;
                rot[i] = rotations[i];
            }
            Some(p) => {
                pos[i] = pos[p] + rot[p] * offset;
                rot[i] = rot[p] * rotations[i];
            }
        }
    }
    (pos, rot)
}
