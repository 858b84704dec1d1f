//! The proof that the ASF/AMC conversion is right: every trial present in both formats
//! (subjects 02-08) gives the same local rotations and the same world-space joint positions
//! through both readers, BVH frame k+1 being AMC frame k. Skipped when ../shared/data/cmu is
//! absent.

use eigengait_core::motion::{SourceMotion, CMU_UNITS_TO_METRES};
use eigengait_core::{asf, bvh};
use glam::DQuat;
use std::path::Path;

const CMU: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/cmu");

/// Angle of the rotation between two quaternions, radians, accurate for tiny angles too.
fn angle(a: DQuat, b: DQuat) -> f64 {
    let d = a.inverse() * b;
    2.0 * d.xyz().length().atan2(d.w.abs())
}

struct Pair {
    name: String,
    from_bvh: SourceMotion,
    from_amc: SourceMotion,
    /// BVH motion frame index of AMC frame 0.
    first: usize,
}

fn pairs() -> Option<Vec<Pair>> {
    let dir = Path::new(CMU);
    if !dir.join("asfamc").is_dir() {
        println!("SKIPPED: {CMU}/asfamc is absent; the cross-format checks did not run");
        return None;
    }
    let mut out = Vec::new();
    let mut names: Vec<String> = std::fs::read_dir(dir.join("asfamc"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".amc"))
        .collect();
    names.sort();
    for amc_name in names {
        let stem = amc_name.trim_end_matches(".amc");
        let bvh_path = dir.join(format!("{stem}.bvh"));
        if !bvh_path.is_file() {
            continue;
        }
        let asf_name = format!("{}.asf", &stem[..2]);
        let read = |p: &Path| std::fs::read_to_string(p).unwrap();
        let asf_text = read(&dir.join("asfamc").join(&asf_name));
        let amc_text = read(&dir.join("asfamc").join(&amc_name));
        let skeleton = asf::parse_asf(&asf_text, &asf_name).unwrap();
        let amc = asf::parse_amc(&amc_text, &amc_name, &skeleton).unwrap();
        let from_amc = asf::read(&asf_text, &asf_name, &amc_text, &amc_name).unwrap();
        let from_bvh = bvh::read_cmu(&read(&bvh_path), &format!("{stem}.bvh")).unwrap();
        let first = amc.frames[0].number - 1;
        assert!(
            first + from_amc.frames.len() <= from_bvh.frames.len(),
            "{amc_name}: more frames than the BVH"
        );
        out.push(Pair { name: stem.to_string(), from_bvh, from_amc, first });
    }
    assert!(!out.is_empty(), "no trial found in both formats");
    Some(out)
}

/// Worst value of `measure` per joint name over all pairs and frames, with where it was.
/// `measure(pair index, BVH joint, AMC joint, AMC frame index)`.
fn worst_per_joint(
    pairs: &[Pair],
    measure: impl Fn(usize, usize, usize, usize) -> f64,
) -> Vec<(String, f64, String)> {
    let joints = &pairs[0].from_bvh.joints;
    let mut worst: Vec<(String, f64, String)> =
        joints.iter().map(|j| (j.name.clone(), 0.0, String::new())).collect();
    for (i, p) in pairs.iter().enumerate() {
        for (jb, joint) in p.from_bvh.joints.iter().enumerate() {
            let ja = p
                .from_amc
                .joint_index(&joint.name)
                .unwrap_or_else(|| panic!("{}: no {}", p.name, joint.name));
            for f in 0..p.from_amc.frames.len() {
                let v = measure(i, jb, ja, f);
                if v > worst[jb].1 {
                    worst[jb] = (joint.name.clone(), v, format!("{} AMC frame index {f}", p.name));
                }
            }
        }
    }
    worst
}

#[test]
fn local_rotations_agree() {
    let Some(pairs) = pairs() else { return };
    let worst = worst_per_joint(&pairs, |i, jb, ja, f| {
        let p = &pairs[i];
        angle(p.from_bvh.frames[p.first + f].rotations[jb], p.from_amc.frames[f].rotations[ja])
            .to_degrees()
    });
    let (name, deg, at) = worst.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    println!(
        "{} trials in both formats; worst local rotation difference {deg:.5} deg ({name}, {at})",
        pairs.len()
    );
    assert!(*deg < 0.5, "{name}: {deg} deg at {at}");
}

