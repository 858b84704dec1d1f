//! PCA invariants on seeded synthetic data: orthonormal components under the weights, exact
//! reconstruction from all components, variances that add up, deterministic signs.

use eigengait_core::pca::{fit, project, Pca};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// m samples of d values with a few strong directions plus noise, and positive weights.
fn synthetic(m: usize, d: usize, seed: u64) -> (Vec<Vec<f64>>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let basis: Vec<Vec<f64>> =
        (0..4).map(|_| (0..d).map(|_| rng.gen_range(-1.0..1.0)).collect()).collect();
    let samples = (0..m)
        .map(|_| {
            let a: Vec<f64> = (0..4).map(|i| rng.gen_range(-1.0..1.0) * (4 - i) as f64).collect();
            (0..d)
                .map(|k| {
                    0.5 + (0..4).map(|i| a[i] * basis[i][k]).sum::<f64>()
                        + rng.gen_range(-0.05..0.05)
                })
                .collect()
        })
        .collect();
    let weights = (0..d).map(|k| if k % 7 == 0 { 3.0 } else { 1.0 }).collect();
    (samples, weights)
}

fn weighted_dot(p: &Pca, w: &[f64], a: usize, b: usize) -> f64 {
    p.component(a).iter().zip(p.component(b)).zip(w).map(|((x, y), w)| x * y * w * w).sum()
}

#[test]
fn components_are_orthonormal_under_the_weights() {
    let (s, w) = synthetic(30, 80, 1);
    let p = fit(&s, &w).unwrap();
    assert_eq!(p.component_count(), 29);
    for a in 0..p.component_count() {
        for b in 0..p.component_count() {
            let want = if a == b { 1.0 } else { 0.0 };
            assert!((weighted_dot(&p, &w, a, b) - want).abs() < 1e-9, "c{a} . c{b}");
        }
    }
}

#[test]
fn projecting_and_reconstructing_from_all_components_gives_the_sample_back() {
    let (s, w) = synthetic(25, 60, 2);
    let p = fit(&s, &w).unwrap();
    let k = p.component_count();
    for (j, x) in s.iter().enumerate() {
        let a = project(&p, &w, x);
        for (i, v) in a.iter().enumerate() {
            assert!((v - p.scores[j * k + i]).abs() < 1e-9, "stored score a_{i}{j}");
        }
        let mut back = p.mean.clone();
        for (i, ai) in a.iter().enumerate() {
            back.iter_mut().zip(p.component(i)).for_each(|(b, c)| *b += ai * c);
        }
        let err = back.iter().zip(x).map(|(b, x)| (b - x).abs()).fold(0.0, f64::max);
        assert!(err < 1e-9, "sample {j} comes back with error {err}");
    }
}

#[test]
fn explained_variance_sums_to_one_and_sigma_is_the_score_spread() {
    let (s, w) = synthetic(40, 50, 3);
    let p = fit(&s, &w).unwrap();
    let ratio = p.explained_variance_ratio();
    assert!((ratio.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    assert!(ratio.windows(2).all(|r| r[0] >= r[1]), "descending");
    assert!(ratio[..4].iter().sum::<f64>() > 0.9, "four planted directions dominate");
    let (m, k) = (s.len(), p.component_count());
    for i in 0..k {
        let col: Vec<f64> = (0..m).map(|j| p.scores[j * k + i]).collect();
        let mean = col.iter().sum::<f64>() / m as f64;
        let var = col.iter().map(|a| (a - mean).powi(2)).sum::<f64>() / (m - 1) as f64;
        assert!(mean.abs() < 1e-9);
        assert!(
            (p.sigma[i] - var.sqrt()).abs() < 1e-9
                && (p.eigenvalues[i] - var).abs() < 1e-9 * var.max(1.0)
        );
    }
}

#[test]
fn signs_are_deterministic_and_independent_of_sample_order() {
    let (s, w) = synthetic(20, 40, 4);
    let p = fit(&s, &w).unwrap();
    assert_eq!(p, fit(&s, &w).unwrap());
    let mut reversed = s.clone();
    reversed.reverse();
    let q = fit(&reversed, &w).unwrap();
    for i in 0..4 {
        let diff = p
            .component(i)
            .iter()
            .zip(q.component(i))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(diff < 1e-6, "component {i} changed by {diff} when the samples were reordered");
    }
}

#[test]
fn bad_input_is_refused_with_a_message() {
    let (s, w) = synthetic(5, 10, 5);
    assert!(fit(&s[..2], &w).unwrap_err().to_string().contains("at least 3"));
    assert!(fit(&s, &w[..9]).unwrap_err().to_string().contains("sample 0"));
    let mut bad = w.clone();
    bad[3] = 0.0;
    assert!(fit(&s, &bad).unwrap_err().to_string().contains("weights"));
    let same = vec![s[0].clone(); 4];
    assert!(fit(&same, &w).unwrap_err().to_string().contains("identical"));
}
