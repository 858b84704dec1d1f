//! The sigma-multiplier sampler (paper section 3).
//!
//! From an origin (the mean, all scores 0, or each sample's scores a_j), one individual per
//! chosen component i and sign s: x = origin + s k sigma_i e_i, k in [0, 5] (sigma units).
//! Individuals are listed origin by origin, component by component, + before -, and each
//! carries its Y, even Y = 0: the sampler shows where evaluation and motion break down (near
//! 3 sigma in the paper), it does not select.
//!
//! From the samples, an individual's `sample` is its origin j, not the rule that wins its
//! evaluation: it is rebuilt on j's own higher components, so that only the pushed direction
//! changes (with the winner, a Y = 0 individual fell back to the mean's higher components and
//! mixed "pushed" with "lost detail"). From the mean it is `None`: the mean is the origin.

use super::params::{Params, SigmaFrom};
use crate::accepted::Accepted;
use crate::fuzzy::{Evaluation, Rules};
use crate::{Error, Result};

/// The sigma-multiplier individuals, all listed up front (they are few: origins x components x 2).
pub(crate) fn sigma_set(rules: &Rules, sigma: &[f64], p: &Params) -> Result<Accepted> {
    if !(p.sigma_k.is_finite() && (0.0..=5.0).contains(&p.sigma_k)) {
        return Err(Error::param("sigma_k", format!("must be in [0, 5] (got {})", p.sigma_k)));
    }
    let dims = rules.dims();
    let components: Vec<usize> = if p.sigma_components.is_empty() {
        (0..dims).collect()
    } else {
        p.sigma_components.clone()
    };
    if let Some(&c) = components.iter().find(|&&c| c >= dims) {
        return Err(Error::param(
            "sigma_components",
            format!("each must be in 0..{dims} (got {c})"),
        ));
    }
    let origins: Vec<(Option<usize>, Vec<f64>)> = match p.sigma_from {
        SigmaFrom::Mean => vec![(None, vec![0.0; dims])],
        SigmaFrom::Samples => {
            (0..rules.sample_count()).map(|j| (Some(j), rules.centre(j).to_vec())).collect()
        }
    };
    let mut set = Accepted::new(dims);
    'all: for (origin, o) in &origins {
        for &c in &components {
            for s in [1.0, -1.0] {
                if set.len() >= p.target {
                    break 'all;
                }
                let mut x = o.clone();
                x[c] += s * p.sigma_k * sigma[c];
                let e = rules.evaluate(&x)?;
                set.push_listed(&x, Evaluation { y: e.y, sample: *origin });
            }
        }
    }
    Ok(set)
}
