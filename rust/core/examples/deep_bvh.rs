//! Benchmark: `bvh::parse` on a generated hierarchy N joints deep (and, beside it, one N joints
//! wide under the root), to show that neither nesting nor joint count costs more than linear time.
//! Usage: `cargo run --release -p eigengait-core --example deep_bvh [-- N]` (default 100000).

use eigengait_core::bvh;
use std::time::Instant;

#[path = "../tests/hierarchy_support/mod.rs"]
mod hierarchy_support;
use hierarchy_support::hierarchy;

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(100_000);
    for deep in [true, false] {
        let text = hierarchy(n, deep);
        let start = Instant::now();
        let result = bvh::parse(&text, "generated.bvh");
        let seconds = start.elapsed().as_secs_f64();
        let outcome = match result {
            Ok(b) => format!("parsed, {} joints", b.joints.len()),
            Err(e) => format!("refused: {e}"),
        };
        let shape = if deep { "deep" } else { "wide" };
        println!("{n} joints {shape} ({} bytes): {seconds:.3} s, {outcome}", text.len());
    }
}
