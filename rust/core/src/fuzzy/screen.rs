//! The screening kernels (AVX-512BW and AVX2 natively, simd128 in WebAssembly): every sample's
//! distance on a quantised grid in i16, 32 samples a block, no branch; then the exact f64
//! distance of only the samples the grid cannot tell apart from the nearest (about 1.3 an
//! evaluation in a GA run).
//!
//! Why a grid: a distance is a maximum of absolute differences, which integers compute
//! exactly, and i16 holds twice the lanes of f32 (one AVX-512 register holds 32 samples, so
//! the 87 samples are 3 blocks of one subtract, one abs and one max per dimension). Early
//! exit was tried and measured: with the parents' winners as the bound, a quarter of the lanes
//! still survive 4 dimensions and the branches cost more than the dimensions they skip; and
//! with the whole screen done, measuring the hints first is wasted work.
//!
//! Exactness: normalised values x within the grid's reach R are stored as q(x) = round(x S),
//! S = 16383 / R, so |q(x) - x S| <= 1/2 (plus S R 2^-53 for the product's rounding) and the
//! grid distance Q_j = max_i |q(u_i) - q(c_ij)| has |Q_j - S d_j| <= E = 1.01. Hence a sample
//! with Q_j > S limit + E lies beyond the limit, and a sample with Q_j > min_k Q_k + 2E lies
//! farther than the sample reaching min_k Q_k. Every sample passing both is re-measured
//! exactly and offered, so the answer is the exact one (ties to the lowest j). For the box
//! count, every d_j <= limit has Q_j <= S limit + E, so none is missed, and a sample with
//! Q_j <= S limit - E - 1 has d_j < limit, so it is counted without being re-measured: only the
//! samples between the two (about none a point) and the nearest's neighbourhood are. A point with a value
//! beyond R (far outside every support) takes the tiled kernel, as do rule bases over 128
//! samples or 64 dimensions.

use super::kernel::{Found, Goal};
use super::wide::{Wide, WIDE};
use super::{Rules, LANES};

/// Blocks held in registers (128 samples) and dimensions; larger rule bases take the tiled kernel.
const MAX_BLOCKS: usize = 4;
const MAX_DIMS: usize = 64;
/// The grid's largest value: differences of two values in +-GRID fit in i16.
const GRID: f64 = 16383.0;
/// The bound E on |Q_j - S d_j| (grid units): 1 and a margin for the products' rounding.
const E: f64 = 1.01;
/// Centre of the padding lanes: farther than any bound from every point on the grid.
const PAD: i16 = i16::MIN;

/// The centres again for the screen, in the tiles' sorted order (row r is sample `order[r]`):
/// `grid` in blocks of WIDE rows (index (b dims + i) WIDE + l for row b WIDE + l), and `rows`
/// in f64 row by row, `stride` values each (dims rounded up to 8, padded with 0, which adds
/// nothing to a maximum of absolute values), for the exact recheck.
#[derive(Debug, Clone)]
pub(super) struct Narrow {
    grid: Vec<i16>,
    rows: Vec<f64>,
    stride: usize,
    /// The grid's reach R (normalised units) and scale S = GRID / R.
    reach: f64,
    scale: f64,
}

impl Narrow {
    /// From `centre(r, i)`, the normalised centre of sorted row r in dimension i.
    pub fn new(centre: impl Fn(usize, usize) -> f64, m: usize, dims: usize) -> Narrow {
        let blocks = m.div_ceil(WIDE);
        let stride = dims.div_ceil(LANES) * LANES;
        let mut rows = vec![0.0; m * stride];
        let mut max_abs = 0.0f64;
        for r in 0..m {
            for i in 0..dims {
                rows[r * stride + i] = centre(r, i);
                max_abs = max_abs.max(centre(r, i).abs());
            }
        }
        // Every support (centre +- 1) lies inside the reach, with room to spare.
        let reach = max_abs + 2.0;
        let scale = GRID / reach;
        let mut grid = vec![PAD; blocks * dims * WIDE];
        for r in 0..m {
            for i in 0..dims {
                grid[((r / WIDE) * dims + i) * WIDE + r % WIDE] =
                    quantise(rows[r * stride + i], scale);
            }
        }
        Narrow { grid, rows, stride, reach, scale }
    }

