//! One block row of the quantised screen (a dimension's quantised centres for WIDE = 32
//! samples) in each instruction set the screen runs on, each on its grid: AVX-512BW on the fine
//! grid (i16 lanes, one register); AVX2 and simd128 on the coarse grid (8-bit lanes, one AVX2
//! register or two simd128 vectors). Implementations only run where the CPU has their
//! instructions (the kernel dispatch checks), hence the unsafe methods.
//!
//! Why two grids: a simd128 vector holds 8 i16 lanes, so 87 samples took 12 vectors of 3
//! instructions a dimension, and 8-bit lanes halve that; AVX2 likewise takes 3 registers a
//! dimension instead of 6 (the direct sampler's medians 1.2, 1.1 and 1.0 ms less CPU natively for
//! 100,000 than the tree before, in three rounds; the GA level: docs/figures-ga.md, issue 12's
//! sixth round). On AVX-512, 2 blocks of 64 8-bit lanes measured no faster than the i16 grid's 3:
//! the coarser steps leave more samples to re-measure, and measuring one exactly first lengthens
//! the chain of dependent steps (the fourth round).
//!
//! Integer arithmetic is exact, so every implementation gives the same bits. The centres and
//! the point are signed (`Cell`, within +- the grid's largest value) and the running distances
//! `Dist`: |u - c| is the saturating signed difference's absolute value (for i8 read as
//! unsigned, since abs of -128 is 0x80, 128), exact up to the type's largest value and at least
//! that beyond, so a distance is only ever under-read past every bound the screen compares with.

use super::screen::{Grid, Narrow};

/// Lanes per block, in every instruction set and grid.
pub(super) const WIDE: usize = 32;

/// A value on a grid: a signed integer made from the low bits of `quantise`'s sum.
pub(super) trait Cell: Copy + Default {
    fn from_low_bits(b: u64) -> Self;
}

/// A running grid distance: non-negative, compared, bounded by its largest value.
pub(super) trait Dist: Copy + Default + Ord {
    /// The largest value: the start of a padding lane (above every real distance and bound).
    const MAX: Self;
    /// `v` (>= 0, floored) as a distance, saturating at MAX.
    fn of(v: f64) -> Self;
    /// self + 2, saturating.
    fn plus2(self) -> Self;
}

/// The cell and distance types of both grids: the same arithmetic on integers of two widths.
macro_rules! integers {
    ($($cell:ty),*; $($dist:ty),*) => {
        $(impl Cell for $cell {
            #[inline(always)]
            fn from_low_bits(b: u64) -> $cell {
                b as $cell
            }
        })*
        $(impl Dist for $dist {
            const MAX: $dist = <$dist>::MAX;
            #[inline(always)]
            fn of(v: f64) -> $dist {
                v as $dist
            }
            #[inline(always)]
            fn plus2(self) -> $dist {
                self.saturating_add(2)
            }
        })*
    };
}
integers!(i8, i16; u8, i16);

/// x on the grid of scale `s` (|x s| <= the grid's largest value): x s rounded to the nearest
/// integer, ties to even, by adding 1.5 2^52 (which leaves the integer in the low mantissa
/// bits); plain arithmetic, unlike a saturating cast, so the compiler keeps it in vectors.
#[inline(always)]
pub(super) fn quantise<C: Cell>(x: f64, s: f64) -> C {
    C::from_low_bits((x * s + SHIFT).to_bits())
}

/// 1.5 2^52: added to a value of magnitude below 2^51, it leaves the value rounded to an
/// integer in the low mantissa bits.
const SHIFT: f64 = 6_755_399_441_055_744.0;

/// `Wide::grid_point` value by value (which compilers vectorise natively).
#[inline(always)]
fn grid_each<C: Cell>(u: &[f64], s: f64, reach: f64, uq: &mut [C]) -> bool {
    let mut outside = false;
    for (&x, q) in u.iter().zip(uq.iter_mut()) {
        *q = quantise(x, s);
        outside |= (x.abs() > reach) | x.is_nan();
    }
    outside
}

