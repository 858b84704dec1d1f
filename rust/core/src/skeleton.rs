//! The canonical skeleton, retargeting a SourceMotion onto it, and forward kinematics.
//!
//! 23 joints in the order of docs/CONTRACTS.md, parents before children, lengths in metres,
//! Y up, every rest frame aligned with the world axes (BVH style). A canonical joint's local
//! rotation is relative to its canonical parent's frame.

use crate::motion::SourceMotion;
use crate::{Error, Result};
use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// Number of canonical joints.
pub const JOINT_COUNT: usize = 23;

/// (name, parent index) of every canonical joint, in the contract's order.
pub const JOINTS: [(&str, Option<usize>); JOINT_COUNT] = [
    ("Hips", None),
    ("LeftUpLeg", Some(0)),
    ("LeftLeg", Some(1)),
    ("LeftFoot", Some(2)),
    ("LeftToeBase", Some(3)),
    ("RightUpLeg", Some(0)),
    ("RightLeg", Some(5)),
    ("RightFoot", Some(6)),
    ("RightToeBase", Some(7)),
    ("LowerBack", Some(0)),
    ("Spine", Some(9)),
    ("Spine1", Some(10)),
    ("Neck", Some(11)),
    ("Neck1", Some(12)),
    ("Head", Some(13)),
    ("LeftShoulder", Some(11)),
    ("LeftArm", Some(15)),
    ("LeftForeArm", Some(16)),
    ("LeftHand", Some(17)),
    ("RightShoulder", Some(11)),
    ("RightArm", Some(19)),
    ("RightForeArm", Some(20)),
    ("RightHand", Some(21)),
];

/// Indices of the joints the gait analysis looks at.
pub const LEFT_ANKLE: usize = 3;
pub const LEFT_TOE: usize = 4;
pub const RIGHT_ANKLE: usize = 7;
pub const RIGHT_TOE: usize = 8;
pub const LEFT_THIGH: usize = 2;
pub const RIGHT_THIGH: usize = 6;

/// The three joints of a leg (canonical indices): hip (UpLeg), knee (Leg), ankle (Foot).
#[derive(Debug, Clone, Copy)]
pub struct Leg {
    pub hip: usize,
    pub knee: usize,
    pub ankle: usize,
}

/// Soft IK (the foot lock's and the retargeting's): share of the leg's length (thigh + shin) up to which a target is reached exactly; beyond
/// it the distance reached approaches the full length without getting there (1.2 mm short at
/// 98 % of an 83 cm leg).
pub const SOFT_FROM: f64 = 0.97;

/// The hip-to-ankle distance reached for a target `d` metres from the hip, on a leg `length`
/// long: `d` up to SOFT_FROM of it, then easing toward `length` (C1).
pub fn soft(d: f64, length: f64) -> f64 {
    let from = SOFT_FROM * length;
    if d <= from {
        return d;
    }
    let room = length - from;
    from + room * (1.0 - (-(d - from) / room).exp())
}

/// The left and right leg and toe, canonical indices.
pub const FEET: [(Leg, usize); 2] = [
    (Leg { hip: 1, knee: 2, ankle: LEFT_ANKLE }, LEFT_TOE),
    (Leg { hip: 5, knee: 6, ankle: RIGHT_ANKLE }, RIGHT_TOE),
];

/// Dropped joints may rotate by at most this much (degrees) before the fold into a child's
/// offset would move that child: the CMU data writes exact zeros there.
const FOLD_TOLERANCE_DEG: f64 = 1e-3;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Joint {
    pub name: String,
    /// -1 for the root, as the WebAssembly API's skeleton JSON wants it.
    pub parent: i32,
    /// Rest position relative to the parent, metres.
    pub offset: [f64; 3],
    /// Tip of a leaf bone relative to this joint, metres.
    pub end_site: Option<[f64; 3]>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Skeleton {
    pub joints: Vec<Joint>,
}

/// One frame of a canonical motion: root position (metres, world) and one local rotation per
/// canonical joint (the root's is its world rotation).
#[derive(Debug, Clone, PartialEq)]
pub struct Pose {
    pub root_position: DVec3,
    pub rotations: Vec<DQuat>,
}

/// A motion on the canonical skeleton. `frame_time` in seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    pub skeleton: Skeleton,
    pub frame_time: f64,
    pub frames: Vec<Pose>,
}

