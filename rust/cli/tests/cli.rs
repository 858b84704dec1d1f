//! The `eigengait` binary on issue 9's reproducers: a closed or full standard output ends in a
//! message or a quiet stop, never a panic (exit 101); option ranges are refused by name; an
//! export that cannot be made names the set and the individual. Runs on the committed model.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

const EXE: &str = env!("CARGO_BIN_EXE_eigengait");
const MODEL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../public/models/gait.egm");

fn eigengait(args: &[&str]) -> Command {
    let mut c = Command::new(EXE);
    c.args(args).stdin(Stdio::null());
    c
}

fn model_args(args: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    v.extend(["--model".into(), MODEL.into()]);
    v
}

/// Runs with standard output a pipe whose reader has already gone.
fn closed_pipe(args: &[String]) -> Output {
    let mut child = Command::new(EXE)
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    child.wait_with_output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("eigengait-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn a_closed_standard_output_stops_quietly() {
    let out = temp("r.bvh");
    let out = out.to_str().unwrap();
    for args in [
        model_args(&["model", "info"]),
        model_args(&["model", "info", "--json"]),
        model_args(&["reconstruct", "--sample", "0", "--out", out]),
        model_args(&["generate", "--target", "20"]),
        model_args(&["sliding", "generated", "--count", "3"]),
        model_args(&["sliding", "footlock", "--count", "2"]),
        vec!["--help".to_string()],
    ] {
        let o = closed_pipe(&args);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn a_full_device_is_an_error_message_and_exit_1() {
    if !Path::new("/dev/full").exists() {
        println!("SKIPPED: no /dev/full on this system");
        return;
    }
    let full = || std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    for args in [
        model_args(&["model", "info"]),
        model_args(&["model", "info", "--json"]),
        model_args(&["generate", "--target", "20"]),
        vec!["--help".to_string()],
        vec!["--version".to_string()],
    ] {
        let o = Command::new(EXE).args(&args).stdout(full()).output().unwrap();
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(
            stderr(&o).starts_with("eigengait: standard output: No space left on device"),
            "{args:?}: {}",
            stderr(&o)
        );
    }
    for args in [
        model_args(&["reconstruct", "--sample", "0", "--out", "/dev/full"]),
        model_args(&["generate", "--target", "20", "--out", "/dev/full"]),
    ] {
        let o = eigengait(&[]).args(&args).output().unwrap();
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains("/dev/full: No space left on device"), "{}", stderr(&o));
    }
}

#[test]
fn metrics_options_out_of_range_are_refused_by_name() {
    let cases: [(&[&str], &str); 4] = [
        (&["metrics", "--count", "0"], "'--count <COUNT>': must be a whole number >= 1"),
        (
            &["metrics", "--count", "10", "--pool", "5"],
            "--pool: must be at least --count = 10 (got 5)",
        ),
        (
            &["metrics", "--max-evaluations", "0"],
            "'--max-evaluations <MAX_EVALUATIONS>': must be a whole number >= 1",
        ),
        (&["metrics", "--count", "5000", "--pool", "6000"], "--count: must be in 1..=3480"),
    ];
    for (args, says) in cases {
        let o = eigengait(&[]).args(model_args(args)).output().unwrap();
        assert!(!o.status.success(), "{args:?} succeeded");
        assert!(o.stdout.is_empty(), "{args:?} printed figures");
        assert!(stderr(&o).contains(says), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn an_export_that_cannot_be_made_names_the_set_and_the_individual() {
    let set = temp("set.json");
    let scores = |v: f64| format!("[{v}{}]", ", 0".repeat(19));
    let text = format!(
        r#"{{"params": {{"alpha": 2, "threshold": 0.01, "dims": 20, "method": "ga"}}, "seed": 1,
        "individuals": [{{"scores": {}, "y": 1, "sample": null}}, {{"scores": {}, "y": 0, "sample": null}}]}}"#,
        scores(0.0),
        scores(1e6)
    );
    std::fs::write(&set, text).unwrap();
    let bvh = temp("x.bvh");
    let args =
        ["export", "--set", set.to_str().unwrap(), "--index", "1", "--out", bvh.to_str().unwrap()];
    let o = eigengait(&[]).args(model_args(&args)).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    let says = format!("{} individual 1: data: the cycle's duration is", set.display());
    assert!(stderr(&o).contains(&says), "{}", stderr(&o));
    assert!(!bvh.exists(), "a BVH was written");
}

#[test]
fn export_keep_is_checked_and_recorded_in_the_manifest() {
    let set = temp("keep-set.json");
    let text = format!(
        r#"{{"params": {{"alpha": 2, "threshold": 0.01, "dims": 20, "method": "ga"}}, "seed": 1,
        "individuals": [{{"scores": [0{}], "y": 1, "sample": null}}]}}"#,
        ", 0".repeat(19)
    );
    std::fs::write(&set, text).unwrap();
    let dir = temp("keep-out");
    let run = |keep: &str| {
        let args = ["export", "--set", set.to_str().unwrap(), "--out", dir.to_str().unwrap()];
        eigengait(&[])
            .args(model_args(&args))
            .args(["--fps", "24", "--keep", keep])
            .output()
            .unwrap()
    };
    let o = run("time");
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("parameter keep: must be \"stride\" or \"speed\" (got \"time\")"),
        "{}",
        stderr(&o)
    );
    let o = run("speed");
    assert!(o.status.success(), "{}", stderr(&o));
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["export"]["keep"], "speed");
    assert_eq!(manifest["export"]["fps"], 24);
}

