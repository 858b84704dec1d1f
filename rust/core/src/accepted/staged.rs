//! A batch of new individuals for the accepted set (a GA generation), so that the set's
//! duplicate check can run on the chunks' threads: while a batch is merged the set does not
//! change, each chunk probes the set's key table for its own candidates (`Accepted::vacancy`,
//! read-only, in parallel), and the merge, in candidate order, only checks each candidate
//! against the batch's earlier ones (a small table that stays in cache) before
//! `Accepted::commit` appends the batch at once. The first of two equal candidates in order
//! wins, as when they were inserted one by one: the same set, any threads.

use super::table::{Probe, Table};
use crate::fuzzy::Evaluation;

/// Rows staged for the accepted set, in the order they were offered.
#[derive(Debug)]
pub(crate) struct Staged {
    dims: usize,
    /// Staged rows, `dims` each (score units): the GA's next population starts as them.
    pub rows: Vec<f64>,
    pub(super) y: Vec<f64>,
    pub(super) sample: Vec<Option<usize>>,
    /// Each row's key and the vacant slot of the set's table its probe ended at.
    pub(super) places: Vec<(u64, usize)>,
    /// This batch's rows by key (row numbers into `rows`), for repeats within the batch.
    seen: Table,
    /// The set's length and key-table size when the batch was started: `places` are slots of
    /// that table, valid only while the set has not changed.
    pub(super) basis: (usize, usize),
}

impl Staged {
    /// An empty batch of rows of `dims`, with room to check `n` of them for repeats (the rows'
    /// buffer is not reserved: the GA hands it a spare population buffer).
    pub fn new(dims: usize, n: usize) -> Staged {
        Staged {
            dims,
            rows: Vec::new(),
            y: Vec::with_capacity(n),
            sample: Vec::with_capacity(n),
            places: Vec::with_capacity(n),
            seen: Table::with_capacity(n),
            basis: (0, 0),
        }
    }

    /// Empties the batch (keeping its buffers), for up to `n` rows to be committed to `set`,
    /// which must already have room for them (`Accepted::reserve`).
    pub fn clear(&mut self, n: usize, set: &super::Accepted) {
        self.basis = set.basis();
        self.rows.clear();
        self.y.clear();
        self.sample.clear();
        self.places.clear();
        self.seen.clear(n);
    }

    pub fn len(&self) -> usize {
        self.y.len()
    }

    /// Stages `x` (key `k`, not in the set: its probe ended at the set's vacant `slot`) unless
    /// an earlier row of the batch equals it; returns whether it was staged.
    pub fn offer(&mut self, x: &[f64], k: u64, slot: usize, e: Evaluation) -> bool {
        let (dims, rows) = (self.dims, &self.rows);
        let same = |r: u32| super::same_bits(&rows[r as usize * dims..(r as usize + 1) * dims], x);
        match self.seen.probe(k, same) {
            Probe::Found(_) => false,
            Probe::Vacant(s) => {
                // The batch was sized for every candidate (`clear`): it never passes half full.
                debug_assert!(!self.seen.full());
                self.seen.fill(s, k, self.len() as u32);
                self.rows.extend_from_slice(x);
                self.y.push(e.y);
                self.sample.push(e.sample);
                self.places.push((k, slot));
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
            staged.clear(n, &set);
            for i in 0..n {
                let (x, e) = candidate(i, salt);
                let k = last_slot(&x);
                if let Some(slot) = set.vacancy(&x, k) {
                    staged.offer(&x, k, slot, e);
                }
                one_by_one.insert_keyed(&x, k, e);
            }
            set.commit(&staged);
            assert_eq!(set.scores(), one_by_one.scores(), "batch {salt}");
            assert_eq!(set.y(), one_by_one.y(), "batch {salt}");
            assert_eq!(set.samples(), one_by_one.samples(), "batch {salt}");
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
        staged.clear(rows.len(), &fresh);
        let slot = fresh.vacancy(&rows[0], 7).unwrap();
        let offered: Vec<bool> = rows.iter().map(|x| staged.offer(x, 7, slot, e)).collect();
        assert_eq!(offered, [true, true, true, false, false]);
    }

    #[test]
    #[cfg(debug_assertions)]
    #[should_panic(expected = "the set changed while a batch was staged")]
    fn a_batch_is_not_committed_to_a_set_changed_since_it_was_started() {
        let mut set = Accepted::with_capacity(2, 0);
        let mut staged = Staged::new(2, 4);
        set.reserve(1);
        staged.clear(1, &set);
        let (x, e) = candidate(0, 0);
        let slot = set.vacancy(&x, key(&x)).unwrap();
        staged.offer(&x, key(&x), slot, e);
        set.insert(&[5.0, 5.0], e);
        set.commit(&staged);
    }
}
