//! One closed 64-frame channel as a periodic orthonormal discrete wavelet transform.
//!
//! Written here rather than taken from a crate: the one maintained Rust DWT crate we found
//! (omni-wave 0.2) pads the ends instead of wrapping them, works in f32 unless a feature is
//! set, and brings ndarray; a gait cycle is periodic, and the transform must invert exactly.
//!
//! One level maps a periodic signal s of even length n to n/2 approximation and n/2 detail
//! coefficients, with the orthonormal low-pass filter h (length L) and g[k] = (-1)^k h[L-1-k]:
//!   a[i] = sum_k h[k] s[(2i + k) mod n],   d[i] = sum_k g[k] s[(2i + k) mod n].
//! The periodised filter bank is orthogonal for every even n (sum of even taps = sum of odd
//! taps = 1/sqrt(2)), so the inverse is the transpose. Six levels take 64 frames to one
//! approximation; the coefficients are ordered coarse to fine:
//!   [a6 (1), d6 (1), d5 (2), d4 (4), d3 (8), d2 (16), d1 (32)]
//! so keeping the first 2^L keeps the L coarsest levels (L = 6 keeps all 64).

use super::FRAMES;
use serde::{Deserialize, Serialize};

/// Levels of a 64-frame cycle (64 = 2^6).
pub const MAX_LEVELS: usize = 6;

/// The wavelet family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Wavelet {
    /// Haar: box steps; a truncated cycle is a staircase.
    Haar,
    /// Daubechies with 2 vanishing moments (4 taps; PyWavelets' `db2`): smooth enough that a
    /// truncated cycle has no steps.
    Db2,
}

impl Wavelet {
    pub const NAMES: &'static str = "haar, db2";

    pub fn parse(name: &str) -> Option<Wavelet> {
        match name {
            "haar" => Some(Wavelet::Haar),
            "db2" => Some(Wavelet::Db2),
            _ => None,
        }
    }

    /// The orthonormal low-pass decomposition filter.
    pub fn low_pass(self) -> Vec<f64> {
        let r2 = std::f64::consts::SQRT_2;
        match self {
            Wavelet::Haar => vec![1.0 / r2, 1.0 / r2],
            Wavelet::Db2 => {
                let r3 = 3f64.sqrt();
                [1.0 + r3, 3.0 + r3, 3.0 - r3, 1.0 - r3].iter().map(|v| v / (4.0 * r2)).collect()
            }
        }
    }
}

/// `model build --features wavelet` without `--levels` (chosen in docs/figures-model.md).
pub const DEFAULT_LEVELS: usize = 4;

/// Coefficients per channel when the `levels` coarsest levels are kept.
pub fn coefficient_count(levels: usize) -> usize {
    1 << levels.min(MAX_LEVELS)
}

fn high_pass(h: &[f64]) -> Vec<f64> {
    let l = h.len();
    (0..l).map(|k| if k % 2 == 0 { h[l - 1 - k] } else { -h[l - 1 - k] }).collect()
}

/// All 64 coefficients of a 64-frame channel, coarse to fine.
pub fn analyse(wavelet: Wavelet, channel: &[f64]) -> Vec<f64> {
    let h = wavelet.low_pass();
    let g = high_pass(&h);
    let mut out = vec![0.0; FRAMES];
    let mut s = channel.to_vec();
    while s.len() > 1 {
        let n = s.len();
        let (mut a, mut d) = (vec![0.0; n / 2], vec![0.0; n / 2]);
        for i in 0..n / 2 {
            for k in 0..h.len() {
                let v = s[(2 * i + k) % n];
                a[i] += h[k] * v;
                d[i] += g[k] * v;
            }
        }
        out[n / 2..n].copy_from_slice(&d);
        s = a;
    }
    out[0] = s[0];
    out
}

/// The 64-frame channel of the first `coefficients.len()` coefficients (coarse to fine), the
/// rest zero: the exact inverse of `analyse` when all 64 are given.
pub fn synthesise(wavelet: Wavelet, coefficients: &[f64]) -> Vec<f64> {
    let h = wavelet.low_pass();
    let g = high_pass(&h);
    let at = |i: usize| coefficients.get(i).copied().unwrap_or(0.0);
    let mut s = vec![at(0)];
    while s.len() < FRAMES {
        let half = s.len();
        let n = 2 * half;
        let mut up = vec![0.0; n];
        for i in 0..half {
            let d = at(half + i);
            for k in 0..h.len() {
                up[(2 * i + k) % n] += h[k] * s[i] + g[k] * d;
            }
        }
        s = up;
    }
    s
}
