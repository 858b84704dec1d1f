//! The paper's fuzzy evaluation function (equations 6-9): triangular memberships, max-min inference.
//!
//! One rule per sample j, one triangular membership per dimension i (the first `dims` principal
//! components), centred on the sample's score a_ij with half-width w_i = alpha * sigma_i
//! (scores and sigma in the model's score units):
//!
//! * M_ij(x_i) = max(0, 1 - |x_i - a_ij| / w_i)          (6)
//! * mu_j = min_i M_ij(x_i)                              (8)
//! * Y = max_j mu_j, the winner is the j reaching Y      (9); no winner when Y = 0.
//!
//! Because 1 - t is decreasing in t, mu_j = max(0, 1 - d_j) with d_j = max_i |x_i - a_ij| / w_i,
//! the Chebyshev distance in score space normalised by w. Y is therefore 1 minus the distance to
//! the nearest sample, and the evaluation is a nearest-neighbour search. Where the CPU has wide
//! vectors (AVX2, AVX-512, WebAssembly simd128) it screens every sample on an integer grid (i16
//! with AVX-512, 8-bit with AVX2 and in WebAssembly) and re-measures exactly only the samples
//! the grid cannot tell from the nearest (`fuzzy/screen.rs`); elsewhere the tiled search stops
//! early: the samplers measure the parent's winner first, a tile of 8 samples is dropped as
//! soon as every one of its lanes exceeds the best distance so far (checked every 4
//! dimensions), and tiles whose dimension-0 centres all lie farther than that are not touched
//! at all (tiles are sorted on dimension 0).
//! Nothing is approximated: the result equals the literal equations up to rounding, 1e-12
//! (tests compare with a naive implementation). Ties go to the lowest j.
//!
//! Layout: samples sorted on their dimension-0 centre (sorted row r is sample `order[r]`) are
//! grouped in tiles of LANES = 8; `tiles` holds, per tile and per dimension i, the 8 normalised
//! centres a_ij / w_i side by side (index (tile * dims + i) * 8 + lane; padding lanes hold 1e300).
//! The tiled inner loop is then one subtract-abs-max over 8 lanes per dimension, which compilers
//! vectorise (SSE2 natively; simd128 in WebAssembly); the kernels and why they agree bit for
//! bit are in `fuzzy/kernel.rs`.

mod inference;

pub use inference::Inference;

use crate::model::Model;
use crate::{Error, Result};

mod batch;
mod kernel;
pub(crate) use batch::{Job, Search};
mod lanes;
#[cfg(any(target_arch = "x86_64", all(target_arch = "wasm32", target_feature = "simd128")))]
mod screen;
#[cfg(all(test, target_arch = "x86_64"))]
mod screen_tests;
#[cfg(any(target_arch = "x86_64", all(target_arch = "wasm32", target_feature = "simd128")))]
mod wide;
pub use kernel::Kernel;

/// The paper's default number of dimensions (components) the rules cover.
pub const DEFAULT_DIMS: usize = 20;
/// The paper's provisional membership width factor.
pub const DEFAULT_ALPHA: f64 = 2.0;

/// Samples per tile: one vector of LANES lanes per dimension.
pub(crate) const LANES: usize = 8;
/// Centre value of the padding lanes of the last tile: never within reach of any point.
const PAD: f64 = 1e300;

/// The result of equations 6-9 for one score vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Inference result Y in [0, 1].
    pub y: f64,
    /// The winning sample (largest mu_j, lowest j on ties); `None` when Y = 0.
    pub sample: Option<usize>,
}

