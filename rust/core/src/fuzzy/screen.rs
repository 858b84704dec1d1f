//! The wide native kernels: every sample's distance in f32 (16 lanes a vector, no branch), then
//! the exact f64 distance of only the few samples that f32 cannot tell apart from the nearest.
//!
//! Exactness: with N = max_i |u_i| + max_ij |c_ij|, each f32 difference is within 2.01 N 2^-24
//! of the exact one (two roundings to f32 and one of the subtraction), and abs and max keep the
//! bound, so |D32_j - d_j| <= E with E = 4 N 2^-24 (and an absolute floor for subnormals). The
//! true winner j* then has D32_j* <= min_k D32_k + 2E and D32_j* <= limit + E; every sample
//! passing both is re-measured exactly and offered, so the answer is the exact one (ties to the
//! lowest j). For the box count, every d_j <= limit has D32_j <= limit + E, so none is missed.
//! Scores too large for f32 (N >= 1e6), and rule bases over 128 samples, take the tiled kernel.

use super::kernel::{Found, Goal};
use super::Rules;

/// Samples per f32 block: one 512-bit vector.
pub(super) const WIDE: usize = 16;
/// Blocks held in registers (128 samples) and dimensions; larger rule bases take the tiled kernel.
const MAX_BLOCKS: usize = 8;
const MAX_DIMS: usize = 64;
/// Centre of the padding lanes (f32): never within reach.
pub(super) const PAD32: f32 = 1e30;

/// The f32 copy of the normalised centres: blocks of WIDE samples in sample order (lane l of
/// block b is sample b WIDE + l), `dims` rows of WIDE each (index (b dims + i) WIDE + l).
#[derive(Debug, Clone)]
pub(super) struct Narrow {
    pub centres: Vec<f32>,
    /// max_ij |c_ij| over the real samples.
    pub max_abs: f64,
}

impl Narrow {
    pub fn new(tiles_f64: impl Fn(usize, usize) -> f64, m: usize, dims: usize) -> Narrow {
        let blocks = m.div_ceil(WIDE);
        let mut centres = vec![PAD32; blocks * dims * WIDE];
        let mut max_abs = 0.0f64;
        for j in 0..m {
            for i in 0..dims {
                let c = tiles_f64(j, i);
                max_abs = max_abs.max(c.abs());
                centres[((j / WIDE) * dims + i) * WIDE + j % WIDE] = c as f32;
            }
        }
        Narrow { centres, max_abs }
    }
}

/// Sixteen f32 lanes; implementations only run where the CPU has their instructions.
pub(super) trait Wide: Copy {
    unsafe fn zero() -> Self;
    /// max(self, |u - c|) lane by lane.
    unsafe fn sub_abs_max(self, c: *const f32, u: f32) -> Self;
    /// Bit l set when lane l <= `bound`.
    unsafe fn le_mask(self, bound: f32) -> u32;
    unsafe fn min_lane(self) -> f32;
    unsafe fn min(self, other: Self) -> Self;
}

impl Rules {
    /// # Safety
    /// The CPU must have the instructions `W` uses.
    #[inline(always)]
    pub(super) unsafe fn search_screened<W: Wide>(
        &self,
        u: &[f64],
        limit: f64,
        goal: Goal,
    ) -> Found {
        let nw = &self.narrow;
        let dims = self.dims;
        let blocks = self.m.div_ceil(WIDE);
        let mut mu = 0.0f64;
        let mut u32s = [0.0f32; MAX_DIMS];
        for (v, &ui) in u32s.iter_mut().zip(u) {
            let a = ui.abs();
            mu = if a > mu { a } else { mu };
            *v = ui as f32;
        }
        // `mu` is never NaN (the vector was checked); 1e6 keeps the f32 error bound small.
        if blocks > MAX_BLOCKS || dims > MAX_DIMS || mu >= 1e6 {
            return self.search_tiled::<super::lanes::Portable>(u, &[], limit, goal);
        }
        let e = 4.0 * (mu + nw.max_abs) * f64::powi(2.0, -24) + 1e-30;
        // The block count as a constant, so that the per-block accumulators live in registers.
        match blocks {
            1 => self.screen::<W, 1>(u, &u32s, e, limit, goal),
            2 => self.screen::<W, 2>(u, &u32s, e, limit, goal),
            3 => self.screen::<W, 3>(u, &u32s, e, limit, goal),
            4 => self.screen::<W, 4>(u, &u32s, e, limit, goal),
            5 => self.screen::<W, 5>(u, &u32s, e, limit, goal),
            6 => self.screen::<W, 6>(u, &u32s, e, limit, goal),
            7 => self.screen::<W, 7>(u, &u32s, e, limit, goal),
            _ => self.screen::<W, 8>(u, &u32s, e, limit, goal),
        }
    }

