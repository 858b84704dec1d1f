//! The BVH writer: write -> read gives back the same rotations (as quaternions, up to sign),
//! root positions, offsets, end sites and frame time, including poses at gimbal lock.

use eigengait_core::bvh;
use eigengait_core::motion::{SourceFrame, SourceJoint, SourceMotion};
use glam::{DQuat, DVec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;

const CMU: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/cmu");
const TOLERANCE_DEG: f64 = 1e-4;

fn angle(a: DQuat, b: DQuat) -> f64 {
    let d = a.inverse() * b;
    2.0 * d.xyz().length().atan2(d.w.abs())
}

/// Writes, reads back and checks the worst differences against the tolerances.
fn assert_round_trip(what: &str, m: &SourceMotion) {
    let (deg, pos) = compare(m, &round_trip(m));
    println!("{what}: worst {deg:.2e} deg, {pos:.2e} units");
    assert!(deg < TOLERANCE_DEG && pos < 1e-6, "{what}: {deg} deg, {pos}");
}

fn round_trip(m: &SourceMotion) -> SourceMotion {
    bvh::parse(&bvh::write(m), "written.bvh")
        .unwrap_or_else(|e| panic!("{e}"))
        .to_source_motion(0)
        .unwrap()
}

/// Worst rotation difference (degrees) and position difference between two motions, joints
/// matched by name.
fn compare(a: &SourceMotion, b: &SourceMotion) -> (f64, f64) {
    assert_eq!(a.frames.len(), b.frames.len());
    assert!((a.frame_time - b.frame_time).abs() < 1e-15, "{} vs {}", a.frame_time, b.frame_time);
    let (mut deg, mut pos) = (0.0f64, 0.0f64);
    for (ja, joint) in a.joints.iter().enumerate() {
        let jb = b.joint_index(&joint.name).unwrap();
        let parent = |m: &SourceMotion, p: Option<usize>| p.map(|i| m.joints[i].name.clone());
        assert_eq!(parent(a, joint.parent), parent(b, b.joints[jb].parent), "{}", joint.name);
        pos = pos.max((joint.offset - b.joints[jb].offset).length());
        assert_eq!(joint.end_site.is_some(), b.joints[jb].end_site.is_some());
        if let (Some(x), Some(y)) = (joint.end_site, b.joints[jb].end_site) {
            pos = pos.max((x - y).length());
        }
        for (fa, fb) in a.frames.iter().zip(&b.frames) {
            deg = deg.max(angle(fa.rotations[ja], fb.rotations[jb]).to_degrees());
        }
    }
    for (fa, fb) in a.frames.iter().zip(&b.frames) {
        pos = pos.max((fa.root_position - fb.root_position).length());
    }
    (deg, pos)
}

/// A small chain with two branches whose joint indices are not in depth-first order.
fn random_motion(seed: u64, frames: usize, gimbal: bool) -> SourceMotion {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let joint = |name: &str, parent: Option<usize>, offset: DVec3, end: Option<DVec3>| {
        SourceJoint { name: name.into(), parent, offset, end_site: end }
    };
    let joints = vec![
        joint("Hips", None, DVec3::new(0.0, 0.9, 0.0), None),
        joint("Spine", Some(0), DVec3::new(0.0, 0.1, 0.0), None),
        joint("LeftUpLeg", Some(0), DVec3::new(0.1, -0.05, 0.0), None),
        joint("Head", Some(1), DVec3::new(0.0, 0.5, 0.02), Some(DVec3::new(0.0, 0.2, 0.0))),
        joint("LeftLeg", Some(2), DVec3::new(0.0, -0.45, 0.0), Some(DVec3::new(0.0, -0.4, 0.1))),
    ];
    let rotation = |rng: &mut ChaCha8Rng| {
        if gimbal {
            let y = if rng.gen_bool(0.5) { 90f64 } else { -90.0 } + rng.gen_range(-1e-6..1e-6);
            DQuat::from_rotation_z(rng.gen_range(-3.1..3.1))
                * DQuat::from_rotation_y(y.to_radians())
                * DQuat::from_rotation_x(rng.gen_range(-3.1..3.1))
        } else {
            let axis = DVec3::new(
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
            );
            DQuat::from_axis_angle(
                axis.normalize_or(DVec3::X),
                rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI),
            )
        }
    };
    let frames = (0..frames)
        .map(|_| SourceFrame {
            root_position: DVec3::new(
                rng.gen_range(-5.0..5.0),
                rng.gen_range(0.0..2.0),
                rng.gen_range(-5.0..5.0),
            ),
            rotations: (0..joints.len()).map(|_| rotation(&mut rng)).collect(),
        })
        .collect();
    SourceMotion { source: "random".into(), joints, frame_time: 1.0 / 60.0, frames }
}

#[test]
fn random_rotations_survive_a_round_trip() {
    assert_round_trip("random rotations", &random_motion(7, 400, false));
}

#[test]
fn gimbal_lock_rotations_survive_a_round_trip() {
    assert_round_trip("rotations at y = +-90 deg", &random_motion(11, 400, true));
}

#[test]
fn zyx_angles_rebuild_the_quaternion_and_keep_y_in_range() {
    let m = random_motion(3, 200, true);
    let more = random_motion(5, 200, false);
    for q in m.frames.iter().chain(&more.frames).flat_map(|f| f.rotations.iter().copied()) {
        let [z, y, x] = bvh::zyx_degrees(q);
        assert!((-90.0..=90.0).contains(&y), "{y}");
        let back = DQuat::from_rotation_z(z.to_radians())
            * DQuat::from_rotation_y(y.to_radians())
            * DQuat::from_rotation_x(x.to_radians());
        assert!(angle(q, back).to_degrees() < 1e-9, "{q:?}");
    }
}

#[test]
fn a_cmu_trial_survives_a_round_trip() {
    let path = Path::new(CMU).join("07_01.bvh");
    if !path.is_file() {
        println!("SKIPPED: {} is absent", path.display());
        return;
    }
    let m = bvh::read_cmu(&std::fs::read_to_string(path).unwrap(), "07_01.bvh").unwrap();
    assert_round_trip("07_01", &m);
}