/// The rule base generated from the samples' scores.
#[derive(Debug, Clone)]
pub struct Rules {
    m: usize,
    dims: usize,
    alpha: f64,
    /// Half-widths alpha * sigma_i (score units), `dims` values.
    width: Vec<f64>,
    /// 1 / width, `dims` values.
    inv_width: Vec<f64>,
    /// Normalised centres a_ij / w_i in tiles of LANES samples (see the module doc).
    tiles: Vec<f64>,
    /// Each tile's smallest and largest normalised dimension-0 centre.
    tile_c0: Vec<(f64, f64)>,
    /// Sorted row r is sample `order[r]`; sample j is row `rank[j]`.
    order: Vec<usize>,
    rank: Vec<usize>,
    /// The centres again for the screening kernels (x86-64 and WebAssembly SIMD only).
    #[cfg(any(target_arch = "x86_64", all(target_arch = "wasm32", target_feature = "simd128")))]
    narrow: screen::Narrow,
    /// The search kernel (results are the same with every kernel; see `fuzzy/kernel.rs`).
    kernel: Kernel,
    /// Raw scores a_ij, m rows of `dims`, in sample order (for the teaching view and samplers).
    scores: Vec<f64>,
}

/// Checks that `x` is finite and > 0, naming the parameter.
pub(crate) fn check_positive(name: &str, x: f64) -> Result<()> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(Error::param(name, format!("must be finite and > 0 (got {x})")))
    }
}

/// Refuses an alpha whose membership widths (alpha sigma_i) or normalised centres
/// (c_ji / width_i) are not ordinary finite floats: a subnormal width makes 1 / width infinite,
/// the kernels then compare infinities (inf - inf is NaN) and no sample can win, so the samplers
/// would search for ever; a width that overflows makes every point equally near every sample.
fn check_widths(alpha: f64, width: &[f64], inv_width: &[f64], raw: &[f64]) -> Result<()> {
    let dims = width.len();
    for (i, (&w, &iw)) in width.iter().zip(inv_width).enumerate() {
        let centres_finite = raw.iter().skip(i).step_by(dims).all(|c| (c * iw).is_finite());
        if !w.is_normal() || !w.is_finite() || !iw.is_finite() || !centres_finite {
            return Err(Error::param(
                "alpha",
                format!(
                    "{alpha} gives component {i} a membership width alpha x sigma[{i}] = {w:e}, \
                     outside what the evaluation can compute (the width and centre / width must \
                     be finite normal numbers; alpha is usually 0.1-10)"
                ),
            ));
        }
    }
    Ok(())
}

