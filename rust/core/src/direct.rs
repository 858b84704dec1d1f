//! An exact uniform sampler of the acceptance region (Y >= threshold), a union of boxes around the samples.
//!
//! Y >= t holds exactly when some rule j has |x_i - a_ij| <= (1 - t) alpha sigma_i in every
//! dimension: the region is the union of m boxes of equal volume. A uniform point of the union:
//! pick a box uniformly, draw a uniform point in it, and keep it with probability 1 / c where c
//! is the number of boxes holding the point (a point in c boxes is proposed c times as often).
//! The box half-widths are shrunk by one part in 10^12 so that rounding never yields Y just
//! under t; every kept point is evaluated by the rules and kept only if Y >= t (checked in tests).
//!
//! The walk-run blend (the paper's future work 1) is the same sampler with other centres: each
//! proposal picks a walk sample W and a run sample R uniformly and centres the box at
//! (1 - b) a_W + b a_R; the point is kept if the unchanged evaluation gives Y >= t. At b = 0 or
//! 1 it is the direct sampler restricted to walks or runs; in between, acceptance falls as the
//! box centre leaves every sample's support (measured in docs/figures-ga.md). Blended
//! proposals skip the 1 / c correction: their centres are a continuum, not m boxes.

use crate::accepted::{check_target, check_threshold, index, Accepted};
use crate::blend::Blend;
use crate::fuzzy::{Evaluation, Rules};
use crate::{Error, Result};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// One run of the direct (or blend) sampler, advanced in batches of proposals.
pub struct Direct {
    rules: Rules,
    target: usize,
    threshold: f64,
    blend: Option<Blend>,
    /// Box half-widths (1 - t) alpha sigma_i, shrunk slightly (score units).
    half: Vec<f64>,
    rng: ChaCha8Rng,
    pub accepted: Accepted,
    pub evaluations: usize,
}

impl Direct {
    /// A run over `rules`; `blend` centres proposals between walks and runs.
    ///
    /// # Errors
    /// `Error::Param` when target or threshold is out of range, or the blend names a sample
    /// the rules do not have.
    pub fn new(
        rules: Rules,
        target: usize,
        seed: u64,
        threshold: f64,
        blend: Option<Blend>,
    ) -> Result<Direct> {
        check_target(target)?;
        check_threshold(threshold)?;
        if let Some(b) = &blend {
            if let Some(&j) = b.walks.iter().chain(&b.runs).find(|&&j| j >= rules.sample_count()) {
                return Err(Error::param(
                    "blend",
                    format!("sample {j} is out of range 0..{}", rules.sample_count()),
                ));
            }
        }
        let half = rules.width().iter().map(|w| (1.0 - threshold) * w * (1.0 - 1e-12)).collect();
        let mut accepted = Accepted::new(rules.dims());
        for j in 0..rules.sample_count() {
            accepted.ban(rules.centre(j));
        }
        let rng = ChaCha8Rng::seed_from_u64(seed);
        Ok(Direct { rules, target, threshold, blend, half, rng, accepted, evaluations: 0 })
    }

    pub fn rules(&self) -> &Rules {
        &self.rules
    }
    pub fn done(&self) -> bool {
        self.accepted.len() >= self.target
    }

    /// Judges up to `max_evaluations` proposals (at least one); returns whether the run is finished.
    pub fn step(&mut self, max_evaluations: usize) -> bool {
        let dims = self.rules.dims();
        let (mut x, mut centre, mut u) = (vec![0.0; dims], vec![0.0; dims], vec![0.0; dims]);
        for _ in 0..max_evaluations.max(1) {
            if self.done() {
                break;
            }
            self.propose_centre(&mut centre);
            for i in 0..dims {
                x[i] = centre[i] + self.rng.gen_range(-self.half[i]..=self.half[i]);
            }
            self.evaluations += 1;
            // The tolerance matches the shrink above: every box that could hold x counts.
            let (c, nearest) = self.rules.boxes_holding(&x, &mut u, 1.0 - self.threshold);
            if self.blend.is_none() && c > 1 && index(&mut self.rng, c) != 0 {
                continue;
            }
            if let Some((d, j)) = nearest.filter(|&(d, _)| 1.0 - d >= self.threshold) {
                self.accepted.insert(&x, Evaluation { y: 1.0 - d, sample: Some(j) });
            }
        }
        self.done()
    }

    /// Writes the next box centre into `centre`.
    fn propose_centre(&mut self, centre: &mut [f64]) {
        match &self.blend {
            None => {
                let j = index(&mut self.rng, self.rules.sample_count());
                centre.copy_from_slice(self.rules.centre(j));
            }
            Some(bl) => {
                let w = bl.walks[index(&mut self.rng, bl.walks.len())];
                let r = bl.runs[index(&mut self.rng, bl.runs.len())];
                let (aw, ar) = (self.rules.centre(w), self.rules.centre(r));
                for i in 0..centre.len() {
                    centre[i] = (1.0 - bl.b) * aw[i] + bl.b * ar[i];
                }
            }
        }
    }
}
