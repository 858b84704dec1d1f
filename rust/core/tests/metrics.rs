//! Naturalness metrics: the data's own cycles measure clean, pushed ones measure worse.

use eigengait_core::metrics::{measure, Metrics};
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{features, motion, Base};
use eigengait_core::skeleton::FEET;
use glam::DVec3;

mod model_support;

fn model() -> Model {
    model_support::committed().1
}

fn mean_of(all: &[Metrics], get: impl Fn(&Metrics) -> f64) -> f64 {
    all.iter().map(get).sum::<f64>() / all.len() as f64
}

fn worst_of(all: &[Metrics], get: impl Fn(&Metrics) -> f64) -> f64 {
    all.iter().map(get).fold(0.0, f64::max)
}

/// Every sample, with its first `dims` scores replaced by `push(i, a_ij, sigma_i)`.
fn measured(model: &Model, dims: usize, push: impl Fn(usize, f64, f64) -> f64) -> Vec<Metrics> {
    (0..model.sample_count())
        .map(|j| {
            let own = model.sample_scores(j);
            let x: Vec<f64> = (0..dims).map(|i| push(i, own[i], model.sigma()[i])).collect();
            measure(model, &features(model, &x, Base::Sample(j)).unwrap()).unwrap()
        })
        .collect()
}

fn report(name: &str, all: &[Metrics]) {
    eprintln!(
        "{name}: skating {:.3} of frames (worst {:.3}), sliding {:.1} cm (worst {:.1}), penetration worst {:.2} cm, \
         out-of-range frames {:.1} (worst excess {:.1} deg), loop jump {:.2} cm / {:.2} deg (worst {:.2} cm / {:.2} deg)",
        mean_of(all, |m| m.skating_fraction), worst_of(all, |m| m.skating_fraction),
        mean_of(all, |m| m.sliding_cm), worst_of(all, |m| m.sliding_cm),
        worst_of(all, |m| m.penetration_cm),
        mean_of(all, |m| m.out_of_range_frames as f64), worst_of(all, |m| m.range_excess_deg),
        mean_of(all, |m| m.loop_jump_cm), mean_of(all, |m| m.loop_jump_deg),
        worst_of(all, |m| m.loop_jump_cm), worst_of(all, |m| m.loop_jump_deg),
    );
}

#[test]
fn the_data_own_samples_measure_clean() {
    let model = model();
    let own = measured(&model, 0, |_, a, _| a);
    report("samples", &own);
    // The baseline is not zero: in the last frames of a swing and the first after the strike
    // the foot is already (or still) within 5 cm of the floor while moving faster than
    // 0.5 m/s, so the literal measure counts a few frames around each landing.
    assert!(mean_of(&own, |m| m.skating_fraction) < 0.15);
    // 3.05 cm (02_03's left toe in mid-stance, as captured, below the floor); 2.9 cm before
    // the retargeting kept each subject's foot heights (issue 7).
    assert!(worst_of(&own, |m| m.penetration_cm) < 3.5);
    assert!(own.iter().all(|m| m.out_of_range_frames == 0), "the ranges come from these samples");
}

/// Per gait (each sample with its first `dims` scores pushed as `measured` does), how far its
/// feet miss the floor and how near its legs come to each other, centimetres: the larger over
/// both feet of |lowest (ankle less its planted height, toe less its)| over the cycle (above:
/// a foot that never comes down; below: one that goes into the floor), and the closest that
/// the two knees, ankles or toes come to each other.
fn feet_and_legs(model: &Model, dims: usize, push: impl Fn(usize, f64) -> f64) -> Vec<(f64, f64)> {
    let r = model.ranges();
    (0..model.sample_count())
        .map(|j| {
            let x: Vec<f64> = (0..dims).map(|i| push(i, model.sigma()[i])).collect();
            let m = motion(model, &features(model, &x, Base::Sample(j)).unwrap(), 1).unwrap();
            let w: Vec<_> = m.frames.iter().map(|p| model.skeleton().world(p).0).collect();
            let gap = FEET
                .iter()
                .map(|&(leg, toe)| {
                    let low = |p: &Vec<DVec3>| {
                        (p[leg.ankle].y - r.planted_ankle).min(p[toe].y - r.planted_toe)
                    };
                    w.iter().map(low).fold(f64::INFINITY, f64::min).abs()
                })
                .fold(0.0, f64::max);
            let ((l, lt), (rl, rt)) = (FEET[0], FEET[1]);
            let pairs = [(l.knee, rl.knee), (l.ankle, rl.ankle), (lt, rt)];
            let near = w
                .iter()
                .flat_map(|p| pairs.map(|(a, b)| (p[a] - p[b]).length()))
                .fold(f64::INFINITY, f64::min);
            (100.0 * gap, 100.0 * near)
        })
        .collect()
}

