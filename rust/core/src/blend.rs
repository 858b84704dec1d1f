//! The walk-run blend (the paper's future work 1): the walk and run samples a blended
//! individual is centred between, and the blend factor b. The direct sampler and the GA use it
//! to centre their proposals at (1 - b) a_W + b a_R.

use crate::accepted::index;
use crate::{Error, Result};
use rand::Rng;

/// Walk and run sample indices for the blend, with the blend factor b in [0, 1].
#[derive(Debug, Clone)]
pub struct Blend {
    pub b: f64,
    pub walks: Vec<usize>,
    pub runs: Vec<usize>,
}

impl Blend {
    /// `is_run[j]` says whether sample j is a run.
    ///
    /// # Errors
    /// `Error::Param` when b is not in [0, 1] or the samples are not both walks and runs.
    pub fn new(b: f64, is_run: &[bool]) -> Result<Blend> {
        if !(b.is_finite() && (0.0..=1.0).contains(&b)) {
            return Err(Error::param("blend", format!("must be in [0, 1] (got {b})")));
        }
        let walks: Vec<usize> = (0..is_run.len()).filter(|&j| !is_run[j]).collect();
        let runs: Vec<usize> = (0..is_run.len()).filter(|&j| is_run[j]).collect();
        if walks.is_empty() || runs.is_empty() {
            return Err(Error::param(
                "blend",
                format!(
                    "needs walk and run samples (the model has {} walks, {} runs)",
                    walks.len(),
                    runs.len()
                ),
            ));
        }
        Ok(Blend { b, walks, runs })
    }

    /// Checks that every walk and run index is a sample of a model with `m` samples.
    ///
    /// # Errors
    /// `Error::Param` naming the first index out of range.
    pub fn check(&self, m: usize) -> Result<()> {
        match self.walks.iter().chain(&self.runs).find(|&&j| j >= m) {
            Some(&j) => Err(Error::param("blend", format!("sample {j} is out of range 0..{m}"))),
            None => Ok(()),
        }
    }

    /// Draws the walk, then the run, a blended individual is centred between (in that order:
    /// a seed's set depends on it).
    pub fn pick(&self, rng: &mut impl Rng) -> (usize, usize) {
        let w = self.walks[index(rng, self.walks.len())];
        (w, self.runs[index(rng, self.runs.len())])
    }

    /// One component of the blended centre, (1 - b) a_W + b a_R.
    pub fn mix(&self, aw: f64, ar: f64) -> f64 {
        (1.0 - self.b) * aw + self.b * ar
    }
}
