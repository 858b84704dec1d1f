//! A trial in both formats (BVH conversion and CMU's ASF/AMC) retargets to the same canonical
//! rotations: the figure the issue asks for, measured on every such trial.

use eigengait_core::dataset::{self, Format, Trial};
use eigengait_core::motion::CMU_UNITS_TO_METRES;
use eigengait_core::skeleton::{retarget, Motion, JOINTS, JOINT_COUNT};
use std::path::Path;

mod model_support;
use model_support::data;

fn amc_twin(dir: &Path, bvh: &Trial) -> Option<Trial> {
    let amc = dir.join("asfamc").join(format!("{}_{}.amc", bvh.subject, bvh.trial));
    let asf = dir.join("asfamc").join(format!("{}.asf", bvh.subject));
    (amc.is_file() && asf.is_file()).then(|| Trial {
        source: format!("{}_{}.amc", bvh.subject, bvh.trial),
        format: Format::AsfAmc,
        path: amc,
        skeleton: Some(asf),
        ..bvh.clone()
    })
}

/// Some AMC copies were trimmed at the start: the BVH frame that matches AMC frame 0 is the
/// one whose root is nearest.
fn offset(bvh: &Motion, amc: &Motion) -> usize {
    let first = amc.frames[0].root_position;
    (0..bvh.frames.len())
        .min_by(|&a, &b| {
            let d = |f: usize| (bvh.frames[f].root_position - first).length();
            d(a).total_cmp(&d(b))
        })
        .unwrap()
}

#[test]
fn both_formats_give_the_same_canonical_rotations() {
    let Some(dir) = data() else { return };
    let mut per_joint = [0.0f64; JOINT_COUNT];
    let mut pairs = 0;
    let mut worst_trial = (String::new(), 0.0f64);
    for t in dataset::list(dir).unwrap().iter().filter(|t| t.format == Format::Bvh) {
        let Some(twin) = amc_twin(dir, t) else { continue };
        let b = retarget(&t.load().unwrap(), CMU_UNITS_TO_METRES).unwrap();
        let a = retarget(&twin.load().unwrap(), CMU_UNITS_TO_METRES).unwrap();
        let off = offset(&b, &a);
        let n = a.frames.len().min(b.frames.len() - off);
        let mut trial_worst = 0.0f64;
        for f in 0..n {
            let (pa, pb) = (&a.frames[f], &b.frames[f + off]);
            assert!(
                (pa.root_position - pb.root_position).length() < 1e-3,
                "{} frame {f}: roots differ",
                t.source
            );
            for (worst, (qa, qb)) in
                per_joint.iter_mut().zip(pa.rotations.iter().zip(&pb.rotations))
            {
                let d = qa.angle_between(*qb).to_degrees();
                *worst = worst.max(d);
                trial_worst = trial_worst.max(d);
            }
        }
        if trial_worst > worst_trial.1 {
            worst_trial = (t.source.clone(), trial_worst);
        }
        pairs += 1;
    }
    if pairs == 0 {
        eprintln!("SKIPPED: no trial in both formats");
        return;
    }
    let table: Vec<String> =
        (0..JOINT_COUNT).map(|j| format!("{} {:.3}", JOINTS[j].0, per_joint[j])).collect();
    eprintln!(
        "cross-format, {pairs} trials, worst canonical rotation difference per joint (degrees): {}",
        table.join(", ")
    );
    eprintln!("worst trial: {} {:.2e} degrees", worst_trial.0, worst_trial.1);
    let agreed = (0..JOINT_COUNT).filter(|&j| per_joint[j] < 0.5).count();
    assert!(agreed == JOINT_COUNT, "joints over 0.5 degrees: {}", table.join(", "));
}
