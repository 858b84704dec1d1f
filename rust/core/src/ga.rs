//! The paper's genetic algorithm (equations 10-13) with the choices the paper leaves open.
//!
//! An individual is a vector of `dims` principal-component scores (eq. 10, score units); a
//! generation is N of them (eq. 11). What the paper states is kept: initial draws uniform in
//! [min_j a_ij - alpha sigma_i, max_j a_ij + alpha sigma_i] (eq. 12), mutation rate rho = 0.1,
//! one-point crossover of randomly paired individuals, culling of every individual with
//! Y < threshold (eq. 13, default 0.01), distinct accepted individuals accumulated until the target.
//!
//! What the paper leaves open, and what is chosen here (the measurements behind each choice are
//! in docs/figures-ga.md, section named in brackets):
//! * First survivors. A literal uniform draw per eq. 12 in 20 dimensions almost never lands
//!   inside a rule's support [The literal reading]. Two answers, chosen by `init` ([`Init`]):
//!   - `grouped` (default), the paper's own future work ("grouping before drawing the random
//!     numbers of (12)"): each draw of generation 0 picks a rule j uniformly and draws every
//!     gene uniformly in a_ij +- reach alpha sigma_i, inside rule j's support and so inside
//!     eq. 12's range; no gene equals a sample's.
//!   - `samples`, the reading first built: N literal eq. 12 draws plus the m samples' own score
//!     vectors (Y = 1), which breed but are never counted. Its early generations are samples
//!     with a few genes swapped (`copy_share` in the report) [Copies of the samples].
//! * Population size N = 1024 by default (`population`): small N leaves supports uncovered,
//!   large N spends evaluations on generation 0 [Population size N].
//! * Pairing: the population is shuffled and consecutive individuals are paired, reshuffling
//!   until N children exist; each pair gives two children cut at one uniform point in 1..dims.
//! * Mutation: each child, with probability rho, has one gene (uniform i) changed: the reading
//!   of "the number of mutations is rho relative to N". How, `mutation` ([`Mutation`]) says:
//!   `local` (default) adds a uniform step in +- reach alpha sigma_i, so the child mostly stays
//!   in its parent's support; `uniform` redraws the gene in its whole eq. 12 range, which
//!   usually throws the child out of every support.
//! * Reach 0.2 (`reach`), not the whole support (1): reach 1 spreads the crowd wider than the
//!   data but its gaits are about as unnatural as the direct sampler's; 0.2 keeps the
//!   naturalness figures at the literal variant's [Copies of the samples]. A reach wider than
//!   the acceptance box (1 - threshold) is narrowed to it: at a threshold near 1 the region is a
//!   small box round each sample, which draws spanning 0.2 of the support would almost never
//!   hit [A threshold near 1].
//! * Walk-run blend: generation 0 is grouped by a blended rule: each draw picks a walk W and a
//!   run R and draws every gene in (1 - b) a_W + b a_R +- reach alpha sigma_i, so walk (b = 0)
//!   and run (b = 1) are the grouped start restricted to walks or runs, not the direct
//!   sampler's whole boxes [Walk-run blend].
//! * Next generation: the children that pass eq. 13 and are new, topped up to N with parents
//!   picked at random (all parents passed eq. 13), so the population never leaves the region.
//! * Distinct means not bit-for-bit equal to an accepted individual or to a sample.
//!
//! Random numbers: xoshiro256++ streams of the seed (`streams`); every draw uses u32 or f64 so
//! that the 32-bit WebAssembly build and the 64-bit native build make the same draws. The
//! run's own stream (stream 0) pairs the parents and tops the population up; each chunk of 128 children
//! of a generation is drawn, crossed, mutated and judged from its own stream (`ga/breed.rs`),
//! so the chunks can run on any number of threads and are merged in order: the same set for
//! the same seed whatever the thread count, natively and in WebAssembly.

use crate::accepted::{index, shuffle, Staged};
use crate::blend::Blend;
use crate::fuzzy::Rules;
use crate::streams::{chunk_rng, Crew, Sharing, Stream, Workers};
use crate::{Error, Result};

