//! Synthetic score sets for the fuzzy/GA/sampler tests: Gaussian scores shaped like a PCA
//! model's (m samples x k components, variance falling with the component index), so these
//! tests run without the model file or the raw data.
#![allow(dead_code)]

use eigengait_core::sampler::Generator;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

pub struct Synthetic {
    pub m: usize,
    pub k: usize,
    /// m x k row-major.
    pub scores: Vec<f64>,
    /// k standard deviations of the columns of `scores`.
    pub sigma: Vec<f64>,
    /// The last `m / 3` samples are runs, shifted along component 0.
    pub is_run: Vec<bool>,
}

fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = rng.gen_range(f64::EPSILON..1.0);
    let v: f64 = rng.gen();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

pub fn synthetic(m: usize, k: usize, seed: u64) -> Synthetic {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let runs = m / 3;
    let is_run: Vec<bool> = (0..m).map(|j| j >= m - runs).collect();
    let mut scores = vec![0.0; m * k];
    for j in 0..m {
        for i in 0..k {
            let shift = if i == 0 && is_run[j] { 3.0 } else { 0.0 };
            scores[j * k + i] = (gaussian(&mut rng) + shift) * 10.0 / (1.0 + i as f64);
        }
    }
    // Centre the columns, as PCA scores are, then measure sigma.
    let mut sigma = vec![0.0; k];
    for i in 0..k {
        let mean = (0..m).map(|j| scores[j * k + i]).sum::<f64>() / m as f64;
        (0..m).for_each(|j| scores[j * k + i] -= mean);
        sigma[i] = ((0..m).map(|j| scores[j * k + i].powi(2)).sum::<f64>() / (m - 1) as f64).sqrt();
    }
    Synthetic { m, k, scores, sigma, is_run }
}

/// A CMU-sized set: 39 samples, 30 components.
pub fn cmu_sized(seed: u64) -> Synthetic {
    synthetic(39, 30, seed)
}

/// A bit-for-bit hash of a set's rows, Y and winners: FNV-1a over their 64-bit words (every
/// score row-major, then every Y, then every winner, u64::MAX for none), as
/// tests/fixtures/sets/fingerprint.py computes it from a set file.
pub fn fingerprint(g: &Generator) -> u64 {
    let set = g.set();
    let winners = set.samples().map(|s| s.map_or(u64::MAX, |j| j as u64));
    let words = set.scores().iter().chain(set.y()).map(|v| v.to_bits()).chain(winners);
    words.fold(0xCBF2_9CE4_8422_2325, |h, w| (h ^ w).wrapping_mul(0x0100_0000_01B3))
}
