//! The screening kernels (AVX-512BW and AVX2 natively, simd128 in WebAssembly): every sample's
//! distance on a quantised grid, 32 samples a block (i16 in AVX-512, 8-bit in AVX2 and simd128:
//! `fuzzy/wide.rs` says why), no branch; then the exact f64 distance of only the samples
//! the grid cannot tell from the nearest (about 1.0 a GA evaluation on the i16 grid, 1.5 on
//! the 8-bit one).
//!
//! Why a grid: a distance is a maximum of absolute differences, which integers compute
//! exactly, and narrow integers hold more lanes than f32 (one AVX-512 register holds 32 i16
//! samples, so the 87 samples are 3 blocks of one subtract, one abs and one max per dimension;
//! in simd128, 6 vectors of 16 8-bit lanes). Early exit was tried and measured: with the
//! parents' winners as the bound, a quarter of the lanes still survive 4 dimensions and the
//! branches cost more than the dimensions they skip.
//!
//! Exactness: normalised values x within the grid's reach R are stored as q(x) = round(x S),
//! S = G / R (G the grid's largest value: 16383 for i16, 127 for 8-bit), so
//! |q(x) - x S| <= 1/2 (plus S R 2^-53 for the product's rounding) and the grid distance
//! Q_j = max_i |q(u_i) - q(c_ij)| has |Q_j - S d_j| <= E = 1.01 (an 8-bit
//! difference past 127 saturates, which only under-reads distances far beyond every limit).
//! Hence a sample with Q_j > S limit + E lies beyond the limit, and a sample with
//! Q_j > min_k Q_k + 2E lies farther than the sample reaching min_k Q_k. The 8-bit grid's
//! coarse steps (1/34 of a membership width here) leave several samples within 2E of the
//! smallest, so there the evaluation measures the first sample k reaching min Q exactly first,
//! and a sample with Q_j > S min(d_k, limit) + E lies farther than k or beyond the limit (the
//! box count keeps min Q + 2E: a direct proposal has fewer samples near it). Every sample
//! passing is re-measured exactly and offered, so the answer is the exact one (ties to the
//! lowest j). For the box count, every d_j <= limit has Q_j <= S limit + E, so none is missed,
//! and a sample with Q_j <= S limit - E - 1 has d_j < limit, so it is counted without being
//! re-measured unless it could be the nearest. A point with a value beyond R (outside every
//! support) takes the tiled kernel, as do rule bases over 128 samples or 64 dimensions.

use super::kernel::{Found, Goal};
use super::wide::{quantise, Cell, Dist, Wide, WIDE};
use super::{Rules, LANES};

/// Blocks held in registers (128 samples) and dimensions; larger rule bases take the tiled kernel.
const MAX_BLOCKS: usize = 128 / WIDE;
const MAX_DIMS: usize = 64;
// The block dispatch in `search_screened` has arms for 1 to 4 blocks, the masks hold a bit per
// lane of every block in a u128, and a block's own masks (`le_mask`, `eq_mask`) are u64.
const _: () = assert!(MAX_BLOCKS <= 4 && MAX_BLOCKS * WIDE <= 128 && WIDE <= 64);
/// The bound E on |Q_j - S d_j| (grid units): 1 and a margin for the products' rounding.
const E: f64 = 1.01;

/// The centres again for the screen, in the tiles' sorted order (row r is sample `order[r]`):
/// on each grid the kernels use (`fine`, i16, for AVX-512; `coarse`, 8-bit, for AVX2 and
/// simd128), and `rows` in f64 row by row, `dims` values each, for the exact recheck.
#[derive(Debug, Clone)]
pub(super) struct Narrow {
    #[cfg(target_arch = "x86_64")]
    pub(super) fine: Grid<i16, i16>,
    pub(super) coarse: Grid<i8, u8>,
    rows: Vec<f64>,
    dims: usize,
    /// The grids' reach R (normalised units).
    reach: f64,
}

/// One grid of the centres: `cells` in blocks of WIDE rows (index (b dims + i) WIDE + l for row
/// b WIDE + l), `start` the running distances' first value per block (0 for a sample's lane,
/// the largest `Dist` for padding: above every real grid distance and every bound, at most
/// G + 1, so padding lanes are never the least and never pass), `scale` S = G / R.
#[derive(Debug, Clone)]
pub(super) struct Grid<C, D> {
    cells: Vec<C>,
    start: Vec<D>,
    scale: f64,
}