mod breed;
mod report;
pub use crate::accepted::{check_target, check_threshold, Accepted, MAX_TARGET};
pub use report::{closeness, Closeness, Report, ALL_PAIRS_UP_TO, PAIR_SAMPLE};

/// The paper's culling threshold (eq. 13).
pub const DEFAULT_THRESHOLD: f64 = 0.01;
/// The paper's mutation rate.
pub const DEFAULT_RHO: f64 = 0.1;
/// Population size N (not given by the paper; chosen by measurement, see docs/figures-ga.md).
pub const DEFAULT_POPULATION: usize = 1024;

/// Default reach (see [`GaParams::reach`]), chosen by measurement (docs/figures-ga.md): 0.2
/// keeps the naturalness figures at the literal variant's while no gene is a sample's copy.
pub const DEFAULT_REACH: f64 = 0.2;

/// Parameters of one GA run (validated by [`Ga::new`]).
#[derive(Debug, Clone, Copy)]
pub struct GaParams {
    pub target: usize,
    pub seed: u64,
    pub threshold: f64,
    pub population: usize,
    pub rho: f64,
    pub init: Init,
    pub mutation: Mutation,
    /// Fraction in (0, 1] of the membership half-width alpha sigma_i that grouped draws and
    /// local mutation steps span: a grouped gene is uniform in a_ij +- reach alpha sigma_i, a
    /// local step uniform in +- reach alpha sigma_i. 1 is the whole support.
    pub reach: f64,
}

impl GaParams {
    pub fn new(target: usize, seed: u64) -> GaParams {
        GaParams {
            target,
            seed,
            threshold: DEFAULT_THRESHOLD,
            population: DEFAULT_POPULATION,
            rho: DEFAULT_RHO,
            init: Init::default(),
            mutation: Mutation::default(),
            reach: DEFAULT_REACH,
        }
    }
}

/// How generation 0 is drawn.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Init {
    /// N uniform draws per eq. 12 plus the m samples' own score vectors (the literal reading).
    Samples,
    /// Eq. 12 grouped by rule: each draw picks a rule j and draws every gene uniformly in its
    /// support |x_i - a_ij| < alpha sigma_i (which lies inside eq. 12's range).
    #[default]
    Grouped,
}

/// How a mutated gene changes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mutation {
    /// Redrawn uniformly in its whole eq. 12 range.
    Uniform,
    /// Moved by a uniform step in [-alpha sigma_i, alpha sigma_i] from its value.
    #[default]
    Local,
}

/// One GA run, advanced a generation at a time.
pub struct Ga {
    p: GaParams,
    rules: Rules,
    lo: Vec<f64>,
    hi: Vec<f64>,
    rng: Stream,
    /// The population, as the rows that hold each individual (`Brood::parent`: a row of the
    /// set, or from `CENTRE` on a sample's own scores), with each one's winning sample (the
    /// evaluation hint). Every individual is a row of the set or a sample: a copy of its
    /// scores would be a second copy of each accepted row.
    pop: Vec<u32>,
    pop_sample: Vec<usize>,
    /// The previous population's buffers, for the next one.
    spare: (Vec<u32>, Vec<usize>),
    /// The generation's new individuals, staged for the set (see `accepted::Staged`); the
    /// rows they take in it become the next population.
    staged: Staged,
    /// Walk-run blend of generation 0's rules, if any.
    blend: Option<Blend>,
    /// The accepted set. The population holds row numbers into it (`pop`): outside the GA it
    /// is only to be read; a set replaced or changed between steps gives wrong parents.
    pub accepted: Accepted,
    /// Where the chunks of a generation are bred and judged (see `streams`).
    workers: Workers,
    /// Whether a generation's chunks go to the workers (timed, see `streams::Sharing`).
    sharing: Sharing,
    pub generations: usize,
    pub evaluations: usize,
    /// Survivors among generation 0's uniform draws (the literal reading's success count).
    pub initial_survivors: usize,
}

