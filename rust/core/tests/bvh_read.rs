//! The BVH reader on the real CMU files (skipped when ../shared/data/cmu is absent) and on the
//! small committed fixtures: structure, frame counts, rotation order, units.

use eigengait_core::bvh::{self, Channel};
use eigengait_core::motion::CMU_UNITS_TO_METRES;
use glam::{DQuat, DVec3};
use std::path::Path;
use std::time::Instant;

const CMU: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/cmu");
const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/bvh");

/// Angle of the rotation between two quaternions, radians, accurate for tiny angles too.
fn angle(a: DQuat, b: DQuat) -> f64 {
    let d = a.inverse() * b;
    2.0 * d.xyz().length().atan2(d.w.abs())
}

fn cmu_bvh_files() -> Option<Vec<std::path::PathBuf>> {
    let dir = Path::new(CMU);
    if !dir.is_dir() {
        println!("SKIPPED: {CMU} is absent; the CMU BVH checks did not run");
        return None;
    }
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "bvh"))
        .collect();
    files.sort();
    Some(files)
}

/// `frame_count` column of INDEX.tsv, by file name.
fn index_frame_counts() -> std::collections::HashMap<String, usize> {
    let text = std::fs::read_to_string(Path::new(CMU).join("INDEX.tsv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split('\t').collect();
    let col = header.iter().position(|h| *h == "frame_count").unwrap();
    lines
        .map(|l| l.split('\t').collect::<Vec<_>>())
        .map(|c| (c[0].to_string(), c[col].parse().unwrap()))
        .collect()
}

#[test]
fn every_cmu_bvh_reads_with_the_documented_structure() {
    let Some(files) = cmu_bvh_files() else { return };
    let counts = index_frame_counts();
    let start = Instant::now();
    let mut frames = 0;
    for path in &files {
        let name = path.file_name().unwrap().to_str().unwrap();
        let text = std::fs::read_to_string(path).unwrap();
        let raw = bvh::parse(&text, name).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(raw.joints.len(), 31, "{name}");
        assert_eq!(raw.channel_count, 96, "{name}");
        assert_eq!(raw.frame_count(), counts[name], "{name}: INDEX.tsv frame_count");
        assert!(
            (raw.frame_time - 1.0 / 120.0).abs() < 1e-6,
            "{name}: frame time {}",
            raw.frame_time
        );
        let root = &raw.joints[0];
        assert_eq!(root.name, "Hips");
        assert_eq!(
            root.channels[..3],
            [Channel::Xposition, Channel::Yposition, Channel::Zposition]
        );
        for j in &raw.joints {
            let rot = &j.channels[j.channels.len() - 3..];
            assert_eq!(
                rot,
                [Channel::Zrotation, Channel::Yrotation, Channel::Xrotation],
                "{name} {}",
                j.name
            );
        }
        let motion = bvh::read_cmu(&text, name).unwrap();
        assert_eq!(motion.frames.len(), raw.frame_count() - 1, "{name}: T-pose frame dropped");
        assert_eq!(motion.source, name);
        frames += motion.frames.len();
        // The thigh is about 0.4 m: the units are CMU's ASF units.
        let shin = motion.joints[motion.joint_index("LeftLeg").unwrap()].offset.length()
            * CMU_UNITS_TO_METRES;
        assert!((0.3..0.5).contains(&shin), "{name}: LeftLeg offset {shin} m");
    }
    println!(
        "read {} BVH files, {frames} motion frames, in {:.3} s (parse + convert, twice each)",
        files.len(),
        start.elapsed().as_secs_f64()
    );
}

#[test]
fn root_values_are_the_first_motion_frame() {
    // NOTES.md: 07_01 frame 2 root = 8.8721 15.7511 -31.7081, Z Y X = 3.7012 4.9122 5.5217.
    let Some(_) = cmu_bvh_files() else { return };
    let text = std::fs::read_to_string(Path::new(CMU).join("07_01.bvh")).unwrap();
    let m = bvh::read_cmu(&text, "07_01.bvh").unwrap();
    let f = &m.frames[0];
    assert!((f.root_position - DVec3::new(8.8721, 15.7511, -31.7081)).length() < 1e-9);
    let expected = DQuat::from_rotation_z(3.7012f64.to_radians())
        * DQuat::from_rotation_y(4.9122f64.to_radians())
        * DQuat::from_rotation_x(5.5217f64.to_radians());
    assert!(angle(f.rotations[0], expected) < 1e-9);
}

#[test]
fn rotation_channels_compose_in_file_order() {
    let text = std::fs::read_to_string(Path::new(FIXTURES).join("orders.bvh")).unwrap();
    let raw = bvh::parse(&text, "orders.bvh").unwrap();
    let m = raw.to_source_motion(0).unwrap();
    for (f, frame) in m.frames.iter().enumerate() {
        for (j, joint) in raw.joints.iter().enumerate() {
            let values =
                &raw.frame(f)[joint.first_channel..joint.first_channel + joint.channels.len()];
            let mut expected = DQuat::IDENTITY;
            for (c, v) in joint.channels.iter().zip(values) {
                let angle = v.to_radians();
                expected *= match c {
                    Channel::Xrotation => DQuat::from_rotation_x(angle),
                    Channel::Yrotation => DQuat::from_rotation_y(angle),
                    Channel::Zrotation => DQuat::from_rotation_z(angle),
                    _ => DQuat::IDENTITY,
                };
            }
            assert!(angle(frame.rotations[j], expected) < 1e-12, "frame {f} joint {}", joint.name);
        }
    }
}

#[test]
fn constant_positions_on_non_root_joints_join_the_offset() {
    let text = std::fs::read_to_string(Path::new(FIXTURES).join("orders.bvh")).unwrap();
    let raw = bvh::parse(&text, "orders.bvh").unwrap();
    let m = raw.to_source_motion(0).unwrap();
    let arm = raw
        .joints
        .iter()
        .position(|j| j.channels.contains(&Channel::Yposition) && j.parent.is_some())
        .unwrap();
    let p = raw.joints[arm].first_channel
        + raw.joints[arm].channels.iter().position(|c| *c == Channel::Yposition).unwrap();
    assert!((m.joints[arm].offset.y - (raw.joints[arm].offset.y + raw.frame(0)[p])).abs() < 1e-12);
}
