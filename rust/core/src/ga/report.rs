//! The figures every sampler run reports (the keys `eigengait generate` prints and the
//! WebAssembly `Generator.reportJson` returns): counts, time, spread, coverage and how far the
//! accepted individuals are from copies of the samples they resemble most.

use crate::accepted::{index, Accepted};
use crate::fuzzy::Rules;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// What every run reports (the keys `eigengait generate` prints).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Report {
    pub target: usize,
    pub accepted: usize,
    pub generations: usize,
    pub evaluations: usize,
    /// Accepted / evaluations.
    pub acceptance_rate: f64,
    /// Wall time of the generation alone (the spread figures below are not included).
    pub seconds: f64,
    /// Mean Euclidean distance between accepted individuals in score space divided by sigma_i
    /// per component: over all pairs up to [`ALL_PAIRS_UP_TO`] individuals, else over
    /// [`PAIR_SAMPLE`] pairs drawn with a fixed seed.
    pub mean_pairwise_distance: f64,
    /// How many samples' supports (mu_j > 0) hold at least one accepted individual.
    pub supports_covered: usize,
    /// Share of genes (over all accepted individuals and the `dims` components) exactly equal,
    /// bit for bit, to the winning sample's score a_ij: 0 for genuinely new gaits, near 1 for
    /// copies of the samples.
    pub copy_share: f64,
    /// Mean Euclidean distance from an accepted individual to its winning sample's scores,
    /// in sigma-normalised score space (sigma units; the same metric as the spread).
    pub mean_distance_to_winner: f64,
}

/// Up to this many individuals every pair counts in `mean_pairwise_distance`.
pub const ALL_PAIRS_UP_TO: usize = 2000;
/// Otherwise this many random pairs.
pub const PAIR_SAMPLE: usize = 200_000;

impl Report {
    pub fn new(
        rules: &Rules,
        set: &Accepted,
        target: usize,
        generations: usize,
        evaluations: usize,
        seconds: f64,
    ) -> Report {
        let accepted = set.len();
        let copy = closeness(rules, set, 0.0);
        Report {
            target,
            accepted,
            generations,
            evaluations,
            acceptance_rate: if evaluations > 0 {
                accepted as f64 / evaluations as f64
            } else {
                0.0
            },
            seconds,
            mean_pairwise_distance: mean_pairwise_distance(rules, set),
            supports_covered: supports_covered(rules, set),
            copy_share: copy.share,
            mean_distance_to_winner: copy.mean_distance,
        }
    }
}

/// How close a set is to copies of its winning samples (individuals without a winner skipped).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Closeness {
    /// Share of genes equal to the winner's a_ij.
    pub share: f64,
    /// Mean sigma-normalised distance to the winner.
    pub mean_distance: f64,
}

/// Copy share and mean distance to the winner; `within` (sigma units) counts a gene as copied
/// when |x_i - a_ij| <= within sigma_i (0 for bit-for-bit equality).
pub fn closeness(rules: &Rules, set: &Accepted, within: f64) -> Closeness {
    let inv_sigma = inv_sigma(rules);
    let (mut copied, mut genes, mut distance, mut counted) = (0usize, 0usize, 0.0, 0usize);
    for (r, s) in set.samples().enumerate() {
        let Some(j) = s else { continue };
        let mut d2 = 0.0;
        for ((x, a), is) in set.row(r).iter().zip(rules.centre(j)).zip(&inv_sigma) {
            let t = (x - a) * is;
            copied += usize::from(t.abs() <= within);
            d2 += t * t;
        }
        genes += set.dims();
        distance += d2.sqrt();
        counted += 1;
    }
    if counted == 0 {
        return Closeness { share: 0.0, mean_distance: 0.0 };
    }
    Closeness { share: copied as f64 / genes as f64, mean_distance: distance / counted as f64 }
}

/// 1 / sigma_i = alpha / width_i.
fn inv_sigma(rules: &Rules) -> Vec<f64> {
    rules.width().iter().map(|w| rules.alpha() / w).collect()
}

fn mean_pairwise_distance(rules: &Rules, set: &Accepted) -> f64 {
    let n = set.len();
    if n < 2 {
        return 0.0;
    }
    let inv_sigma = inv_sigma(rules);
    let dist = |a: usize, b: usize| {
        let (x, y) = (set.row(a), set.row(b));
        x.iter().zip(y).zip(&inv_sigma).map(|((p, q), s)| ((p - q) * s).powi(2)).sum::<f64>().sqrt()
    };
    if n <= ALL_PAIRS_UP_TO {
        let total: f64 =
            (0..n).flat_map(|a| (a + 1..n).map(move |b| (a, b))).map(|(a, b)| dist(a, b)).sum();
        return total / (n * (n - 1) / 2) as f64;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(0x5EED);
    let mut total = 0.0;
    for _ in 0..PAIR_SAMPLE {
        let a = index(&mut rng, n);
        let b = (a + 1 + index(&mut rng, n - 1)) % n;
        total += dist(a, b);
    }
    total / PAIR_SAMPLE as f64
}

fn supports_covered(rules: &Rules, set: &Accepted) -> usize {
    let mut covered = vec![false; rules.sample_count()];
    for i in 0..set.len() {
        rules.supports_holding(set.row(i), &mut covered);
    }
    covered.iter().filter(|&&c| c).count()
}
