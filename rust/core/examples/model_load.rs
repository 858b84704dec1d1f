//! Benchmark: how long `Model::from_bytes` takes natively, beside a baseline (copying the bytes).
//! Usage: `cargo run --release -p eigengait-core --example model_load [-- MODEL]`.

use eigengait_core::model::Model;
use std::time::Instant;

fn median_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[runs / 2]
}

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| "public/models/gait.egm".into());
    let bytes = match std::fs::read(&path) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("model_load: {path}: {e}");
            std::process::exit(1);
        }
    };
    let copy = median_ms(50, || drop(std::hint::black_box(bytes.to_vec())));
    let load = median_ms(50, || match Model::from_bytes(std::hint::black_box(&bytes)) {
        Ok(m) => drop(std::hint::black_box(m)),
        Err(e) => panic!("{path}: {e}"),
    });
    println!("{path}: {} bytes; from_bytes median {load:.2} ms over 50 runs (baseline, copying the bytes: {copy:.3} ms)", bytes.len());
}
