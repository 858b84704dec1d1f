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
//!
//! Proposals come in chunks of 1024, chunk c drawn from its own random stream c + 1 of the
//! seed (see `streams`), so chunks can be proposed on any number of threads and are merged in
//! order: the same set for the same seed whatever the thread count.

use crate::accepted::{check_target, check_threshold, index, key, Accepted};
use crate::blend::Blend;
use crate::fuzzy::{Evaluation, Rules};
use crate::streams::{chunk_rng, Stream, Workers};
use crate::Result;
use rand::distributions::{Distribution, Uniform};

/// Proposals per chunk: each chunk draws from its own stream (see `streams`).
const CHUNK: usize = 1024;

/// One run of the direct (or blend) sampler, advanced in chunks of proposals.
pub struct Direct {
    rules: Rules,
    target: usize,
    seed: u64,
    threshold: f64,
    blend: Option<Blend>,
    /// Uniform draws in +- the box half-widths (1 - t) alpha sigma_i, shrunk slightly (score
    /// units), one per dimension, set up once rather than at every draw.
    half: Vec<Uniform<f64>>,
    /// Chunks proposed so far.
    chunks: usize,
    workers: Workers,
    pub accepted: Accepted,
    pub evaluations: usize,
}

/// A chunk's kept proposals: rows of `dims` with their evaluations and their proposal numbers
/// inside the chunk (so that a run stopping at its target counts the proposals before it).
struct Kept {
    x: Vec<f64>,
    judged: Vec<(usize, Evaluation)>,
    /// Each kept row's key in the accepted set (computed on the chunk's thread).
    keys: Vec<u64>,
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
            b.check(rules.sample_count())?;
        }
        let half = rules
            .width()
            .iter()
            .map(|w| (1.0 - threshold) * w * (1.0 - 1e-12))
            .map(|h| Uniform::new_inclusive(-h, h))
            .collect();
        let mut accepted = Accepted::with_capacity(rules.dims(), target);
        for j in 0..rules.sample_count() {
            accepted.ban(rules.centre(j));
        }
        Ok(Direct {
            rules,
            target,
            seed,
            threshold,
            blend,
            half,
            chunks: 0,
            workers: Workers::default(),
            accepted,
            evaluations: 0,
        })
    }

    pub fn rules(&self) -> &Rules {
        &self.rules
    }
    /// The rules, to choose their search kernel (results do not change).
    pub fn rules_mut(&mut self) -> &mut Rules {
        &mut self.rules
    }
    /// Runs the chunks on `workers` (results do not change).
    pub fn set_workers(&mut self, workers: Workers) {
        self.workers = workers;
    }
    pub fn done(&self) -> bool {
        self.accepted.len() >= self.target
    }

    /// Judges whole chunks of proposals until at least `max_evaluations` were judged in this
    /// call or the target is reached; returns whether the run is finished. With several
    /// threads, that many chunks are proposed at once and merged in order.
    pub fn step(&mut self, max_evaluations: usize) -> bool {
        let start = self.evaluations;
        while !self.done()
            && (self.evaluations == start || self.evaluations - start < max_evaluations)
        {
            let first = self.chunks;
            let batch = self.workers.threads();
            let kept = self.workers.map(batch, |c| self.propose(first + c));
            self.chunks += batch;
            let dims = self.rules.dims();
            for k in &kept {
                let before = self.evaluations;
                self.accepted.warm(&k.keys);
                for ((x, &(p, e)), &key) in k.x.chunks_exact(dims).zip(&k.judged).zip(&k.keys) {
                    self.accepted.insert_keyed(x, key, e);
                    if self.done() {
                        self.evaluations = before + p + 1;
                        return true;
                    }
                }
                self.evaluations = before + CHUNK;
            }
        }
        self.done()
    }

    /// Chunk `c`'s CHUNK proposals, from stream c + 1: the ones kept (Y >= threshold, and for
    /// a point in several boxes, the 1 / count draw won).
    fn propose(&self, c: usize) -> Kept {
        let dims = self.rules.dims();
        let mut rng = chunk_rng(self.seed, c as u64 + 1);
        let (mut x, mut centre, mut u) = (vec![0.0; dims], vec![0.0; dims], vec![0.0; dims]);
        // Room for every proposal up front: about 80% are kept, and growing copies them.
        let mut kept = Kept {
            x: Vec::with_capacity(CHUNK * dims),
            judged: Vec::with_capacity(CHUNK),
            keys: Vec::with_capacity(CHUNK),
        };
        for p in 0..CHUNK {
            self.propose_centre(&mut rng, &mut centre);
            for i in 0..dims {
                x[i] = centre[i] + self.half[i].sample(&mut rng);
            }
            // The tolerance matches the shrink above: every box that could hold x counts.
            let (count, nearest) = self.rules.boxes_holding(&x, &mut u, 1.0 - self.threshold);
            if self.blend.is_none() && count > 1 && index(&mut rng, count) != 0 {
                continue;
            }
            if let Some((d, j)) = nearest.filter(|&(d, _)| 1.0 - d >= self.threshold) {
                kept.x.extend_from_slice(&x);
                kept.judged.push((p, Evaluation { y: 1.0 - d, sample: Some(j) }));
                kept.keys.push(key(&x));
            }
        }
        kept
    }

    /// Writes the next box centre into `centre`.
    fn propose_centre(&self, rng: &mut Stream, centre: &mut [f64]) {
        match &self.blend {
            None => {
                let j = index(rng, self.rules.sample_count());
                centre.copy_from_slice(self.rules.centre(j));
            }
            Some(bl) => {
                let (w, r) = bl.pick(rng);
                let (aw, ar) = (self.rules.centre(w), self.rules.centre(r));
                for i in 0..centre.len() {
                    centre[i] = bl.mix(aw[i], ar[i]);
                }
            }
        }
    }
}
