//! Fourier and wavelet models beside the time-domain one, on the real data: the file round
//! trip of every kind, a Fourier model with every harmonic rebuilding the time model's joint
//! positions, the loop seam of a Fourier reconstruction, and damaged feature headers refused.

use eigengait_core::features::wavelet::Wavelet;
use eigengait_core::features::{FeatureKind, FRAMES};
use eigengait_core::metrics::seam_profile;
use eigengait_core::model::build::{self, SampleCycle};
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{self, Base};
use eigengait_core::Error;
use std::sync::OnceLock;

mod model_support;
use model_support::{committed, data};

fn cycles() -> Option<&'static Vec<SampleCycle>> {
    static CYCLES: OnceLock<Option<Vec<SampleCycle>>> = OnceLock::new();
    CYCLES.get_or_init(|| data().map(|dir| build::collect(dir, false).unwrap().1)).as_ref()
}

const KINDS: [FeatureKind; 4] = [
    FeatureKind::Time,
    FeatureKind::Fourier { harmonics: 8 },
    FeatureKind::Wavelet { wavelet: Wavelet::Db2, levels: 5 },
    FeatureKind::Wavelet { wavelet: Wavelet::Haar, levels: 3 },
];

#[test]
fn every_kind_round_trips_through_the_model_file() {
    let Some(cycles) = cycles() else { return };
    for kind in KINDS {
        let model = build::fit_features(cycles, kind).unwrap();
        let bytes = model.to_bytes();
        let loaded = Model::from_bytes(&bytes).unwrap();
        assert!(loaded.to_bytes() == bytes, "{kind:?}: bytes change on a round trip");
        assert_eq!(loaded.features(), kind);
        assert_eq!(loaded.feature_len(), 4611, "{kind:?}: downstream sees the time layout");
        assert_eq!(loaded.stored_feature_len(), kind.len());
        // Loading maps the coefficients back exactly as the build did.
        assert!(loaded.mean() == model.mean() && loaded.components() == model.components());
        let json = serde_json::to_value(loaded.summary()).unwrap();
        assert_eq!(json["features"]["kind"], kind.name());
        if !kind.is_time() {
            assert!(bytes.len() < committed().0.len() * 6 / 10, "{kind:?}: {} bytes", bytes.len());
        }
    }
}

#[test]
fn a_fourier_model_with_every_harmonic_rebuilds_the_time_models_joint_positions() {
    let Some(cycles) = cycles() else { return };
    let time = build::fit(cycles).unwrap();
    let fourier = build::fit_features(cycles, FeatureKind::Fourier { harmonics: 32 }).unwrap();
    let (mut worst, mut mean) = (0.0f64, 0.0);
    for j in 0..time.sample_count() {
        let a = reconstruct::features(&time, &[], Base::Sample(j)).unwrap();
        let b = reconstruct::features(&fourier, &[], Base::Sample(j)).unwrap();
        let (m, w) = reconstruct::position_error(&time, &a, &b).unwrap();
        worst = worst.max(w);
        mean += m / time.sample_count() as f64;
    }
    eprintln!(
        "H = 32 against the time model: mean {:.4} mm, worst {:.4} mm",
        1e3 * mean,
        1e3 * worst
    );
    assert!(worst < 1e-3, "worst joint {worst} m");
    // With 16 harmonics the samples lose their finest detail: about a millimetre on average
    // (1.10 mm since the planted feet stand still through each contact, issue 7; 0.58 before).
    let h16 = build::fit_features(cycles, FeatureKind::Fourier { harmonics: 16 }).unwrap();
    let mut mean16 = 0.0;
    for j in 0..time.sample_count() {
        let a = reconstruct::features(&time, &[], Base::Sample(j)).unwrap();
        let b = reconstruct::features(&h16, &[], Base::Sample(j)).unwrap();
        mean16 +=
            reconstruct::position_error(&time, &a, &b).unwrap().0 / time.sample_count() as f64;
    }
    eprintln!("H = 16 against the time model: mean {:.3} mm", 1e3 * mean16);
    assert!(mean16 < 1.5e-3 && mean16 > 1e-5, "mean {mean16} m");
}

/// Per frame f of one cycle played twice: the worst joint's step (cm) from frame f to f + 1.
fn steps(model: &Model, x: &[f32]) -> Vec<f64> {
    let motion = reconstruct::motion(model, x, 2).unwrap();
    let world: Vec<_> = motion.frames.iter().map(|p| model.skeleton().world(p).0).collect();
    (0..FRAMES)
        .map(|f| {
            world[f]
                .iter()
                .zip(&world[f + 1])
                .map(|(a, b)| 100.0 * (*b - *a).length())
                .fold(0.0, f64::max)
        })
        .collect()
}

