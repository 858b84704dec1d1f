//! PCA (the paper's KL transform) through nalgebra: mean, components, eigenvalues, scores.
//!
//! Samples are rows x_j (d values, natural units). Each feature k is weighted by w_k before
//! the analysis, so the components are orthonormal in the weighted space: with
//! y = w .* (x - mean), the score on component i is a_i = sum_k c_ik w_k^2 (x_k - mean_k) and
//! x = mean + sum_i a_i c_i. Components are stored in natural units (c_ik, unweighted).
//! The m x m Gram matrix of the weighted, centred samples is eigen-decomposed (m << d);
//! its eigenvalues over (m - 1) are the variances of the scores.

use crate::{Error, Result};
use nalgebra::{DMatrix, SymmetricEigen};

#[derive(Debug, Clone, PartialEq)]
pub struct Pca {
    /// d
    pub mean: Vec<f64>,
    /// k x d row-major, natural units; unit length and orthogonal under the weights.
    pub components: Vec<f64>,
    /// k, descending: variance of the scores on each component (m - 1 denominator).
    pub eigenvalues: Vec<f64>,
    /// k: standard deviation of the scores on each component (m - 1 denominator).
    pub sigma: Vec<f64>,
    /// m x k row-major: a_ij of sample j on component i at [j * k + i].
    pub scores: Vec<f64>,
    pub dim: usize,
    pub count: usize,
}

impl Pca {
    /// k = m - 1: the centred samples span at most that many directions.
    pub fn component_count(&self) -> usize {
        self.eigenvalues.len()
    }

    pub fn component(&self, i: usize) -> &[f64] {
        &self.components[i * self.dim..(i + 1) * self.dim]
    }

    pub fn explained_variance_ratio(&self) -> Vec<f64> {
        let total: f64 = self.eigenvalues.iter().sum();
        self.eigenvalues.iter().map(|l| l / total).collect()
    }
}

/// Fits the PCA to `samples` (m rows of d values) under per-feature `weights` (d, > 0).
///
/// # Errors
/// `Error::Data` for fewer than 3 samples or a row not as long as the weights,
/// `Error::Param` when a weight is not finite and > 0.
pub fn fit(samples: &[Vec<f64>], weights: &[f64]) -> Result<Pca> {
    let m = samples.len();
    if m < 3 {
        return Err(Error::Data(format!("PCA needs at least 3 samples (got {m})")));
    }
    let d = weights.len();
    if let Some(j) = samples.iter().position(|s| s.len() != d) {
        return Err(Error::Data(format!(
            "sample {j} has {} values, the weights {d}",
            samples[j].len()
        )));
    }
    if let Some(k) = weights.iter().position(|w| !(w.is_finite() && *w > 0.0)) {
        return Err(Error::param(
            "weights",
            format!("each must be finite and > 0 (value {k} is {})", weights[k]),
        ));
    }
    let mut mean = vec![0.0; d];
    for s in samples {
        mean.iter_mut().zip(s).for_each(|(a, v)| *a += v / m as f64);
    }
    let y = DMatrix::from_fn(m, d, |j, k| weights[k] * (samples[j][k] - mean[k]));
    let gram = &y * y.transpose();
    let eigen = SymmetricEigen::new(gram);
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| eigen.eigenvalues[b].total_cmp(&eigen.eigenvalues[a]));
    let k = m - 1;
    let largest = eigen.eigenvalues[order[0]];
    let mut components = Vec::with_capacity(k * d);
    let mut eigenvalues = Vec::with_capacity(k);
    for &o in &order[..k] {
        let g = eigen.eigenvalues[o];
        if g.is_nan() || g <= largest * 1e-12 {
            return Err(Error::Data(format!(
                "the {m} samples span only {} directions: some are (nearly) identical",
                eigenvalues.len()
            )));
        }
        let u = eigen.eigenvectors.column(o);
        let mut c: Vec<f64> = (y.transpose() * u).iter().map(|v| v / g.sqrt()).collect();
        // Deterministic sign: the entry of largest magnitude is positive.
        let big = (0..d).fold(0, |b, i| if c[i].abs() > c[b].abs() { i } else { b });
        if c[big] < 0.0 {
            c.iter_mut().for_each(|v| *v = -*v);
        }
        c.iter_mut().zip(weights).for_each(|(v, w)| *v /= w);
        components.extend(c);
        eigenvalues.push(g / (m - 1) as f64);
    }
    let mut pca =
        Pca { mean, components, eigenvalues, sigma: vec![], scores: vec![], dim: d, count: m };
    let mut scores = Vec::with_capacity(m * k);
    for s in samples {
        scores.extend(project(&pca, weights, s));
    }
    pca.sigma = (0..k)
        .map(|i| ((0..m).map(|j| scores[j * k + i].powi(2)).sum::<f64>() / (m - 1) as f64).sqrt())
        .collect();
    pca.scores = scores;
    Ok(pca)
}

/// Scores of `x` (natural units, d values) on every component.
pub fn project(pca: &Pca, weights: &[f64], x: &[f64]) -> Vec<f64> {
    let centred_w2: Vec<f64> =
        x.iter().zip(&pca.mean).zip(weights).map(|((v, m), w)| (v - m) * w * w).collect();
    (0..pca.component_count())
        .map(|i| pca.component(i).iter().zip(&centred_w2).map(|(c, y)| c * y).sum())
        .collect()
}
