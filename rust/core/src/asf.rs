//! ASF skeleton and AMC motion reading (CMU's original Acclaim format) into a SourceMotion.
//!
//! Acclaim conventions, checked against the CMU BVH conversion (tests/asf_vs_bvh.rs): an
//! order such as `XYZ` or `rx ry rz` lists rotations in the order they are applied, so the
//! matrix is Rz * Ry * Rx; a bone's `axis` C gives its local frame, and its rotation in the
//! world-aligned rest frame that `SourceMotion` uses is C * M * C^-1 with M the AMC rotation.
//! A BVH-style joint sits at the start of its bone: a child bone's joint is offset by the
//! parent bone's `direction * length`; bones hanging off root have offset 0; leaf bones get an
//! end site of `direction * length`. Lengths and root translations stay in CMU's ASF units
//! (inches * 0.45, as the CMU BVH conversion has them: multiply by `CMU_UNITS_TO_METRES`).

mod amc;
mod bonedata;
mod read_asf;

pub use amc::{parse_amc, Amc, AmcFrame};
pub use read_asf::parse_asf;

use crate::bvh::Channel;
use crate::error::Result;
use crate::motion::{SourceFrame, SourceJoint, SourceMotion};
use crate::words;
use glam::{DQuat, DVec3};

/// CMU captures at 120 frames a second; AMC files do not say so themselves.
pub const AMC_FRAME_TIME: f64 = 1.0 / 120.0;

