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
use crate::fuzzy::{Evaluation, Job, Rules, Search};
use crate::streams::{chunk_rng, Stream, Workers};
use crate::Result;
use offsets::Offsets;

mod offsets;

/// Proposals per chunk: each chunk draws from its own stream (see `streams`).
const CHUNK: usize = 1024;
/// Chunks a thread proposes at once (with more than one thread).
const AHEAD: usize = 4;

/// One run of the direct (or blend) sampler, advanced in chunks of proposals.
pub struct Direct {
    draw: Draw,
    target: usize,
    /// Chunks proposed so far.
    chunks: usize,
    workers: Workers,
    pub accepted: Accepted,
    pub evaluations: usize,
}

/// What a chunk's proposals are drawn from (read by every chunk, on any thread).
struct Draw {
    rules: Rules,
    seed: u64,
    threshold: f64,
    blend: Option<Blend>,
    /// Uniform offsets in +- the box half-widths (1 - t) alpha sigma_i, shrunk slightly (score
    /// units), one per dimension, set up once rather than at every draw.
    offsets: Offsets,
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
        let half: Vec<f64> =
            rules.width().iter().map(|w| (1.0 - threshold) * w * (1.0 - 1e-12)).collect();
        let offsets = Offsets::new(&half);
        let mut accepted = Accepted::with_capacity(rules.dims(), target);
        for j in 0..rules.sample_count() {
            accepted.ban(rules.centre(j));
        }
        Ok(Direct {
            draw: Draw { rules, seed, threshold, blend, offsets },
            target,
            chunks: 0,
            workers: Workers::default(),
            accepted,
            evaluations: 0,
        })
    }

    pub fn rules(&self) -> &Rules {
        &self.draw.rules
    }
    /// The rules, to choose their search kernel (results do not change).
    pub fn rules_mut(&mut self) -> &mut Rules {
        &mut self.draw.rules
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
    /// threads, a few chunks a thread are proposed at once and each merged in order as soon
    /// as it is in (the proposals do not depend on the set, so the threads keep proposing
    /// while the set grows).
    pub fn step(&mut self, max_evaluations: usize) -> bool {
        let start = self.evaluations;
        let dims = self.draw.rules.dims();
        while !self.done()
            && (self.evaluations == start || self.evaluations - start < max_evaluations)
        {
            let first = self.chunks;
            let threads = self.workers.threads();
            // Alone, one chunk at a time; with threads, up to AHEAD chunks a thread, but no
            // more than the target needs at an acceptance of one half, so that a small target
            // is not drawn many times over.
            let needed = (self.target - self.accepted.len()).div_ceil(CHUNK / 2);
            let batch = if threads > 1 { needed.clamp(threads, AHEAD * threads) } else { 1 };
            let (draw, target) = (&self.draw, self.target);
            let (accepted, evaluations) = (&mut self.accepted, &mut self.evaluations);
            let mut finished = false;
            self.workers.map_merge(
                batch,
                |c| draw.propose(first + c),
                |_, k| {
                    let before = *evaluations;
                    accepted.pages_ahead(k.keys.len());
                    accepted.warm(&k.keys);
                    for ((x, &(p, e)), &key) in k.x.chunks_exact(dims).zip(&k.judged).zip(&k.keys) {
                        accepted.insert_keyed(x, key, e);
                        if accepted.len() >= target {
                            *evaluations = before + p + 1;
                            finished = true;
                            return false;
                        }
                    }
                    *evaluations = before + CHUNK;
                    true
                },
            );
            self.chunks += batch;
            if finished {
                return true;
            }
        }
        self.done()
    }
}

impl Draw {
    /// Chunk `c`'s CHUNK proposals, from stream c + 1: the ones kept (Y >= threshold, and for
    /// a point in several boxes, the 1 / count draw won).
    fn propose(&self, c: usize) -> Kept {
        self.rules.run(Proposals { draw: self, c })
    }

    /// Draws the next proposal into `scratch.x`: a box centre (a sample, or a blend of a walk
    /// and a run, made in `scratch.centre`), then a uniform point in the box round it, and
    /// that point normalised into `scratch.u`.
    #[inline(always)]
    fn propose_point(&self, rng: &mut Stream, scratch: &mut Scratch) {
        let Scratch { words, centre, x, u } = scratch;
        let inv_width = self.rules.inv_width();
        match &self.blend {
            None => {
                let a = self.rules.centre(index(rng, self.rules.sample_count()));
                Offsets::words(rng, words);
                self.offsets.place(words, a, inv_width, x, u);
            }
            Some(bl) => {
                let (w, r) = bl.pick(rng);
                let (aw, ar) = (self.rules.centre(w), self.rules.centre(r));
                for ((c, &wi), &ri) in centre.iter_mut().zip(aw).zip(ar) {
                    *c = bl.mix(wi, ri);
                }
                Offsets::words(rng, words);
                self.offsets.place(words, centre, inv_width, x, u);
            }
        }
    }
}

/// A proposal's rows, `dims` each: its random words, the blended box centre, the point (score
/// units) and the point normalised (x_i / width_i).
struct Scratch {
    words: Vec<u64>,
    centre: Vec<f64>,
    x: Vec<f64>,
    u: Vec<f64>,
}

/// One chunk's proposals, drawn and counted in one loop with the search inlined (see
/// `fuzzy::Job`).
struct Proposals<'a> {
    draw: &'a Draw,
    c: usize,
}

impl Job for Proposals<'_> {
    type Out = Kept;
    #[inline(always)]
    fn run<S: Search>(self, s: &S) -> Kept {
        let (run, c) = (self.draw, self.c);
        let dims = run.rules.dims();
        let mut rng = chunk_rng(run.seed, c as u64 + 1);
        let mut scratch = Scratch {
            words: vec![0; dims],
            centre: vec![0.0; dims],
            x: vec![0.0; dims],
            u: vec![0.0; dims],
        };
        // Room for every proposal up front: about 80% are kept, and growing copies them.
        let mut kept = Kept {
            x: Vec::with_capacity(CHUNK * dims),
            judged: Vec::with_capacity(CHUNK),
            keys: Vec::with_capacity(CHUNK),
        };
        for p in 0..CHUNK {
            run.propose_point(&mut rng, &mut scratch);
            let (x, u) = (&scratch.x, &scratch.u);
            // The tolerance matches the shrink above: every box that could hold x counts.
            let (count, nearest) = s.boxes_holding_normalised(u, 1.0 - run.threshold);
            if run.blend.is_none() && count > 1 && index(&mut rng, count) != 0 {
                continue;
            }
            if let Some((d, j)) = nearest.filter(|&(d, _)| 1.0 - d >= run.threshold) {
                kept.x.extend_from_slice(x);
                kept.judged.push((p, Evaluation { y: 1.0 - d, sample: Some(j) }));
                kept.keys.push(key(x));
            }
        }
        kept
    }
}
