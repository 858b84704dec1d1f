//! The evaluation's search kernels (scalar, tiled, and natively AVX2 / AVX-512 screens on an i16
//! grid with an exact recheck) give the same bits: on many points of every kind (uniform in
//! eq. 12's range, near samples, on samples, halfway between two samples where ties fall, a
//! hair from halfway, far out, huge),
//! for rule bases of 39 and 87 samples (one, several and a partial f32 block) and several dims;
//! and whole GA and direct runs give the same set with every kernel.

#[path = "sampler_support/mod.rs"]
mod support;

use eigengait_core::fuzzy::{Kernel, Rules};
use eigengait_core::ga::initial_range;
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
    for (m, k, dims, alpha) in
        [(39, 30, 20, 2.0), (87, 30, 20, 2.0), (87, 30, 5, 0.7), (16, 8, 7, 3.0)]
    {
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
            assert_eq!(g.set().samples(), want.set().samples());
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