impl Ga {
    /// With `blend`, generation 0 is grouped round blended rules (module docs), so the
    /// population starts between walks and runs.
    ///
    /// # Errors
    /// `Error::Param` naming the parameter out of its range (target, threshold, population,
    /// rho, reach), or `blend` when it names a sample the rules do not have.
    pub fn new(rules: Rules, p: GaParams, blend: Option<Blend>) -> Result<Ga> {
        check_target(p.target)?;
        check_threshold(p.threshold)?;
        if !(2..=1_000_000).contains(&p.population) {
            return Err(Error::param(
                "population",
                format!("must be in 2..=1000000 (got {})", p.population),
            ));
        }
        if !(p.rho.is_finite() && (0.0..=1.0).contains(&p.rho)) {
            return Err(Error::param("rho", format!("must be in [0, 1] (got {})", p.rho)));
        }
        if !(p.reach.is_finite() && p.reach > 0.0 && p.reach <= 1.0) {
            return Err(Error::param("reach", format!("must be in (0, 1] (got {})", p.reach)));
        }
        let (lo, hi) = initial_range(&rules);
        let mut accepted = Accepted::with_capacity(rules.dims(), p.target);
        for j in 0..rules.sample_count() {
            accepted.ban(rules.centre(j));
        }
        if let Some(b) = &blend {
            b.check(rules.sample_count())?;
        }
        let rng = chunk_rng(p.seed, 0);
        let staged = Staged::new(rules.dims(), p.population);
        Ok(Ga {
            p,
            rules,
            lo,
            hi,
            rng,
            pop: vec![],
            pop_sample: vec![],
            spare: (vec![], vec![]),
            staged,
            blend,
            accepted,
            workers: Workers::default(),
            sharing: Sharing::default(),
            generations: 0,
            evaluations: 0,
            initial_survivors: 0,
        })
    }

    pub fn rules(&self) -> &Rules {
        &self.rules
    }
    /// The rules, to choose their search kernel (results do not change).
    pub fn rules_mut(&mut self) -> &mut Rules {
        &mut self.rules
    }
    /// Runs the chunks of each generation on `workers` (results do not change).
    pub fn set_workers(&mut self, workers: Workers) {
        self.workers = workers;
        self.sharing = Sharing::default();
    }
    pub fn done(&self) -> bool {
        self.accepted.len() >= self.p.target
    }

    /// The reach used: `reach`, narrowed to the acceptance box's 1 - threshold (module docs).
    pub fn reach(&self) -> f64 {
        self.p.reach.min(1.0 - self.p.threshold)
    }

    /// Runs whole generations until at least `max_evaluations` candidates were judged in this
    /// call or the target is reached; returns whether the run is finished.
    pub fn step(&mut self, max_evaluations: usize) -> bool {
        let workers = std::mem::take(&mut self.workers);
        let start = self.evaluations;
        let mut sharing = std::mem::take(&mut self.sharing);
        // A helper brings the set's fresh pages in meanwhile (`Accepted::pages_beside`), then
        // joins the crew.
        let pages = self.accepted.pages_beside();
        let buffers = self.accepted.buffers();
        workers.crew(
            self.p.population.div_ceil(breed::CHUNK),
            |crew| {
                while !self.done()
                    && (self.evaluations == start || self.evaluations - start < max_evaluations)
                {
                    sharing.run(crew, |c| self.generation(c));
                }
            },
            |stop| pages.run(stop),
        );
        debug_assert_eq!(buffers, self.accepted.buffers(), "the set moved under its populating");
        self.sharing = sharing;
        self.workers = workers;
        self.done()
    }

