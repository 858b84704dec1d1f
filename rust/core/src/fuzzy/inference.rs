//! Equations 6-9 written out for one score vector, every intermediate kept: what the teaching
//! views show (each membership M_ij, each fitness mu_j, Y and the winner), so the page draws the
//! core's numbers instead of computing them a second time.

use super::{Evaluation, Rules};
use crate::Result;
use serde::Serialize;

/// Every step of the inference for one score vector over `dims` dimensions and m rules.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Inference {
    /// M_ij(x_i) of equation 6, m x dims row-major: rule j's memberships at `j * dims..`.
    pub memberships: Vec<f64>,
    /// mu_j = min_i M_ij(x_i) of equation 8, one per rule, in sample order.
    pub mu: Vec<f64>,
    /// Y = max_j mu_j of equation 9.
    pub y: f64,
    /// The winning sample as `Rules::evaluate` gives it; `None` when Y = 0.
    pub winner: Option<usize>,
}

impl Rules {
    /// The whole inference for `x` (`dims` scores, score units). Y and the winner are
    /// `evaluate`'s, so they are the very figures the samplers used.
    ///
    /// # Errors
    /// As `check`.
    pub fn infer(&self, x: &[f64]) -> Result<Inference> {
        let Evaluation { y, sample } = self.evaluate(x)?;
        let (m, dims) = (self.sample_count(), self.dims());
        let memberships: Vec<f64> =
            (0..m).flat_map(|j| (0..dims).map(move |i| self.membership(i, j, x[i]))).collect();
        let mu = memberships
            .chunks_exact(dims)
            .map(|row| row.iter().fold(1.0, |a, &b| f64::min(a, b)))
            .collect();
        Ok(Inference { memberships, mu, y, winner: sample })
    }
}
