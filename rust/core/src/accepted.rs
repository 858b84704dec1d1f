//! What every sampler shares: the set of distinct accepted individuals, the checks of the
//! target and threshold, and the random draws that are the same on 32- and 64-bit targets.
//!
//! Kept apart from `ga` so that `direct` (which `ga` uses for the blend's first survivors)
//! needs nothing from `ga`.

use crate::fuzzy::Evaluation;
use crate::{Error, Result};
pub(crate) use pages::Ranges;
use rand::Rng;
pub(crate) use staged::{Batch, Staged};
use std::mem::MaybeUninit;
use table::{Probe, Table};

mod pages;
mod staged;
mod table;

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
pub(crate) fn index(rng: &mut impl Rng, n: usize) -> usize {
    rng.gen_range(0..n as u32) as usize
}

/// A well-mixed 64-bit key of a vector's bits: four independent lanes (dimension i feeds lane
/// i % 4) folded at the end, so the chain of dependent multiplies is a quarter as long. The
/// dimensions are taken four at a time so that the lanes stay in registers: indexed by
/// i % 4, they were kept in memory, each step waiting on the store of the one before (perf:
/// breeding, keys and the staged merge 7.0 -> 5.2 ms of a GA run's 28).
pub(crate) fn key(x: &[f64]) -> u64 {
    const MUL: u64 = 0xFF51_AFD7_ED55_8CCD;
    let mix = |l: u64, v: f64| (l ^ v.to_bits()).wrapping_mul(MUL).rotate_left(29);
    let mut h = [
        0x9E37_79B9_7F4A_7C15u64,
        0xC2B2_AE3D_27D4_EB4F,
        0x1656_67B1_9E37_79F9,
        0x27D4_EB2F_1656_67C5,
    ];
    let quads = x.chunks_exact(4);
    let rest = quads.remainder();
    for q in quads {
        h = [mix(h[0], q[0]), mix(h[1], q[1]), mix(h[2], q[2]), mix(h[3], q[3])];
    }
    for (l, &v) in h.iter_mut().zip(rest) {
        *l = mix(*l, v);
    }
    let mut k = x.len() as u64;
    for l in h {
        k = (k ^ l).wrapping_mul(MUL).rotate_left(29);
    }
    k ^ (k >> 32)
}

/// Whether two rows are equal bit for bit, as the key reads them: with `==` on f64, 0.0 and
/// -0.0 (different keys) would be one row and a NaN never equal to itself.
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(p, q)| p.to_bits() == q.to_bits())
}

/// Copies a row of scores into memory not yet written (`src` and `dst` of one length: every
/// value of `dst` is written). A plain loop: a hand-rolled copy of 4 values a step measured the
/// same as memmove, since what a row's copy costs is the fresh lines it stores to
/// (docs/figures-ga.md, "Sixth round: the GA's copies and the set").
#[inline(always)]
pub(crate) fn copy_row(dst: &mut [MaybeUninit<f64>], src: &[f64]) {
    assert_eq!(dst.len(), src.len(), "rows of different lengths");
    for (d, &s) in dst.iter_mut().zip(src) {
        d.write(s);
    }
}

/// The winners column's "no sample" (Y = 0).
const NO_SAMPLE: u32 = u32::MAX;

/// A winner as the set stores it. A model has far fewer than 2^32 - 1 samples (their scores
/// alone would fill 32 GB), so every sample number fits.
#[inline]
fn winner(sample: Option<usize>) -> u32 {
    sample.map_or(NO_SAMPLE, |j| {
        debug_assert!(j < NO_SAMPLE as usize, "sample {j} past the winners column's range");
        j as u32
    })
}

#[inline]
fn unwinner(s: u32) -> Option<usize> {
    (s != NO_SAMPLE).then_some(s as usize)
}