impl Rules {
    /// Builds the rules from `scores` (m x k row-major, score units) and `sigma` (k values, the
    /// standard deviation of each component's scores), over the first `dims` components.
    ///
    /// # Errors
    /// `Error::Param` naming the argument: fewer than 2 samples, dims outside
    /// 1..=min(m - 1, k), arrays of the wrong length, a score that is not finite, alpha not > 0, a sigma not > 0, or an alpha whose
    /// widths alpha x sigma_i (or the centres over them) are not finite normal numbers.
    pub fn new(
        scores: &[f64],
        m: usize,
        k: usize,
        sigma: &[f64],
        dims: usize,
        alpha: f64,
    ) -> Result<Rules> {
        check_positive("alpha", alpha)?;
        if m < 2 {
            return Err(Error::param(
                "samples",
                format!("the rules need at least 2 samples (got {m})"),
            ));
        }
        if dims < 1 || dims > m - 1 || dims > k {
            return Err(Error::param(
                "dims",
                format!("must be in 1..={} (got {dims})", (m - 1).min(k)),
            ));
        }
        if scores.len() != m * k {
            return Err(Error::param(
                "scores",
                format!("must hold m x k = {m} x {k} = {} values (got {})", m * k, scores.len()),
            ));
        }
        if sigma.len() != k {
            return Err(Error::param(
                "sigma",
                format!("must hold k = {k} values (got {})", sigma.len()),
            ));
        }
        if let Some(p) = scores.iter().position(|v| !v.is_finite()) {
            return Err(Error::param(
                "scores",
                format!(
                    "value {} (sample {}, component {}) is not finite",
                    scores[p],
                    p / k,
                    p % k
                ),
            ));
        }
        for (i, &s) in sigma[..dims].iter().enumerate() {
            check_positive(&format!("sigma[{i}]"), s)?;
        }
        let width: Vec<f64> = sigma[..dims].iter().map(|s| alpha * s).collect();
        let inv_width: Vec<f64> = width.iter().map(|w| 1.0 / w).collect();
        let raw: Vec<f64> =
            (0..m).flat_map(|j| scores[j * k..j * k + dims].iter().copied()).collect();
        check_widths(alpha, &width, &inv_width, &raw)?;
        let mut order: Vec<usize> = (0..m).collect();
        order.sort_by(|&a, &b| raw[a * dims].total_cmp(&raw[b * dims]).then(a.cmp(&b)));
        let n_tiles = m.div_ceil(LANES);
        let mut tiles = vec![PAD; n_tiles * dims * LANES];
        let mut tile_c0 = vec![(f64::INFINITY, f64::NEG_INFINITY); n_tiles];
        for (r, &j) in order.iter().enumerate() {
            let (t, l) = (r / LANES, r % LANES);
            for i in 0..dims {
                tiles[(t * dims + i) * LANES + l] = raw[j * dims + i] * inv_width[i];
            }
            let c0 = raw[j * dims] * inv_width[0];
            tile_c0[t] = (tile_c0[t].0.min(c0), tile_c0[t].1.max(c0));
        }
        let mut rank = vec![0; m];
        for (r, &j) in order.iter().enumerate() {
            rank[j] = r;
        }
        #[cfg(any(
            target_arch = "x86_64",
            all(target_arch = "wasm32", target_feature = "simd128")
        ))]
        let narrow = screen::Narrow::new(|r, i| raw[order[r] * dims + i] * inv_width[i], m, dims);
        let kernel = Kernel::best();
        Ok(Rules {
            m,
            dims,
            alpha,
            width,
            inv_width,
            tiles,
            tile_c0,
            order,
            rank,
            #[cfg(any(
                target_arch = "x86_64",
                all(target_arch = "wasm32", target_feature = "simd128")
            ))]
            narrow,
            kernel,
            scores: raw,
        })
    }

    /// The rules of a model's samples (its scores and sigma as stored) over `dims` components.
    ///
    /// # Errors
    /// As `Rules::new`.
    pub fn from_model(model: &Model, dims: usize, alpha: f64) -> Result<Rules> {
        Rules::new(
            model.scores(),
            model.sample_count(),
            model.component_count(),
            model.sigma(),
            dims,
            alpha,
        )
    }

    /// The search kernel in use (the fastest this CPU has unless `set_kernel` chose another).
    pub fn kernel(&self) -> Kernel {
        self.kernel
    }
    /// Chooses the search kernel; refused when this CPU cannot run it. Results do not change.
    ///
    /// # Errors
    /// `Error::Param` naming the kernel and the ones this CPU has, when it cannot run `kernel`.
    pub fn set_kernel(&mut self, kernel: Kernel) -> Result<()> {
        if !kernel.available() {
            return Err(Error::param(
                "kernel",
                format!(
                    "{} is not available on this CPU (available: {})",
                    kernel.name(),
                    Kernel::all_available().iter().map(|k| k.name()).collect::<Vec<_>>().join(", ")
                ),
            ));
        }
        self.kernel = kernel;
        Ok(())
    }

    pub fn sample_count(&self) -> usize {
        self.m
    }
    pub fn dims(&self) -> usize {
        self.dims
    }
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
    /// Half-widths alpha * sigma_i of the memberships (score units).
    pub fn width(&self) -> &[f64] {
        &self.width
    }
    /// 1 / width_i per dimension: a vector's normalised values are x_i times these.
    pub(crate) fn inv_width(&self) -> &[f64] {
        &self.inv_width
    }
    /// Sample j's first `dims` scores a_ij.
    pub fn centre(&self, j: usize) -> &[f64] {
        &self.scores[j * self.dims..(j + 1) * self.dims]
    }

    /// Refuses a score vector of the wrong length or with a NaN.
    ///
    /// # Errors
    /// `Error::Param` when `x` is not `dims` long or holds a NaN.
    pub fn check(&self, x: &[f64]) -> Result<()> {
        if x.len() != self.dims {
            return Err(Error::param(
                "scores",
                format!("must hold dims = {} values (got {})", self.dims, x.len()),
            ));
        }
        if let Some(i) = x.iter().position(|v| v.is_nan()) {
            return Err(Error::param("scores", format!("value {i} is NaN")));
        }
        Ok(())
    }

    /// Equations 6-9 on one score vector (`dims` values, score units).
    ///
    /// # Errors
    /// As `check`.
    pub fn evaluate(&self, x: &[f64]) -> Result<Evaluation> {
        self.check(x)?;
        let mut u = vec![0.0; self.dims];
        let e = self.searcher().judge(x, &mut u, &[], 0.0);
        Ok(e.unwrap_or(Evaluation { y: 0.0, sample: None }))
    }

    /// Membership M_ij(x_i) of equation 6.
    pub fn membership(&self, i: usize, j: usize, x_i: f64) -> f64 {
        (1.0 - (x_i - self.scores[j * self.dims + i]).abs() * self.inv_width[i]).max(0.0)
    }

    /// mu_j of equation 8 for every rule, in sample order (for the teaching view).
    ///
    /// # Errors
    /// As `check`.
    pub fn fitness_all(&self, x: &[f64]) -> Result<Vec<f64>> {
        self.check(x)?;
        Ok((0..self.m)
            .map(|j| (0..self.dims).map(|i| self.membership(i, j, x[i])).fold(1.0, f64::min))
            .collect())
    }

    /// The evaluation of an already checked vector with `search`: `None` when Y < `threshold`
    /// (then Y is not computed exactly); otherwise the exact evaluation (see `Search::judge`).
    #[inline(always)]
    fn judge_with(
        &self,
        x: &[f64],
        u: &mut [f64],
        hints: &[usize],
        threshold: f64,
        search: impl Fn(&[f64], &[usize], f64) -> kernel::Found,
    ) -> Option<Evaluation> {
        self.normalise(x, u);
        // Distances strictly below 1 give Y > 0; a margin of a few ulps keeps the pruning from
        // dropping a sample whose Y rounds to exactly the threshold.
        let limit = if threshold > 0.0 { (1.0 - threshold) * (1.0 + 1e-12) } else { 1.0 };
        let f = search(u, hints, limit);
        if f.j == usize::MAX {
            return None;
        }
        let y = 1.0 - f.d;
        if y <= 0.0 || y < threshold {
            return None;
        }
        Some(Evaluation { y, sample: Some(f.j) })
    }

    /// The rules whose boxes d_j <= `bound` hold `x` (`dims` scores, score units): how many,
    /// and the nearest (lowest j on ties) with its normalised distance d_j. The direct
    /// sampler's count, for tests and teaching.
    ///
    /// # Errors
    /// As `check`, or `Error::Param` when `bound` is not in (0, 1].
    pub fn count_boxes(&self, x: &[f64], bound: f64) -> Result<(usize, Option<(f64, usize)>)> {
        self.check(x)?;
        if !(bound > 0.0 && bound <= 1.0) {
            return Err(Error::param("bound", format!("must be in (0, 1] (got {bound})")));
        }
        Ok(self.searcher().boxes_holding(x, &mut vec![0.0; self.dims], bound))
    }

    /// Marks in `covered` (sample order) every rule whose support holds `x` (mu_j > 0).
    pub fn supports_holding(&self, x: &[f64], covered: &mut [bool]) {
        let mut u = vec![0.0; self.dims];
        self.normalise(x, &mut u);
        for t in 0..self.tile_c0.len() {
            if let Some(d) = self.tile_distances(&u, t, 1.0) {
                for (l, &dl) in d.iter().enumerate() {
                    if dl < 1.0 && t * LANES + l < self.m {
                        covered[self.order[t * LANES + l]] = true;
                    }
                }
            }
        }
    }

    #[inline(always)]
    fn normalise(&self, x: &[f64], u: &mut [f64]) {
        for ((ui, xi), iw) in u.iter_mut().zip(x).zip(&self.inv_width) {
            *ui = xi * iw;
        }
    }
}
