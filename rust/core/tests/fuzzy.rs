//! The fuzzy evaluation against a literal implementation of equations 6-9, its parameter
//! guards, and its known values (Y = 1 at a sample, linear fall-off, Y = 0 far away).

#[path = "sampler_support/mod.rs"]
mod support;

use eigengait_core::fuzzy::Rules;
use eigengait_core::ga::initial_range;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Equations 6-9 as written: every membership of every rule, min then max (first max wins).
fn naive(
    scores: &[f64],
    k: usize,
    sigma: &[f64],
    dims: usize,
    alpha: f64,
    x: &[f64],
) -> (f64, Option<usize>, f64) {
    let m = scores.len() / k;
    let mut mus: Vec<f64> = (0..m)
        .map(|j| {
            (0..dims)
                .map(|i| {
                    let d = (x[i] - scores[j * k + i]).abs();
                    let w = alpha * sigma[i];
                    if d >= w {
                        0.0
                    } else {
                        1.0 - d / w
                    }
                })
                .fold(1.0, f64::min)
        })
        .collect();
    let (mut best, mut j) = (0.0, None);
    for (jj, &mu) in mus.iter().enumerate() {
        if mu > best {
            best = mu;
            j = Some(jj);
        }
    }
    // The runner-up's mu, to skip winner comparisons on near-ties.
    mus.sort_by(|a, b| b.total_cmp(a));
    (best, j, mus.get(1).copied().unwrap_or(0.0))
}

#[test]
fn equals_the_literal_equations_on_many_points() {
    let s = support::cmu_sized(7);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut nonzero = 0;
    for &(dims, alpha) in &[(20, 2.0), (1, 2.0), (5, 0.7), (30, 3.0), (20, 8.0)] {
        let rules = Rules::new(&s.scores, s.m, s.k, &s.sigma, dims, alpha).unwrap();
        let (lo, hi) = initial_range(&rules);
        for n in 0..20_000 {
            let x: Vec<f64> = if n % 2 == 0 {
                (0..dims).map(|i| rng.gen_range(lo[i]..hi[i])).collect()
            } else {
                // Near a sample: inside or just outside its support.
                let j = rng.gen_range(0..s.m);
                (0..dims)
                    .map(|i| s.scores[j * s.k + i] + rng.gen_range(-1.1..1.1) * alpha * s.sigma[i])
                    .collect()
            };
            let fast = rules.evaluate(&x).unwrap();
            let (y, j, second) = naive(&s.scores, s.k, &s.sigma, dims, alpha, &x);
            assert!(
                (fast.y - y).abs() <= 1e-12,
                "dims {dims} alpha {alpha}: Y {} vs naive {y}",
                fast.y
            );
            if y - second > 1e-9 {
                assert_eq!(fast.sample, j, "dims {dims} alpha {alpha}: winner");
            }
            if y == 0.0 {
                assert_eq!(fast.sample, None);
            } else {
                nonzero += 1;
            }
        }
    }
    // The comparison means something only if many points had Y > 0.
    assert!(nonzero > 20_000, "only {nonzero} points with Y > 0");
}

#[test]
fn the_whole_inference_is_the_literal_equations_and_evaluate() {
    let s = support::cmu_sized(5);
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let (dims, alpha) = (6, 2.0);
    let rules = Rules::new(&s.scores, s.m, s.k, &s.sigma, dims, alpha).unwrap();
    let mut won = 0;
    for _ in 0..500 {
        let j0 = rng.gen_range(0..s.m);
        let x: Vec<f64> = (0..dims)
            .map(|i| s.scores[j0 * s.k + i] + rng.gen_range(-1.2..1.2) * alpha * s.sigma[i])
            .collect();
        let r = rules.infer(&x).unwrap();
        assert_eq!((r.memberships.len(), r.mu.len()), (s.m * dims, s.m));
        for j in 0..s.m {
            for (i, &x_i) in x.iter().enumerate() {
                let literal =
                    (1.0 - (x_i - s.scores[j * s.k + i]).abs() / (alpha * s.sigma[i])).max(0.0);
                assert!((r.memberships[j * dims + i] - literal).abs() <= 1e-12, "M_{i}{j}");
            }
            let min =
                r.memberships[j * dims..(j + 1) * dims].iter().fold(1.0, |a, &b| f64::min(a, b));
            assert_eq!(r.mu[j], min, "mu_{j}");
        }
        let e = rules.evaluate(&x).unwrap();
        assert_eq!((r.y, r.winner), (e.y, e.sample));
        let max = r.mu.iter().fold(0.0, |a, &b| f64::max(a, b));
        assert!((r.y - max).abs() <= 1e-12, "Y {} vs max mu {max}", r.y);
        won += usize::from(r.winner.is_some());
    }
    assert!(won > 100 && won < 500, "{won} of 500 points had a winner");
}

