//! The evaluation's search kernels (scalar, tiled, and natively screens with an exact recheck:
//! AVX-512 on the i16 grid, AVX2 on the 8-bit one; the WebAssembly build's 8-bit screen is
//! checked against these in tests/web; `fuzzy/screen_tests.rs` runs both grids' screens on any
//! CPU) give the same bits: on many points of every kind (uniform in eq. 12's range, near
//! samples, on samples, halfway between two samples where ties fall, a hair from halfway, far
//! out, huge), for rule bases of 39 and 87 samples (one, several and a partial block), several
//! dims, and alpha 0.7 to 50 (at 50 the normalised centres sit near 0, so far points saturate
//! the 8-bit grid's differences);
//! the direct sampler's box count likewise, on both sides of box borders; and whole GA and
//! direct runs give the same set with every kernel.

#[path = "sampler_support/mod.rs"]
mod support;

use eigengait_core::fuzzy::{Kernel, Rules};
use eigengait_core::ga::{initial_range, Accepted};
use eigengait_core::sampler::{Generator, Method, Params};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn points(rules: &Rules, n: usize, rng: &mut ChaCha8Rng) -> Vec<Vec<f64>> {
    let dims = rules.dims();
    let (lo, hi) = initial_range(rules);
    let m = rules.sample_count();
    (0..n)
        .map(|v| match v % 7 {
            0 => (0..dims).map(|i| rng.gen_range(lo[i]..hi[i])).collect(),
            1 => {
                let j = rng.gen_range(0..m);
                let w = rules.width();
                rules
                    .centre(j)
                    .iter()
                    .zip(w)
                    .map(|(a, w)| a + rng.gen_range(-0.5..0.5) * w)
                    .collect()
            }
            2 => rules.centre(rng.gen_range(0..m)).to_vec(),
            3 => {
                let (a, b) = (rules.centre(rng.gen_range(0..m)), rules.centre(rng.gen_range(0..m)));
                a.iter().zip(b).map(|(a, b)| 0.5 * (a + b)).collect()
            }
            4 => (0..dims).map(|i| 3.0 * rng.gen_range(lo[i]..hi[i])).collect(),
            5 => {
                // Two samples a hair apart in distance: far below the screens' grid step,
                // so only the exact recheck can tell them apart.
                let (a, b) = (rules.centre(rng.gen_range(0..m)), rules.centre(rng.gen_range(0..m)));
                let w = rules.width();
                (0..dims).map(|i| 0.5 * (a[i] + b[i]) + rng.gen_range(-1e-9..1e-9) * w[i]).collect()
            }
            _ => (0..dims).map(|i| if i == v % dims { 1e9 } else { 0.0 }).collect(),
        })
        .collect()
}

#[test]
fn every_kernel_gives_the_scalar_bits() {
    let kernels = Kernel::all_available();
    println!("kernels on this CPU: {:?}", kernels);
    assert!(kernels.contains(&Kernel::Scalar) && kernels.contains(&Kernel::Tiled));
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for (m, k, dims, alpha) in [
        (39, 30, 20, 2.0),
        (87, 30, 20, 2.0),
        (87, 30, 5, 0.7),
        (16, 8, 7, 3.0),
        (87, 30, 20, 50.0),
    ] {
        let s = support::synthetic(m, k, 5);
        let mut rules = Rules::new(&s.scores, s.m, s.k, &s.sigma, dims, alpha).unwrap();
        let xs = points(&rules, 12_000, &mut rng);
        rules.set_kernel(Kernel::Scalar).unwrap();
        let want: Vec<_> = xs.iter().map(|x| rules.evaluate(x).unwrap()).collect();
        assert!(want.iter().filter(|e| e.y > 0.0).count() > 4000, "points must reach the supports");
        for &kernel in &kernels[1..] {
            rules.set_kernel(kernel).unwrap();
            for (x, w) in xs.iter().zip(&want) {
                let e = rules.evaluate(x).unwrap();
                assert_eq!(
                    (e.y.to_bits(), e.sample),
                    (w.y.to_bits(), w.sample),
                    "{kernel:?} at {x:?} (m {m}, dims {dims})"
                );
            }
        }
    }
}