/// Accepted individuals, distinct bit for bit, in the order they were accepted.
/// Layout: `scores` is accepted x dims row-major (score units); `y` and `sample` one per individual
/// (`sample` a u32, `NO_SAMPLE` for none: a quarter of an `Option<usize>`'s 16 bytes a row).
#[derive(Debug, Clone)]
pub struct Accepted {
    dims: usize,
    scores: Vec<f64>,
    y: Vec<f64>,
    sample: Vec<u32>,
    /// The keys of the accepted rows (numbered from 0) and the banned ones (from MAX_TARGET).
    seen: Table,
    /// Vectors that are never accepted (the samples' own scores).
    banned: Vec<f64>,
    /// Rows whose pages (scores, Y, winners) were brought in ahead of their stores (`pages`).
    populated: usize,
}

/// Rows whose pages the set brings in at once, ahead of its stores (1.3 MB of scores at 20
/// dimensions): a dozen calls for 100,000 rows, and not far ahead of the stores.
const PAGES_AHEAD: usize = 8192;

impl Accepted {
    pub fn new(dims: usize) -> Accepted {
        Accepted::with_capacity(dims, 0)
    }
    /// Room for `n` individuals (and a few banned vectors) up front: no copying as the set
    /// grows, no rehashing.
    pub fn with_capacity(dims: usize, n: usize) -> Accepted {
        Accepted {
            dims,
            scores: Vec::with_capacity(n * dims),
            y: Vec::with_capacity(n),
            sample: Vec::with_capacity(n),
            seen: Table::with_capacity(n + 128),
            banned: vec![],
            populated: 0,
        }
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
    /// The sample whose rule won individual i's Y (`None` where Y is 0).
    pub fn sample(&self, i: usize) -> Option<usize> {
        unwinner(self.sample[i])
    }
    /// The winning sample of each individual in turn (see `sample`).
    pub fn samples(&self) -> impl ExactSizeIterator<Item = Option<usize>> + '_ {
        self.sample.iter().map(|&s| unwinner(s))
    }
    /// Marks the samples' own score vectors as not to be accepted.
    pub fn ban(&mut self, x: &[f64]) {
        self.ban_keyed(x, key(x));
    }

    /// `ban` with `x`'s key given (tests choose keys that collide).
    fn ban_keyed(&mut self, x: &[f64], k: u64) {
        let b = self.banned.len() / self.dims;
        if let Err((slot, k)) = self.find(x, k) {
            self.banned.extend_from_slice(x);
            self.seen.fill(slot, k, (MAX_TARGET + b) as u32);
        }
    }

    /// Adds `x` if it is new; returns whether it was added. One probe of the key table (which
    /// also holds the banned vectors).
    pub fn insert(&mut self, x: &[f64], e: Evaluation) -> bool {
        self.insert_keyed(x, key(x), e)
    }

    /// `insert` with `x`'s key already computed (by a sampler's chunk, on its own thread).
    pub(crate) fn insert_keyed(&mut self, x: &[f64], k: u64, e: Evaluation) -> bool {
        match self.find(x, k) {
            Ok(_) => false,
            Err((slot, k)) => {
                let row = self.len() as u32;
                self.seen.fill(slot, k, row);
                self.push(x, e);
                true
            }
        }
    }

    /// Makes room in the key table for `n` more rows, so that a batch of up to `n` can be
    /// probed (`vacancy`) and committed without the table being rebuilt between.
    pub(crate) fn reserve(&mut self, n: usize) {
        if !self.seen.has_room(n) {
            self.rebuild(n);
        }
        self.pages_ahead(n);
    }