impl<C: Cell, D: Dist> Grid<C, D> {
    /// The grid of largest value `g` of the centres `rows` (m rows of `dims`) within `reach`.
    fn new(rows: &[f64], m: usize, dims: usize, reach: f64, g: f64) -> Grid<C, D> {
        let blocks = m.div_ceil(WIDE);
        let scale = g / reach;
        let mut cells = vec![C::default(); blocks * dims * WIDE];
        let start = (0..blocks * WIDE).map(|r| if r < m { D::default() } else { D::MAX }).collect();
        for r in 0..m {
            for i in 0..dims {
                cells[((r / WIDE) * dims + i) * WIDE + r % WIDE] =
                    quantise(rows[r * dims + i], scale);
            }
        }
        Grid { cells, start, scale }
    }

    /// The grid bound of an exact distance `d` (at most the limit, about 1): floor(S d + E).
    #[inline(always)]
    fn bound(&self, d: f64) -> D {
        D::of((self.scale * d + E).floor())
    }

    /// The largest grid distance that proves d_j <= `d`: floor(S d - E) less one step for the
    /// rounding of S d itself (`None` when none does).
    #[inline(always)]
    fn sure(&self, d: f64) -> Option<D> {
        let s = (self.scale * d - E).floor() - 1.0;
        (s >= 0.0).then_some(D::of(s))
    }
}

impl Narrow {
    /// From `centre(r, i)`, the normalised centre of sorted row r in dimension i.
    pub fn new(centre: impl Fn(usize, usize) -> f64, m: usize, dims: usize) -> Narrow {
        let mut rows = vec![0.0; m * dims];
        let mut max_abs = 0.0f64;
        for r in 0..m {
            for i in 0..dims {
                rows[r * dims + i] = centre(r, i);
                max_abs = max_abs.max(centre(r, i).abs());
            }
        }
        // Every support (centre +- 1) lies inside the reach: a point beyond it is outside them
        // all. Any wider and the steps are coarser.
        let reach = max_abs + 1.0;
        Narrow {
            #[cfg(target_arch = "x86_64")]
            fine: Grid::new(&rows, m, dims, reach, 16383.0),
            coarse: Grid::new(&rows, m, dims, reach, 127.0),
            rows,
            dims,
            reach,
        }
    }

    /// The exact Chebyshev distance from `u` (`dims` values) to sorted row `r`: LANES running
    /// maxima (which the compiler keeps in vectors), the last dims % LANES values into the
    /// first lanes, then their maximum. Read from `u` itself: a padded copy of it cost a
    /// memory fill and copy a search, which WebAssembly engines run as calls.
    #[inline(always)]
    fn exact(&self, u: &[f64], r: usize) -> f64 {
        let row = &self.rows[r * self.dims..(r + 1) * self.dims];
        let mut m = [0.0f64; LANES];
        let (rows, us) = (row.chunks_exact(LANES), u.chunks_exact(LANES));
        // Written as the running maxima are, so that a NaN is dropped as the scalar kernel
        // drops it (a plain store would let it reach the final maximum).
        for (l, (c, v)) in rows.remainder().iter().zip(us.remainder()).enumerate() {
            let a = (v - c).abs();
            m[l] = if a > 0.0 { a } else { 0.0 };
        }
        for (c, v) in rows.zip(us) {
            for l in 0..LANES {
                let a = (v[l] - c[l]).abs();
                m[l] = if a > m[l] { a } else { m[l] };
            }
        }
        // A tree of maxima (which stays in vectors) rather than a chain through every lane.
        let max = |a: f64, b: f64| if b > a { b } else { a };
        let h: [f64; 4] = std::array::from_fn(|l| max(m[l], m[l + 4]));
        max(max(h[0], h[2]), max(h[1], h[3]))
    }
}

impl Rules {
    /// # Safety
    /// The CPU must have the instructions `W` uses.
    #[inline(always)]
    pub(super) unsafe fn search_screened<W: Wide>(
        &self,
        u: &[f64],
        hints: &[usize],
        limit: f64,
        goal: Goal,
    ) -> Found {
        let nw = &self.narrow;
        let dims = self.dims;
        let blocks = self.m.div_ceil(WIDE);
        if blocks > MAX_BLOCKS || dims > MAX_DIMS {
            return self.search_tiled::<super::lanes::Portable>(u, hints, limit, goal);
        }
        let mut uq = [W::Cell::default(); MAX_DIMS];
        if W::grid_point(u, W::grid(nw).scale, nw.reach, &mut uq[..dims]) {
            return self.search_tiled::<super::lanes::Portable>(u, hints, limit, goal);
        }
        // The hints are not needed: the whole screen finds the nearest's neighbourhood itself.
        let mut f = Found { d: limit, j: usize::MAX, count: 0 };
        // The block count as a constant, so that the per-block accumulators live in registers.
        let s = Screen::<W> { rules: self, u, uq: &uq, limit, goal };
        match blocks {
            1 => s.run::<1>(&mut f),
            2 => s.run::<2>(&mut f),
            3 => s.run::<3>(&mut f),
            _ => s.run::<4>(&mut f),
        }
        if goal == Goal::Nearest {
            f.count = 0;
        }
        f
    }
}