#[test]
fn every_kernel_gives_the_same_runs() {
    let s = support::cmu_sized(7);
    for method in [Method::Ga, Method::Direct] {
        let p = Params { method, target: 4000, seed: 12, ..Default::default() };
        let run = |kernel: Kernel| {
            let mut g =
                Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p.clone()).unwrap();
            g.set_kernel(kernel).unwrap();
            g.run().unwrap();
            g
        };
        let want = run(Kernel::Scalar);
        for kernel in Kernel::all_available() {
            let g = run(kernel);
            assert_eq!(g.set().scores(), want.set().scores(), "{method:?} {kernel:?}");
            assert_eq!(g.set().y(), want.set().y());
            let winners = |s: &Accepted| s.samples().collect::<Vec<_>>();
            assert_eq!(winners(g.set()), winners(want.set()), "{method:?} {kernel:?}");
            assert_eq!(g.evaluations(), want.evaluations());
        }
    }
}

#[test]
fn unavailable_kernels_are_refused_by_name() {
    let s = support::cmu_sized(7);
    let mut rules = Rules::new(&s.scores, s.m, s.k, &s.sigma, 20, 2.0).unwrap();
    for k in [Kernel::Scalar, Kernel::Tiled, Kernel::Avx2, Kernel::Avx512] {
        match rules.set_kernel(k) {
            Ok(()) => assert!(k.available()),
            Err(e) => {
                assert!(!k.available());
                assert!(e.to_string().contains(k.name()), "{e}");
            }
        }
    }
}

/// The direct sampler's box count (`Rules::count_boxes`) is the scalar kernel's with every
/// kernel: at proposals (uniform in a box round a sample) and at points found by bisection a
/// hair either side of where a box's border crosses a line, so that a sample lies within a
/// grid step of the bound, where the screens must re-measure rather than count.
#[test]
fn every_kernel_counts_the_scalar_boxes() {
    let kernels = Kernel::all_available();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for (m, k, dims, alpha) in
        [(87, 30, 20, 2.0), (39, 30, 20, 2.0), (16, 8, 7, 3.0), (87, 30, 20, 50.0)]
    {
        let s = support::synthetic(m, k, 9);
        let mut rules = Rules::new(&s.scores, s.m, s.k, &s.sigma, dims, alpha).unwrap();
        let w = rules.width().to_vec();
        let mut cases = vec![];
        let mut borders = 0;
        for v in 0..3000 {
            let bound = [0.99, 0.9, 0.5, 1.0][v % 4];
            let j = rng.gen_range(0..m);
            let a = rules.centre(j).to_vec();
            let dir: Vec<f64> = (0..dims).map(|i| rng.gen_range(-1.0..1.0) * w[i]).collect();
            let at = |t: f64| -> Vec<f64> { (0..dims).map(|i| a[i] + t * dir[i]).collect() };
            cases.push((at(rng.gen_range(0.0..bound)), bound));
            // Bisection on the scalar count between the centre and far out.
            rules.set_kernel(Kernel::Scalar).unwrap();
            let count = |rules: &Rules, t: f64| rules.count_boxes(&at(t), bound).unwrap().0;
            let (mut lo, mut hi) = (0.0, 3.0);
            if count(&rules, lo) == count(&rules, hi) {
                continue;
            }
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                if count(&rules, mid) == count(&rules, lo) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            borders += 1;
            cases.push((at(lo), bound));
            cases.push((at(hi), bound));
        }
        assert!(borders > 1000, "bisection must find box borders (found {borders})");
        for bad in [0.0, 1.5, f64::NAN] {
            let e = rules.count_boxes(rules.centre(0), bad).unwrap_err().to_string();
            assert!(e.contains("bound") && e.contains("(0, 1]"), "{e}");
        }
        rules.set_kernel(Kernel::Scalar).unwrap();
        let want: Vec<_> = cases.iter().map(|(x, b)| rules.count_boxes(x, *b).unwrap()).collect();
        assert!(want.iter().filter(|w| w.0 > 1).count() > 500, "points must lie in several boxes");
        for &kernel in &kernels[1..] {
            rules.set_kernel(kernel).unwrap();
            for ((x, b), w) in cases.iter().zip(&want) {
                let got = rules.count_boxes(x, *b).unwrap();
                assert_eq!(
                    (got.0, got.1.map(|(d, j)| (d.to_bits(), j))),
                    (w.0, w.1.map(|(d, j)| (d.to_bits(), j))),
                    "{kernel:?} at {x:?}, bound {b} (m {m}, dims {dims})"
                );
            }
        }
    }
}
