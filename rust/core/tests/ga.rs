//! The genetic algorithm on synthetic CMU-sized scores: every accepted individual passes
//! eq. 13 and is distinct, runs are reproducible from the seed, the report is consistent, and
//! the literal reading's success rate (uniform draws per eq. 12) is measured and printed.

#[path = "sampler_support/mod.rs"]
mod support;

use eigengait_core::fuzzy::Rules;
use eigengait_core::ga::{initial_range, Ga, GaParams};
use eigengait_core::sampler::{Generator, Method, Params};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::HashSet;

fn run(target: usize, seed: u64, threshold: f64) -> Generator {
    let s = support::cmu_sized(7);
    let p = Params { method: Method::Ga, target, seed, threshold, ..Default::default() };
    let mut g = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p).unwrap();
    g.run();
    g
}

#[test]
fn accepted_individuals_pass_selection_and_are_distinct() {
    for threshold in [0.01, 0.3] {
        let g = run(20_000, 5, threshold);
        let set = g.set();
        assert_eq!(set.len(), 20_000);
        let mut seen = HashSet::new();
        for i in 0..set.len() {
            let x = set.row(i);
            let e = g.rules().evaluate(x).unwrap();
            assert!(e.y >= threshold, "individual {i}: Y {} < {threshold}", e.y);
            assert_eq!((e.y, e.sample), (set.y[i], set.sample[i]), "stored evaluation of {i}");
            assert!(seen.insert(x.iter().map(|v| v.to_bits()).collect::<Vec<_>>()), "duplicate {i}");
            for j in 0..g.rules().sample_count() {
                assert_ne!(x, g.rules().centre(j), "individual {i} is sample {j}");
            }
        }
        let r = g.report(0.0);
        assert_eq!((r.target, r.accepted), (20_000, 20_000));
        assert!(r.evaluations >= r.accepted && r.generations >= 2);
        assert!((r.acceptance_rate - r.accepted as f64 / r.evaluations as f64).abs() < 1e-15);
        assert!(r.mean_pairwise_distance > 0.5, "spread {}", r.mean_pairwise_distance);
        assert!(r.supports_covered > 30, "supports covered {}", r.supports_covered);
    }
}

#[test]
fn same_seed_same_individuals_other_seed_others() {
    let (a, b, c) = (run(3000, 9, 0.01), run(3000, 9, 0.01), run(3000, 10, 0.01));
    assert_eq!(a.set().scores, b.set().scores);
    assert_eq!(a.set().sample, b.set().sample);
    assert_ne!(a.set().scores, c.set().scores);
}

#[test]
fn stepping_in_batches_gives_the_same_run() {
    let whole = run(5000, 4, 0.01);
    let s = support::cmu_sized(7);
    let p = Params { target: 5000, seed: 4, ..Default::default() };
    let mut g = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p).unwrap();
    let mut steps = 0;
    while !g.step(100) {
        steps += 1;
    }
    assert!(steps > 2);
    assert_eq!(g.set().scores, whole.set().scores);
    assert_eq!(g.generations(), whole.generations());
}

#[test]
fn literal_initial_draws_rarely_survive() {
    // Eq. 12's uniform draws in 20 dimensions: the rate at which one passes eq. 13.
    let s = support::cmu_sized(7);
    let rules = Rules::new(&s.scores, s.m, s.k, &s.sigma, 20, 2.0).unwrap();
    let (lo, hi) = initial_range(&rules);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let n = 200_000;
    let hits = (0..n)
        .filter(|_| {
            let x: Vec<f64> = (0..20).map(|i| rng.gen_range(lo[i]..hi[i])).collect();
            rules.evaluate(&x).unwrap().y >= 0.01
        })
        .count();
    println!("literal eq. 12 draws passing eq. 13: {hits} of {n} ({:.2e})", hits as f64 / n as f64);
    assert!((hits as f64) < 0.01 * n as f64, "{hits} of {n}: the literal reading is not as hard as claimed");
    // The GA itself counts its generation-0 survivors the same way.
    let mut ga = Ga::new(rules, GaParams::new(100, 1), None).unwrap();
    ga.step(1);
    assert!(ga.initial_survivors < 20, "{}", ga.initial_survivors);
}

#[test]
fn refuses_bad_parameters() {
    let s = support::cmu_sized(7);
    let bad = [
        (Params { target: 0, ..Default::default() }, "target"),
        (Params { threshold: 0.0, ..Default::default() }, "threshold"),
        (Params { threshold: 1.0, ..Default::default() }, "(0, 1)"),
        (Params { population: 1, ..Default::default() }, "population"),
        (Params { dims: 31, ..Default::default() }, "1..=30"),
        (Params { alpha: -2.0, ..Default::default() }, "alpha"),
    ];
    for (p, word) in bad {
        let e = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p).err().expect("refused").to_string();
        assert!(e.contains(word), "{e}");
    }
    let e = Params::from_json(r#"{"target": 5, "colour": 1}"#).unwrap_err().to_string();
    assert!(e.contains("colour"), "{e}");
}
