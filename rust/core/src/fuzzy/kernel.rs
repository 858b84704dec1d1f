//! The nearest-sample search behind the evaluation, in interchangeable kernels that give the
//! same bits: a scalar one (sample by sample), the tiled one (8 samples a vector, in f64, for
//! the build's baseline: SSE2 natively, simd128 in WebAssembly when the build enables it), and
//! the screens on an integer grid with an exact f64 recheck (`fuzzy/screen.rs`): AVX2 and AVX-512
//! natively, picked at run time from what the CPU has, and simd128 in the WebAssembly SIMD
//! build.
//!
//! Every kernel computes the same function: among the samples whose normalised Chebyshev
//! distance d_j = max_i |u_i - c_ij| is at most `limit`, the one with the smallest d_j, the
//! lowest j on ties. Subtract, absolute value and max are exact in IEEE arithmetic and max is
//! order-free, so the distances, and so the answer, are identical bit for bit whatever the
//! vector width or the order tiles and samples are visited in; pruning only skips samples that
//! provably lie farther than the best found so far. Tests compare the kernels on many points.

use super::lanes::{self, Lanes};
#[cfg(target_arch = "x86_64")]
use super::wide;
use super::{Rules, LANES};

/// A search kernel (all give identical results; they differ in speed only).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Kernel {
    /// Sample after sample, dimension after dimension, stopping a sample once it is too far.
    Scalar,
    /// Tiles of 8 samples in the build's own vector width (SSE2; simd128 in a SIMD wasm build).
    Tiled,
    /// Every sample on an 8-bit grid, 32 lanes a vector, then an exact f64 recheck of the few
    /// nearest (`fuzzy/screen.rs`; x86-64 with AVX2 only).
    Avx2,
    /// The same on a finer i16 grid, 32 lanes a vector (x86-64 with AVX-512BW only).
    Avx512,
    /// The same screen on an 8-bit grid in i8x16 vectors (the WebAssembly SIMD build only).
    Simd128,
}

impl Kernel {
    pub fn name(self) -> &'static str {
        match self {
            Kernel::Scalar => "scalar",
            Kernel::Tiled => "tiled",
            Kernel::Avx2 => "avx2",
            Kernel::Avx512 => "avx512",
            Kernel::Simd128 => "simd128",
        }
    }

    /// Whether this CPU (and build) can run the kernel.
    pub fn available(self) -> bool {
        match self {
            Kernel::Scalar | Kernel::Tiled => true,
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx512 => std::arch::is_x86_feature_detected!("avx512bw"),
            #[cfg(not(target_arch = "x86_64"))]
            Kernel::Avx2 | Kernel::Avx512 => false,
            Kernel::Simd128 => cfg!(all(target_arch = "wasm32", target_feature = "simd128")),
        }
    }

    /// The fastest kernel this CPU can run.
    pub fn best() -> Kernel {
        [Kernel::Avx512, Kernel::Avx2, Kernel::Simd128]
            .into_iter()
            .find(|k| k.available())
            .unwrap_or(Kernel::Tiled)
    }

    /// Every kernel this CPU can run, scalar first.
    pub fn all_available() -> Vec<Kernel> {
        [Kernel::Scalar, Kernel::Tiled, Kernel::Avx2, Kernel::Avx512, Kernel::Simd128]
            .into_iter()
            .filter(|k| k.available())
            .collect()
    }
}

/// What a search looks for: the nearest sample within `limit` (the evaluation), or every
/// sample within `limit` counted, with the nearest (the direct sampler's box count).
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Goal {
    Nearest,
    Count,
}

/// The answer: the nearest sample within the limit (`usize::MAX` when none) with its distance,
/// and for `Goal::Count` how many samples lie within the limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Found {
    pub(super) d: f64,
    pub(super) j: usize,
    pub(super) count: usize,
}

impl Found {
    #[inline(always)]
    pub(super) fn offer(&mut self, d: f64, j: usize) {
        if d < self.d || (d == self.d && j < self.j) {
            self.d = d;
            self.j = j;
        }
    }
}

