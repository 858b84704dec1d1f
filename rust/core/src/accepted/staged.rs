//! A batch of new individuals for the accepted set (a GA generation), so that the set's
//! duplicate check can run on the chunks' threads: while a batch is merged the set does not
//! change, each chunk probes the set's key table for its own candidates (`Accepted::vacancy`,
//! read-only, in parallel), and the merge, in candidate order, only checks each candidate
//! against the batch's earlier ones (a small table that stays in cache) before
//! `Accepted::stage` takes the batch in at once. The first of two equal candidates in order
//! wins, as when they were inserted one by one: the same set, any threads.
//!
//! A staged row is written once, straight into the room after the set's rows (`Batch`,
//! in `Accepted::stage`): committing only moves the set's length over it. Before, the
//! rows went to a buffer of their own and were copied into the set (16 MB in 100 copies over
//! a GA run of 100,000; with the top-ups, about half of the run's `memmove` time:
//! docs/figures-ga.md, "Sixth round").

use super::table::{Probe, Table};
use crate::fuzzy::Evaluation;
use std::mem::MaybeUninit;

/// A batch's bookkeeping, kept from one batch to the next for its buffers: each staged row's
/// evaluation, key and slot, in the order they were offered (the rows are in the set's room).
#[derive(Debug)]
pub(crate) struct Staged {
    dims: usize,
    pub(super) y: Vec<f64>,
    pub(super) sample: Vec<u32>,
    /// Each row's key and the vacant slot of the set's table its probe ended at.
    pub(super) places: Vec<(u64, usize)>,
    /// This batch's rows by key (row numbers into the batch), for repeats within the batch.
    seen: Table,
}

impl Staged {
    /// An empty batch of rows of `dims`, with room to check `n` of them for repeats.
    pub fn new(dims: usize, n: usize) -> Staged {
        Staged {
            dims,
            y: Vec::with_capacity(n),
            sample: Vec::with_capacity(n),
            places: Vec::with_capacity(n),
            seen: Table::with_capacity(n),
        }
    }

    /// Empties the batch (keeping its buffers), for up to `n` rows to be taken in by a set
    /// (see `Accepted::stage`).
    pub(super) fn clear(&mut self, n: usize) {
        self.y.clear();
        self.sample.clear();
        self.places.clear();
        self.seen.clear(n);
    }

    pub fn len(&self) -> usize {
        self.y.len()
    }

    /// Values in each row the batch stages.
    pub(super) fn dims(&self) -> usize {
        self.dims
    }
}

/// A batch being staged: its bookkeeping and the room after the set's rows where its rows are
/// written (`room[r * dims..]` holds row r for every r below the batch's length; the rest is
/// not yet written).
pub(crate) struct Batch<'a> {
    pub(super) staged: &'a mut Staged,
    pub(super) room: &'a mut [MaybeUninit<f64>],
}

