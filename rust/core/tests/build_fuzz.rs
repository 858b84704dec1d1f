//! Seeded mutation fuzzing through the whole pipeline (issue 9): a small data folder of real
//! CMU trials (three BVH, one ASF/AMC) with one file mutated goes through `model build`
//! (dataset, readers, retargeting, cycles, PCA), the model to bytes and back through
//! `Model::from_bytes`. Each mutant must either be refused with a message that names the
//! mutated file (and, for a parse error, a line in range), or build a model that loads again,
//! passes the load checks and holds only finite values. Mutations: the readers' fuzzing ones
//! plus values pushed to the edge of the plausibility bounds, which parse and must then be
//! survived by everything after the readers. Skipped, saying so, without the real data.

use eigengait_core::model::{build, Model};
use eigengait_core::Error;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};

mod mutate_support;
use mutate_support::{mutate, MAX_MESSAGE};

const CMU: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/cmu");
/// Builds per run: each takes about 60 ms.
const MUTANTS: usize = 24;
const BVH: [&str; 3] = ["07_01.bvh", "07_02.bvh", "09_01.bvh"];
const ASF: &str = "35.asf";
const AMC: &str = "35_01.amc";

/// A data folder holding the trials, each as given (one of them mutated).
fn folder(n: usize, files: &[(&str, String)]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("eigengait-build-fuzz-{}-{n}", std::process::id()));
    std::fs::create_dir_all(dir.join("asfamc")).unwrap();
    let index = |name: &str| {
        let text = std::fs::read_to_string(Path::new(CMU).join(name)).unwrap();
        let mut lines = text.lines();
        let header = lines.next().unwrap().to_string();
        (header, lines.map(String::from).collect::<Vec<_>>())
    };
    let pick = |(header, rows): (String, Vec<String>), keep: &[&str]| {
        let rows: Vec<String> = rows
            .into_iter()
            .filter(|r| keep.iter().any(|k| r.starts_with(&format!("{k}\t"))))
            .collect();
        format!("{header}\n{}\n", rows.join("\n"))
    };
    std::fs::write(dir.join("INDEX.tsv"), pick(index("INDEX.tsv"), &BVH)).unwrap();
    std::fs::write(dir.join("asfamc/INDEX.tsv"), pick(index("asfamc/INDEX.tsv"), &[AMC])).unwrap();
    for (name, text) in files {
        let at =
            if name.ends_with(".bvh") { dir.join(name) } else { dir.join("asfamc").join(name) };
        std::fs::write(at, text).unwrap();
    }
    dir
}

/// One motion value (a number after the header) pushed to the edge of its plausible range:
/// up to 1e6 length units for a position, 36,000 degrees for a rotation.
fn edge_value(text: &str, rng: &mut ChaCha8Rng, motion_from: usize) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let n = rng.gen_range(motion_from..lines.len());
    let mut words: Vec<String> = lines[n].split_whitespace().map(String::from).collect();
    let numeric: Vec<usize> =
        (0..words.len()).filter(|&i| words[i].parse::<f64>().is_ok()).collect();
    if let Some(&i) = numeric.get(rng.gen_range(0..numeric.len().max(1))) {
        let sign = if rng.gen_bool(0.5) { "-" } else { "" };
        let v = ["999999", "35999", "1e5", "3000", "0.00001"][rng.gen_range(0..5)];
        words[i] = format!("{sign}{v}");
        lines[n] = words.join(" ");
    }
    lines.join("\n")
}

#[test]
fn mutated_trials_are_refused_by_name_or_build_a_model_that_loads() {
    let real = Path::new(CMU);
    if !real.join("asfamc").join(AMC).is_file() {
        println!("SKIPPED: {CMU} is absent, so the whole-pipeline fuzzing did not run");
        return;
    }
    let read = |p: &str| std::fs::read_to_string(real.join(p)).unwrap();
    let clean: Vec<(&str, String)> = BVH
        .iter()
        .map(|f| (*f, read(f)))
        .chain([(ASF, read(&format!("asfamc/{ASF}"))), (AMC, read(&format!("asfamc/{AMC}")))])
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let (mut refused, mut built) = (0, 0);
    for n in 0..MUTANTS {
        let which = n % clean.len();
        let (name, text) = &clean[which];
        let mutant = if rng.gen_bool(0.5) {
            mutate(text, &mut rng)
        } else {
            // Past the hierarchy / the ASF header, where the motion values are.
            let from = text.lines().position(|l| l.starts_with("Frame Time") || l == ":bonedata");
            edge_value(text, &mut rng, from.map_or(4, |i| i + 1))
        };
        let mut files = clean.clone();
        files[which].1 = mutant.clone();
        let dir = folder(n, &files);
        let outcome = build::build(&dir, false);
        std::fs::remove_dir_all(&dir).unwrap();
        match outcome {
            Err(e) => {
                let text = e.to_string();
                assert!(
                    text.contains(name),
                    "mutant {n} of {name}: the message does not name it: {text}"
                );
                assert!(
                    text.len() <= MAX_MESSAGE && !text.chars().any(char::is_control),
                    "{text:?}"
                );
                if let Error::Parse { at, .. } = &e {
                    assert!(at.line >= 1 && at.line <= mutant.lines().count() + 1, "{text}");
                }
                refused += 1;
            }
            Ok(b) => {
                let bytes = b.model.to_bytes();
                let back = Model::from_bytes(&bytes).unwrap_or_else(|e| {
                    panic!("mutant {n} of {name} built a model that does not load: {e}")
                });
                assert!(back.to_bytes() == bytes, "mutant {n}: the model does not round-trip");
                for reason in b.left_out.iter().map(|l| &l.reason) {
                    assert!(reason.len() <= MAX_MESSAGE, "{reason}");
                }
                built += 1;
            }
        }
    }
    println!("{MUTANTS} mutated data folders: {refused} refused naming the file, {built} built a model that loads");
}