/// A data folder of four real trials (three BVH, one ASF/AMC), or None when the data is absent.
fn small_data() -> Option<PathBuf> {
    let cmu = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/cmu");
    if !cmu.join("asfamc/35_01.amc").is_file() {
        println!("SKIPPED model build checks: {} is absent", cmu.display());
        return None;
    }
    let dir = temp("data");
    std::fs::create_dir_all(dir.join("asfamc")).unwrap();
    let keep = |index: &str, files: &[&str]| {
        let text = std::fs::read_to_string(cmu.join(index)).unwrap();
        let rows: Vec<&str> = text
            .lines()
            .enumerate()
            .filter(|(i, l)| *i == 0 || files.iter().any(|f| l.starts_with(&format!("{f}\t"))))
            .map(|(_, l)| l)
            .collect();
        std::fs::write(dir.join(index), rows.join("\n") + "\n").unwrap();
    };
    keep("INDEX.tsv", &["07_01.bvh", "07_02.bvh", "09_01.bvh"]);
    keep("asfamc/INDEX.tsv", &["35_01.amc"]);
    for f in ["07_01.bvh", "07_02.bvh", "09_01.bvh", "asfamc/35.asf", "asfamc/35_01.amc"] {
        std::fs::copy(cmu.join(f), dir.join(f)).unwrap();
    }
    Some(dir)
}

#[test]
fn model_build_survives_a_closed_or_full_standard_output() {
    let Some(data) = small_data() else { return };
    let out = temp("small.egm");
    let args: Vec<String> =
        ["model", "build", "--data", data.to_str().unwrap(), "--out", out.to_str().unwrap()]
            .map(String::from)
            .to_vec();
    let o = closed_pipe(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(out.is_file(), "the model was not written");
    if Path::new("/dev/full").exists() {
        let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
        let o = Command::new(EXE).args(&args).stdout(full).output().unwrap();
        assert_eq!(o.status.code(), Some(1));
        assert!(stderr(&o).contains("standard output: No space left on device"), "{}", stderr(&o));
        let mut to_full = args.clone();
        *to_full.last_mut().unwrap() = "/dev/full".into();
        let o = Command::new(EXE).args(&to_full).output().unwrap();
        assert_eq!(o.status.code(), Some(1));
        assert!(stderr(&o).contains("/dev/full: No space left on device"), "{}", stderr(&o));
    }
}

#[test]
fn a_megabyte_line_on_standard_input_gives_a_short_message() {
    use std::io::Write;
    let mut child = eigengait(&[])
        .args(model_args(&["evaluate"]))
        .stdin(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let line = format!("[\"{}\"]\n", "x".repeat(1 << 20));
    child.stdin.take().unwrap().write_all(line.as_bytes()).unwrap();
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.starts_with("eigengait: stdin line 1: expected a JSON array") && e.len() < 400,
        "{} bytes",
        e.len()
    );
}
