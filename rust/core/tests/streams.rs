//! Same seed, same set, whatever the thread count: the GA (both generation-0 variants, and
//! seeded by the blend), the direct sampler and its blend, with 1, 2, 3 and 8 threads, whole
//! and in steps; GA runs full of repeated children (within a chunk, and across the chunks of
//! a generation run on several threads) give the set the one-by-one merge gave;
//! and a thread count of 0 refused by name.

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
            assert!(g.set().samples().eq(one.set().samples()), "{what}");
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

/// Runs `p` on 1, 2 and 3 threads, checking that no individual repeats an earlier one or a
/// sample, bit for bit, and that the set's size, evaluations, generations and fingerprint are
/// `expected`: what each child inserted into the set one by one, in order, gave. A merge that
/// kept the wrong one of two equal children, let a repeat through or stopped at the wrong
/// child changes these.
fn assert_as_one_by_one(p: &Params, expected: (usize, usize, usize, u64)) {
    for threads in [1, 2, 3] {
        let g = run(p, threads, None);
        let set = g.set();
        let mut seen = std::collections::HashSet::new();
        for i in 0..set.len() {
            let bits: Vec<u64> = set.row(i).iter().map(|v| v.to_bits()).collect();
            assert!(seen.insert(bits), "{threads} threads: individual {i} repeats an earlier one");
            for j in 0..g.rules().sample_count() {
                assert_ne!(set.row(i), g.rules().centre(j), "{threads} threads: {i} is sample {j}");
            }
        }
        let got = (set.len(), g.evaluations(), g.generations(), support::fingerprint(&g));
        assert_eq!(got, expected, "{threads} threads");
    }
}

#[test]
fn repeated_children_are_refused_first_in_order_on_any_thread_count() {
    // Two dimensions and 16 parents: children often repeat a parent, an earlier individual or
    // another child of the same generation (about two in three are refused), so this run
    // exercises every branch of the merge: a repeat of the set found on the chunk's thread, a
    // repeat within the generation found in order, the target reached mid-generation.
    let p = Params {
        method: Method::Ga,
        target: 2000,
        seed: 9,
        dims: 2,
        population: 16,
        ..Default::default()
    };
    // What the build before the duplicate check moved to the chunks' threads gave (about 24
    // repeats within a generation in this run).
    assert_as_one_by_one(&p, (2000, 5489, 344, 14_388_722_456_704_086_369));
}

#[test]
fn repeats_across_the_chunks_of_a_generation_are_refused_first_in_order_on_any_thread_count() {
    // 512 children of 2 dimensions a generation: four chunks of 128, run on several threads
    // at once. At threshold 0.9 few draws of generation 0 survive, so generation 1's 512
    // children are bred from a few parents, and without mutation (rho 0) no new gene values
    // appear: children repeat ones of earlier chunks of their own generation (found only by
    // the in-order merge) and of earlier generations (found on the chunks' threads); about 640
    // of the 6143 children are repeats.
    let p = Params {
        method: Method::Ga,
        target: 4000,
        seed: 11,
        dims: 2,
        population: 512,
        rho: 0.0,
        threshold: 0.9,
        ..Default::default()
    };
    // What the build before the duplicate check moved to the chunks' threads gave.
    assert_as_one_by_one(&p, (4000, 6143, 12, 7_749_433_403_004_119_855));
}
