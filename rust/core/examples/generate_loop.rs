//! Benchmark driver for the generation profile (bench/profile.sh): loads the model once, then
//! runs one sampler to its target `runs` times, printing each run's wall and CPU milliseconds, so that a
//! sampling profiler sees generation alone (no model load, no report, no set file).
//! Usage: `cargo run --release -p eigengait-core --example generate_loop -- MODEL METHOD TARGET RUNS`.
//! Columns (named on stderr): wall ms, then CPU ms of the calling thread. `THREADS=N` runs the
//! chunks on N worker threads (default 1); the generations then run on a worker, not on the
//! calling thread (`Workers::crew`), so the second column is instead the CPU
//! milliseconds of the whole process (every thread, spinning included).

use eigengait_core::model::Model;
use eigengait_core::sampler::{Generator, Method, Params};
use std::time::Instant;

/// CPU time this thread has run, ns, steadier than the wall clock on a machine shared with
/// other work: clock_gettime(CLOCK_THREAD_CPUTIME_ID) (Linux's schedstat file is only updated
/// at scheduler ticks, 4 ms here, too coarse for runs of a few tens of ms); 0 elsewhere.
#[cfg(target_os = "linux")]
fn cpu_ns() -> u64 {
    clock_ns(3) // CLOCK_THREAD_CPUTIME_ID
}
#[cfg(target_os = "linux")]
fn process_cpu_ns() -> u64 {
    clock_ns(2) // CLOCK_PROCESS_CPUTIME_ID
}
#[cfg(target_os = "linux")]
fn clock_ns(clock: i32) -> u64 {
    #[repr(C)]
    struct Timespec {
        sec: i64,
        nsec: i64,
    }
    extern "C" {
        fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
    }
    let mut ts = Timespec { sec: 0, nsec: 0 };
    // SAFETY: glibc's clock_gettime with a valid clock id writes one timespec.
    if unsafe { clock_gettime(clock, &mut ts) } == 0 {
        ts.sec as u64 * 1_000_000_000 + ts.nsec as u64
    } else {
        0
    }
}
#[cfg(not(target_os = "linux"))]
fn cpu_ns() -> u64 {
    0
}
#[cfg(not(target_os = "linux"))]
fn process_cpu_ns() -> u64 {
    0
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() != 5 {
        eprintln!("usage: generate_loop MODEL ga|direct TARGET RUNS");
        std::process::exit(2);
    }
    let bytes = std::fs::read(&a[1]).unwrap_or_else(|e| panic!("{}: {e}", a[1]));
    let model = Model::from_bytes(&bytes).unwrap_or_else(|e| panic!("{}: {e}", a[1]));
    let method = match a[2].as_str() {
        "ga" => Method::Ga,
        "direct" => Method::Direct,
        m => panic!("method must be ga or direct (got {m})"),
    };
    let target: usize = a[3].parse().expect("TARGET is a count");
    let runs: usize = a[4].parse().expect("RUNS is a count");
    let threads: usize =
        std::env::var("THREADS").map_or(1, |t| t.parse().expect("THREADS is a count"));
    if threads > 1 {
        eprintln!("wall_ms process_cpu_ms");
    } else {
        eprintln!("wall_ms cpu_ms");
    }
    for seed in 1..=runs as u64 {
        let params = Params { method, target, seed, ..Params::default() };
        let (start, cpu, all) = (Instant::now(), cpu_ns(), process_cpu_ns());
        let mut g = Generator::from_model(&model, params).expect("valid parameters");
        // Timed, unlike the CLI's figure: starting the pool takes well under a millisecond.
        g.set_threads(threads).expect("a thread count in 1..=1024");
        g.run().expect("the run reaches its target");
        let ms = start.elapsed().as_secs_f64() * 1e3;
        std::hint::black_box(g.set().len());
        let cpu_ms = if threads > 1 {
            process_cpu_ns().saturating_sub(all)
        } else {
            cpu_ns().saturating_sub(cpu)
        } as f64
            / 1e6;
        println!("{ms:.3} {cpu_ms:.3}");
    }
}