impl Rules {
    /// Searches for `u` (normalised scores) with the rules' kernel; `hints` are samples tried
    /// first (their distances tighten the pruning bound early).
    #[inline]
    pub(super) fn search(&self, u: &[f64], hints: &[usize], limit: f64, goal: Goal) -> Found {
        match self.kernel {
            Kernel::Scalar => self.search_scalar(u, limit, goal),
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `set_kernel` and `best` only select Avx2 / Avx512 when the CPU has them.
            Kernel::Avx2 => unsafe { self.search_avx2(u, hints, limit, goal) },
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx512 => unsafe { self.search_avx512(u, hints, limit, goal) },
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            Kernel::Simd128 => self.search_simd128(u, hints, limit, goal),
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            // SAFETY: this arm is only compiled where the build enables simd128, so every
            // instruction the simd128 lanes use is available.
            _ => unsafe { self.search_tiled::<lanes::Simd128>(u, hints, limit, goal) },
            #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
            // SAFETY: the portable lanes use no instruction the build's baseline lacks.
            _ => unsafe { self.search_tiled::<lanes::Portable>(u, hints, limit, goal) },
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn search_avx2(&self, u: &[f64], hints: &[usize], limit: f64, goal: Goal) -> Found {
        self.search_screened::<wide::Wide256>(u, hints, limit, goal)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512bw")]
    unsafe fn search_avx512(&self, u: &[f64], hints: &[usize], limit: f64, goal: Goal) -> Found {
        self.search_screened::<wide::Wide512>(u, hints, limit, goal)
    }

    /// The reference: every sample in turn, each dropped once a dimension puts it past the bound.
    pub(super) fn search_scalar(&self, u: &[f64], limit: f64, goal: Goal) -> Found {
        let mut f = Found { d: limit, j: usize::MAX, count: 0 };
        for r in 0..self.m {
            let (t, l) = (r / LANES, r % LANES);
            let base = t * self.dims * LANES + l;
            let bound = if goal == Goal::Nearest { f.d } else { limit };
            let mut d = 0.0f64;
            for (i, &ui) in u.iter().enumerate() {
                let v = (ui - self.tiles[base + i * LANES]).abs();
                d = if v > d { v } else { d };
                if d > bound {
                    break;
                }
            }
            if d <= limit {
                f.count += 1;
                f.offer(d, self.order[r]);
            }
        }
        if goal == Goal::Nearest {
            f.count = 0;
        }
        f
    }

    /// The tiled search: hints first, then tiles from the one holding u_0 outwards on dimension
    /// 0 (tiles are sorted on it), stopping each way once a tile's dimension-0 range alone is
    /// past the bound; inside a tile, one vector subtract-abs-max per dimension, the tile
    /// dropped once every lane is past the bound (checked every 4 dimensions).
    ///
    /// # Safety
    /// The CPU must have the instructions `L` uses.
    #[inline(always)]
    pub(super) unsafe fn search_tiled<L: Lanes>(
        &self,
        u: &[f64],
        hints: &[usize],
        limit: f64,
        goal: Goal,
    ) -> Found {
        let mut f = Found { d: limit, j: usize::MAX, count: 0 };
        if goal == Goal::Nearest {
            for &h in hints {
                if h < self.m {
                    f.offer(self.distance(u, self.rank[h]), h);
                }
            }
        }
        let n = self.tile_c0.len();
        let u0 = u[0];
        let start = self.tile_c0.partition_point(|&(_, hi)| hi < u0).min(n - 1);
        for t in start..n {
            let bound = if goal == Goal::Nearest { f.d } else { limit };
            if self.tile_c0[t].0 - u0 > bound {
                break;
            }
            self.visit::<L>(u, t, bound, limit, goal, &mut f);
        }
        for t in (0..start).rev() {
            let bound = if goal == Goal::Nearest { f.d } else { limit };
            if u0 - self.tile_c0[t].1 > bound {
                break;
            }
            self.visit::<L>(u, t, bound, limit, goal, &mut f);
        }
        f
    }

    #[inline(always)]
    unsafe fn visit<L: Lanes>(
        &self,
        u: &[f64],
        t: usize,
        bound: f64,
        limit: f64,
        goal: Goal,
        f: &mut Found,
    ) {
        let Some(d) = self.tile_scan::<L>(u, t, bound) else { return };
        for (l, &dl) in d.iter().enumerate() {
            let Some(&j) = self.order.get(t * LANES + l) else { break };
            if dl <= limit {
                if goal == Goal::Count {
                    f.count += 1;
                }
                f.offer(dl, j);
            }
        }
    }

    /// The Chebyshev distances from `u` to the LANES samples of tile `t`, or `None` once every
    /// lane exceeds `stop` (checked every 4 dimensions).
    #[inline(always)]
    unsafe fn tile_scan<L: Lanes>(&self, u: &[f64], t: usize, stop: f64) -> Option<[f64; LANES]> {
        let tile = &self.tiles[t * self.dims * LANES..(t + 1) * self.dims * LANES];
        let mut d = L::zero();
        for (block, ub) in tile.chunks(4 * LANES).zip(u.chunks(4)) {
            for (c, &ui) in block.chunks_exact(LANES).zip(ub) {
                d = d.sub_abs_max(c.try_into().expect("tile rows hold LANES values"), ui);
            }
            if d.all_gt(stop) {
                return None;
            }
        }
        Some(d.to_array())
    }

    /// The Chebyshev distances from `u` to the LANES samples of tile `t` (portable lanes: for
    /// the teaching view's coverage count, which is not on the hot path).
    pub(super) fn tile_distances(&self, u: &[f64], t: usize, stop: f64) -> Option<[f64; LANES]> {
        // SAFETY: the portable lanes use no instruction the build's baseline lacks.
        unsafe { self.tile_scan::<lanes::Portable>(u, t, stop) }
    }

    /// The full Chebyshev distance from `u` to sorted row `r` (four running maxima, so that
    /// the chain of dependent max operations is a quarter as long).
    #[inline(always)]
    pub(super) fn distance(&self, u: &[f64], r: usize) -> f64 {
        let (t, l) = (r / LANES, r % LANES);
        let col = &self.tiles[t * self.dims * LANES + l..];
        let mut m = [0.0f64; 4];
        for (i, &ui) in u.iter().enumerate() {
            let v = (ui - col[i * LANES]).abs();
            m[i % 4] = if v > m[i % 4] { v } else { m[i % 4] };
        }
        let (a, b) = (if m[1] > m[0] { m[1] } else { m[0] }, if m[3] > m[2] { m[3] } else { m[2] });
        if b > a {
            b
        } else {
            a
        }
    }
}
