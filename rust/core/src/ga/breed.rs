//! One chunk of a GA generation: up to CHUNK children drawn (generation 0) or bred from their
//! parent pairs (one-point crossover, then mutation), each judged by eq. 13, all from the
//! chunk's own random stream so that chunks can run on any thread (see `streams`).

use super::{GaParams, Init, Mutation};
use crate::accepted::{index, key, Accepted, MAX_TARGET};
use crate::blend::Blend;
use crate::fuzzy::{Evaluation, Rules};
use crate::streams::{chunk_rng, Stream};
use rand::Rng;
use std::mem::MaybeUninit;

/// Children per chunk (even, so that a pair's two children share a chunk).
pub(super) const CHUNK: usize = 128;

/// The first population row number that names a sample's own scores (`Init::Samples`): row
/// numbers below it are rows of the set.
pub(super) const CENTRE: u32 = MAX_TARGET as u32;

/// What every chunk of one generation reads.
pub(super) struct Brood<'a> {
    pub rules: &'a Rules,
    pub p: &'a GaParams,
    /// Generation 0 grouped round blended rules, with a blend.
    pub blend: Option<&'a Blend>,
    /// The span of grouped draws and local steps, a share of alpha sigma_i (`Ga::reach`).
    pub reach: f64,
    pub lo: &'a [f64],
    pub hi: &'a [f64],
    /// The population: the row of each individual (see `parent`), and its winning sample.
    pub pop: &'a [u32],
    pub pop_sample: &'a [usize],
    /// Parent pairs, child 2q and 2q + 1 from pair q.
    pub pairs: &'a [(usize, usize)],
    pub generation: usize,
    /// Children in the generation (N).
    pub n: usize,
    /// The accepted set as it was when the generation began (it changes only after it).
    pub set: &'a Accepted,
}

/// A chunk's children (rows of `dims`, score units) with each one's evaluation, `None` when
/// it fails eq. 13, each one's key in the accepted set, and for each that passes and is not in
/// the set, where its key would go (`Accepted::vacancy`): all found here, on the chunk's thread.
pub(super) struct Chunk {
    pub children: Vec<f64>,
    pub judged: Vec<Option<Evaluation>>,
    pub keys: Vec<u64>,
    pub vacant: Vec<Option<usize>>,
}

impl Brood<'_> {
    /// Chunk `k`: children k CHUNK .. min(N, (k + 1) CHUNK), on stream (generation, k).
    pub fn chunk(&self, k: usize, initial: bool) -> Chunk {
        let dims = self.rules.dims();
        // Stream 0 is the run's own; chunk streams are numbered after it, 2^16 a generation
        // (N <= 10^6 gives at most 7,813 chunks).
        let stream = ((self.generation as u64) << 16) + k as u64 + 1;
        let mut rng = chunk_rng(self.p.seed, stream);
        let (first, last) = (k * CHUNK, self.n.min((k + 1) * CHUNK));
        let mut children = Vec::with_capacity((last - first) * dims);
        let mut hints = Vec::with_capacity(last - first);
        if initial {
            for _ in first..last {
                hints.push(self.draw_initial(&mut rng, &mut children));
            }
        } else {
            for q in first / 2..last.div_ceil(2) {
                let (a, b) = self.pairs[q];
                let cut = if dims > 1 { 1 + index(&mut rng, dims - 1) } else { 1 };
                for (c, (one, other)) in [(a, b), (b, a)].into_iter().enumerate() {
                    if 2 * q + c < last {
                        self.cross(&mut rng, one, other, cut, &mut children);
                        hints.push([self.pop_sample[one], self.pop_sample[other]]);
                    }
                }
            }
        }
        let judged = self.rules.judge_rows(&children, &hints, self.p.threshold);
        let keys: Vec<u64> = children.chunks_exact(dims).map(key).collect();
        let vacant = children
            .chunks_exact(dims)
            .zip(&keys)
            .zip(&judged)
            .map(|((c, &k), e)| e.and_then(|_| self.set.vacancy(c, k)))
            .collect();
        Chunk { children, judged, keys, vacant }
    }

    /// One draw per eq. 12, literal or grouped by rule (see [`Init`]), or grouped by blended
    /// rule with a blend; returns its hints.
    fn draw_initial(&self, rng: &mut Stream, children: &mut Vec<f64>) -> [usize; 2] {
        let dims = self.rules.dims();
        let (w, r) = (self.rules.width(), self.reach);
        if let Some(bl) = self.blend {
            let (wi, ri) = bl.pick(rng);
            let (aw, ar) = (self.rules.centre(wi), self.rules.centre(ri));
            for i in 0..dims {
                let c = bl.mix(aw[i], ar[i]);
                children.push(rng.gen_range(c - r * w[i]..=c + r * w[i]));
            }
            return if bl.b < 0.5 { [wi, ri] } else { [ri, wi] };
        }
        match self.p.init {
            Init::Samples => {
                for i in 0..dims {
                    children.push(rng.gen_range(self.lo[i]..=self.hi[i]));
                }
                [usize::MAX; 2]
            }
            Init::Grouped => {
                let j = index(rng, self.rules.sample_count());
                let a = self.rules.centre(j);
                for i in 0..dims {
                    let (lo, hi) =
                        ((a[i] - r * w[i]).max(self.lo[i]), (a[i] + r * w[i]).min(self.hi[i]));
                    children.push(rng.gen_range(lo..=hi));
                }
                [j, usize::MAX]
            }
        }
    }

    /// The scores of the population's individual `i`: a row of the set or a sample's.
    fn parent(&self, i: usize) -> &[f64] {
        match self.pop[i].checked_sub(CENTRE) {
            None => self.set.row(self.pop[i] as usize),
            Some(j) => self.rules.centre(j as usize),
        }
    }

    /// The child with genes 0..cut of `one` and cut.. of `other`, then mutated with rate rho.
    fn cross(
        &self,
        rng: &mut Stream,
        one: usize,
        other: usize,
        cut: usize,
        children: &mut Vec<f64>,
    ) {
        let dims = self.rules.dims();
        let start = children.len();
        children.reserve(dims);
        cross_into(
            &mut children.spare_capacity_mut()[..dims],
            self.parent(one),
            self.parent(other),
            cut,
        );
        // SAFETY: `cross_into` wrote every one of the `dims` values after the old length.
        unsafe { children.set_len(start + dims) };
        if rng.gen::<f64>() < self.p.rho {
            let i = index(rng, dims);
            let w = self.reach * self.rules.width()[i];
            children[start + i] = match self.p.mutation {
                Mutation::Uniform => rng.gen_range(self.lo[i]..=self.hi[i]),
                Mutation::Local => children[start + i] + rng.gen_range(-w..=w),
            };
        }
    }
}