impl Batch<'_> {
    pub fn len(&self) -> usize {
        self.staged.len()
    }

    /// Row `r` of the batch (written: `r` is below its length, which the slice checks).
    fn row(&self, r: usize) -> &[f64] {
        let dims = self.staged.dims;
        let written = &self.room[..self.len() * dims];
        let row = &written[r * dims..(r + 1) * dims];
        // SAFETY: a `Batch` is only made by `Accepted::stage`, right after `clear`, so every
        // element of the room below len x dims was written by `offer` (it writes a row before
        // the length counts it), and MaybeUninit<f64> has f64's layout.
        unsafe { &*(row as *const [MaybeUninit<f64>] as *const [f64]) }
    }

    /// Stages `x` (key `k`, not in the set: its probe ended at the set's vacant `slot`) unless
    /// an earlier row of the batch equals it; returns whether it was staged.
    ///
    /// # Panics
    /// When the batch is full (more rows than `Accepted::stage` was asked room for).
    pub fn offer(&mut self, x: &[f64], k: u64, slot: usize, e: Evaluation) -> bool {
        let same = |r: u32| super::same_bits(self.row(r as usize), x);
        match self.staged.seen.probe(k, same) {
            Probe::Found(_) => false,
            Probe::Vacant(s) => {
                let (r, dims) = (self.len(), self.staged.dims);
                super::copy_row(&mut self.room[r * dims..(r + 1) * dims], x);
                let staged = &mut *self.staged;
                // The batch was sized for every candidate (`clear`): it never passes half full.
                debug_assert!(!staged.seen.full());
                staged.seen.fill(s, k, r as u32);
                staged.y.push(e.y);
                staged.sample.push(super::winner(e.sample));
                staged.places.push((k, slot));
                true
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{key, table::Probe, Accepted};
    use super::Staged;
    use crate::fuzzy::Evaluation;

    /// A key whose high bits are all set: every vector's probe starts at the table's last slot,
    /// so each probe runs through one long cluster that wraps round to slot 0.
    fn last_slot(x: &[f64]) -> u64 {
        key(x) | 0xFFFF_0000_0000_0000
    }

    /// Candidate `i` of a batch: a point of a 3 x 3 grid, so repeats are frequent; Y tells
    /// which of two equal candidates was kept.
    fn candidate(i: usize, salt: usize) -> ([f64; 2], Evaluation) {
        let c = (i * 7 + salt * 5) % 11;
        let x = [(c % 3) as f64, (c / 3 % 3) as f64];
        (x, Evaluation { y: (salt * 100 + i) as f64 / 1000.0, sample: Some(i % 4) })
    }

    #[test]
    fn a_staged_batch_gives_the_set_one_by_one_inserts_give() {
        let mut set = Accepted::with_capacity(2, 0);
        set.ban_keyed(&[1.0, 1.0], last_slot(&[1.0, 1.0]));
        set.ban_keyed(&[2.0, 0.0], last_slot(&[2.0, 0.0]));
        let mut one_by_one = set.clone();
        let mut staged = Staged::new(2, 4);
        // Three batches: the first has repeats within itself and of the banned vectors, the
        // later ones of earlier batches too.
        for (salt, n) in [(0, 12), (1, 20), (2, 30)] {
            set.reserve(n);
            set.stage(&mut staged, n, |set, batch| {
                for i in 0..n {
                    let (x, e) = candidate(i, salt);
                    let k = last_slot(&x);
                    if let Some(slot) = set.vacancy(&x, k) {
                        batch.offer(&x, k, slot, e);
                    }
                    one_by_one.insert_keyed(&x, k, e);
                }
            });
            assert_eq!(set.scores(), one_by_one.scores(), "batch {salt}");
            assert_eq!(set.y(), one_by_one.y(), "batch {salt}");
            assert!(set.samples().eq(one_by_one.samples()), "batch {salt}");
            for i in 0..set.len() {
                let x = set.row(i);
                match set.probe(x, last_slot(x)) {
                    Probe::Found(row) => assert_eq!(row as usize, i, "batch {salt}"),
                    Probe::Vacant(_) => panic!("batch {salt}: row {i} is not in the table"),
                }
            }
        }
        // 9 grid points less the 2 banned: the grid is used up, and the table wrapped.
        assert_eq!(set.len(), 7);
    }

    #[test]
    fn rows_are_told_apart_bit_for_bit() {
        // The same key for every row, so each is compared with the earlier ones: 0 and -0 are
        // two rows (their keys differ, as the set's docs say), a NaN row equals itself.
        let e = Evaluation { y: 0.5, sample: Some(0) };
        let rows = [[0.0, 1.0], [-0.0, 1.0], [f64::NAN, 1.0], [f64::NAN, 1.0], [0.0, 1.0]];
        let mut set = Accepted::with_capacity(2, 0);
        let added: Vec<bool> = rows.iter().map(|x| set.insert_keyed(x, 7, e)).collect();
        assert_eq!(added, [true, true, true, false, false]);
        let mut fresh = Accepted::with_capacity(2, 0);
        fresh.reserve(rows.len());
        let mut staged = Staged::new(2, rows.len());
        let offered: Vec<bool> = fresh.stage(&mut staged, rows.len(), |set, batch| {
            let slot = set.vacancy(&rows[0], 7).unwrap();
            rows.iter().map(|x| batch.offer(x, 7, slot, e)).collect()
        });
        assert_eq!(offered, [true, true, true, false, false]);
        assert_eq!(fresh.len(), 3);
        assert_eq!(fresh.row(1)[0].to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn the_room_is_written_in_place_and_a_full_batch_is_refused() {
        // Rows of 1, 4 and 7 values (the copy's short, exact and overlapping cases), staged into
        // a set whose room is past rows it already holds.
        for dims in [1, 4, 7] {
            let row = |i: usize| (0..dims).map(|d| (i * 10 + d) as f64 - 0.5).collect::<Vec<_>>();
            let e = Evaluation { y: 0.5, sample: Some(1) };
            let mut set = Accepted::with_capacity(dims, 0);
            set.insert(&row(0), e);
            set.reserve(3);
            let mut staged = Staged::new(dims, 3);
            set.stage(&mut staged, 3, |set, batch| {
                for i in 1..4 {
                    let slot = set.vacancy(&row(i), key(&row(i))).unwrap();
                    assert!(batch.offer(&row(i), key(&row(i)), slot, e));
                }
            });
            assert_eq!(set.len(), 4);
            for i in 0..4 {
                assert_eq!(set.row(i), row(i), "{dims} dims, row {i}");
            }
            let full = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                set.reserve(1);
                set.stage(&mut staged, 1, |set, batch| {
                    for i in 4..6 {
                        let slot = set.vacancy(&row(i), key(&row(i))).unwrap();
                        batch.offer(&row(i), key(&row(i)), slot, e);
                    }
                })
            }));
            assert!(full.is_err(), "a second row past the batch's room was staged");
            assert_eq!(set.len(), 4, "a batch that panicked was taken in");
        }
    }
}