impl Skeleton {
    pub fn parent(&self, j: usize) -> Option<usize> {
        usize::try_from(self.joints[j].parent).ok()
    }

    pub fn offset(&self, j: usize) -> DVec3 {
        DVec3::from_array(self.joints[j].offset)
    }

    /// World positions (metres) and world rotations of every joint in `pose`.
    pub fn world(&self, pose: &Pose) -> (Vec<DVec3>, Vec<DQuat>) {
        let joints = (0..self.joints.len()).map(|j| (self.parent(j), self.offset(j)));
        crate::motion::forward_kinematics(joints, pose.root_position, &pose.rotations)
    }

    /// Length of the left and right leg (thigh + shin, metres), averaged: the scale that
    /// root translation is measured against when motions move between skeletons.
    pub fn leg_length(&self) -> f64 {
        let side = |knee: usize| self.offset(knee).length() + self.offset(knee + 1).length();
        0.5 * (side(LEFT_THIGH) + side(RIGHT_THIGH))
    }

    /// The joint-wise mean of several skeletons with the canonical hierarchy.
    ///
    /// # Errors
    /// `Error::Data` when there are no skeletons.
    pub fn mean(all: &[Skeleton]) -> Result<Skeleton> {
        let first = all.first().ok_or_else(|| Error::Data("no skeletons to average".into()))?;
        let n = all.len() as f64;
        let avg =
            |get: &dyn Fn(&Skeleton) -> DVec3| (all.iter().map(get).sum::<DVec3>() / n).to_array();
        let joints = (0..first.joints.len())
            .map(|j| Joint {
                name: first.joints[j].name.clone(),
                parent: first.joints[j].parent,
                offset: avg(&|s: &Skeleton| s.offset(j)),
                end_site: first.joints[j].end_site.map(|_| {
                    avg(&|s: &Skeleton| {
                        s.joints[j].end_site.map(DVec3::from_array).unwrap_or_default()
                    })
                }),
            })
            .collect();
        Ok(Skeleton { joints })
    }
}

