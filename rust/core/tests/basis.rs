//! The GPU bases on the committed model: each row is the matching `reconstruct::features`, and
//! base + sum x_i c_i rebuilds any individual; `dims` past k is refused naming the parameter.

use eigengait_core::basis::{pose_basis, scalar_basis};
use eigengait_core::features::SCALARS_AT;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{features, Base};

mod model_support;

fn model() -> Model {
    model_support::committed().1
}

/// Value f of row r across both bases (f < F P: pose, else the scalars).
fn value(pose: &[f32], scalars: &[f32], r: usize, f: usize) -> f64 {
    if f < SCALARS_AT {
        pose[r * SCALARS_AT + f] as f64
    } else {
        scalars[r * 3 + f - SCALARS_AT] as f64
    }
}

#[test]
fn rows_are_the_matching_individuals() {
    let model = model();
    let (m, k) = (model.sample_count(), model.component_count());
    for dims in [0, 1, 20, k] {
        let (pose, scalars) =
            (pose_basis(&model, dims).unwrap(), scalar_basis(&model, dims).unwrap());
        assert_eq!(pose.len(), (m + 1 + dims) * SCALARS_AT);
        assert_eq!(scalars.len(), (m + 1 + dims) * 3);
        // Sample j's base is the individual with zero first scores and j's higher components.
        for j in [0, m / 2, m - 1] {
            let want = features(&model, &vec![0.0; dims], Base::Sample(j)).unwrap();
            for (f, w) in want.iter().enumerate() {
                let v = value(&pose, &scalars, j, f);
                assert!(
                    (v - *w as f64).abs() < 1e-5,
                    "dims {dims} sample {j} value {f}: {v} vs {w}"
                );
            }
        }
        let mean = features(&model, &[], Base::Mean).unwrap();
        assert!(
            mean.iter().enumerate().all(|(f, w)| value(&pose, &scalars, m, f) == *w as f64),
            "row m is the mean"
        );
        for i in 0..dims {
            let c = model.component(i);
            assert!(
                c.iter()
                    .enumerate()
                    .all(|(f, w)| value(&pose, &scalars, m + 1 + i, f) == *w as f64),
                "row {} is component {i}",
                m + 1 + i
            );
        }
    }
}

#[test]
fn base_plus_scores_rebuild_the_features() {
    let model = model();
    let (m, k) = (model.sample_count(), model.component_count());
    for dims in [1, 20, k] {
        let (pose, scalars) =
            (pose_basis(&model, dims).unwrap(), scalar_basis(&model, dims).unwrap());
        for j in [0, m / 2, m - 1] {
            // An individual near sample j: its first dims scores shifted a little.
            let x: Vec<f64> = model.sample_scores(j)[..dims]
                .iter()
                .enumerate()
                .map(|(i, a)| a + 0.1 * model.sigma()[i])
                .collect();
            let rebuilt = |base: usize, f: usize| {
                value(&pose, &scalars, base, f)
                    + (0..dims).map(|i| x[i] * value(&pose, &scalars, m + 1 + i, f)).sum::<f64>()
            };
            let want = features(&model, &x, Base::Sample(j)).unwrap();
            let mean = features(&model, &x, Base::Mean).unwrap();
            for f in [0, 5, 1000, SCALARS_AT - 1, SCALARS_AT, SCALARS_AT + 2] {
                let tol = |w: f32| 1e-4 * (1.0 + w.abs() as f64);
                assert!(
                    (rebuilt(j, f) - want[f] as f64).abs() < tol(want[f]),
                    "dims {dims} sample {j} value {f}"
                );
                assert!(
                    (rebuilt(m, f) - mean[f] as f64).abs() < tol(mean[f]),
                    "dims {dims} mean value {f}"
                );
            }
        }
    }
}

#[test]
fn dims_past_k_is_refused() {
    let model = model();
    let k = model.component_count();
    for e in [pose_basis(&model, k + 1).unwrap_err(), scalar_basis(&model, k + 1).unwrap_err()] {
        let e = e.to_string();
        assert!(e.contains("dims") && e.contains(&format!("0..={k}")), "{e}");
    }
}