/// WIDE lanes of running distances, on one of the screen's grids.
pub(super) trait Wide: Copy {
    /// The grid's cells and running distances.
    type Cell: Cell;
    type Dist: Dist;
    /// Whether the screen measures its grid-nearest sample exactly before choosing which
    /// others to re-measure (`fuzzy/screen.rs`): worth it on the coarse 8-bit grid, which
    /// leaves about 2.5 samples a GA evaluation within min Q + 2 but only 1.5 within S d_k + E
    /// of the grid-nearest sample k's exact distance d_k; on the fine i16 grid about one
    /// sample is left anyway, and measuring first only lengthens the chain of dependent steps.
    const EXACT_FIRST: bool;
    /// This width's grid of the centres.
    fn grid(narrow: &Narrow) -> &Grid<Self::Cell, Self::Dist>;
    /// Puts the point `u` on the grid of scale `s` (`quantise`, value by value, into `uq`, as
    /// long as `u`) and says whether a value lies beyond `reach` or is NaN (then the point is
    /// outside every support and the grid is not used). No branch per value.
    #[inline(always)]
    unsafe fn grid_point(u: &[f64], s: f64, reach: f64, uq: &mut [Self::Cell]) -> bool {
        grid_each(u, s, reach, uq)
    }
    /// The lanes at `p` (WIDE distances): the start (0, or the largest `Dist` for padding).
    unsafe fn load(p: *const Self::Dist) -> Self;
    /// max(self, |u - c|) lane by lane, `c` pointing at WIDE cells.
    unsafe fn sub_abs_max(self, c: *const Self::Cell, u: Self::Cell) -> Self;
    /// min(self, other) lane by lane.
    unsafe fn min(self, other: Self) -> Self;
    /// Bit l set when lane l <= `bound`.
    unsafe fn le_mask(self, bound: Self::Dist) -> u64;
    /// Bit l set when lane l == `v`.
    unsafe fn eq_mask(self, v: Self::Dist) -> u64;
    /// The smallest lane.
    unsafe fn min_lane(self) -> Self::Dist;
    /// The lanes, lane l at index l.
    unsafe fn to_array(self) -> [Self::Dist; WIDE];
}

