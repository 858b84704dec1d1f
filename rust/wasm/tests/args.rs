//! The facade's pure-Rust halves, natively on the committed model: pose and scalar bases
//! rebuild `reconstruct::features`, batch evaluation interleaves the core's results, bad
//! arguments are refused naming the parameter.

use eigengait_core::fuzzy::Rules;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{self, Mode};
use eigengait_wasm::basis;

fn model() -> Option<Model> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../public/models/gait.egm");
    match std::fs::read(path) {
        Ok(bytes) => Some(Model::from_bytes(&bytes).expect("the committed model loads")),
        Err(_) => {
            println!("SKIPPED: public/models/gait.egm is absent");
            None
        }
    }
}

#[test]
fn bases_rebuild_the_features() {
    let Some(model) = model() else { return };
    let (m, k) = (model.sample_count(), model.component_count());
    let fp = basis::FRAME_PART;
    for dims in [1, 20, k] {
        let pose = basis::pose_basis(&model, dims).unwrap();
        let scalars = basis::scalar_basis(&model, dims).unwrap();
        assert_eq!(pose.len(), (m + 1 + dims) * fp);
        assert_eq!(scalars.len(), (m + 1 + dims) * 3);
        for j in [0, m / 2, m - 1] {
            // An individual near sample j: its first dims scores shifted a little.
            let x: Vec<f64> = model.sample_scores(j)[..dims].iter().enumerate().map(|(i, a)| a + 0.1 * model.sigma()[i]).collect();
            let want = reconstruct::features(&model, &x, Some(j), Mode::Sample).unwrap();
            let row = |r: usize, f: usize| if f < fp { pose[r * fp + f] as f64 } else { scalars[r * 3 + f - fp] as f64 };
            for f in [0, 5, 1000, fp - 1, fp, fp + 2] {
                let v = row(j, f) + (0..dims).map(|i| x[i] * row(m + 1 + i, f)).sum::<f64>();
                assert!((v - want[f] as f64).abs() < 1e-4 * (1.0 + want[f].abs() as f64), "dims {dims} sample {j} value {f}");
            }
            let mean = reconstruct::features(&model, &x, None, Mode::Mean).unwrap();
            let v = row(m, 7) + (0..dims).map(|i| x[i] * row(m + 1 + i, 7)).sum::<f64>();
            assert!((v - mean[7] as f64).abs() < 1e-4 * (1.0 + mean[7].abs() as f64));
        }
    }
    let e = basis::pose_basis(&model, k + 1).unwrap_err().to_string();
    assert!(e.contains("dims") && e.contains(&format!("0..={k}")), "{e}");
}

#[test]
fn evaluate_interleaves_y_and_winner() {
    let Some(model) = model() else { return };
    let rules = Rules::from_model(&model, 20, 2.0).unwrap();
    let mut xs: Vec<f64> = (0..5).flat_map(|j| model.sample_scores(j * 3)[..20].iter().map(|a| a * 1.01)).collect();
    xs.extend([1e6; 20]);
    let out = basis::evaluate(&model, &xs, 2.0, 20).unwrap();
    assert_eq!(out.len(), 12);
    for (n, x) in xs.chunks(20).enumerate() {
        let e = rules.evaluate(x).unwrap();
        assert_eq!(out[2 * n], e.y);
        assert_eq!(out[2 * n + 1], e.sample.map_or(-1.0, |j| j as f64));
    }
    assert_eq!(&out[10..], &[0.0, -1.0]);
    let e = basis::evaluate(&model, &xs[..39], 2.0, 20).unwrap_err().to_string();
    assert!(e.contains("multiple of dims"), "{e}");
    let mut bad = xs.clone();
    bad[45] = f64::NAN;
    let e = basis::evaluate(&model, &bad, 2.0, 20).unwrap_err().to_string();
    assert!(e.contains("vector 2") && e.contains("NaN"), "{e}");
}

#[test]
fn mode_and_sample_are_checked() {
    let Some(model) = model() else { return };
    let m = model.sample_count() as i32;
    assert_eq!(basis::mode(&model, 3, "sample").unwrap(), (Some(3), Mode::Sample));
    assert_eq!(basis::mode(&model, -1, "mean").unwrap(), (None, Mode::Mean));
    for (s, mode, word) in [(-1, "sample", "sample"), (m, "sample", "sample"), (0, "median", "mode")] {
        let e = basis::mode(&model, s, mode).unwrap_err().to_string();
        assert!(e.contains(word), "{e}");
    }
}
