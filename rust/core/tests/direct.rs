//! The direct sampler: every point has Y >= threshold, and the points are uniform over the
//! union of boxes (box counts match equal volumes; the share of points in overlaps matches
//! the overlaps' share of the union's volume, estimated by plain rejection sampling).

#[path = "sampler_support/mod.rs"]
mod support;

use eigengait_core::fuzzy::Rules;
use eigengait_core::ga::initial_range;
use eigengait_core::sampler::{Generator, Method, Params};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn direct(dims: usize, target: usize, threshold: f64) -> Generator {
    let s = support::cmu_sized(21);
    let p =
        Params { method: Method::Direct, target, seed: 2, threshold, dims, ..Default::default() };
    let mut g = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p).unwrap();
    g.run().unwrap();
    g
}

/// How many boxes (mu_j >= t) hold x.
fn boxes(rules: &Rules, x: &[f64], t: f64) -> Vec<usize> {
    let mu = rules.fitness_all(x).unwrap();
    (0..mu.len()).filter(|&j| mu[j] >= t).collect()
}

#[test]
fn every_point_passes_the_threshold() {
    for t in [0.01, 0.5] {
        let g = direct(20, 20_000, t);
        for i in 0..g.set().len() {
            let e = g.rules().evaluate(g.set().row(i)).unwrap();
            assert!(e.y >= t, "point {i}: Y {} < {t}", e.y);
            assert_eq!(
                (e.y, e.sample),
                (g.set().y()[i], g.set().sample(i)),
                "stored evaluation of {i}"
            );
        }
        assert_eq!(g.set().len(), 20_000);
    }
}

#[test]
fn boxes_receive_equal_shares() {
    let t = 0.01;
    let g = direct(20, 39_000, t);
    let mut count = vec![0usize; 39];
    for i in 0..g.set().len() {
        for j in boxes(g.rules(), g.set().row(i), t) {
            count[j] += 1;
        }
    }
    let total: usize = count.iter().sum();
    let expected = total as f64 / 39.0;
    let chi2: f64 = count.iter().map(|&c| (c as f64 - expected).powi(2) / expected).sum();
    println!("box counts: chi-square {chi2:.1} on 38 degrees of freedom");
    // 38 dof: the 99.9th percentile is about 70.
    assert!(chi2 < 70.0, "chi-square {chi2:.1}: box counts {count:?}");
}

#[test]
fn overlaps_get_their_volume_share() {
    // In 2 dimensions the boxes overlap a lot, so a sampler without the 1/c correction would
    // put far too many points in overlaps.
    let (dims, t) = (2, 0.01);
    let g = direct(dims, 40_000, t);
    let rules = g.rules();
    let in_overlap = |x: &[f64]| boxes(rules, x, t).len() >= 2;
    let direct_share = (0..g.set().len()).filter(|&i| in_overlap(g.set().row(i))).count() as f64
        / g.set().len() as f64;
    let (lo, hi) = initial_range(rules);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (mut inside, mut overlap) = (0usize, 0usize);
    while inside < 40_000 {
        let x: Vec<f64> = (0..dims).map(|i| rng.gen_range(lo[i]..hi[i])).collect();
        let c = boxes(rules, &x, t).len();
        inside += (c >= 1) as usize;
        overlap += (c >= 2) as usize;
    }
    let reference = overlap as f64 / inside as f64;
    println!(
        "share of points in overlaps: direct {direct_share:.4}, rejection reference {reference:.4}"
    );
    assert!(reference > 0.3, "the test needs overlaps ({reference})");
    assert!(
        (direct_share - reference).abs() < 0.015,
        "direct {direct_share} vs reference {reference}"
    );
}
