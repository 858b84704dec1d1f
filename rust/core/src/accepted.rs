//! What every sampler shares: the set of distinct accepted individuals, the checks of the
//! target and threshold, and the random draws that are the same on 32- and 64-bit targets.
//!
//! Kept apart from `ga` so that `direct` (which `ga` uses for the blend's first survivors)
//! needs nothing from `ga`.

use crate::fuzzy::Evaluation;
use crate::{Error, Result};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// Checks the culling threshold: Y >= t must leave a region of positive volume.
///
/// # Errors
/// `Error::Param` when t is not in (0, 1).
pub fn check_threshold(t: f64) -> Result<()> {
    if t.is_finite() && t > 0.0 && t < 1.0 {
        Ok(())
    } else {
        Err(Error::param("threshold", format!("must be in (0, 1) (got {t})")))
    }
}

/// The largest target: 10^6 individuals of 20 scores are 160 MB, about what a browser tab's
/// WebAssembly memory can hold beside the model.
pub const MAX_TARGET: usize = 1_000_000;

/// Checks a target count.
///
/// # Errors
/// `Error::Param` when n is not in 1..=`MAX_TARGET`.
pub fn check_target(n: usize) -> Result<()> {
    if (1..=MAX_TARGET).contains(&n) {
        Ok(())
    } else {
        Err(Error::param("target", format!("must be in 1..={MAX_TARGET} (got {n})")))
    }
}

/// A u32-based index draw, identical on 32- and 64-bit targets.
#[inline]
pub(crate) fn index(rng: &mut ChaCha8Rng, n: usize) -> usize {
    rng.gen_range(0..n as u32) as usize
}

/// Passes an already well-mixed u64 through.
#[derive(Default)]
pub(crate) struct PassHasher(u64);
impl Hasher for PassHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, _: &[u8]) {
        unreachable!("only u64 keys are hashed")
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = v;
    }
}

fn key(x: &[f64]) -> u64 {
    let mut h = 0x9E37_79B9_7F4A_7C15u64;
    for v in x {
        h = (h ^ v.to_bits()).wrapping_mul(0xFF51_AFD7_ED55_8CCD).rotate_left(29);
    }
    h
}

/// Accepted individuals, distinct bit for bit, in the order they were accepted.
/// Layout: `scores` is accepted x dims row-major (score units); `y` and `sample` one per individual.
#[derive(Debug, Clone, Default)]
pub struct Accepted {
    dims: usize,
    scores: Vec<f64>,
    y: Vec<f64>,
    sample: Vec<Option<usize>>,
    seen: HashMap<u64, u32, BuildHasherDefault<PassHasher>>,
    /// Indices whose key collided with another vector's (practically never used).
    spill: Vec<u32>,
    /// Vectors that are never accepted (the samples' own scores), and their sorted keys.
    banned: Vec<f64>,
    banned_keys: Vec<u64>,
}

impl Accepted {
    pub fn new(dims: usize) -> Accepted {
        Accepted { dims, ..Default::default() }
    }
    pub fn len(&self) -> usize {
        self.y.len()
    }
    pub fn is_empty(&self) -> bool {
        self.y.is_empty()
    }
    pub fn dims(&self) -> usize {
        self.dims
    }
    /// accepted x dims row-major, score units.
    pub fn scores(&self) -> &[f64] {
        &self.scores
    }
    /// Individual i's scores.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.scores[i * self.dims..(i + 1) * self.dims]
    }
    /// Y of each individual, in [0, 1].
    pub fn y(&self) -> &[f64] {
        &self.y
    }
    /// The sample whose rule won each individual's Y (`None` where Y is 0).
    pub fn samples(&self) -> &[Option<usize>] {
        &self.sample
    }
    /// Marks the samples' own score vectors as not to be accepted.
    pub fn ban(&mut self, x: &[f64]) {
        self.banned.extend_from_slice(x);
        let k = key(x);
        let at = self.banned_keys.partition_point(|&b| b < k);
        self.banned_keys.insert(at, k);
    }
    fn known(&self, x: &[f64], k: u64) -> bool {
        let same = |i: u32| self.row(i as usize) == x;
        (self.banned_keys.binary_search(&k).is_ok()
            && self.banned.chunks_exact(self.dims).any(|b| b == x))
            || self.seen.get(&k).is_some_and(|&i| same(i))
            || self.spill.iter().any(|&i| same(i))
    }
    /// Adds `x` if it is new; returns whether it was added.
    pub fn insert(&mut self, x: &[f64], e: Evaluation) -> bool {
        let k = key(x);
        if self.known(x, k) {
            return false;
        }
        let i = self.len() as u32;
        if let std::collections::hash_map::Entry::Vacant(slot) = self.seen.entry(k) {
            slot.insert(i);
        } else {
            self.spill.push(i);
        }
        self.push(x, e);
        true
    }

    /// Appends without the distinctness check: only for the sigma sampler, whose listing is
    /// a known move per origin, component and sign, so k = 0 lists each origin once per
    /// component and sign on purpose (it shows the origin's own Y, it does not select).
    pub(crate) fn push_listed(&mut self, x: &[f64], e: Evaluation) {
        self.push(x, e);
    }

    fn push(&mut self, x: &[f64], e: Evaluation) {
        self.scores.extend_from_slice(x);
        self.y.push(e.y);
        self.sample.push(e.sample);
    }
}

/// Fisher-Yates with u32 draws (the same on every target).
pub(crate) fn shuffle(rng: &mut ChaCha8Rng, v: &mut [usize]) {
    for i in (1..v.len()).rev() {
        v.swap(i, index(rng, i + 1));
    }
}
