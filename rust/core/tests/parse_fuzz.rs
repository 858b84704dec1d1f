//! Seeded mutation fuzzing of the three readers: lines deleted, duplicated, swapped, files cut
//! at random bytes, numbers replaced by garbage, NaN, 1e400, absurd finite values (1e308),
//! braces, a byte-order mark, CRLF, control characters and megabyte tokens inserted. The readers
//! must never panic, and every error must be a parse error naming the file and a line in range,
//! in a message of bounded length without control characters (issue 9).
//! Starts from short real CMU files (../shared/data/cmu) or, when absent, the small fixtures.

use eigengait_core::{asf, bvh, Error};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

const CMU: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/cmu");
const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures");
const MUTANTS_PER_FORMAT: usize = 2000;

mod mutate_support;
use mutate_support::{mutate, MAX_MESSAGE};

/// Runs `read` on the mutant and checks: no panic; an error names one of `files` and a line
/// within the file (or one past its end).
fn check(
    what: &str,
    mutant: &str,
    files: &[&str],
    read: impl FnOnce() -> Result<(), Error>,
) -> bool {
    let outcome = catch_unwind(AssertUnwindSafe(read))
        .unwrap_or_else(|_| panic!("{what}: reader panicked on:\n{mutant}"));
    match outcome {
        Ok(()) => false,
        Err(Error::Parse { at, message }) => {
            assert!(
                files.contains(&at.file.as_str()),
                "{what}: error names `{}`: {message}",
                at.file
            );
            assert!(
                at.line >= 1 && at.line <= mutant.lines().count() + 1,
                "{what}: line {} of {}: {message}",
                at.line,
                mutant.lines().count()
            );
            assert!(!message.is_empty());
            assert!(message.len() <= MAX_MESSAGE, "{what}: a {}-byte message", message.len());
            assert!(!message.chars().any(char::is_control), "{what}: {message:?}");
            true
        }
        Err(e) => panic!("{what}: not a parse error: {e}"),
    }
}

/// The first `frames` motion lines of a BVH, with `Frames:` rewritten to match.
fn short_bvh(text: &str, frames: usize) -> String {
    let motion = text.find("MOTION").unwrap();
    let mut out = text[..motion].to_string();
    out.push_str(&format!("MOTION\nFrames: {frames}\n"));
    let rest: Vec<&str> = text[motion..].lines().skip(2).take(frames + 1).collect();
    out.push_str(&rest.join("\n"));
    out
}

/// The AMC header and its first `frames` frames.
fn short_amc(text: &str, frames: usize) -> String {
    let end = text
        .lines()
        .position(|l| l.trim() == (frames + 1).to_string())
        .unwrap_or(text.lines().count());
    text.lines().take(end).collect::<Vec<_>>().join("\n")
}

struct Inputs {
    bvh: String,
    asf: String,
    amc: String,
}

/// The small fixtures always; short cuts of real CMU files too when they are present.
fn inputs() -> Vec<(&'static str, Inputs)> {
    let fixture = |p: &str| std::fs::read_to_string(Path::new(FIXTURES).join(p)).unwrap();
    let mut out = vec![(
        "fixtures",
        Inputs {
            bvh: fixture("bvh/orders.bvh"),
            asf: fixture("asf/tiny.asf"),
            amc: fixture("asf/tiny.amc"),
        },
    )];
    let real = Path::new(CMU);
    if real.join("asfamc").is_dir() {
        let read = |p: &str| std::fs::read_to_string(real.join(p)).unwrap();
        out.push((
            "CMU 07_01 (12 frames)",
            Inputs {
                bvh: short_bvh(&read("07_01.bvh"), 12),
                asf: read("asfamc/07.asf"),
                amc: short_amc(&read("asfamc/07_01.amc"), 12),
            },
        ));
    } else {
        println!("SKIPPED real data ({CMU} absent): fuzzing the fixtures only");
    }
    out
}

#[test]
fn readers_never_panic_and_always_name_file_and_line() {
    for (seed, (name, inputs)) in inputs().into_iter().enumerate() {
        fuzz(name, &inputs, seed as u64);
    }
}

fn fuzz(name: &str, inputs: &Inputs, seed: u64) {
    bvh::parse(&inputs.bvh, "seed.bvh").unwrap();
    asf::read(&inputs.asf, "seed.asf", &inputs.amc, "seed.amc").unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(2024 + seed);
    let (mut bvh_errors, mut asf_errors, mut amc_errors) = (0, 0, 0);
    for i in 0..MUTANTS_PER_FORMAT {
        let m = mutate(&inputs.bvh, &mut rng);
        bvh_errors += check(&format!("bvh mutant {i}"), &m, &["m.bvh"], || {
            bvh::read_cmu(&m, "m.bvh").map(drop)
        }) as usize;
        let m = mutate(&inputs.asf, &mut rng);
        asf_errors += check(&format!("asf mutant {i}"), &m, &["m.asf"], || {
            asf::parse_asf(&m, "m.asf").map(drop)
        }) as usize;
        let m = mutate(&inputs.amc, &mut rng);
        amc_errors += check(&format!("amc mutant {i}"), &m, &["m.amc"], || {
            asf::read(&inputs.asf, "m.asf", &m, "m.amc").map(drop)
        }) as usize;
    }
    println!("{name}: {MUTANTS_PER_FORMAT} mutants per format; rejected with a located message: bvh {bvh_errors}, asf {asf_errors}, amc {amc_errors}");
    // Most mutations break something; a fuzzer that never trips the readers is not fuzzing.
    for (what, n) in [("bvh", bvh_errors), ("asf", asf_errors), ("amc", amc_errors)] {
        assert!(n > MUTANTS_PER_FORMAT / 4, "{what}: only {n} mutants rejected");
    }
}
