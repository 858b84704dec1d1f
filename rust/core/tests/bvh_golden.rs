//! The golden BVH that tests/web/bvh-loader.test.ts loads with three.js's BVHLoader:
//! tests/fixtures/bvh/golden.bvh and its sidecar golden.json (expected per-frame local
//! quaternions [x, y, z, w] per joint, root positions, frame time). With EIGENGAIT_BLESS=1 this
//! test rewrites both; otherwise it checks the committed files still match what the writer makes.

use eigengait_core::bvh;
use eigengait_core::motion::{SourceFrame, SourceJoint, SourceMotion};
use glam::{DQuat, DVec3};
use std::path::Path;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/bvh");

/// Metres. Frames sweep every joint through large angles, one of them through y = 90 degrees.
fn golden_motion() -> SourceMotion {
    let joint =
        |name: &str, parent: Option<usize>, offset: [f64; 3], end: Option<[f64; 3]>| SourceJoint {
            name: name.into(),
            parent,
            offset: DVec3::from_array(offset),
            end_site: end.map(DVec3::from_array),
        };
    let joints = vec![
        joint("Hips", None, [0.0, 0.0, 0.0], None),
        joint("LeftUpLeg", Some(0), [0.1, -0.05, 0.0], None),
        joint("LeftLeg", Some(1), [0.0, -0.42, 0.0], Some([0.0, -0.4, 0.05])),
        joint("Spine", Some(0), [0.0, 0.12, -0.01], None),
        joint("Head", Some(3), [0.0, 0.45, 0.02], Some([0.0, 0.2, 0.0])),
    ];
    let frames = (0..8)
        .map(|f| {
            let t = f as f64 / 7.0;
            SourceFrame {
                root_position: DVec3::new(0.05 * t, 0.95 + 0.02 * t, 1.2 * t),
                rotations: (0..joints.len())
                    .map(|j| {
                        let s = (j + 1) as f64;
                        DQuat::from_rotation_z(1.3 * t * s - 0.5)
                            * DQuat::from_rotation_y(if j == 3 && f == 4 {
                                std::f64::consts::FRAC_PI_2
                            } else {
                                0.9 * t - 0.4 * s
                            })
                            * DQuat::from_rotation_x(2.7 * t - 0.2 * s)
                    })
                    .collect(),
            }
        })
        .collect();
    SourceMotion { source: "golden".into(), joints, frame_time: 1.0 / 30.0, frames }
}

fn sidecar(m: &SourceMotion) -> String {
    let frames: Vec<serde_json::Value> = m
        .frames
        .iter()
        .map(|f| {
            serde_json::json!({
                "root_position": f.root_position.to_array(),
                "quaternions": f.rotations.iter().map(|q| q.to_array()).collect::<Vec<_>>(),
            })
        })
        .collect();
    let doc = serde_json::json!({
        "units": "metres, seconds; quaternions [x, y, z, w], local, one per joint",
        "frame_time": m.frame_time,
        "joints": m.joints.iter().map(|j| j.name.clone()).collect::<Vec<_>>(),
        "frames": frames,
    });
    serde_json::to_string_pretty(&doc).unwrap() + "\n"
}

#[test]
fn golden_fixture_matches_the_writer() {
    let m = golden_motion();
    let (text, json) = (bvh::write(&m), sidecar(&m));
    let (bvh_path, json_path) =
        (Path::new(FIXTURES).join("golden.bvh"), Path::new(FIXTURES).join("golden.json"));
    if std::env::var("EIGENGAIT_BLESS").as_deref() == Ok("1") {
        std::fs::write(&bvh_path, &text).unwrap();
        std::fs::write(&json_path, &json).unwrap();
        println!("BLESSED: rewrote {} and {}", bvh_path.display(), json_path.display());
        return;
    }
    let committed = |p: &Path| {
        std::fs::read_to_string(p).unwrap_or_else(|e| {
            panic!("{}: {e} (run with EIGENGAIT_BLESS=1 to create it)", p.display())
        })
    };
    assert!(
        committed(&bvh_path) == text,
        "{} differs from the writer's output; rerun with EIGENGAIT_BLESS=1 if the change is meant",
        bvh_path.display()
    );
    assert!(
        committed(&json_path) == json,
        "{} differs; rerun with EIGENGAIT_BLESS=1 if the change is meant",
        json_path.display()
    );
}
