//! Same seed, same set, whatever the thread count: the GA (both generation-0 variants, and
//! seeded by the blend), the direct sampler and its blend, with 1, 2, 3 and 8 threads, whole
//! and in steps; and a thread count of 0 refused by name.

#[path = "sampler_support/mod.rs"]
mod support;

use eigengait_core::ga::Init;
use eigengait_core::sampler::{Generator, Method, Params};

fn run(p: &Params, threads: usize, step: Option<usize>) -> Generator {
    let s = support::cmu_sized(7);
    let mut g = Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, p.clone()).unwrap();
    g.set_threads(threads).unwrap();
    match step {
        None => g.run().unwrap(),
        Some(n) => while !g.step(n).unwrap() {},
    }
    g
}

#[test]
fn the_set_does_not_depend_on_the_thread_count() {
    let cases = [
        Params { method: Method::Ga, target: 6000, seed: 3, ..Default::default() },
        Params {
            method: Method::Ga,
            target: 3000,
            seed: 4,
            init: Init::Samples,
            ..Default::default()
        },
        Params {
            method: Method::Ga,
            target: 2000,
            seed: 5,
            blend: Some(0.5),
            ..Default::default()
        },
        Params { method: Method::Direct, target: 6000, seed: 6, ..Default::default() },
        Params {
            method: Method::Direct,
            target: 1500,
            seed: 7,
            blend: Some(0.3),
            ..Default::default()
        },
    ];
    for p in &cases {
        let one = run(p, 1, None);
        assert_eq!(one.set().len(), p.target);
        for (threads, step) in [(2, None), (3, Some(700)), (8, None), (1, Some(1))] {
            let g = run(p, threads, step);
            let what =
                format!("{:?} blend {:?}, {threads} threads, step {step:?}", p.method, p.blend);
            assert_eq!(g.set().scores(), one.set().scores(), "{what}");
            assert_eq!(g.set().y(), one.set().y(), "{what}");
            assert_eq!(g.set().samples(), one.set().samples(), "{what}");
            assert_eq!(g.evaluations(), one.evaluations(), "{what}");
            assert_eq!(g.generations(), one.generations(), "{what}");
        }
    }
}

#[test]
fn a_thread_count_of_zero_is_refused() {
    let s = support::cmu_sized(7);
    let mut g =
        Generator::new(&s.scores, s.m, s.k, &s.sigma, &s.is_run, Params::default()).unwrap();
    let e = g.set_threads(0).unwrap_err().to_string();
    assert!(e.contains("threads") && e.contains("1..=1024"), "{e}");
}