/// Joints whose BVH OFFSET is 0 where the ASF puts the parent bone's `direction * length`:
/// the BVH conversion leaves out the lengths of `thorax` (parent of Neck and the shoulders) and
/// of `lwrist`/`rwrist` (parents of the finger and thumb joints).
const DROPPED_BY_BVH: [&str; 7] = [
    "Neck",
    "LeftShoulder",
    "RightShoulder",
    "LeftFingerBase",
    "LThumb",
    "RightFingerBase",
    "RThumb",
];

#[test]
fn offsets_agree_except_the_bones_the_bvh_conversion_drops() {
    let Some(pairs) = pairs() else { return };
    for p in &pairs {
        for jb in &p.from_bvh.joints {
            let ja = &p.from_amc.joints[p.from_amc.joint_index(&jb.name).unwrap()];
            let parent_name =
                |m: &SourceMotion, j: Option<usize>| j.map(|i| m.joints[i].name.clone());
            assert_eq!(
                parent_name(&p.from_bvh, jb.parent),
                parent_name(&p.from_amc, ja.parent),
                "{} {}",
                p.name,
                jb.name
            );
            if DROPPED_BY_BVH.contains(&jb.name.as_str()) {
                assert_eq!(jb.offset, glam::DVec3::ZERO, "{} {}", p.name, jb.name);
                assert!(
                    ja.offset.length() > 1.0,
                    "{} {}: ASF offset {}",
                    p.name,
                    jb.name,
                    ja.offset
                );
            } else {
                // BVH OFFSETs are written with 5 decimals.
                assert!(
                    (jb.offset - ja.offset).abs().max_element() < 1e-5,
                    "{} {}: {} vs {}",
                    p.name,
                    jb.name,
                    jb.offset,
                    ja.offset
                );
            }
            match (jb.end_site, ja.end_site) {
                (Some(b), Some(a)) => {
                    assert!((a - b).abs().max_element() < 1e-5, "{} {} end site", p.name, jb.name)
                }
                (b, a) => assert_eq!(b.is_some(), a.is_some(), "{} {} end site", p.name, jb.name),
            }
        }
    }
}

/// Worst position disagreement per joint, cm, with the ASF offsets as read or with the
/// offsets the BVH conversion drops set to zero.
fn position_disagreement(pairs: &[Pair], like_bvh: bool) -> Vec<(String, f64, String)> {
    let adjusted: Vec<SourceMotion> = pairs
        .iter()
        .map(|p| {
            let mut m = p.from_amc.clone();
            for j in m
                .joints
                .iter_mut()
                .filter(|j| like_bvh && DROPPED_BY_BVH.contains(&j.name.as_str()))
            {
                j.offset = glam::DVec3::ZERO;
            }
            m
        })
        .collect();
    worst_per_joint(pairs, |i, jb, ja, f| {
        let b = pairs[i].from_bvh.world_positions(pairs[i].first + f)[jb];
        let a = adjusted[i].world_positions(f)[ja];
        (a - b).length() * CMU_UNITS_TO_METRES * 100.0
    })
}

#[test]
fn world_positions_agree() {
    let Some(pairs) = pairs() else { return };
    let like_bvh = position_disagreement(&pairs, true);
    let as_read = position_disagreement(&pairs, false);
    println!("worst world-position disagreement over {} trials, cm: ASF as read | ASF with the BVH's dropped offsets", pairs.len());
    for ((name, raw, at), (_, adj, at_adj)) in as_read.iter().zip(&like_bvh) {
        println!("{name:>16}: {raw:8.4} ({at}) | {adj:.5} ({at_adj})");
    }
    for (name, cm, at) in &like_bvh {
        assert!(*cm < 1.0, "{name}: {cm} cm at {at}");
    }
    // As read, the joints above the thorax are off by at most the dropped bone lengths.
    let dropped_cm = |p: &Pair, names: &[&str]| -> f64 {
        names
            .iter()
            .map(|n| p.from_amc.joints[p.from_amc.joint_index(n).unwrap()].offset.length())
            .sum::<f64>()
            * CMU_UNITS_TO_METRES
            * 100.0
    };
    let bound = pairs
        .iter()
        .map(|p| {
            dropped_cm(p, &["Neck", "LeftFingerBase"])
                .max(dropped_cm(p, &["Neck", "RightFingerBase"]))
        })
        .fold(0.0, f64::max);
    for (name, cm, at) in &as_read {
        assert!(*cm < bound + 0.01, "{name}: {cm} cm at {at} (bound {bound})");
    }
}