#[test]
fn known_values() {
    let s = support::cmu_sized(3);
    let rules = Rules::new(&s.scores, s.m, s.k, &s.sigma, 20, 2.0).unwrap();
    for j in 0..s.m {
        let a = rules.centre(j).to_vec();
        let e = rules.evaluate(&a).unwrap();
        assert_eq!((e.y, e.sample), (1.0, Some(j)));
        // Half a membership width along one component: mu_j = 0.5 (others could only be lower
        // unless another sample is that close, which these scores do not have).
        let mut x = a.clone();
        x[4] += 0.5 * 2.0 * s.sigma[4];
        let mus = rules.fitness_all(&x).unwrap();
        assert!((mus[j] - 0.5).abs() < 1e-12, "mu_j = {}", mus[j]);
        assert!((rules.membership(4, j, x[4]) - 0.5).abs() < 1e-12);
        let e = rules.evaluate(&x).unwrap();
        assert!(e.y >= 0.5 - 1e-12);
    }
    let far = vec![1e6; 20];
    assert_eq!(rules.evaluate(&far).unwrap().sample, None);
    assert_eq!(rules.evaluate(&far).unwrap().y, 0.0);
    let inf = vec![f64::INFINITY; 20];
    assert_eq!(rules.evaluate(&inf).unwrap().y, 0.0);
}

fn message(r: Result<impl std::fmt::Debug, eigengait_core::Error>) -> String {
    r.expect_err("must be refused").to_string()
}

#[test]
fn refuses_bad_parameters_naming_them() {
    let s = support::cmu_sized(5);
    let new = |dims, alpha| Rules::new(&s.scores, s.m, s.k, &s.sigma, dims, alpha);
    for a in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let m = message(new(20, a));
        assert!(m.contains("alpha") && m.contains("> 0"), "{m}");
    }
    // Positive and finite, but the widths alpha x sigma_i are subnormal or overflow: the
    // kernels would compare infinities and no sample could win (a sampler would never finish).
    for a in [1e-310, 5e-324, 1e308] {
        let m = message(new(20, a));
        assert!(m.contains("alpha") && m.contains("membership width"), "{m}");
    }
    for d in [0, 39, 100] {
        let m = message(new(d, 2.0));
        assert!(m.contains("dims") && m.contains("1..=30"), "{m}");
    }
    let small = support::synthetic(10, 30, 1);
    let m = message(Rules::new(&small.scores, 10, 30, &small.sigma, 10, 2.0));
    assert!(m.contains("dims") && m.contains("1..=9"), "{m}");
    let m = message(Rules::new(&s.scores[1..], s.m, s.k, &s.sigma, 20, 2.0));
    assert!(m.contains("scores") && m.contains("39 x 30"), "{m}");
    let m = message(Rules::new(&s.scores, s.m, s.k, &s.sigma[1..], 20, 2.0));
    assert!(m.contains("sigma"), "{m}");
    let mut bad = s.scores.clone();
    bad[31] = f64::NAN;
    let m = message(Rules::new(&bad, s.m, s.k, &s.sigma, 20, 2.0));
    assert!(m.contains("sample 1, component 1"), "{m}");

    let rules = new(20, 2.0).unwrap();
    let m = message(rules.evaluate(&[0.0; 19]));
    assert!(m.contains("scores") && m.contains("dims = 20"), "{m}");
    let mut x = vec![0.0; 20];
    x[3] = f64::NAN;
    let m = message(rules.evaluate(&x));
    assert!(m.contains("value 3 is NaN"), "{m}");
}
