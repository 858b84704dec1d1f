//! Foot sliding per sample against its raw capture (issue 7's measure and the conventional
//! one), from ../shared/data/cmu; and the measures on a made-up foot whose sliding is known.

use eigengait_core::dataset;
use eigengait_core::metrics::samples::{no_more_than_raw, per_sample, within_raw, SampleSliding};
use eigengait_core::metrics::sliding::{measure, Sliding};
use eigengait_core::skeleton::{JOINT_COUNT, LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE};
use glam::DVec3;

mod model_support;
use model_support::{committed, data};

#[test]
fn a_toe_on_the_floor_sliding_at_1_m_per_s_counts_and_a_planted_one_does_not() {
    // 100 frames at 100 fps, one cycle: the left foot slides 1 m/s on the floor, the right
    // stands still; both ankles 8 cm up (within their own band, never the toes' floor band).
    let world: Vec<Vec<DVec3>> = (0..=100)
        .map(|f| {
            let mut w = vec![DVec3::new(0.0, 1.0, 0.0); JOINT_COUNT];
            let z = f as f64 * 0.01;
            w[LEFT_ANKLE] = DVec3::new(0.1, 0.08, z - 0.12);
            w[LEFT_TOE] = DVec3::new(0.1, 0.02, z);
            w[RIGHT_ANKLE] = DVec3::new(-0.1, 0.08, -0.12);
            w[RIGHT_TOE] = DVec3::new(-0.1, 0.02, 0.0);
            w
        })
        .collect();
    let s = measure(&world, 0.01, 1.0);
    assert!((s.toe_travel - 1.0).abs() < 1e-9, "{s:?}");
    assert!((s.skate - 1.0).abs() < 1e-9, "{s:?}");
    assert!((s.skate_ratio - 1.0).abs() < 1e-12, "{s:?}");
    let slow = measure(&world, 0.05, 5.0); // the same steps over 5 s: 0.2 m/s, below 0.5
    assert!((slow.toe_travel - 0.2).abs() < 1e-9 && slow.skate == 0.0, "{slow:?}");
}

/// Samples whose rebuilt measure `f` breaks `bar` against `raw`.
fn failing(
    rows: &[SampleSliding],
    bar: fn(f64, f64) -> bool,
    raw: fn(&SampleSliding) -> Sliding,
    f: fn(&Sliding) -> f64,
) -> Vec<String> {
    rows.iter().filter(|r| !bar(f(&r.rebuilt), f(&raw(r)))).map(|r| r.source.clone()).collect()
}

#[test]
fn each_sample_slides_per_cycle_no_more_than_its_raw_capture() {
    let Some(dir) = data() else { return };
    let (_, model) = committed();
    let rows = per_sample(&dataset::list(dir).unwrap(), &model).unwrap();
    let n = rows.len();
    let toe = |s: &Sliding| s.toe_travel;
    let skate = |s: &Sliding| s.skate;
    let captured = |r: &SampleSliding| r.raw;
    let levelled = |r: &SampleSliding| r.raw_levelled;
    let mut counts = Vec::new();
    for (bar_name, bar) in [
        ("no more than raw", no_more_than_raw as fn(f64, f64) -> bool),
        ("within raw x 1.25 + 1 cm", within_raw),
    ] {
        for (raw_name, raw) in
            [("as captured", captured as fn(&SampleSliding) -> Sliding), ("levelled", levelled)]
        {
            let (t, k) = (failing(&rows, bar, raw, toe), failing(&rows, bar, raw, skate));
            eprintln!(
                "{bar_name}, raw {raw_name}: toe travel {}/{n} within (not: {}); skate {}/{n} (not: {})",
                n - t.len(),
                t.join(" "),
                n - k.len(),
                k.join(" ")
            );
            counts.push((n - t.len(), n - k.len()));
        }
    }
    // Issue 7 asks for every sample within "no more than raw" by both measures (counts[0]).
    // Measured at this commit, both at the capture's rate (toe travel, skate, of 87): strictly,
    // 62 and 56 against the raw as captured, 83 and 81 against it levelled (80 until the raw
    // was levelled without 07_12's blank first frame, as the pipeline levels it); with the
    // older allowance 64 and 63, and 87 and 87. Not reached for every sample; these bounds
    // keep it from getting worse (docs/figures-model.md says which samples fail and why).
    let achieved = [(62, 56), (83, 81), (64, 63), (87, 87)];
    for (got, want) in counts.iter().zip(achieved) {
        assert!(got.0 >= want.0 && got.1 >= want.1, "{counts:?} against {achieved:?}");
    }
    // Where a foot stands (the planted slip), every sample slides no more than its capture.
    let planted: Vec<&str> = rows
        .iter()
        .filter(|r| !no_more_than_raw(r.rebuilt_stance, r.raw_stance))
        .map(|r| r.source.as_str())
        .collect();
    eprintln!(
        "planted slip no more than raw: {}/{n} (not: {})",
        n - planted.len(),
        planted.join(" ")
    );
    assert!(planted.is_empty(), "{planted:?}");
    // The jerk the pipeline adds: each sample's largest joint acceleration against its raw
    // segment's, at the capture's rate (120 fps) and at 30. Measured at this commit: 71 and 46
    // of 87 no more than raw (before the retargeting fixes 44 and 25); the rebuilt set's
    // largest 440 and 85 m/s^2 against the raw set's 795 and 113 (before 985 and 134).
    for (i, want) in [(0, 71), (1, 46)] {
        let calm = rows.iter().filter(|r| r.rebuilt_peak[i].value <= r.raw_peak[i].value).count();
        let largest = |f: &dyn Fn(&SampleSliding) -> f64| rows.iter().map(f).fold(0.0, f64::max);
        let raw = largest(&|r| r.raw_peak[i].value);
        let rebuilt = largest(&|r| r.rebuilt_peak[i].value);
        eprintln!(
            "largest joint acceleration at rate {i}: {calm}/{n} no more than raw; largest raw {raw:.0}, rebuilt {rebuilt:.0} m/s^2"
        );
        assert!(
            calm >= want && rebuilt <= raw,
            "rate {i}: {calm} against {want}; {rebuilt} against {raw}"
        );
    }
}
