//! The accepted set's key table: which score vectors it already holds. A flat open-addressed
//! table probed linearly (in place of a general hash map, whose entry API and 16-byte buckets
//! cost about 60 ns an insert in the profile), split in two so that the probe stays in cache:
//! an 8-bit tag per slot (the table is at most half full: 2^18 tags, 256 KB, for 100,000
//! individuals), read on every probe, and the row number per slot, read only when a tag
//! matches (once in 255 slots of another vector passed) and written on an insert. The tags
//! were 16-bit (512 KB) until the sixth round: at about one slot passed a probe, the 8-bit
//! tags' extra row comparisons cost less than the cache a table twice the size took from the
//! rows (docs/figures-ga.md, "Sixth round").
//!
//! The slot comes from the key's high bits, the tag from its low bits (0: empty). A tag match
//! is confirmed by comparing the rows themselves, so distinct vectors that share a key are
//! both kept: correctness never rests on the key.

/// Where a probe ended: at the row holding the vector, or at the empty slot it would take.
pub(super) enum Probe {
    Found(u32),
    Vacant(usize),
}

#[derive(Debug, Clone)]
pub(super) struct Table {
    tags: Vec<u8>,
    rows: Vec<u32>,
    /// 64 - log2(slots): the key's high bits pick the slot.
    shift: u32,
    entries: usize,
}

impl Table {
    /// Room for `n` rows at most half full (at least 16 slots).
    pub fn with_capacity(n: usize) -> Table {
        let len = (2 * n).next_power_of_two().max(16);
        Table {
            tags: vec![0; len],
            rows: vec![0; len],
            shift: 64 - len.trailing_zeros(),
            entries: 0,
        }
    }

    /// Brings the table's pages in at once (see `accepted::pages`).
    pub fn populate(&self) {
        super::pages::populate(&self.tags, 0, self.tags.len());
        super::pages::populate(&self.rows, 0, self.rows.len());
    }

    /// Whether one more entry would pass half full (then rebuild with twice the capacity).
    pub fn full(&self) -> bool {
        !self.has_room(1)
    }

    /// Whether `n` more entries keep the table at most half full.
    pub fn has_room(&self, n: usize) -> bool {
        2 * (self.entries + n) <= self.tags.len()
    }

    /// Empties the table, keeping room for at least `n` rows.
    pub fn clear(&mut self, n: usize) {
        if (2 * n).next_power_of_two().max(16) > self.tags.len() {
            *self = Table::with_capacity(n);
        } else {
            self.tags.fill(0);
            self.entries = 0;
        }
    }

    /// Looks `key` up; `same(row)` tells whether the row of a matching tag holds the vector
    /// sought.
    #[inline]
    pub fn probe(&self, key: u64, same: impl Fn(u32) -> bool) -> Probe {
        let mask = self.tags.len() - 1;
        let tag = tag(key);
        let mut s = (key >> self.shift) as usize;
        loop {
            let t = self.tags[s];
            if t == 0 {
                return Probe::Vacant(s);
            }
            if t == tag && same(self.rows[s]) {
                return Probe::Found(self.rows[s]);
            }
            s = (s + 1) & mask;
        }
    }

    /// Reads the first tag and row slot each key probes, all at once, so that the cache misses
    /// overlap instead of each insert waiting on its own (the table is too large to stay cached
    /// while the set's rows stream out).
    pub fn warm(&self, keys: impl Iterator<Item = u64>) {
        let mut any = 0u32;
        for key in keys {
            let s = (key >> self.shift) as usize;
            // The row slot too: an insert writes it, and a write to a line not in the cache
            // holds up every store behind it.
            any |= u32::from(self.tags[s]) | self.rows[s];
        }
        std::hint::black_box(any);
    }

    /// Adds `row` with `key`, a row known to hold a vector not in the table.
    pub fn add(&mut self, key: u64, row: u32) {
        if let Probe::Vacant(slot) = self.probe(key, |_| false) {
            self.fill(slot, key, row);
        }
    }

    /// Puts `row` with `key` in the first empty slot from `slot` on, where `slot` is the empty
    /// slot a probe of `key` ended at before other rows were added (and `row`'s vector is known
    /// to be none of theirs). Every slot from the key's home to `slot` was full at probe time
    /// and nothing is ever removed, so they are full still: the first empty slot from `slot` on
    /// is the first from the home, the one a probe of `key` now ends at, and the key's cluster
    /// stays contiguous.
    #[inline]
    pub fn fill_from(&mut self, mut slot: usize, key: u64, row: u32) {
        let mask = self.tags.len() - 1;
        while self.tags[slot] != 0 {
            slot = (slot + 1) & mask;
        }
        self.fill(slot, key, row);
    }

    /// Puts `row` with `key` in the vacant slot a probe of `key` returned.
    #[inline]
    pub fn fill(&mut self, slot: usize, key: u64, row: u32) {
        self.tags[slot] = tag(key);
        self.rows[slot] = row;
        self.entries += 1;
    }
}

/// A key's tag: its low 8 bits, never 0 (the empty slot).
fn tag(key: u64) -> u8 {
    (key as u8).max(1)
}