#[test]
fn the_loop_seam_of_a_fourier_reconstruction_is_an_ordinary_frame_step() {
    let Some(cycles) = cycles() else { return };
    let time = build::fit(cycles).unwrap();
    let m = time.sample_count();
    for h in [4, 8, 16] {
        let model = build::fit_features(cycles, FeatureKind::Fourier { harmonics: h }).unwrap();
        let (mut seam, mut data_seam) = (0.0, 0.0);
        for j in 0..m {
            let x = reconstruct::features(&model, &[], Base::Sample(j)).unwrap();
            // The step from the last frame into the next loop's first, against the others.
            let s = steps(&model, &x);
            let ordinary = s[..FRAMES - 1].iter().copied().fold(0.0, f64::max);
            assert!(
                s[FRAMES - 1] <= ordinary,
                "H = {h}, sample {j}: seam step {} cm, largest other {ordinary} cm",
                s[FRAMES - 1]
            );
            // Its acceleration (second difference) against the data's own seam.
            let p = seam_profile(&model, &x).unwrap();
            let d =
                seam_profile(&time, &reconstruct::features(&time, &[], Base::Sample(j)).unwrap())
                    .unwrap();
            seam += (p.seam[0].0 + p.seam[1].0) / (2 * m) as f64;
            data_seam += (d.seam[0].0 + d.seam[1].0) / (2 * m) as f64;
        }
        eprintln!("H = {h}: mean seam acceleration {seam:.3} cm, the data's {data_seam:.3} cm");
        assert!(
            seam <= data_seam,
            "H = {h}: the series adds a seam: {seam} cm against {data_seam} cm"
        );
    }
}

#[test]
fn a_header_with_bad_feature_parameters_is_refused_by_name() {
    let Some(cycles) = cycles() else { return };
    let model = build::fit_features(cycles, FeatureKind::Fourier { harmonics: 8 }).unwrap();
    let bytes = model.to_bytes();
    let text = String::from_utf8_lossy(&bytes[8..]).into_owned();
    assert!(text.contains(r#""features":{"kind":"fourier","harmonics":8}"#));
    // Same length, so only the feature parameters are wrong.
    for (from, to, want) in [
        (r#""harmonics":8}"#, r#""harmonics":0}"#, "harmonics: must be in 1..=32"),
        (r#""harmonics":8}"#, r#""harmonics":9}"#, "arrays"),
        (r#""kind":"fourier""#, r#""kind":"fourie?""#, "header JSON"),
    ] {
        let mut damaged = bytes.clone();
        let at = 8 + text.find(from).unwrap();
        damaged[at..at + to.len()].copy_from_slice(to.as_bytes());
        // Resealed, so that the checks behind the checksum are the ones that answer.
        let n = damaged.len() - 4;
        let sum = eigengait_core::model::checksum(&damaged[..n]);
        damaged[n..].copy_from_slice(&sum.to_le_bytes());
        match Model::from_bytes(&damaged) {
            Err(Error::Model(m)) => assert!(m.contains(want), "{to}: {m}"),
            other => panic!("{to}: expected a model error, got {other:?}"),
        }
    }
    let err = build::fit_features(cycles, FeatureKind::Fourier { harmonics: 33 }).unwrap_err();
    assert!(err.to_string().contains("harmonics: must be in 1..=32 (got 33)"), "{err}");
}

#[test]
fn a_fourier_cycle_resampled_between_frames_passes_through_its_frames() {
    use eigengait_core::features::{decode, decode_frames};
    let Some(cycles) = cycles() else { return };
    let model = build::fit_features(cycles, FeatureKind::Fourier { harmonics: 8 }).unwrap();
    let x = reconstruct::features(&model, &[], Base::Sample(5)).unwrap();
    let at64 = decode(&x).unwrap();
    // 30 fps of a ~1.1 s cycle, and twice the model's rate: every second frame is a model frame.
    let double = decode_frames(&x, 2 * FRAMES).unwrap();
    assert_eq!(double.frames.len(), 2 * FRAMES);
    for (f, pose) in at64.frames.iter().enumerate() {
        let other = &double.frames[2 * f];
        assert!((pose.root_position - other.root_position).length() < 1e-5, "frame {f}");
        for (a, b) in pose.rotations.iter().zip(&other.rotations) {
            assert!(a.angle_between(*b) < 1e-5, "frame {f}");
        }
    }
    let odd = decode_frames(&x, 33).unwrap();
    assert_eq!(odd.frames.len(), 33);
    assert_eq!(odd.duration, at64.duration);
    assert!(decode_frames(&x, 1)
        .unwrap_err()
        .to_string()
        .contains("frames: must be in 2..=100000"));
}