/// Writes into `child` (every one of its values) genes 0..cut of `a` and cut.. of `b` (all
/// three of one length), in one pass of 4 values a step, each value picked without a branch
/// and the last step overlapping where the length is not a multiple of 4: loads, selects and
/// stores inlined, in place of two memmove calls a child. (What a crossover costs is mostly
/// the parents' lines coming in, either way: docs/figures-ga.md, "Sixth round".)
#[inline(always)]
fn cross_into(child: &mut [MaybeUninit<f64>], a: &[f64], b: &[f64], cut: usize) {
    let n = child.len();
    assert!(a.len() == n && b.len() == n, "parents and child of different lengths");
    let pick = |i: usize| if i < cut { a[i] } else { b[i] };
    if n < 4 {
        for (i, c) in child.iter_mut().enumerate() {
            c.write(pick(i));
        }
        return;
    }
    let mut at = 0;
    loop {
        let (x, y): (&[f64; 4], &[f64; 4]) =
            (a[at..at + 4].try_into().unwrap(), b[at..at + 4].try_into().unwrap());
        let to: &mut [MaybeUninit<f64>; 4] = (&mut child[at..at + 4]).try_into().unwrap();
        *to = std::array::from_fn(|e| MaybeUninit::new(if at + e < cut { x[e] } else { y[e] }));
        if at + 4 == n {
            return;
        }
        at = (at + 4).min(n - 4);
    }
}

#[cfg(test)]
mod tests {
    use std::mem::MaybeUninit;

    #[test]
    fn a_crossed_child_has_the_first_parents_genes_before_the_cut_and_the_others_after() {
        for n in 1..=11 {
            let a: Vec<f64> = (0..n).map(|i| i as f64).collect();
            let b: Vec<f64> = (0..n).map(|i| -1.0 - i as f64).collect();
            for cut in 0..=n {
                let mut child = vec![MaybeUninit::new(f64::NAN); n];
                super::cross_into(&mut child, &a, &b, cut);
                // SAFETY: every value was initialised above.
                let got: Vec<f64> = child.iter().map(|c| unsafe { c.assume_init() }).collect();
                let want: Vec<f64> = (0..n).map(|i| if i < cut { a[i] } else { b[i] }).collect();
                assert_eq!(got, want, "{n} genes cut at {cut}");
            }
        }
    }
}