/// Retargets `src` onto the canonical skeleton; `metres_per_unit` scales its lengths (CMU:
/// `motion::CMU_UNITS_TO_METRES`). Joints outside the canonical set are dropped; a dropped
/// joint between two kept ones (LHipJoint, RHipJoint) is folded into the child's offset, which
/// is exact only while it does not rotate, so a frame where it does is an error.
///
/// # Errors
/// `Error::Data` naming the source when a canonical joint is missing or out of the
/// canonical hierarchy, or a folded joint rotates.
pub fn retarget(src: &SourceMotion, metres_per_unit: f64) -> Result<Motion> {
    let index: Vec<usize> = JOINTS
        .iter()
        .map(|(name, _)| {
            src.joint_index(name).ok_or_else(|| {
                Error::Data(format!(
                    "{}: joint {name} of the canonical skeleton is missing",
                    src.source
                ))
            })
        })
        .collect::<Result<_>>()?;
    // For every canonical joint, the dropped source joints between it and its canonical parent.
    let mut folded: Vec<Vec<usize>> = vec![Vec::new(); JOINT_COUNT];
    let mut joints = Vec::with_capacity(JOINT_COUNT);
    for (c, (name, parent)) in JOINTS.iter().enumerate() {
        let s = index[c];
        let mut offset = src.joints[s].offset;
        if let Some(cp) = parent {
            let mut up = src.joints[s].parent;
            while up != Some(index[*cp]) {
                let Some(u) = up else {
                    return Err(Error::Data(format!(
                        "{}: {name} does not descend from {} as the canonical skeleton needs",
                        src.source, JOINTS[*cp].0
                    )));
                };
                offset += src.joints[u].offset;
                folded[c].push(u);
                up = src.joints[u].parent;
            }
        }
        let end_site = end_site_of(src, s).map(|e| (e * metres_per_unit).to_array());
        joints.push(Joint {
            name: name.to_string(),
            parent: parent.map_or(-1, |p| p as i32),
            offset: (offset * metres_per_unit).to_array(),
            end_site,
        });
    }
    let skeleton = Skeleton { joints };
    check_bones(&skeleton, &src.source)?;
    let mut frames = Vec::with_capacity(src.frames.len());
    for (f, frame) in src.frames.iter().enumerate() {
        let mut rotations = Vec::with_capacity(JOINT_COUNT);
        for c in 0..JOINT_COUNT {
            let mut r = frame.rotations[index[c]];
            for &u in &folded[c] {
                let angle = frame.rotations[u].angle_between(DQuat::IDENTITY).to_degrees();
                if angle > FOLD_TOLERANCE_DEG {
                    return Err(Error::Data(format!(
                        "{}: motion frame {}: {} rotates by {angle:.4} degrees; the canonical skeleton folds it into {}'s offset, which needs it to stay at 0",
                        src.source, f + 1, src.joints[u].name, JOINTS[c].0
                    )));
                }
                r = frame.rotations[u] * r;
            }
            rotations.push(r.normalize());
        }
        frames.push(Pose { root_position: frame.root_position * metres_per_unit, rotations });
    }
    Ok(Motion { skeleton, frame_time: src.frame_time, frames })
}

/// Every offset and end site within `bounds::BONE_METRES`: the readers bound a file's lengths
/// in its own units, this bounds them once they are metres.
fn check_bones(skeleton: &Skeleton, source: &str) -> Result<()> {
    for j in &skeleton.joints {
        let v = j.end_site.iter().chain([&j.offset]).map(|v| DVec3::from_array(*v).length());
        let longest = v.fold(0.0, f64::max);
        if !(0.0..=crate::bounds::BONE_METRES).contains(&longest) {
            return Err(Error::Data(format!(
                "{source}: joint {} is {} m from its parent or its end site; a bone beyond {} m is implausible (wrong units?)",
                j.name,
                crate::error::number(longest),
                crate::bounds::BONE_METRES
            )));
        }
    }
    Ok(())
}

/// Rotation vector (axis * angle, radians) of the shortest rotation equal to `q` (|v| <= pi).
pub fn rotation_vector(q: DQuat) -> DVec3 {
    let q = if q.w < 0.0 { -q } else { q };
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    if s < 1e-12 {
        return 2.0 * v;
    }
    v * (2.0 * s.atan2(q.w) / s)
}

/// The tip of a kept leaf: the source's end site, or for a hand whose finger joints are
/// dropped, the first non-zero rest position down its first-child chain (CMU BVH: the finger
/// base sits at offset 0, the index finger beyond it).
fn end_site_of(src: &SourceMotion, s: usize) -> Option<DVec3> {
    let is_kept = |name: &str| JOINTS.iter().any(|(n, _)| *n == name);
    let has_kept_child = src.joints.iter().any(|j| j.parent == Some(s) && is_kept(&j.name));
    if has_kept_child {
        return None;
    }
    let mut at = s;
    let mut tip = DVec3::ZERO;
    loop {
        if let Some(e) = src.joints[at].end_site {
            return Some(tip + e);
        }
        let child = src.joints.iter().position(|j| j.parent == Some(at))?;
        tip += src.joints[child].offset;
        if tip.length() > 1e-9 {
            return Some(tip);
        }
        at = child;
    }
}