    fn generation(&mut self, workers: &Crew) {
        let dims = self.rules.dims();
        let n = self.p.population;
        // Generation 0, or a later one when no draw of generation 0 survived (grouped draws
        // at a high threshold): there are no parents yet.
        let initial = self.pop_sample.is_empty();
        let pairs = if initial { vec![] } else { self.pairs(n) };
        // The set stays as it is while the chunks probe it; the generation joins it at the end,
        // and no more than `remaining` of its children can join.
        let remaining = self.p.target - self.accepted.len();
        let room = n.min(remaining);
        self.accepted.reserve(room);
        let reach = self.reach();
        // The last generation's buffers, reused: no fresh pages every generation.
        let (mut next, mut next_sample) = std::mem::take(&mut self.spare);
        next.clear();
        next_sample.clear();
        let evaluations = &mut self.evaluations;
        let first = self.accepted.len();
        self.accepted.stage(&mut self.staged, room, |set, batch| {
            let brood = breed::Brood {
                rules: &self.rules,
                p: &self.p,
                blend: self.blend.as_ref(),
                reach,
                lo: &self.lo,
                hi: &self.hi,
                pop: &self.pop,
                pop_sample: &self.pop_sample,
                pairs: &pairs,
                generation: self.generations,
                n,
                set,
            };
            // Each chunk is merged in order as soon as it is in, while later chunks still run.
            let each = |k| brood.chunk(k, initial);
            workers.map_merge(n.div_ceil(breed::CHUNK), each, |_, chunk| {
                let children = chunk.children.chunks_exact(dims).zip(&chunk.judged);
                let places = chunk.keys.iter().zip(&chunk.vacant);
                for ((c, judged), (&k, &vacant)) in children.zip(places) {
                    if batch.len() >= remaining {
                        return false;
                    }
                    *evaluations += 1;
                    let (Some(e), Some(slot)) = (*judged, vacant) else { continue };
                    if batch.offer(c, k, slot, e) {
                        next_sample.push(e.sample.unwrap_or(0));
                    }
                }
                true
            });
        });
        let staged = self.staged.len();
        if initial {
            self.initial_survivors += staged;
        }
        // The staged rows, now the set's rows first.., are the next population's first rows.
        next.extend((first..first + staged).map(|r| r as u32));
        if initial && self.p.init == Init::Samples {
            for j in 0..self.rules.sample_count() {
                next.push(breed::CENTRE + j as u32);
                next_sample.push(j);
            }
        }
        // Top up with random parents so the population stays at N (or grows towards it).
        let parents = self.pop_sample.len();
        while next_sample.len() < n && parents > 0 {
            let r = index(&mut self.rng, parents);
            next.push(self.pop[r]);
            next_sample.push(self.pop_sample[r]);
        }
        self.spare = (
            std::mem::replace(&mut self.pop, next),
            std::mem::replace(&mut self.pop_sample, next_sample),
        );
        self.generations += 1;
    }

    /// The parent pairs of the next N children, from the run's own stream: the population
    /// shuffled and taken two by two, reshuffled when it runs out.
    fn pairs(&mut self, n: usize) -> Vec<(usize, usize)> {
        let size = self.pop_sample.len();
        let mut perm: Vec<usize> = (0..size).collect();
        let mut at = size;
        let mut pairs = Vec::with_capacity(n.div_ceil(2));
        while pairs.len() < n.div_ceil(2) {
            if at + 1 >= size {
                shuffle(&mut self.rng, &mut perm);
                at = 0;
            }
            pairs.push((perm[at], perm[(at + 1) % size]));
            at += 2;
        }
        pairs
    }
}

/// Eq. 12's range per dimension: [min_j a_ij - alpha sigma_i, max_j a_ij + alpha sigma_i].
pub fn initial_range(rules: &Rules) -> (Vec<f64>, Vec<f64>) {
    let dims = rules.dims();
    let mut lo = vec![f64::INFINITY; dims];
    let mut hi = vec![f64::NEG_INFINITY; dims];
    for j in 0..rules.sample_count() {
        for (i, &a) in rules.centre(j).iter().enumerate() {
            lo[i] = lo[i].min(a - rules.width()[i]);
            hi[i] = hi[i].max(a + rules.width()[i]);
        }
    }
    (lo, hi)
}
