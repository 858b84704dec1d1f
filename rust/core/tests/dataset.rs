//! Listing the trials: both formats, each trial once, sorted, labelled; clear errors otherwise.

use eigengait_core::dataset::{list, Format, Label};
use std::path::PathBuf;

mod model_support;
use model_support::data;

#[test]
fn the_cmu_folder_lists_every_trial_once_in_order() {
    let Some(dir) = data() else { return };
    let trials = list(dir).unwrap();
    let bvh = trials.iter().filter(|t| t.format == Format::Bvh).count();
    let amc = trials.len() - bvh;
    eprintln!("{} trials: {bvh} BVH, {amc} ASF/AMC not also in BVH", trials.len());
    assert_eq!(bvh, 39, "every BVH is kept");
    let keys: Vec<(String, String)> =
        trials.iter().map(|t| (t.subject.clone(), t.trial.clone())).collect();
    let mut sorted = keys.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(keys, sorted, "sorted by subject and trial, no trial twice");
    // 07_01 exists in both formats and is taken from the BVH.
    let t = trials.iter().find(|t| t.subject == "07" && t.trial == "01").unwrap();
    assert_eq!((t.format, t.source.as_str()), (Format::Bvh, "07_01.bvh"));
    assert!(trials
        .iter()
        .any(|t| t.source == "35_01.amc"
            && t.skeleton.as_ref().is_some_and(|s| s.ends_with("35.asf"))));
    assert_eq!(trials.iter().filter(|t| t.label == Label::Run).count(), 12);
}

fn folder(name: &str, index: &str, files: &[&str]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("eigengait-dataset-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("INDEX.tsv"), index).unwrap();
    for f in files {
        std::fs::write(dir.join(f), "").unwrap();
    }
    dir
}

#[test]
fn bad_folders_and_index_lines_are_named_in_the_error() {
    let none = std::env::temp_dir().join("eigengait-dataset-no-such-folder");
    assert!(list(&none).unwrap_err().to_string().contains("not a motion data folder"));
    let header = "file\tsubject\ttrial\tlabel\n";
    let cases = [
        (
            "nolabel",
            "file\tsubject\ttrial\n".to_string(),
            "INDEX.tsv:1: header lacks the column `label`",
        ),
        (
            "hop",
            format!("{header}01_01.bvh\t01\t01\thop\n"),
            "INDEX.tsv:2: label must be `walk` or `run` (got `hop`)",
        ),
        (
            "missing",
            format!("{header}01_01.bvh\t01\t01\twalk\n01_02.bvh\t01\t02\twalk\n"),
            "INDEX.tsv:3: 01_02.bvh is listed but not in",
        ),
        ("short", format!("{header}01_01.bvh\t01\n"), "INDEX.tsv:2: missing `label` (column 4)"),
    ];
    for (name, index, want) in cases {
        let dir = folder(name, &index, &["01_01.bvh"]);
        let err = list(&dir).unwrap_err().to_string();
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(err.contains(want), "{name}: {err}");
    }
}
