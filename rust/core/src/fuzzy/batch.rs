//! Judging a chunk's rows at once: the kernel is chosen once for the chunk and the loop is
//! compiled for its instruction set, so that each evaluation's normalising and search inline
//! into one loop instead of a dispatch and a call per evaluation. The results are `judge`'s.

#[cfg(any(target_arch = "x86_64", all(target_arch = "wasm32", target_feature = "simd128")))]
use super::kernel::Kernel;
#[cfg(any(target_arch = "x86_64", all(target_arch = "wasm32", target_feature = "simd128")))]
use super::{kernel::Goal, wide};
use super::{Evaluation, Rules};

/// The batch loop compiled with one instruction set enabled, searching with its lanes.
macro_rules! judge_rows_for {
    ($name:ident, $feature:literal, $wide:ty) => {
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = $feature)]
        unsafe fn $name(
            &self,
            rows: &[f64],
            hints: &[[usize; 2]],
            threshold: f64,
        ) -> Vec<Option<Evaluation>> {
            self.judge_each(rows, hints, threshold, |u, h, l| {
                self.search_screened::<$wide>(u, h, l, Goal::Nearest)
            })
        }
    };
}

impl Rules {
    /// `judge` on each row of `rows` (rows of `dims`, score units) with its row of `hints`.
    pub(crate) fn judge_rows(
        &self,
        rows: &[f64],
        hints: &[[usize; 2]],
        threshold: f64,
    ) -> Vec<Option<Evaluation>> {
        match self.kernel {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `set_kernel` and `best` only select Avx512 when the CPU has AVX-512BW.
            Kernel::Avx512 => unsafe { self.judge_rows_avx512(rows, hints, threshold) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as above, with AVX2.
            Kernel::Avx2 => unsafe { self.judge_rows_avx2(rows, hints, threshold) },
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            // SAFETY: this build was compiled with simd128: the module only loads where it exists.
            Kernel::Simd128 => self.judge_each(rows, hints, threshold, |u, h, l| unsafe {
                self.search_screened::<wide::Wide128>(u, h, l, Goal::Nearest)
            }),
            _ => {
                let mut u = vec![0.0; self.dims];
                let each = rows.chunks_exact(self.dims).zip(hints);
                each.map(|(x, h)| self.judge(x, &mut u, h, threshold)).collect()
            }
        }
    }

    judge_rows_for!(judge_rows_avx512, "avx512bw", wide::Wide512);
    judge_rows_for!(judge_rows_avx2, "avx2", wide::Wide256);

    #[cfg(any(target_arch = "x86_64", all(target_arch = "wasm32", target_feature = "simd128")))]
    #[inline(always)]
    fn judge_each(
        &self,
        rows: &[f64],
        hints: &[[usize; 2]],
        threshold: f64,
        search: impl Fn(&[f64], &[usize], f64) -> super::kernel::Found,
    ) -> Vec<Option<Evaluation>> {
        let mut u = vec![0.0; self.dims];
        let each = rows.chunks_exact(self.dims).zip(hints);
        each.map(|(x, h)| self.judge_with(x, &mut u, h, threshold, &search)).collect()
    }
}