/// One screened search: the point in f64 and on the grid, and what is sought.
struct Screen<'a, W: Wide> {
    rules: &'a Rules,
    u: &'a [f64],
    uq: &'a [W::Cell; MAX_DIMS],
    limit: f64,
    goal: Goal,
}

impl<W: Wide> Screen<'_, W> {
    #[inline(always)]
    unsafe fn run<const B: usize>(&self, f: &mut Found) {
        let rules = self.rules;
        let nw = &rules.narrow;
        let g = W::grid(nw);
        let dims = rules.dims;
        let grid = g.cells.as_ptr();
        let mut d: [W; B] = std::array::from_fn(|b| W::load(g.start.as_ptr().add(b * WIDE)));
        for (i, &q) in self.uq[..dims].iter().enumerate() {
            for (b, db) in d.iter_mut().enumerate() {
                *db = db.sub_abs_max(grid.add((b * dims + i) * WIDE), q);
            }
        }
        let least = d[1..].iter().fold(d[0], |a, &b| a.min(b)).min_lane();
        let reach = g.bound(self.limit);
        // `near`: samples with a larger grid distance are farther than the nearest (or beyond
        // the limit); `taken`: the row already measured, if any. Masks hold bit b WIDE + l for
        // row b WIDE + l, taken without a branch per block (which block holds the nearest
        // varies from point to point).
        // The box count takes min Q + 2 even where the evaluation measures first: a direct
        // proposal leaves about 1.2 samples within it, and measuring k first only lengthens
        // the chain (about 1 ms less per 100,000 accepted individuals in WebAssembly without it).
        // The same rule now decides AVX2's box count, where it was not measured natively.
        let (near, taken) = if W::EXACT_FIRST && self.goal == Goal::Nearest {
            // The first row reaching the smallest grid distance (never a padding lane: those
            // start at the largest distance, above every real one), measured exactly: its
            // distance d_k bounds the nearest's, and f.d is then min(d_k, limit).
            let mut at = 0u128;
            for (b, db) in d.iter().enumerate() {
                at |= (db.eq_mask(least) as u128) << (b * WIDE);
            }
            let k = at.trailing_zeros() as usize;
            let dk = nw.exact(self.u, k);
            if dk <= self.limit {
                f.count += 1;
                f.offer(dk, rules.order[k]);
            }
            // k's bit is the lowest of `at` (no shift by a variable, which WebAssembly would
            // call a helper for).
            (g.bound(f.d), at & at.wrapping_neg())
        } else {
            // Q_j > min Q + 2E means Q_j >= min Q + 3 on the integer grid.
            (reach.min(least.plus2()), 0)
        };
        // Only the samples passing are re-measured. For the box count, every sample the grid
        // cannot place beyond the limit passes, and of those, the ones it places within the
        // limit for certain (Q_j <= S limit - E, one step of margin) are counted without
        // re-measuring unless they could be the nearest: in a direct proposal about 0.85 boxes
        // beside the nearest's hold the point. Their grid distances are read lane by lane,
        // which costs less than two more masks a block in simd128.
        let count = self.goal == Goal::Count;
        let bound = if count { reach } else { near };
        let mut mask = 0u128;
        let mut q = [[W::Dist::default(); WIDE]; B];
        for (b, db) in d.iter().enumerate() {
            mask |= (db.le_mask(bound) as u128) << (b * WIDE);
            if count {
                q[b] = db.to_array();
            }
        }
        mask &= !taken;
        let sure = g.sure(self.limit);
        while mask != 0 {
            let r = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let qr = q[r / WIDE][r % WIDE];
            if count && sure.is_some_and(|s| qr <= s) && qr > near {
                f.count += 1;
                continue;
            }
            let dj = nw.exact(self.u, r);
            if dj <= self.limit {
                f.count += 1;
                f.offer(dj, rules.order[r]);
            }
        }
    }
}
