//! Test-only portable widths of the screen (plain arrays of WIDE lanes, on the fine i16 grid
//! and the coarse 8-bit one, with the x86 lanes' exact semantics), and a test running the
//! generic screen with each against the scalar search. Without them a machine lacking
//! AVX-512 (CI) would never run the i16 grid's screen, and the 8-bit screen would run
//! natively only where AVX2 is present.

use super::kernel::{Found, Goal};
use super::screen::{Grid, Narrow};
use super::wide::{Wide, WIDE};
use super::Rules;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A portable width: `$dist` lanes; `$diff(u, c)` is |u - c| as the x86 lanes compute it (a
/// saturating subtract, then abs read in the distance type); max, min and the compares in the
/// distance type's order (signed i16 as `_mm512_max_epi16`, unsigned u8 as `_mm256_max_epu8`).
macro_rules! portable {
    ($name:ident, $cell:ty, $dist:ty, $grid:ident, $exact_first:expr, $diff:expr) => {
        #[derive(Clone, Copy)]
        pub(super) struct $name([$dist; WIDE]);

        impl Wide for $name {
            type Cell = $cell;
            type Dist = $dist;
            const EXACT_FIRST: bool = $exact_first;
            fn grid(narrow: &Narrow) -> &Grid<$cell, $dist> {
                &narrow.$grid
            }
            unsafe fn load(p: *const $dist) -> Self {
                $name(std::array::from_fn(|l| *p.add(l)))
            }
            unsafe fn sub_abs_max(self, c: *const $cell, u: $cell) -> Self {
                let diff: fn($cell, $cell) -> $dist = $diff;
                $name(std::array::from_fn(|l| diff(u, *c.add(l)).max(self.0[l])))
            }
            unsafe fn min(self, other: Self) -> Self {
                $name(std::array::from_fn(|l| self.0[l].min(other.0[l])))
            }
            unsafe fn le_mask(self, bound: $dist) -> u64 {
                (0..WIDE).fold(0, |m, l| m | ((self.0[l] <= bound) as u64) << l)
            }
            unsafe fn eq_mask(self, v: $dist) -> u64 {
                (0..WIDE).fold(0, |m, l| m | ((self.0[l] == v) as u64) << l)
            }
            unsafe fn min_lane(self) -> $dist {
                self.0.into_iter().min().expect("WIDE lanes")
            }
            unsafe fn to_array(self) -> [$dist; WIDE] {
                self.0
            }
        }
    };
}

// vpsubsw then vpabsw (abs of -32768 stays 0x8000, i16::MIN, as wrapping_abs gives).
portable!(Fine, i16, i16, fine, false, |u, c| u.saturating_sub(c).wrapping_abs());
// vpsubsb then vpabsb read as unsigned (abs of -128 is 0x80, 128).
portable!(Coarse, i8, u8, coarse, true, |u, c| u.saturating_sub(c).unsigned_abs());

/// Rules of `m` random samples over `dims` of `k` components with width factor `alpha`: half
/// spread wide, half in a tight cluster (where boxes overlap and grid distances tie).
fn rules(m: usize, k: usize, dims: usize, alpha: f64, rng: &mut ChaCha8Rng) -> Rules {
    let sigma: Vec<f64> = (0..k).map(|i| 3.0 / (1.0 + i as f64)).collect();
    let spread = |p: usize| if (p / k).is_multiple_of(2) { 2.0 } else { 0.3 };
    let scores: Vec<f64> =
        (0..m * k).map(|p| rng.gen_range(-1.0..1.0) * spread(p) * sigma[p % k]).collect();
    Rules::new(&scores, m, k, &sigma, dims, alpha).unwrap()
}

/// Normalised points of every kind: near a centre (within and just past its support), on one,
/// halfway between two (ties), a hair from halfway, and a hair either side of a box border
/// found by bisection on the scalar count along a line from a centre.
fn points(rules: &Rules, n: usize, rng: &mut ChaCha8Rng) -> Vec<(Vec<f64>, f64)> {
    let (m, dims) = (rules.m, rules.dims);
    let centre = |j: usize| -> Vec<f64> {
        rules.centre(j).iter().zip(rules.inv_width()).map(|(a, w)| a * w).collect()
    };
    let mut out = vec![];
    for v in 0..n {
        let limit = [1.0, 0.99, 0.9, 0.5][v % 4];
        let (a, b) = (centre(rng.gen_range(0..m)), centre(rng.gen_range(0..m)));
        let u: Vec<f64> = match v % 5 {
            0 => a.iter().map(|c| c + rng.gen_range(-1.2..1.2)).collect(),
            1 => a.clone(),
            2 => a.iter().zip(&b).map(|(a, b)| 0.5 * (a + b)).collect(),
            3 => {
                a.iter().zip(&b).map(|(a, b)| 0.5 * (a + b) + rng.gen_range(-1e-9..1e-9)).collect()
            }
            _ => {
                let dir: Vec<f64> = (0..dims).map(|_| rng.gen_range(-1.0..1.0)).collect();
                let at = |t: f64| -> Vec<f64> { (0..dims).map(|i| a[i] + t * dir[i]).collect() };
                let count = |t: f64| rules.search_scalar(&at(t), limit, Goal::Count).count;
                let (mut lo, mut hi) = (0.0, 3.0);
                if count(lo) != count(hi) {
                    for _ in 0..60 {
                        let mid = 0.5 * (lo + hi);
                        if count(mid) == count(lo) {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    out.push((at(hi), limit));
                }
                at(lo)
            }
        };
        out.push((u, limit));
    }
    out
}

/// The generic screen with width `W` gives the scalar search's answer bit for bit, for both
/// goals; returns how many points the screen itself took (not the tiled fallback). Only a
/// bound too tight can fail here: one too loose (a smallest lane read too large, say) lets
/// more samples through to the exact recheck, which costs time but keeps the answer.
fn agrees<W: Wide>(rules: &Rules, pts: &[(Vec<f64>, f64)], what: &str) -> usize {
    let bits = |f: Found| (f.d.to_bits(), f.j, f.count);
    // The grids' reach (as `Narrow::new` sets it): a point beyond it takes the tiled kernel.
    let reach =
        1.0 + rules.tiles.iter().filter(|c| c.abs() < 1e299).fold(0.0f64, |a, c| a.max(c.abs()));
    let mut screened = 0;
    for (u, limit) in pts {
        screened += (rules.dims <= 64 && u.iter().all(|x| x.abs() <= reach)) as usize;
        for goal in [Goal::Nearest, Goal::Count] {
            let want = rules.search_scalar(u, *limit, goal);
            // SAFETY: the portable widths use no instruction beyond the build's baseline.
            let got = unsafe { rules.search_screened::<W>(u, &[], *limit, goal) };
            assert_eq!(
                bits(got),
                bits(want),
                "{what}: limit {limit}, count {}, u {u:?}",
                goal == Goal::Count
            );
        }
    }
    screened
}

#[test]
fn portable_screens_give_the_scalar_answer() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    // Blocks 1-4 (a partial last block in most), dims 1, 20, 64 and 65 (past the screen's
    // dimensions: the tiled fallback), and alpha 50, where the centres sit near 0 and the
    // grid's scale is large.
    for (m, k, dims, alpha) in [
        (39, 30, 20, 2.0),
        (87, 30, 20, 2.0),
        (128, 70, 20, 0.7),
        (87, 30, 1, 2.0),
        (16, 8, 7, 3.0),
        (100, 70, 64, 2.0),
        (87, 70, 65, 2.0),
        (87, 30, 20, 50.0),
    ] {
        let rules = rules(m, k, dims, alpha, &mut rng);
        let pts = points(&rules, 4000, &mut rng);
        let what = format!("m {m}, dims {dims}, alpha {alpha}");
        let fine = agrees::<Fine>(&rules, &pts, &format!("i16 grid, {what}"));
        let coarse = agrees::<Coarse>(&rules, &pts, &format!("8-bit grid, {what}"));
        assert_eq!(fine, coarse);
        if dims <= 64 {
            assert!(fine > 3000, "most points must take the screen ({what}: {fine})");
        }
        let near = pts.iter().filter(|(u, l)| rules.search_scalar(u, *l, Goal::Count).count > 1);
        let near = near.count();
        println!("{what}: {} points, {fine} screened, {near} in several boxes", pts.len());
        assert!(near > 500, "points must lie in several boxes ({what}: {near})");
    }
}