    /// Brings in the pages the next `n` rows will be stored to, `PAGES_AHEAD` rows at a time,
    /// and the key table's on the first call: in a process's first run they are fresh, and
    /// one call for many pages costs about half what faulting them one by one does (`pages`).
    /// Only a speed-up: rows past the reserved capacity fault as before.
    pub(crate) fn pages_ahead(&mut self, n: usize) {
        let want = self.len() + n;
        if want <= self.populated {
            return;
        }
        if self.populated == 0 {
            self.seen.populate();
        }
        let (from, to, dims) = (self.populated, want.max(self.populated + PAGES_AHEAD), self.dims);
        pages::populate(&self.scores, from * dims, to * dims);
        pages::populate(&self.y, from, to);
        pages::populate(&self.sample, from, to);
        self.populated = to;
    }

    /// The pages still to be brought in for the set's reserved rows, for another thread to
    /// populate while the set fills (with more than one thread: the second core is idle most
    /// of a GA run). The merging thread's own `pages_ahead` then finds them present. The
    /// addresses stay the set's while it fills: its buffers hold the target from the start.
    pub(crate) fn pages_beside(&self) -> Ranges {
        let (from, dims) = (self.populated.max(self.len()), self.dims);
        let mut r = Ranges::default();
        r.add(&self.scores, from * dims, self.scores.capacity());
        r.add(&self.y, from, self.y.capacity());
        r.add(&self.sample, from, self.sample.capacity());
        r
    }

    /// Where the set's buffers lie: `pages_beside`'s ranges stay valid only while this is
    /// unchanged (checked after each GA step in debug builds).
    pub(crate) fn buffers(&self) -> [usize; 3] {
        [self.scores.as_ptr() as usize, self.y.as_ptr() as usize, self.sample.as_ptr() as usize]
    }

    /// The vacant slot of the key table where `x` (key `k`) would go, or `None` when the set
    /// (or the banned vectors) holds it. Read-only, so a batch's chunks can all probe at once;
    /// the batch must have been `reserve`d.
    pub(crate) fn vacancy(&self, x: &[f64], k: u64) -> Option<usize> {
        match self.probe(x, k) {
            Probe::Found(_) => None,
            Probe::Vacant(slot) => Some(slot),
        }
    }

