//! Benchmark: `bvh::parse` on a generated hierarchy N joints deep (and, beside it, one N joints
//! wide under the root), to show that neither nesting nor joint count costs more than linear time.
//! Usage: `cargo run --release -p eigengait-core --example deep_bvh [-- N]` (default 100000).

use eigengait_core::bvh;
use std::time::Instant;

/// A BVH whose joints nest `n` deep (`deep`) or hang side by side off the root, one frame.
fn hierarchy(n: usize, deep: bool) -> String {
    let mut s = String::from(
        "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n",
    );
    for i in 0..n {
        s.push_str(&format!("JOINT J{i}\n{{\nOFFSET 0 1 0\nCHANNELS 0\n"));
        if !deep {
            s.push_str("}\n");
        }
    }
    if deep {
        s.push_str(&"}\n".repeat(n));
    }
    s.push_str("}\nMOTION\nFrames: 1\nFrame Time: 0.008333\n0 0 0\n");
    s
}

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
