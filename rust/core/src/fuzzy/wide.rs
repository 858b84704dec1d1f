//! Thirty-two i16 lanes (one block row of the quantised screen: a dimension's quantised centres
//! for 32 samples) in each instruction set the screen runs on: AVX-512BW (one register), AVX2
//! (two) and WebAssembly simd128 (four). Implementations only run where the CPU has their
//! instructions (the kernel dispatch checks), hence the unsafe methods.
//!
//! Integer arithmetic is exact, so every implementation gives the same bits: the saturating
//! subtraction only saturates for padding lanes (whose centre is i16::MIN), and the absolute
//! values are then never negative, so signed and unsigned comparisons agree.

/// Lanes per block.
pub(super) const WIDE: usize = 32;

/// Thirty-two i16 lanes.
pub(super) trait Wide: Copy {
    unsafe fn zero() -> Self;
    /// max(self, |u - c|) lane by lane (saturating subtraction), `c` pointing at 32 i16.
    unsafe fn sub_abs_max(self, c: *const i16, u: i16) -> Self;
    /// min(self, other) lane by lane.
    unsafe fn min(self, other: Self) -> Self;
    /// Bit l set when lane l <= `bound`.
    unsafe fn le_mask(self, bound: i16) -> u32;
    /// The smallest lane (all lanes are >= 0).
    unsafe fn min_lane(self) -> i16;
    /// The lanes, lane l at index l.
    unsafe fn to_array(self) -> [i16; WIDE];
}

#[cfg(target_arch = "x86_64")]
pub(super) use x86::{Wide256, Wide512};

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Wide;
    use std::arch::x86_64::*;

    /// The smallest of 8 non-negative i16 (phminposuw compares them as unsigned).
    #[inline(always)]
    unsafe fn min8(m: __m128i) -> i16 {
        _mm_cvtsi128_si32(_mm_minpos_epu16(m)) as u16 as i16
    }

    #[derive(Clone, Copy)]
    pub struct Wide512(__m512i);

    impl Wide for Wide512 {
        #[inline(always)]
        unsafe fn zero() -> Self {
            Wide512(_mm512_setzero_si512())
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
        unsafe fn le_mask(self, bound: i16) -> u32 {
            _mm512_cmple_epi16_mask(self.0, _mm512_set1_epi16(bound))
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
        unsafe fn to_array(self) -> [i16; super::WIDE] {
            let mut a = [0; super::WIDE];
            _mm512_storeu_si512(a.as_mut_ptr() as *mut _, self.0);
            a
        }
    }

    #[derive(Clone, Copy)]
    pub struct Wide256(__m256i, __m256i);

    impl Wide for Wide256 {
        #[inline(always)]
        unsafe fn zero() -> Self {
            Wide256(_mm256_setzero_si256(), _mm256_setzero_si256())
        }
        #[inline(always)]
        unsafe fn sub_abs_max(self, c: *const i16, u: i16) -> Self {
            let u = _mm256_set1_epi16(u);
            let v0 = _mm256_subs_epi16(u, _mm256_loadu_si256(c as *const __m256i));
            let v1 = _mm256_subs_epi16(u, _mm256_loadu_si256(c.add(16) as *const __m256i));
            Wide256(
                _mm256_max_epi16(_mm256_abs_epi16(v0), self.0),
                _mm256_max_epi16(_mm256_abs_epi16(v1), self.1),
            )
        }
        #[inline(always)]
        unsafe fn min(self, other: Self) -> Self {
            Wide256(_mm256_min_epi16(self.0, other.0), _mm256_min_epi16(self.1, other.1))
        }
        #[inline(always)]
        unsafe fn le_mask(self, bound: i16) -> u32 {
            let b = _mm256_set1_epi16(bound);
            // Lanes over the bound as bytes, packed in lane order (packs interleaves halves).
            let gt =
                _mm256_packs_epi16(_mm256_cmpgt_epi16(self.0, b), _mm256_cmpgt_epi16(self.1, b));
            !(_mm256_movemask_epi8(_mm256_permute4x64_epi64::<0b11_01_10_00>(gt)) as u32)
        }
        #[inline(always)]
        unsafe fn min_lane(self) -> i16 {
            let m = _mm256_min_epi16(self.0, self.1);
            min8(_mm_min_epi16(_mm256_castsi256_si128(m), _mm256_extracti128_si256::<1>(m)))
        }
        #[inline(always)]
        unsafe fn to_array(self) -> [i16; super::WIDE] {
            let mut a = [0; super::WIDE];
            _mm256_storeu_si256(a.as_mut_ptr() as *mut __m256i, self.0);
            _mm256_storeu_si256(a.as_mut_ptr().add(16) as *mut __m256i, self.1);
            a
        }
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(super) use wasm::Wide128;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod wasm {
    use super::Wide;
    use core::arch::wasm32::*;

    #[derive(Clone, Copy)]
    pub struct Wide128([v128; 4]);

    impl Wide for Wide128 {
        #[inline(always)]
        unsafe fn zero() -> Self {
            Wide128([i16x8_splat(0); 4])
        }
        #[inline(always)]
        unsafe fn sub_abs_max(self, c: *const i16, u: i16) -> Self {
            let (u, p) = (i16x8_splat(u), c as *const v128);
            let mut d = self.0;
            for (k, dk) in d.iter_mut().enumerate() {
                *dk = i16x8_max(*dk, i16x8_abs(i16x8_sub_sat(u, v128_load(p.add(k)))));
            }
            Wide128(d)
        }
        #[inline(always)]
        unsafe fn min(self, other: Self) -> Self {
            let mut d = self.0;
            for (dk, ok) in d.iter_mut().zip(other.0) {
                *dk = i16x8_min(*dk, ok);
            }
            Wide128(d)
        }
        #[inline(always)]
        unsafe fn le_mask(self, bound: i16) -> u32 {
            let b = i16x8_splat(bound);
            let mut mask = 0;
            for (k, &dk) in self.0.iter().enumerate() {
                mask |= (i16x8_bitmask(i16x8_le(dk, b)) as u32) << (8 * k);
            }
            mask
        }
        #[inline(always)]
        unsafe fn min_lane(self) -> i16 {
            let [a, b, c, d] = self.0;
            let m = i16x8_min(i16x8_min(a, b), i16x8_min(c, d));
            let m = i16x8_min(m, i64x2_shuffle::<1, 0>(m, m));
            let m = i16x8_min(m, i32x4_shuffle::<1, 0, 3, 2>(m, m));
            let m = i16x8_min(m, i16x8_shuffle::<1, 0, 3, 2, 5, 4, 7, 6>(m, m));
            i16x8_extract_lane::<0>(m)
        }
        #[inline(always)]
        unsafe fn to_array(self) -> [i16; super::WIDE] {
            let mut a = [0; super::WIDE];
            for (k, &dk) in self.0.iter().enumerate() {
                v128_store(a.as_mut_ptr().add(8 * k) as *mut v128, dk);
            }
            a
        }
    }
}
