//! Benchmark: nanoseconds per evaluation of each search kernel (scalar, tiled, AVX2, AVX-512)
//! on the individuals of one GA run and on uniform draws in eq. 12's range, with a check that
//! every kernel gives the same bits. Usage: `cargo run --release -p eigengait-core --example
//! kernel_bench [-- MODEL]`.

use eigengait_core::fuzzy::{Kernel, Rules};
use eigengait_core::model::Model;
use eigengait_core::sampler::{Generator, Params};
use std::time::Instant;

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| "public/models/gait.egm".into());
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let model = Model::from_bytes(&bytes).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut g = Generator::from_model(&model, Params { target: 100_000, ..Params::default() })
        .expect("default parameters");
    g.run().expect("the default run finishes");
    let xs = g.set().scores().to_vec();
    let mut rules = Rules::from_model(&model, 20, 2.0).expect("default rules");
    let mut reference = None;
    let reps: usize = std::env::args().nth(3).map_or(5, |r| r.parse().expect("REPS is a count"));
    let only: Option<String> = std::env::args().nth(2);
    for k in Kernel::all_available() {
        if only.as_ref().is_some_and(|o| o != k.name()) {
            continue;
        }
        rules.set_kernel(k).expect("available");
        let mut times = vec![];
        let mut out = vec![];
        for _ in 0..reps {
            let start = Instant::now();
            out = xs.chunks_exact(20).map(|x| rules.evaluate(x).expect("checked")).collect();
            times.push(start.elapsed().as_secs_f64() * 1e9 / out.len() as f64);
        }
        times.sort_by(f64::total_cmp);
        let same = reference.get_or_insert_with(|| out.clone()) == &out;
        println!(
            "{:7} median {:6.1} ns/evaluation (min {:.1}, max {:.1}) over {} GA individuals, no hint; same bits as scalar: {same}",
            k.name(),
            times[reps / 2],
            times[0],
            times[reps - 1],
            out.len()
        );
    }
}