    #[inline(always)]
    unsafe fn screen<W: Wide, const B: usize>(
        &self,
        u: &[f64],
        u32s: &[f32; MAX_DIMS],
        e: f64,
        limit: f64,
        goal: Goal,
    ) -> Found {
        let dims = self.dims;
        // Dimension-major: one broadcast per dimension feeds every block's independent chain.
        let mut d = [W::zero(); B];
        let centres = self.narrow.centres.as_ptr();
        for (i, &ui) in u32s[..dims].iter().enumerate() {
            for (b, db) in d.iter_mut().enumerate() {
                *db = db.sub_abs_max(centres.add((b * dims + i) * WIDE), ui);
            }
        }
        let bound = match goal {
            Goal::Nearest => {
                let min32 = d[1..].iter().fold(d[0], |a, &b| a.min(b)).min_lane();
                (min32 as f64 + 2.0 * e).min(limit + e)
            }
            Goal::Count => limit + e,
        };
        // Rounded up to f32, so that no lane within the bound compares false.
        let bound32 = next_up_f32(bound);
        let mut f = Found { d: limit, j: usize::MAX, count: 0 };
        for (b, db) in d.iter().enumerate() {
            let mut mask = db.le_mask(bound32);
            while mask != 0 {
                let j = b * WIDE + mask.trailing_zeros() as usize;
                mask &= mask - 1;
                if j >= self.m {
                    break;
                }
                let dj = self.distance(u, self.rank[j]);
                if dj <= limit {
                    f.count += 1;
                    f.offer(dj, j);
                }
            }
        }
        if goal == Goal::Nearest {
            f.count = 0;
        }
        f
    }
}

/// The smallest f32 >= x (x finite or infinite, not NaN).
fn next_up_f32(x: f64) -> f32 {
    let y = x as f32;
    if (y as f64) >= x {
        y
    } else {
        f32::from_bits(if y >= 0.0 { y.to_bits() + 1 } else { y.to_bits() - 1 })
    }
}

#[cfg(target_arch = "x86_64")]
pub(super) use x86::{Wide256, Wide512};

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Wide;
    use std::arch::x86_64::*;

    #[derive(Clone, Copy)]
    pub struct Wide512(__m512);

    impl Wide for Wide512 {
        #[inline(always)]
        unsafe fn zero() -> Self {
            Wide512(_mm512_setzero_ps())
        }
        #[inline(always)]
        unsafe fn sub_abs_max(self, c: *const f32, u: f32) -> Self {
            let v = _mm512_abs_ps(_mm512_sub_ps(_mm512_set1_ps(u), _mm512_loadu_ps(c)));
            Wide512(_mm512_max_ps(v, self.0))
        }
        #[inline(always)]
        unsafe fn le_mask(self, bound: f32) -> u32 {
            _mm512_cmp_ps_mask::<_CMP_LE_OQ>(self.0, _mm512_set1_ps(bound)) as u32
        }
        #[inline(always)]
        unsafe fn min_lane(self) -> f32 {
            _mm512_reduce_min_ps(self.0)
        }
        #[inline(always)]
        unsafe fn min(self, other: Self) -> Self {
            Wide512(_mm512_min_ps(self.0, other.0))
        }
    }

    #[derive(Clone, Copy)]
    pub struct Wide256(__m256, __m256);

    impl Wide for Wide256 {
        #[inline(always)]
        unsafe fn zero() -> Self {
            Wide256(_mm256_setzero_ps(), _mm256_setzero_ps())
        }
        #[inline(always)]
        unsafe fn sub_abs_max(self, c: *const f32, u: f32) -> Self {
            let (u, sign) = (_mm256_set1_ps(u), _mm256_set1_ps(-0.0));
            let v0 = _mm256_andnot_ps(sign, _mm256_sub_ps(u, _mm256_loadu_ps(c)));
            let v1 = _mm256_andnot_ps(sign, _mm256_sub_ps(u, _mm256_loadu_ps(c.add(8))));
            Wide256(_mm256_max_ps(v0, self.0), _mm256_max_ps(v1, self.1))
        }
        #[inline(always)]
        unsafe fn le_mask(self, bound: f32) -> u32 {
            let b = _mm256_set1_ps(bound);
            let m0 = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LE_OQ>(self.0, b)) as u32;
            let m1 = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LE_OQ>(self.1, b)) as u32;
            m0 | (m1 << 8)
        }
        #[inline(always)]
        unsafe fn min_lane(self) -> f32 {
            let m = _mm256_min_ps(self.0, self.1);
            let m = _mm_min_ps(_mm256_castps256_ps128(m), _mm256_extractf128_ps::<1>(m));
            let m = _mm_min_ps(m, _mm_movehl_ps(m, m));
            let m = _mm_min_ss(m, _mm_shuffle_ps::<1>(m, m));
            _mm_cvtss_f32(m)
        }
        #[inline(always)]
        unsafe fn min(self, other: Self) -> Self {
            Wide256(_mm256_min_ps(self.0, other.0), _mm256_min_ps(self.1, other.1))
        }
    }
}