    /// Stages a batch of up to `n` new rows in `staged` and takes it in: `merge` gets the set,
    /// read-only, for the batch's candidates to be probed against (`vacancy`), and the batch,
    /// which writes each row it stages straight into the room after the set's rows; when
    /// `merge` returns, the set's length moves over them and their keys are recorded. The set
    /// must have room in its key table for them (`reserve`).
    pub(crate) fn stage<R>(
        &mut self,
        staged: &mut Staged,
        n: usize,
        merge: impl FnOnce(&Accepted, &mut Batch<'_>) -> R,
    ) -> R {
        let dims = self.dims;
        // The room is sized, and the length moved, in the set's dims; the batch writes rows of
        // its own: they must agree, or `set_len` would cover elements never written.
        assert_eq!(staged.dims(), dims, "a batch of rows of another length than the set's");
        debug_assert!(self.seen.has_room(n), "stage: the key table was not reserved for {n}");
        // Within the capacity the set reserved for its target this moves nothing.
        self.scores.reserve(n * dims);
        staged.clear(n);
        let room: *mut [MaybeUninit<f64>] = &mut self.scores.spare_capacity_mut()[..n * dims];
        // SAFETY: `room` is the scores' capacity past their length, which no shared borrow of
        // the set reaches (the set reads only its rows below its length, and `pages_beside`
        // only the capacity's addresses), and which stays where it is while `merge` runs: the
        // set is then only borrowed shared, so it can neither grow (move its buffer) nor
        // store rows. `room` is not used after `merge` returns (only the batch's length and
        // bookkeeping are read below).
        let mut batch = Batch { staged, room: unsafe { &mut *room } };
        let out = merge(self, &mut batch);
        // The batch's slots were probed in this table, which `merge` (given the set shared)
        // could neither change nor rebuild: they still point where they did.
        let (first, rows) = (self.len(), batch.len());
        // SAFETY: the batch's `rows` rows were written, in order, into the room right after the
        // scores' length (`Batch::offer` writes a row before its length counts it), and the
        // set has not changed since: those elements are initialised.
        let Batch { staged, .. } = batch;
        unsafe { self.scores.set_len((first + rows) * dims) };
        let staged = &*staged;
        self.y.extend_from_slice(&staged.y);
        self.sample.extend_from_slice(&staged.sample);
        for (i, &(k, slot)) in staged.places.iter().enumerate() {
            self.seen.fill_from(slot, k, (first + i) as u32);
        }
        out
    }

    /// Brings the key table's slots for `keys` into the cache (see `Table::warm`).
    pub(crate) fn warm(&self, keys: &[u64]) {
        self.seen.warm(keys.iter().copied());
    }

    /// The row holding `x` (banned rows from MAX_TARGET), or the vacant slot of its key, and
    /// the key.
    fn find(&mut self, x: &[f64], k: u64) -> std::result::Result<u32, (usize, u64)> {
        if self.seen.full() {
            self.rebuild(1);
        }
        match self.probe(x, k) {
            Probe::Found(row) => Ok(row),
            Probe::Vacant(slot) => Err((slot, k)),
        }
    }

    /// Probes the key table for `x` (key `k`), confirming a tag match against the rows.
    fn probe(&self, x: &[f64], k: u64) -> Probe {
        let (dims, scores, banned) = (self.dims, &self.scores, &self.banned);
        let same = |row: u32| {
            let (rows, r) = match (row as usize).checked_sub(MAX_TARGET) {
                Some(b) => (banned, b),
                None => (scores, row as usize),
            };
            same_bits(&rows[r * dims..(r + 1) * dims], x)
        };
        self.seen.probe(k, same)
    }

    /// The key table again with twice the room (at least `n` more), from the rows themselves.
    fn rebuild(&mut self, n: usize) {
        let dims = self.dims.max(1);
        let (accepted, banned) = (self.scores.chunks_exact(dims), self.banned.chunks_exact(dims));
        let rows = accepted.len() + banned.len();
        let mut seen = Table::with_capacity((2 * rows).max(rows + n) + 128);
        let ids = (0..accepted.len()).chain(MAX_TARGET..MAX_TARGET + banned.len());
        for (x, id) in accepted.chain(banned).zip(ids) {
            seen.add(key(x), id as u32);
        }
        self.seen = seen;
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
        self.sample.push(winner(e.sample));
    }
}

/// Fisher-Yates with u32 draws (the same on every target).
pub(crate) fn shuffle(rng: &mut impl Rng, v: &mut [usize]) {
    for i in (1..v.len()).rev() {
        v.swap(i, index(rng, i + 1));
    }
}

#[cfg(test)]
mod tests {
    /// The key as first written, dimension by dimension: the set's key table, and so the
    /// order in which probes meet rows, must not move.
    fn key_one_by_one(x: &[f64]) -> u64 {
        const MUL: u64 = 0xFF51_AFD7_ED55_8CCD;
        let mut h = [
            0x9E37_79B9_7F4A_7C15u64,
            0xC2B2_AE3D_27D4_EB4F,
            0x1656_67B1_9E37_79F9,
            0x27D4_EB2F_1656_67C5,
        ];
        for (i, v) in x.iter().enumerate() {
            let l = &mut h[i % 4];
            *l = (*l ^ v.to_bits()).wrapping_mul(MUL).rotate_left(29);
        }
        let mut k = x.len() as u64;
        for l in h {
            k = (k ^ l).wrapping_mul(MUL).rotate_left(29);
        }
        k ^ (k >> 32)
    }

    #[test]
    fn the_key_is_the_one_by_one_key_for_every_length() {
        let x: Vec<f64> = (0..67).map(|i| (i as f64 * 0.37).sin() * 1e3).collect();
        for n in 0..=x.len() {
            assert_eq!(super::key(&x[..n]), key_one_by_one(&x[..n]), "{n} dimensions");
        }
    }
}