#[cfg(target_arch = "x86_64")]
pub(super) use x86::{Wide256, Wide512};

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{Grid, Narrow, Wide, WIDE};
    use std::arch::x86_64::*;

    /// The smallest of 8 non-negative i16 (phminposuw compares them as unsigned).
    #[inline(always)]
    unsafe fn min8(m: __m128i) -> i16 {
        _mm_cvtsi128_si32(_mm_minpos_epu16(m)) as u16 as i16
    }

    /// AVX-512BW: one register of 32 i16 lanes a block, on the fine grid.
    #[derive(Clone, Copy)]
    pub struct Wide512(__m512i);

    impl Wide for Wide512 {
        type Cell = i16;
        type Dist = i16;
        const EXACT_FIRST: bool = false;
        #[inline(always)]
        fn grid(narrow: &Narrow) -> &Grid<i16, i16> {
            &narrow.fine
        }
        #[inline(always)]
        unsafe fn load(p: *const i16) -> Self {
            Wide512(_mm512_loadu_si512(p as *const _))
        }
        #[inline(always)]
        unsafe fn sub_abs_max(self, c: *const i16, u: i16) -> Self {
            let v = _mm512_subs_epi16(_mm512_set1_epi16(u), _mm512_loadu_si512(c as *const _));
            Wide512(_mm512_max_epi16(_mm512_abs_epi16(v), self.0))
        }
        #[inline(always)]
        unsafe fn min(self, other: Self) -> Self {
            Wide512(_mm512_min_epi16(self.0, other.0))
        }
        #[inline(always)]
        unsafe fn le_mask(self, bound: i16) -> u64 {
            _mm512_cmple_epi16_mask(self.0, _mm512_set1_epi16(bound)) as u64
        }
        #[inline(always)]
        unsafe fn eq_mask(self, v: i16) -> u64 {
            _mm512_cmpeq_epi16_mask(self.0, _mm512_set1_epi16(v)) as u64
        }
        #[inline(always)]
        unsafe fn min_lane(self) -> i16 {
            let m = _mm256_min_epi16(
                _mm512_castsi512_si256(self.0),
                _mm512_extracti64x4_epi64::<1>(self.0),
            );
            min8(_mm_min_epi16(_mm256_castsi256_si128(m), _mm256_extracti128_si256::<1>(m)))
        }
        #[inline(always)]
        unsafe fn to_array(self) -> [i16; WIDE] {
            let mut a = [0; WIDE];
            _mm512_storeu_si512(a.as_mut_ptr() as *mut _, self.0);
            a
        }
    }

    /// AVX2: one register of 32 8-bit lanes a block, on the coarse grid (as simd128's).
    #[derive(Clone, Copy)]
    pub struct Wide256(__m256i);

    impl Wide for Wide256 {
        type Cell = i8;
        type Dist = u8;
        const EXACT_FIRST: bool = true;
        #[inline(always)]
        fn grid(narrow: &Narrow) -> &Grid<i8, u8> {
            &narrow.coarse
        }
        #[inline(always)]
        unsafe fn load(p: *const u8) -> Self {
            Wide256(_mm256_loadu_si256(p as *const __m256i))
        }
        #[inline(always)]
        unsafe fn sub_abs_max(self, c: *const i8, u: i8) -> Self {
            let v = _mm256_subs_epi8(_mm256_set1_epi8(u), _mm256_loadu_si256(c as *const __m256i));
            Wide256(_mm256_max_epu8(_mm256_abs_epi8(v), self.0))
        }
        #[inline(always)]
        unsafe fn min(self, other: Self) -> Self {
            Wide256(_mm256_min_epu8(self.0, other.0))
        }
        #[inline(always)]
        unsafe fn le_mask(self, bound: u8) -> u64 {
            // x <= b exactly when max(x, b) == b (no unsigned 8-bit compare in AVX2).
            let b = _mm256_set1_epi8(bound as i8);
            _mm256_movemask_epi8(_mm256_cmpeq_epi8(_mm256_max_epu8(self.0, b), b)) as u32 as u64
        }
        #[inline(always)]
        unsafe fn eq_mask(self, v: u8) -> u64 {
            let v = _mm256_set1_epi8(v as i8);
            _mm256_movemask_epi8(_mm256_cmpeq_epi8(self.0, v)) as u32 as u64
        }
        #[inline(always)]
        unsafe fn min_lane(self) -> u8 {
            let hi = _mm256_extracti128_si256::<1>(self.0);
            let m = _mm_min_epu8(_mm256_castsi256_si128(self.0), hi);
            // Each byte pair's smaller value in its low byte, then the smallest of 8 u16.
            let m = _mm_min_epu8(m, _mm_srli_epi16(m, 8));
            let m = _mm_and_si128(m, _mm_set1_epi16(0xff));
            _mm_cvtsi128_si32(_mm_minpos_epu16(m)) as u16 as u8
        }
        #[inline(always)]
        unsafe fn to_array(self) -> [u8; WIDE] {
            let mut a = [0; WIDE];
            _mm256_storeu_si256(a.as_mut_ptr() as *mut __m256i, self.0);
            a
        }
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(super) use wasm::Wide128;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod wasm {
    use super::{Grid, Narrow, Wide, WIDE};
    use core::arch::wasm32::*;

    /// simd128: two vectors of 16 8-bit lanes a block, on the coarse grid.
    #[derive(Clone, Copy)]
    pub struct Wide128([v128; 2]);

    impl Wide for Wide128 {
        type Cell = i8;
        type Dist = u8;
        const EXACT_FIRST: bool = true;
        #[inline(always)]
        fn grid(narrow: &Narrow) -> &Grid<i8, u8> {
            &narrow.coarse
        }
        /// Two values a vector, each grid value stored straight from its lane's low byte (the
        /// shuffle gathering them that the compiler wrote costs V8 a constant rebuilt every
        /// pass).
        #[inline(always)]
        unsafe fn grid_point(u: &[f64], s: f64, reach: f64, uq: &mut [i8]) -> bool {
            let uq = &mut uq[..u.len()];
            let (sv, shift, rv) = (f64x2_splat(s), f64x2_splat(super::SHIFT), f64x2_splat(reach));
            let (p, q) = (u.as_ptr() as *const v128, uq.as_mut_ptr() as *mut u8);
            let mut out = f64x2_splat(0.0);
            for k in 0..u.len() / 2 {
                let v = v128_load(p.add(k));
                let g = f64x2_add(f64x2_mul(v, sv), shift);
                v128_store8_lane::<0>(g, q.add(2 * k));
                v128_store8_lane::<8>(g, q.add(2 * k + 1));
                out = v128_or(out, v128_or(f64x2_ne(v, v), f64x2_gt(f64x2_abs(v), rv)));
            }
            let pairs_end = u.len() - u.len() % 2;
            v128_any_true(out) | super::grid_each(&u[pairs_end..], s, reach, &mut uq[pairs_end..])
        }
        #[inline(always)]
        unsafe fn load(p: *const u8) -> Self {
            let p = p as *const v128;
            Wide128([v128_load(p), v128_load(p.add(1))])
        }
        #[inline(always)]
        unsafe fn sub_abs_max(self, c: *const i8, u: i8) -> Self {
            let (u, p) = (i8x16_splat(u), c as *const v128);
            let mut d = self.0;
            for (k, dk) in d.iter_mut().enumerate() {
                *dk = u8x16_max(*dk, i8x16_abs(i8x16_sub_sat(u, v128_load(p.add(k)))));
            }
            Wide128(d)
        }
        #[inline(always)]
        unsafe fn min(self, other: Self) -> Self {
            let mut d = self.0;
            for (dk, ok) in d.iter_mut().zip(other.0) {
                *dk = u8x16_min(*dk, ok);
            }
            Wide128(d)
        }
        #[inline(always)]
        unsafe fn le_mask(self, bound: u8) -> u64 {
            let b = u8x16_splat(bound);
            let mut mask = 0;
            for (k, &dk) in self.0.iter().enumerate() {
                mask |= (i8x16_bitmask(u8x16_le(dk, b)) as u64) << (16 * k);
            }
            mask
        }
        #[inline(always)]
        unsafe fn eq_mask(self, v: u8) -> u64 {
            let v = u8x16_splat(v);
            let mut mask = 0;
            for (k, &dk) in self.0.iter().enumerate() {
                mask |= (i8x16_bitmask(i8x16_eq(dk, v)) as u64) << (16 * k);
            }
            mask
        }
        #[inline(always)]
        unsafe fn min_lane(self) -> u8 {
            let [a, b] = self.0;
            let m = u8x16_min(a, b);
            let m = u8x16_min(m, i64x2_shuffle::<1, 0>(m, m));
            let m = u8x16_min(m, i32x4_shuffle::<1, 0, 3, 2>(m, m));
            let m = u8x16_min(m, i16x8_shuffle::<1, 0, 3, 2, 5, 4, 7, 6>(m, m));
            let m = u8x16_min(
                m,
                i8x16_shuffle::<1, 0, 3, 2, 5, 4, 7, 6, 9, 8, 11, 10, 13, 12, 15, 14>(m, m),
            );
            u8x16_extract_lane::<0>(m)
        }
        #[inline(always)]
        unsafe fn to_array(self) -> [u8; WIDE] {
            let mut a = [0; WIDE];
            for (k, &dk) in self.0.iter().enumerate() {
                v128_store(a.as_mut_ptr().add(16 * k) as *mut v128, dk);
            }
            a
        }
    }
}
