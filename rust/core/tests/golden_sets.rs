//! Golden sets: GA and direct runs from the committed model give, bit for bit, the sets the
//! build of 41fd2cd gave, with every kernel this CPU has and on 1 and 2 threads. The
//! fingerprints in tests/fixtures/sets/fingerprints.txt were made from that build's CLI set
//! files by tests/fixtures/sets/fingerprint.py (its docs give the commands), not by this code,
//! so a change to the kernels, the draws, the set or the threads that moves one bit fails here.
//! A model rebuilt on purpose changes every set: then remake the fixture as the script says.

#[path = "model_support/mod.rs"]
mod model;
#[path = "sampler_support/mod.rs"]
mod support;

use eigengait_core::fuzzy::Kernel;
use eigengait_core::sampler::{Generator, Method, Params};

const NAME: &str = "tests/fixtures/sets/fingerprints.txt";
const FIXTURE: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/sets/fingerprints.txt");

#[test]
fn runs_from_the_committed_model_give_the_golden_sets() {
    let (_, m) = model::committed();
    let text = std::fs::read_to_string(FIXTURE).expect(NAME);
    let mut checked = 0;
    for (n, line) in text.lines().enumerate() {
        let f: Vec<&str> = line.split_whitespace().collect();
        let [method, seed, target, want] = f[..] else {
            panic!("{NAME}:{}: expected 'method seed target fingerprint'", n + 1)
        };
        let method = match method {
            "ga" => Method::Ga,
            "direct" => Method::Direct,
            other => panic!("{NAME}:{}: unknown method {other}", n + 1),
        };
        let p = Params {
            method,
            seed: seed.parse().unwrap(),
            target: target.parse().unwrap(),
            ..Default::default()
        };
        let want: u64 = want.parse().unwrap();
        for kernel in Kernel::all_available() {
            for threads in [1, 2] {
                let mut g = Generator::from_model(&m, p.clone()).unwrap();
                g.set_kernel(kernel).unwrap();
                g.set_threads(threads).unwrap();
                g.run().unwrap();
                assert_eq!(g.set().len(), p.target);
                let what = format!("{NAME}:{}: {kernel:?}, {threads} threads", n + 1);
                assert_eq!(support::fingerprint(&g), want, "{what}");
                checked += 1;
            }
        }
    }
    assert!(checked >= 4 * 2 * 3, "only {checked} runs checked");
}