    /// The exact Chebyshev distance from `u` (padded with 0 to `stride`) to sorted row `r`:
    /// LANES running maxima (which the compiler keeps in vectors), then their maximum.
    #[inline(always)]
    fn exact(&self, u: &[f64; MAX_DIMS], r: usize) -> f64 {
        let row = &self.rows[r * self.stride..(r + 1) * self.stride];
        let mut m = [0.0f64; LANES];
        for (c, v) in row.chunks_exact(LANES).zip(u.chunks_exact(LANES)) {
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

    /// The grid bound of an exact distance `d`: floor(S d + E), capped to i16.
    #[inline(always)]
    fn bound(&self, d: f64) -> i32 {
        (self.scale * d + E).floor().min(i16::MAX as f64) as i32
    }

    /// The largest grid distance that proves d_j <= `d`: floor(S d - E) less one step for the
    /// rounding of S d itself (negative when none does).
    #[inline(always)]
    fn sure(&self, d: f64) -> i32 {
        ((self.scale * d - E).floor() - 1.0).clamp(-1.0, i16::MAX as f64 - 1.0) as i32
    }
}

/// x on the grid of scale `s` (|x s| <= GRID): x s rounded to the nearest integer, ties to
/// even, by adding 1.5 2^52 (which leaves the integer in the low mantissa bits); plain
/// arithmetic, unlike a saturating cast, so the compiler keeps it in vectors.
#[inline(always)]
fn quantise(x: f64, s: f64) -> i16 {
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    (x * s + SHIFT).to_bits() as i16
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
        let (mut u64s, mut uq) = ([0.0f64; MAX_DIMS], [0i16; MAX_DIMS]);
        // No branch per value, so that this stays in vectors.
        let mut outside = false;
        for ((&x, q), w) in u.iter().zip(uq.iter_mut()).zip(u64s.iter_mut()) {
            *w = x;
            *q = quantise(x, nw.scale);
            outside |= (x.abs() > nw.reach) | x.is_nan();
        }
        if outside {
            return self.search_tiled::<super::lanes::Portable>(u, hints, limit, goal);
        }
        // The hints are not needed: the whole screen finds the nearest's neighbourhood itself.
        let mut f = Found { d: limit, j: usize::MAX, count: 0 };
        // The block count as a constant, so that the per-block accumulators live in registers.
        let s = Screen { rules: self, u64s: &u64s, uq: &uq, limit, goal };
        match blocks {
            1 => s.run::<W, 1>(&mut f),
            2 => s.run::<W, 2>(&mut f),
            3 => s.run::<W, 3>(&mut f),
            _ => s.run::<W, 4>(&mut f),
        }
        if goal == Goal::Nearest {
            f.count = 0;
        }
        f
    }
}

/// One screened search: the point in f64 and on the grid, and what is sought.
struct Screen<'a> {
    rules: &'a Rules,
    u64s: &'a [f64; MAX_DIMS],
    uq: &'a [i16; MAX_DIMS],
    limit: f64,
    goal: Goal,
}

impl Screen<'_> {
    #[inline(always)]
    unsafe fn run<W: Wide, const B: usize>(&self, f: &mut Found) {
        let rules = self.rules;
        let nw = &rules.narrow;
        let dims = rules.dims;
        let grid = nw.grid.as_ptr();
        let mut d = [W::zero(); B];
        for (i, &q) in self.uq[..dims].iter().enumerate() {
            for (b, db) in d.iter_mut().enumerate() {
                *db = db.sub_abs_max(grid.add((b * dims + i) * WIDE), q);
            }
        }
        // Samples the grid cannot place beyond the limit, and those it cannot tell from the
        // nearest: only these are re-measured (and counted, for the box count).
        let reach = nw.bound(self.limit);
        let least = d[1..].iter().fold(d[0], |a, &b| a.min(b)).min_lane() as i32;
        // Q_j > min Q + 2E means Q_j >= min Q + 3 on the integer grid.
        let near = reach.min(least + 2) as i16;
        // For the box count, the samples the grid places within the limit for certain
        // (Q_j <= S limit - E, one step of margin) are counted without re-measuring unless
        // they could be the nearest: in a direct proposal about 0.85 boxes beside the
        // nearest's hold the point. Their grid distances are read lane by lane, which costs
        // less than two more masks a block in simd128.
        let count = self.goal == Goal::Count;
        let (sure, reach) = (nw.sure(self.limit) as i16, reach as i16);
        // Every block's passing lanes in one mask (bit b WIDE + l for row b WIDE + l), taken
        // without a branch per block: which block holds the nearest varies from point to
        // point, so a test per block was mispredicted; one loop over the usual one or two
        // set bits is not. Padding lanes never pass: their grid distance is at least
        // 2^15 - GRID, and every limit is at most 1 (S limit <= GRID / 2).
        let bound = if count { reach } else { near };
        let mut mask = 0u128;
        let mut q = [[0i16; WIDE]; B];
        for (b, db) in d.iter().enumerate() {
            mask |= (db.le_mask(bound) as u128) << (b * WIDE);
            if count {
                q[b] = db.to_array();
            }
        }
        while mask != 0 {
            let r = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            if r >= rules.m {
                break;
            }
            if count && q[r / WIDE][r % WIDE] <= sure && q[r / WIDE][r % WIDE] > near {
                f.count += 1;
                continue;
            }
            let dj = nw.exact(self.u64s, r);
            if dj <= self.limit {
                f.count += 1;
                f.offer(dj, rules.order[r]);
            }
        }
    }
}
