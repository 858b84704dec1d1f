//! A sampler's loop over a chunk with one kernel's search inlined: the kernel is chosen once for
//! the chunk and the loop (a [`Job`]) is compiled for that kernel's instruction set, so that
//! each evaluation's normalising and search inline into it instead of a dispatch and a call per
//! evaluation. The GA's children are judged this way, and the direct sampler's proposals drawn
//! and counted. Results are `judge`'s and `boxes_holding`'s.

use super::kernel::{Found, Goal};
#[cfg(any(target_arch = "x86_64", all(target_arch = "wasm32", target_feature = "simd128")))]
use super::{kernel::Kernel, wide};
use super::{Evaluation, Rules};

/// The evaluation with one kernel's search, for a [`Job`]'s loop (`Rules::searcher` chooses
/// the kernel at each call instead).
pub(crate) trait Search {
    /// The evaluation of an already checked vector: `None` when Y < `threshold` (then Y is
    /// not computed exactly); otherwise the exact evaluation. `u` is scratch space of `dims`
    /// values; `hints` are samples likely to be near (the parents' winners), which the tiled
    /// kernel tries first so that the tiles after them can be dropped early.
    fn judge(
        &self,
        x: &[f64],
        u: &mut [f64],
        hints: &[usize],
        threshold: f64,
    ) -> Option<Evaluation>;
    /// The rules whose boxes d_j <= `bound` hold `x` (for the direct sampler): how many, and
    /// the nearest (lowest j on ties) with its distance. When Y >= 1 - `bound`, that nearest
    /// box is the winner of equation 9, so one pass gives both the count and the evaluation.
    fn boxes_holding(&self, x: &[f64], u: &mut [f64], bound: f64) -> (usize, Option<(f64, usize)>);
    /// `boxes_holding` of a point already normalised (`u` = x_i / width_i, as
    /// `Rules::inv_width` gives it), for a caller that computes u while it makes x.
    fn boxes_holding_normalised(&self, u: &[f64], bound: f64) -> (usize, Option<(f64, usize)>);
}

/// A loop over a chunk that evaluates with a [`Search`]; `Rules::run` compiles it once per
/// kernel. Implementations mark `run` `#[inline(always)]`, so that it is compiled inside the
/// kernel's instruction-set function.
pub(crate) trait Job {
    type Out;
    fn run<S: Search>(self, search: &S) -> Self::Out;
}

/// The rules searched by `find`, one kernel's search.
struct With<'a, F> {
    rules: &'a Rules,
    find: F,
}

impl<F: Fn(&[f64], &[usize], f64, Goal) -> Found> Search for With<'_, F> {
    #[inline(always)]
    fn judge(
        &self,
        x: &[f64],
        u: &mut [f64],
        hints: &[usize],
        threshold: f64,
    ) -> Option<Evaluation> {
        self.rules.judge_with(x, u, hints, threshold, |u, h, l| (self.find)(u, h, l, Goal::Nearest))
    }
    #[inline(always)]
    fn boxes_holding(&self, x: &[f64], u: &mut [f64], bound: f64) -> (usize, Option<(f64, usize)>) {
        self.rules.normalise(x, u);
        self.boxes_holding_normalised(u, bound)
    }
    #[inline(always)]
    fn boxes_holding_normalised(&self, u: &[f64], bound: f64) -> (usize, Option<(f64, usize)>) {
        let f = (self.find)(u, &[], bound, Goal::Count);
        (f.count, (f.j != usize::MAX).then_some((f.d, f.j)))
    }
}

/// `job` run with a screen's search, compiled with one instruction set enabled.
macro_rules! run_for {
    ($name:ident, $feature:literal, $wide:ty) => {
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = $feature)]
        unsafe fn $name<J: Job>(&self, job: J) -> J::Out {
            job.run(&With {
                rules: self,
                find: |u: &[f64], h: &[usize], l: f64, g: Goal| {
                    self.search_screened::<$wide>(u, h, l, g)
                },
            })
        }
    };
}

impl Rules {
    /// Runs `job` with the rules' kernel, its loop compiled for that kernel.
    pub(crate) fn run<J: Job>(&self, job: J) -> J::Out {
        match self.kernel {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `set_kernel` and `best` only select Avx512 when the CPU has AVX-512BW.
            Kernel::Avx512 => unsafe { self.run_avx512(job) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as above, with AVX2.
            Kernel::Avx2 => unsafe { self.run_avx2(job) },
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            Kernel::Simd128 => job.run(&With {
                rules: self,
                find: |u: &[f64], h: &[usize], l: f64, g: Goal| self.search_simd128(u, h, l, g),
            }),
            _ => job.run(&self.searcher()),
        }
    }

    /// The rules with their kernel chosen at each call (for single evaluations).
    pub(super) fn searcher(&self) -> impl Search + '_ {
        With {
            rules: self,
            find: |u: &[f64], h: &[usize], l: f64, g: Goal| self.search(u, h, l, g),
        }
    }

    /// The simd128 screen, kept a call in WebAssembly: inlined into the direct sampler's loop
    /// it measured slower there (46.9 against 42.9 ms for 100,000 under Node; natively the
    /// inlined loop is faster), and inlined into `search` (single evaluations) it measured
    /// 337 against main's 228 ns a `GaitModel.evaluate` once the box count took its own rule.
    /// One call a goal, each compiled with its goal fixed, so that neither carries the other's
    /// branches and live values (the GA and single evaluations seek the nearest, the direct
    /// sampler counts).
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    pub(super) fn search_simd128(&self, u: &[f64], h: &[usize], l: f64, g: Goal) -> Found {
        match g {
            Goal::Nearest => self.nearest_simd128(u, h, l),
            Goal::Count => self.count_simd128(u, l),
        }
    }

    /// `search_simd128` seeking the nearest.
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(never)]
    fn nearest_simd128(&self, u: &[f64], h: &[usize], l: f64) -> Found {
        // SAFETY: this build was compiled with simd128: the module only loads where it exists.
        unsafe { self.search_screened::<wide::Wide128>(u, h, l, Goal::Nearest) }
    }

    /// `search_simd128` counting the boxes.
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(never)]
    fn count_simd128(&self, u: &[f64], l: f64) -> Found {
        // SAFETY: as above.
        unsafe { self.search_screened::<wide::Wide128>(u, &[], l, Goal::Count) }
    }

    run_for!(run_avx512, "avx512bw", wide::Wide512);
    run_for!(run_avx2, "avx2", wide::Wide256);

    /// `judge` on each row of `rows` (rows of `dims`, score units) with its row of `hints`.
    pub(crate) fn judge_rows(
        &self,
        rows: &[f64],
        hints: &[[usize; 2]],
        threshold: f64,
    ) -> Vec<Option<Evaluation>> {
        self.run(JudgeRows { dims: self.dims, rows, hints, threshold })
    }
}

/// The GA's chunk of children, judged.
struct JudgeRows<'a> {
    dims: usize,
    rows: &'a [f64],
    hints: &'a [[usize; 2]],
    threshold: f64,
}

impl Job for JudgeRows<'_> {
    type Out = Vec<Option<Evaluation>>;
    #[inline(always)]
    fn run<S: Search>(self, s: &S) -> Self::Out {
        let mut u = vec![0.0; self.dims];
        let each = self.rows.chunks_exact(self.dims).zip(self.hints);
        each.map(|(x, h)| s.judge(x, &mut u, h, self.threshold)).collect()
    }
}
