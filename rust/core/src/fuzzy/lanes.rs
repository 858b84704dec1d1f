//! Eight f64 lanes (one tile row: a dimension's centres for 8 samples) for the tiled kernel:
//! portable arrays (which the compiler vectorises) and WebAssembly simd128 intrinsics.
//!
//! One operation matters: d = max(d, |u - c|) lane by lane, with max(v, d) = v if v > d else d
//! (what x86 `maxpd` and wasm `f64x2.pmax` compute), and the test "every lane > stop". All are
//! exact, so every implementation gives the same bits.

use super::LANES;

/// The lane operations of the tiled search. Implementations are only used where the CPU has
/// their instructions (the kernel dispatch checks), hence the unsafe methods.
pub(super) trait Lanes: Copy {
    unsafe fn zero() -> Self;
    /// max(self, |u - c|) lane by lane.
    unsafe fn sub_abs_max(self, c: &[f64; LANES], u: f64) -> Self;
    /// Whether every lane is > `stop`.
    unsafe fn all_gt(self, stop: f64) -> bool;
    unsafe fn to_array(self) -> [f64; LANES];
}

/// Plain arrays: the compiler vectorises them for the build's baseline (SSE2 natively).
#[derive(Clone, Copy)]
pub(super) struct Portable([f64; LANES]);

impl Lanes for Portable {
    #[inline(always)]
    unsafe fn zero() -> Self {
        Portable([0.0; LANES])
    }
    #[inline(always)]
    unsafe fn sub_abs_max(mut self, c: &[f64; LANES], u: f64) -> Self {
        for (d, &cl) in self.0.iter_mut().zip(c) {
            let v = (u - cl).abs();
            *d = if v > *d { v } else { *d };
        }
        self
    }
    #[inline(always)]
    unsafe fn all_gt(self, stop: f64) -> bool {
        self.0.iter().fold(true, |all, &v| all & (v > stop))
    }
    #[inline(always)]
    unsafe fn to_array(self) -> [f64; LANES] {
        self.0
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(super) use wasm::Simd128;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod wasm {
    use super::{Lanes, LANES};
    use core::arch::wasm32::*;

    #[derive(Clone, Copy)]
    pub struct Simd128([v128; 4]);

    impl Lanes for Simd128 {
        #[inline(always)]
        unsafe fn zero() -> Self {
            Simd128([f64x2_splat(0.0); 4])
        }
        #[inline(always)]
        unsafe fn sub_abs_max(self, c: &[f64; LANES], u: f64) -> Self {
            let u = f64x2_splat(u);
            let p = c.as_ptr() as *const v128;
            let mut d = self.0;
            for (k, dk) in d.iter_mut().enumerate() {
                let v = f64x2_abs(f64x2_sub(u, v128_load(p.add(k))));
                // pmax(d, v) = d < v ? v : d, the scalar rule.
                *dk = f64x2_pmax(*dk, v);
            }
            Simd128(d)
        }
        #[inline(always)]
        unsafe fn all_gt(self, stop: f64) -> bool {
            let s = f64x2_splat(stop);
            let m = v128_and(
                v128_and(f64x2_gt(self.0[0], s), f64x2_gt(self.0[1], s)),
                v128_and(f64x2_gt(self.0[2], s), f64x2_gt(self.0[3], s)),
            );
            i64x2_all_true(m)
        }
        #[inline(always)]
        unsafe fn to_array(self) -> [f64; LANES] {
            let mut a = [0.0; LANES];
            let p = a.as_mut_ptr() as *mut v128;
            for (k, &dk) in self.0.iter().enumerate() {
                v128_store(p.add(k), dk);
            }
            a
        }
    }
}