/// What breaks when the first five scores go to +-5 sigma (alternating), on this model:
/// every frame leaves the joint ranges the data spans, the loop seam grows, the feet miss the
/// floor (most float: a foot that never comes down to it), and the legs close on each other
/// (knees, ankles or toes passing within a few centimetres). Skating and sliding do not grow:
/// those measures count a foot moving low over the floor, and a floating foot is not low. Nor
/// does penetration in itself (how far a foot goes below its planted height): here it falls
/// (mean 0.20 -> 0.17 cm), as it did on an earlier retargeting (0.29 -> 0.17-0.27 cm), while
/// the feet float more; the claim that holds is that the feet miss the floor, either way.
#[test]
fn scores_at_5_sigma_measure_worse() {
    let model = model();
    let push = |i: usize, s: f64| if i.is_multiple_of(2) { 5.0 * s } else { -5.0 * s };
    let own = measured(&model, 0, |_, a, _| a);
    let pushed = measured(&model, 5, |i, _, s| push(i, s));
    report("samples", &own);
    report("5 sigma", &pushed);
    assert!(
        mean_of(&pushed, |m| m.out_of_range_frames as f64)
            > mean_of(&own, |m| m.out_of_range_frames as f64) + 5.0
    );
    assert!(
        mean_of(&pushed, |m| m.loop_jump_cm) > mean_of(&own, |m| m.loop_jump_cm),
        "the loop seam grows"
    );
    let before = feet_and_legs(&model, 0, |_, _| 0.0);
    let after = feet_and_legs(&model, 5, push);
    let mean =
        |v: &[(f64, f64)], f: fn(&(f64, f64)) -> f64| v.iter().map(f).sum::<f64>() / v.len() as f64;
    let (gap, near) = (|g: &(f64, f64)| g.0, |g: &(f64, f64)| g.1);
    eprintln!(
        "feet off the floor, mean: samples {:.2} cm, 5 sigma {:.2} cm; legs' closest approach, \
         mean: samples {:.1} cm, 5 sigma {:.1} cm; penetration, mean: samples {:.2} cm, 5 sigma {:.2} cm",
        mean(&before, gap),
        mean(&after, gap),
        mean(&before, near),
        mean(&after, near),
        mean_of(&own, |m| m.penetration_cm),
        mean_of(&pushed, |m| m.penetration_cm)
    );
    // Measured: 0.84 -> 2.53 cm and 10.7 -> 4.7 cm; on the model before the retargeting fixes
    // 1.06 -> 2.16 and 10.7 -> 6.1, with last session's steep-foot variant 1.06 -> 2.63 and 10.7 -> 5.5
    // (its penetration 0.29 -> 0.17 failed the old claim). The legs' claim is the model's since
    // the retargeting: before it (1b12f0a) the pushed legs came no closer (11.3 -> 10.6 cm),
    // while the feet missed the floor by far more (2.25 -> 12.8 cm).
    assert!(mean(&after, gap) > 1.5 * mean(&before, gap), "the feet miss the floor");
    assert!(mean(&after, near) < 0.7 * mean(&before, near), "the legs close on each other");
}

#[test]
fn a_feature_vector_of_the_wrong_length_is_an_error() {
    let model = model();
    assert!(measure(&model, &[0.0; 3]).unwrap_err().to_string().contains("4611"));
}
