//! Naturalness metrics: the data's own cycles measure clean, pushed ones measure worse.

use eigengait_core::metrics::{measure, Metrics};
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{features, Base};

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

#[test]
fn scores_at_5_sigma_measure_worse() {
    let model = model();
    let own = measured(&model, 0, |_, a, _| a);
    let pushed = measured(&model, 5, |i, _, s| if i % 2 == 0 { 5.0 * s } else { -5.0 * s });
    report("5 sigma", &pushed);
    assert!(
        mean_of(&pushed, |m| m.out_of_range_frames as f64)
            > mean_of(&own, |m| m.out_of_range_frames as f64) + 5.0
    );
    // On average: the worst of both is one captured toe (02_03's left toe, 3.05 cm below the
    // floor in mid-stance), which the pushed copy of that sample keeps.
    assert!(
        mean_of(&pushed, |m| m.penetration_cm) > mean_of(&own, |m| m.penetration_cm),
        "penetration grows"
    );
    assert!(
        mean_of(&pushed, |m| m.loop_jump_cm) > mean_of(&own, |m| m.loop_jump_cm),
        "the loop seam grows"
    );
}

#[test]
fn a_feature_vector_of_the_wrong_length_is_an_error() {
    let model = model();
    assert!(measure(&model, &[0.0; 3]).unwrap_err().to_string().contains("4611"));
}
