//! The ASF/AMC reader: known answers on a hand-written skeleton, and every CMU file in
//! ../shared/data/cmu/asfamc (skipped when absent) against its INDEX.tsv.

use eigengait_core::asf;
use glam::{DQuat, DVec3};
use std::f64::consts::FRAC_PI_2;
use std::path::Path;
use std::time::Instant;

const CMU: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/cmu");
const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/asf");

fn angle(a: DQuat, b: DQuat) -> f64 {
    let d = a.inverse() * b;
    2.0 * d.xyz().length().atan2(d.w.abs())
}

fn tiny() -> eigengait_core::motion::SourceMotion {
    let read = |n: &str| std::fs::read_to_string(Path::new(FIXTURES).join(n)).unwrap();
    asf::read(&read("tiny.asf"), "tiny.asf", &read("tiny.amc"), "tiny.amc").unwrap()
}

#[test]
fn hand_written_skeleton_gives_the_expected_joints() {
    let m = tiny();
    let names: Vec<&str> = m.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["Hips", "LeftUpLeg", "LeftLeg", "LowerBack"]);
    assert_eq!(m.joints[1].offset, DVec3::ZERO, "a bone off root starts at the root");
    assert!(
        (m.joints[2].offset - DVec3::new(0.0, -2.0, 0.0)).length() < 1e-12,
        "parent bone's direction * length"
    );
    assert_eq!(m.joints[2].parent, Some(1));
    assert!((m.joints[2].end_site.unwrap() - DVec3::new(0.0, -3.0, 4.0)).length() < 1e-12);
    assert!((m.joints[3].end_site.unwrap() - DVec3::new(0.0, 1.5, 0.0)).length() < 1e-12);
    assert_eq!(m.joints[1].end_site, None);
    assert_eq!(m.frames.len(), 2);
    assert_eq!(m.source, "tiny.amc");
    assert!((m.frame_time - 1.0 / 120.0).abs() < 1e-15);
}

#[test]
fn acclaim_rotations_are_applied_in_listed_order_inside_the_bone_axis() {
    let m = tiny();
    let f = &m.frames[0];
    let (x, y, z) = (10f64.to_radians(), 20f64.to_radians(), 30f64.to_radians());
    assert!((f.root_position - DVec3::new(1.0, 2.0, 3.0)).length() < 1e-12);
    let root = DQuat::from_rotation_z(z) * DQuat::from_rotation_y(y) * DQuat::from_rotation_x(x);
    assert!(angle(f.rotations[0], root) < 1e-12);
    // axis Z 90 turns the bone's X onto world Y: rx 90 in the bone is a quarter turn about Y.
    assert!(angle(f.rotations[1], DQuat::from_rotation_y(FRAC_PI_2)) < 1e-12);
    let (a, b, c) = (30f64.to_radians(), (-45f64).to_radians(), 60f64.to_radians());
    let tibia = DQuat::from_rotation_z(c) * DQuat::from_rotation_y(b) * DQuat::from_rotation_x(a);
    assert!(angle(f.rotations[2], tibia) < 1e-12);
    assert_eq!(f.rotations[3], DQuat::IDENTITY, "a bone without dof does not turn");
    let p = m.world_positions(1);
    let expected_knee = m.frames[1].root_position
        + m.frames[1].rotations[0] * m.frames[1].rotations[1] * DVec3::new(0.0, -2.0, 0.0);
    assert!((p[2] - expected_knee).length() < 1e-12);
}

#[test]
fn trimmed_files_keep_their_frame_numbers() {
    let read = |n: &str| std::fs::read_to_string(Path::new(FIXTURES).join(n)).unwrap();
    let skeleton = asf::parse_asf(&read("tiny.asf"), "tiny.asf").unwrap();
    let amc = asf::parse_amc(&read("tiny.amc"), "tiny.amc", &skeleton).unwrap();
    let numbers: Vec<usize> = amc.frames.iter().map(|f| f.number).collect();
    assert_eq!(numbers, [5, 6]);
}

/// INDEX.tsv `notes` start with `frames A-B`.
fn index_ranges() -> Vec<(String, usize, usize)> {
    let text = std::fs::read_to_string(Path::new(CMU).join("asfamc/INDEX.tsv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split('\t').collect();
    let notes = header.iter().position(|h| *h == "notes").unwrap();
    lines
        .map(|l| {
            let c: Vec<&str> = l.split('\t').collect();
            let range = c[notes].strip_prefix("frames ").unwrap().split(';').next().unwrap();
            let (a, b) = range.split_once('-').unwrap();
            (c[0].to_string(), a.parse().unwrap(), b.parse().unwrap())
        })
        .collect()
}

#[test]
fn every_cmu_amc_reads_with_the_frames_its_index_lists() {
    let dir = Path::new(CMU).join("asfamc");
    if !dir.is_dir() {
        println!("SKIPPED: {} is absent; the CMU ASF/AMC checks did not run", dir.display());
        return;
    }
    let ranges = index_ranges();
    let start = Instant::now();
    let mut frames = 0;
    let mut subjects = std::collections::BTreeSet::new();
    for (amc_name, first, last) in &ranges {
        let asf_name = format!("{}.asf", &amc_name[..2]);
        subjects.insert(asf_name.clone());
        let asf_text = std::fs::read_to_string(dir.join(&asf_name)).unwrap();
        let amc_text = std::fs::read_to_string(dir.join(amc_name)).unwrap();
        let skeleton = asf::parse_asf(&asf_text, &asf_name).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(skeleton.bones.len(), 30, "{asf_name}");
        let amc = asf::parse_amc(&amc_text, amc_name, &skeleton).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            (amc.frames[0].number, amc.frames.last().unwrap().number),
            (*first, *last),
            "{amc_name}"
        );
        let m = asf::to_source_motion(&skeleton, &amc);
        assert_eq!(m.joints.len(), 31, "{amc_name}");
        assert!(
            m.joints
                .iter()
                .all(|j| j.name != "root" && !j.name.chars().next().unwrap().is_lowercase()),
            "{amc_name}: every bone mapped to a BVH name"
        );
        frames += m.frames.len();
    }
    println!(
        "read {} AMC files with {} ASF skeletons, {frames} frames, in {:.3} s",
        ranges.len(),
        subjects.len(),
        start.elapsed().as_secs_f64()
    );
}
