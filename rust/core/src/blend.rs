//! The walk-run blend (the paper's future work 1): the walk and run samples a blended
//! individual is centred between, and the blend factor b. The direct sampler and the GA use it
//! to centre their proposals at (1 - b) a_W + b a_R.

use crate::{Error, Result};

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
}
