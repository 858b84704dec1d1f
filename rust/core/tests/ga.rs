//! The genetic algorithm on synthetic CMU-sized scores, in both variants (generation 0 grouped
//! by rule with local mutation, the default; the literal samples-seeded one with uniform
//! redraws): every accepted individual passes eq. 13, is distinct and is no sample, runs are
//! reproducible from the seed and from steps, the report is consistent, grouped individuals
//! copy no sample's genes, and the literal reading's success rate is measured and printed.

#[path = "sampler_support/mod.rs"]
mod support;

use eigengait_core::fuzzy::Rules;
use eigengait_core::ga::{closeness, initial_range, Ga, GaParams, Init, Mutation};
use eigengait_core::sampler::{Generator, Method, Params};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::HashSet;

const LITERAL: (Init, Mutation) = (Init::Samples, Mutation::Uniform);
const GROUPED: (Init, Mutation) = (Init::Grouped, Mutation::Local);

fn params(target: usize, seed: u64, threshold: f64, (init, mutation): (Init, Mutation)) -> Params {
    Params { method: Method::Ga, target, seed, threshold, init, mutation, ..Default::default() }
}

fn run_with(p: Params) -> Generator {
    let s = support::cmu_sized(7);
    let mut g = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p).unwrap();
    g.run().unwrap();
    g
}

fn run(target: usize, seed: u64, threshold: f64) -> Generator {
    run_with(params(target, seed, threshold, GROUPED))
}

#[test]
fn accepted_individuals_pass_selection_and_are_distinct() {
    for (threshold, variant) in [(0.01, GROUPED), (0.3, GROUPED), (0.01, LITERAL), (0.3, LITERAL)] {
        let g = run_with(params(20_000, 5, threshold, variant));
        let set = g.set();
        assert_eq!(set.len(), 20_000);
        let mut seen = HashSet::new();
        for i in 0..set.len() {
            let x = set.row(i);
            let e = g.rules().evaluate(x).unwrap();
            assert!(e.y >= threshold, "individual {i}: Y {} < {threshold}", e.y);
            assert_eq!((e.y, e.sample), (set.y()[i], set.sample(i)), "stored evaluation of {i}");
            assert!(
                seen.insert(x.iter().map(|v| v.to_bits()).collect::<Vec<_>>()),
                "duplicate {i}"
            );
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
    for v in [GROUPED, LITERAL] {
        let (a, b, c) = (
            run_with(params(3000, 9, 0.01, v)),
            run_with(params(3000, 9, 0.01, v)),
            run_with(params(3000, 10, 0.01, v)),
        );
        assert_eq!(a.set().scores(), b.set().scores());
        assert!(a.set().samples().eq(b.set().samples()));
        assert_ne!(a.set().scores(), c.set().scores());
    }
    // The variants are different algorithms, not relabelled ones.
    assert_ne!(
        run_with(params(3000, 9, 0.01, GROUPED)).set().scores(),
        run_with(params(3000, 9, 0.01, LITERAL)).set().scores()
    );
}

#[test]
fn stepping_in_batches_gives_the_same_run() {
    for v in [GROUPED, LITERAL] {
        let whole = run_with(params(5000, 4, 0.01, v));
        let s = support::cmu_sized(7);
        let mut g =
            Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, params(5000, 4, 0.01, v))
                .unwrap();
        let mut steps = 0;
        while !g.step(100).unwrap() {
            steps += 1;
        }
        assert!(steps > 2);
        assert_eq!(g.set().scores(), whole.set().scores());
        assert_eq!(g.generations(), whole.generations());
    }
}

/// Copy share and distance to the winner, recomputed the plain way.
fn naive_closeness(g: &Generator, within: f64) -> (f64, f64) {
    let (set, rules) = (g.set(), g.rules());
    let sigma: Vec<f64> = rules.width().iter().map(|w| w / rules.alpha()).collect();
    let (mut copied, mut dist) = (0, 0.0);
    for r in 0..set.len() {
        let a = rules.centre(set.sample(r).unwrap());
        let x = set.row(r);
        copied += (0..set.dims()).filter(|&i| (x[i] - a[i]).abs() <= within * sigma[i]).count();
        dist += (0..set.dims()).map(|i| ((x[i] - a[i]) / sigma[i]).powi(2)).sum::<f64>().sqrt();
    }
    (copied as f64 / (set.len() * set.dims()) as f64, dist / set.len() as f64)
}

#[test]
fn grouped_individuals_copy_no_sample_genes() {
    // Printed with --nocapture: the figures docs/figures-ga.md gives for the real model.
    for target in [1000, 20_000] {
        let (grouped, literal) = (run(target, 3, 0.01), run_with(params(target, 3, 0.01, LITERAL)));
        for (name, g) in [("grouped", &grouped), ("literal", &literal)] {
            let r = g.report(0.0);
            let (exact, dist) = naive_closeness(g, 0.0);
            let (near, _) = naive_closeness(g, 0.05);
            println!("{name} {target}: copy share {exact:.4} (within 0.05 sigma {near:.4}), distance to winner {dist:.3}, spread {:.3}", r.mean_pairwise_distance);
            assert!(
                (r.copy_share - exact).abs() < 1e-12
                    && (r.mean_distance_to_winner - dist).abs() < 1e-9 * dist
            );
            assert_eq!(closeness(g.rules(), g.set(), 0.05).share, near);
        }
        let (rg, rl) = (grouped.report(0.0), literal.report(0.0));
        assert!(rg.copy_share < 1e-3, "grouped copy share {}", rg.copy_share);
        // A uniform gene within +- 0.4 sigma lands within 0.05 sigma one time in 8.
        assert!(naive_closeness(&grouped, 0.05).0 < 0.2);
        // The literal variant breeds the samples themselves: many genes are copies.
        assert!(
            rl.copy_share > 10.0 * rg.copy_share.max(1e-3),
            "literal copy share {}",
            rl.copy_share
        );
        assert!(
            rg.mean_distance_to_winner > 0.5,
            "grouped distance {}",
            rg.mean_distance_to_winner
        );
    }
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
    assert!(
        (hits as f64) < 0.01 * n as f64,
        "{hits} of {n}: the literal reading is not as hard as claimed"
    );
    // The GA itself counts its generation-0 survivors the same way.
    let mut ga =
        Ga::new(rules, GaParams { init: Init::Samples, ..GaParams::new(100, 1) }, None).unwrap();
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
        (Params { reach: 0.0, ..Default::default() }, "reach"),
        (Params { reach: 1.5, ..Default::default() }, "(0, 1]"),
    ];
    for (p, word) in bad {
        let e = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p)
            .err()
            .expect("refused")
            .to_string();
        assert!(e.contains(word), "{e}");
    }
    let e = Params::from_json(r#"{"target": 5, "colour": 1}"#).unwrap_err().to_string();
    assert!(e.contains("colour"), "{e}");
    let e = Params::from_json(r#"{"init": "copies"}"#).unwrap_err().to_string();
    assert!(e.contains("copies") && e.contains("grouped"), "{e}");
    let p =
        Params::from_json(r#"{"init": "samples", "mutation": "uniform", "reach": 0.5}"#).unwrap();
    assert_eq!((p.init, p.mutation, p.reach), (Init::Samples, Mutation::Uniform, 0.5));
}