#[derive(Debug, Clone, PartialEq)]
pub struct AsfRoot {
    /// Channels of the AMC `root` line, in order (translations in ASF units, rotations).
    pub order: Vec<Channel>,
    /// Rotation order of `orientation` (`axis XYZ`), as rotation channels.
    pub axis: Vec<Channel>,
    /// Added to every frame's root translation, ASF units.
    pub position: DVec3,
    /// Radians, in `axis` order.
    pub orientation: DVec3,
    pub line: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct AsfBone {
    /// CMU bone name, e.g. `lfemur`.
    pub name: String,
    /// `direction * length`, ASF units, in the world-aligned rest frame.
    pub vector: DVec3,
    /// The `axis` rotation C (bone frame to world-aligned rest frame).
    pub axis: DQuat,
    /// Rotation channels of the AMC line, in order.
    pub dof: Vec<Channel>,
    /// Parent bone; `None` when the bone hangs off root.
    pub parent: Option<usize>,
    pub children: Vec<usize>,
    /// Line of the bone's `begin`.
    pub line: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Asf {
    pub file: String,
    pub root: AsfRoot,
    /// In `:bonedata` order.
    pub bones: Vec<AsfBone>,
    /// Bones hanging off root, in `:hierarchy` order.
    pub root_children: Vec<usize>,
    /// `:units angle` (AMC values follow it unless the AMC says `:RADIANS`/`:DEGREES`).
    pub degrees: bool,
    /// Multiplies the file's lengths and root translations into CMU ASF units.
    pub length_scale: f64,
}

/// The BVH joint name the CMU MotionBuilder-friendly conversion gives each ASF bone.
pub fn bvh_name(bone: &str) -> Option<&'static str> {
    const NAMES: [(&str, &str); 31] = [
        ("root", "Hips"),
        ("lhipjoint", "LHipJoint"),
        ("lfemur", "LeftUpLeg"),
        ("ltibia", "LeftLeg"),
        ("lfoot", "LeftFoot"),
        ("ltoes", "LeftToeBase"),
        ("rhipjoint", "RHipJoint"),
        ("rfemur", "RightUpLeg"),
        ("rtibia", "RightLeg"),
        ("rfoot", "RightFoot"),
        ("rtoes", "RightToeBase"),
        ("lowerback", "LowerBack"),
        ("upperback", "Spine"),
        ("thorax", "Spine1"),
        ("lowerneck", "Neck"),
        ("upperneck", "Neck1"),
        ("head", "Head"),
        ("lclavicle", "LeftShoulder"),
        ("lhumerus", "LeftArm"),
        ("lradius", "LeftForeArm"),
        ("lwrist", "LeftHand"),
        ("lhand", "LeftFingerBase"),
        ("lfingers", "LeftHandIndex1"),
        ("lthumb", "LThumb"),
        ("rclavicle", "RightShoulder"),
        ("rhumerus", "RightArm"),
        ("rradius", "RightForeArm"),
        ("rwrist", "RightHand"),
        ("rhand", "RightFingerBase"),
        ("rfingers", "RightHandIndex1"),
        ("rthumb", "RThumb"),
    ];
    NAMES.iter().find(|(b, _)| *b == bone).map(|(_, n)| *n)
}

/// Rotations applied in the listed order (Acclaim): `[X, Y, Z]` gives Rz * Ry * Rx. Radians.
/// Position channels in `order` are passed over together with their value.
pub fn compose(order: &[Channel], angles: impl IntoIterator<Item = f64>) -> DQuat {
    order
        .iter()
        .zip(angles)
        .filter(|(c, _)| c.is_rotation())
        .fold(DQuat::IDENTITY, |q, (c, a)| DQuat::from_axis_angle(c.axis(), a) * q)
}

/// Reads an ASF skeleton and an AMC motion of it into a `SourceMotion` with BVH joint names
/// (bones without a CMU name keep their ASF name) in the BVH conversion's joint order.
///
/// # Errors
/// `Error::Parse` naming the file and line from `parse_asf` or `parse_amc`.
pub fn read(
    asf_text: &str,
    asf_file: &str,
    amc_text: &str,
    amc_file: &str,
) -> Result<SourceMotion> {
    let asf = parse_asf(asf_text, asf_file)?;
    let amc = parse_amc(amc_text, amc_file, &asf)?;
    Ok(to_source_motion(&asf, &amc))
}

/// Joints depth-first from root, children in `:hierarchy` order (the BVH conversion's order).
fn joint_order(asf: &Asf) -> Vec<usize> {
    let mut order = Vec::with_capacity(asf.bones.len());
    let mut stack: Vec<usize> = asf.root_children.iter().rev().copied().collect();
    while let Some(b) = stack.pop() {
        order.push(b);
        stack.extend(asf.bones[b].children.iter().rev());
    }
    order
}

pub fn to_source_motion(asf: &Asf, amc: &Amc) -> SourceMotion {
    let order = joint_order(asf);
    let mut joint_of_bone = vec![0; asf.bones.len()];
    let mut joints = vec![SourceJoint {
        name: "Hips".into(),
        parent: None,
        offset: DVec3::ZERO,
        end_site: None,
    }];
    for &b in &order {
        let bone = &asf.bones[b];
        joint_of_bone[b] = joints.len();
        joints.push(SourceJoint {
            name: bvh_name(&bone.name).map_or_else(|| bone.name.clone(), str::to_string),
            parent: Some(bone.parent.map_or(0, |p| joint_of_bone[p])),
            offset: bone.parent.map_or(DVec3::ZERO, |p| asf.bones[p].vector),
            end_site: bone.children.is_empty().then_some(bone.vector),
        });
    }
    let root_axis = compose(&asf.root.axis, asf.root.orientation.to_array());
    let frames = amc
        .frames
        .iter()
        .map(|f| {
            let translation: DVec3 = asf
                .root
                .order
                .iter()
                .zip(&f.root)
                .filter(|(c, _)| !c.is_rotation())
                .map(|(c, v)| c.axis() * *v)
                .sum();
            let mut rotations = Vec::with_capacity(joints.len());
            rotations.push(
                root_axis * compose(&asf.root.order, f.root.iter().copied()) * root_axis.inverse(),
            );
            for &b in &order {
                let bone = &asf.bones[b];
                let m = compose(&bone.dof, f.bones[b].iter().copied());
                rotations.push(bone.axis * m * bone.axis.inverse());
            }
            SourceFrame { root_position: asf.root.position + translation, rotations }
        })
        .collect();
    SourceMotion { source: words::file_name(&amc.file), joints, frame_time: AMC_FRAME_TIME, frames }
}
