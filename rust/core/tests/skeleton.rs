//! Retargeting onto the canonical skeleton, checked against the source's own forward kinematics.

use eigengait_core::dataset;
use eigengait_core::motion::CMU_UNITS_TO_METRES;
use eigengait_core::skeleton::{retarget, JOINTS, JOINT_COUNT};

mod model_support;
use model_support::data;

#[test]
fn fk_of_retargeted_motion_matches_source_within_1cm_on_every_trial() {
    let Some(dir) = data() else { return };
    let trials = dataset::list(dir).unwrap();
    let mut worst = 0.0f64;
    let mut checked = 0;
    for t in &trials {
        let Ok(src) = t.load() else {
            eprintln!("{}: not readable in this build, not checked", t.source);
            continue;
        };
        let motion = retarget(&src, CMU_UNITS_TO_METRES).unwrap();
        assert_eq!(motion.frames.len(), src.frames.len());
        let index: Vec<usize> = JOINTS.iter().map(|(n, _)| src.joint_index(n).unwrap()).collect();
        for (f, pose) in motion.frames.iter().enumerate() {
            let (pos, _) = motion.skeleton.world(pose);
            let want = src.world_positions(f);
            for c in 0..JOINT_COUNT {
                let err = (pos[c] - want[index[c]] * CMU_UNITS_TO_METRES).length();
                worst = worst.max(err);
                assert!(err < 0.01, "{} frame {f} joint {}: {err} m", t.source, JOINTS[c].0);
            }
        }
        checked += 1;
    }
    eprintln!("FK vs source: {checked} trials, worst joint error {:.2e} m", worst);
    assert!(checked >= 39, "only {checked} trials checked");
}

#[test]
fn skeleton_lengths_are_in_metres_and_hands_keep_a_tip() {
    let Some(dir) = data() else { return };
    let t = &dataset::list(dir).unwrap()[0];
    let motion = retarget(&t.load().unwrap(), CMU_UNITS_TO_METRES).unwrap();
    let leg = motion.skeleton.leg_length();
    assert!((0.6..1.2).contains(&leg), "thigh + shin {leg} m");
    for name in ["LeftHand", "RightHand", "Head", "LeftToeBase", "RightToeBase"] {
        let j = motion.skeleton.joints.iter().find(|j| j.name == name).unwrap();
        let tip = j.end_site.expect(name);
        let len = (tip[0] * tip[0] + tip[1] * tip[1] + tip[2] * tip[2]).sqrt();
        assert!(len > 0.01 && len < 0.3, "{name} tip {len} m");
    }
}

/// A small source hierarchy: the canonical joints with an LHipJoint between Hips and LeftUpLeg.
fn source_with_hip_joint(hip_rotation_deg: f64) -> eigengait_core::motion::SourceMotion {
    use eigengait_core::motion::{SourceFrame, SourceJoint, SourceMotion};
    use glam::{DQuat, DVec3};
    let mut joints: Vec<SourceJoint> = Vec::new();
    let find = |joints: &[SourceJoint], name: &str| joints.iter().position(|j| j.name == name);
    for (name, parent) in JOINTS {
        let mut parent = parent.and_then(|p| find(&joints, JOINTS[p].0));
        if name == "LeftUpLeg" {
            joints.push(SourceJoint {
                name: "LHipJoint".into(),
                parent,
                offset: DVec3::ZERO,
                end_site: None,
            });
            parent = Some(joints.len() - 1);
        }
        joints.push(SourceJoint {
            name: name.into(),
            parent,
            offset: DVec3::new(0.0, -1.0, 0.5),
            end_site: None,
        });
    }
    let hip = find(&joints, "LHipJoint").unwrap();
    let frames = (0..3)
        .map(|f| {
            let mut rotations = vec![DQuat::IDENTITY; joints.len()];
            if f == 1 {
                rotations[hip] = DQuat::from_rotation_x(hip_rotation_deg.to_radians());
            }
            SourceFrame { root_position: DVec3::new(0.0, 10.0, 0.0), rotations }
        })
        .collect();
    SourceMotion { source: "synthetic.bvh".into(), joints, frame_time: 1.0 / 120.0, frames }
}

#[test]
fn a_rotating_hip_joint_cannot_be_folded_and_says_where() {
    let ok = retarget(&source_with_hip_joint(0.0), 1.0).unwrap();
    // LHipJoint's zero offset is folded into LeftUpLeg, whose parent is now Hips.
    assert_eq!(ok.skeleton.joints[1].parent, 0);
    assert_eq!(ok.skeleton.joints[1].offset, [0.0, -1.0, 0.5]);
    let err = retarget(&source_with_hip_joint(2.0), 1.0).unwrap_err().to_string();
    assert!(
        err.contains("synthetic.bvh: motion frame 2: LHipJoint rotates by 2.0000 degrees"),
        "{err}"
    );
    let mut missing = source_with_hip_joint(0.0);
    missing.joints.iter_mut().find(|j| j.name == "Neck1").unwrap().name = "Neck2".into();
    assert!(retarget(&missing, 1.0)
        .unwrap_err()
        .to_string()
        .contains("joint Neck1 of the canonical skeleton is missing"));
}
