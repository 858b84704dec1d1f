//! Every malformed ASF or AMC case gets an `Error::Parse` naming the file, the line and what
//! was expected. Inputs are the committed fixtures tiny.asf / tiny.amc with one thing broken.

use eigengait_core::{asf, Error};
use std::path::Path;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/asf");

fn fixture(name: &str) -> String {
    std::fs::read_to_string(Path::new(FIXTURES).join(name)).unwrap()
}

/// `text` with the first line starting (after indentation) with `start` replaced by `with`;
/// returns the new text and that line's number.
fn replace(text: &str, start: &str, with: &str) -> (String, usize) {
    let mut lines: Vec<&str> = text.lines().collect();
    let n = lines
        .iter()
        .position(|l| l.trim_start().starts_with(start))
        .unwrap_or_else(|| panic!("no `{start}`"));
    lines[n] = with;
    (lines.join("\n") + "\n", n + 1)
}

fn expect_error(asf_text: &str, amc_text: &str, file: &str, line: usize, says: &str) {
    let err = match asf::read(asf_text, "bad.asf", amc_text, "bad.amc") {
        Ok(_) => panic!("accepted; expected {file}:{line} saying `{says}`"),
        Err(e) => e,
    };
    let Error::Parse { at, message } = &err else { panic!("not a parse error: {err}") };
    assert_eq!((at.file.as_str(), at.line), (file, line), "{err}");
    assert!(message.contains(says), "`{err}` does not say `{says}`");
}

/// The ASF with one line replaced; the error is expected on that line plus `shift`.
fn bad_asf_at(start: &str, with: &str, shift: isize, says: &str) {
    let (text, line) = replace(&fixture("tiny.asf"), start, with);
    expect_error(
        &text,
        &fixture("tiny.amc"),
        "bad.asf",
        line.checked_add_signed(shift).unwrap(),
        says,
    );
}

fn bad_asf(start: &str, with: &str, says: &str) {
    bad_asf_at(start, with, 0, says)
}

fn bad_amc_at(start: &str, with: &str, shift: isize, says: &str) {
    let (text, line) = replace(&fixture("tiny.amc"), start, with);
    expect_error(
        &fixture("tiny.asf"),
        &text,
        "bad.amc",
        line.checked_add_signed(shift).unwrap(),
        says,
    );
}

fn bad_amc(start: &str, with: &str, says: &str) {
    bad_amc_at(start, with, 0, says)
}

#[test]
fn amc_bone_the_asf_lacks() {
    bad_amc("lfemur 90", "rfemur 90", "bone `rfemur` is not in the skeleton bad.asf");
}

#[test]
fn amc_line_with_the_wrong_number_of_values() {
    bad_amc("ltibia 30", "ltibia 30 -45", "`ltibia` has 2 values, expected 3");
}

#[test]
fn amc_non_numeric_and_non_finite_values() {
    bad_amc("ltibia 30", "ltibia 30 abc 60", "`ltibia` Yrotation: expected a number, got `abc`");
    bad_amc("ltibia 30", "ltibia 30 NaN 60", "`NaN` is not a finite number");
    bad_amc("root 1 2", "root 1 2 1e400 10 20 30", "`1e400` is not a finite number");
}

#[test]
fn amc_frame_missing_a_bone() {
    let (text, _) = replace(&fixture("tiny.amc"), "ltibia 0 0 0", "");
    let frame_line = text.lines().position(|l| l.trim() == "6").unwrap() + 1;
    expect_error(
        &fixture("tiny.asf"),
        &text,
        "bad.amc",
        frame_line,
        "frame 6 has no line for bone `ltibia`",
    );
}

#[test]
fn amc_frame_numbers_must_count_up() {
    bad_amc("6", "8", "frame 8 follows frame 5: expected 6");
}

#[test]
fn amc_bone_twice_in_a_frame() {
    bad_amc_at("lfemur -30", "ltibia 1 2 3", 1, "bone `ltibia` given twice in frame 6");
}

#[test]
fn amc_values_before_the_first_frame() {
    bad_amc_at("5", "", 1, "expected a frame number, got `root`");
}

#[test]
fn amc_unknown_keyword() {
    bad_amc(":DEGREES", ":DEGREEZ", "unknown AMC keyword `:DEGREEZ`");
}

#[test]
fn empty_amc() {
    expect_error(&fixture("tiny.asf"), "", "bad.amc", 1, "no frames");
}

#[test]
fn empty_asf() {
    expect_error("", &fixture("tiny.amc"), "bad.asf", 1, "empty file");
}

#[test]
fn asf_missing_section() {
    let text: String = fixture("tiny.asf").split(":hierarchy").next().unwrap().to_string();
    let last = text.lines().count();
    expect_error(&text, &fixture("tiny.amc"), "bad.asf", last, "no `:hierarchy` section");
}

#[test]
fn asf_bone_without_end() {
    let text = fixture("tiny.asf");
    let (text, _) = replace(&text, "end", "");
    let begin = text.lines().position(|l| l.trim() == "begin").unwrap() + 1;
    let second = text.lines().skip(begin).position(|l| l.trim() == "begin").unwrap() + begin + 1;
    expect_error(
        &text,
        &fixture("tiny.amc"),
        "bad.asf",
        second,
        "`begin` inside a bone: missing `end`",
    );
}

#[test]
fn asf_bad_numbers() {
    bad_asf("length 2", "length two", "bone length: expected a number, got `two`");
    bad_asf("direction 0 -1 0", "direction 0 inf 0", "`inf` is not a finite number");
    bad_asf("direction 0 -1 0", "direction 0 -1", "bone direction: expected 3 numbers, got 2");
}

#[test]
fn asf_unknown_dof_and_axis_order() {
    bad_asf("dof rx ry rz", "dof rx rw rz", "dof: unknown channel `rw`");
    bad_asf("dof rx ry rz", "dof rx tx", "dof `Xposition`: translating bones are not supported");
    bad_asf("axis 0 0 90", "axis 0 0 90 XYQ", "unknown channel `rQ`");
}

#[test]
fn asf_hierarchy_names_an_unknown_bone() {
    bad_asf("lfemur ltibia", "lfemur rtibia", "`rtibia` is not a bone of :bonedata");
}

#[test]
fn asf_bone_with_two_parents() {
    bad_asf("lfemur ltibia", "lfemur ltibia lowerback", "bone `lowerback` has a parent already");
}

#[test]
fn asf_bone_not_connected_to_root() {
    let text = fixture("tiny.asf");
    let (text, _) = replace(&text, "lfemur ltibia", "");
    let section = text.lines().position(|l| l.starts_with(":hierarchy")).unwrap() + 1;
    expect_error(
        &text,
        &fixture("tiny.amc"),
        "bad.asf",
        section,
        "bone `ltibia` (line 25) is not connected to root",
    );
}

#[test]
fn asf_bad_units() {
    bad_asf("angle deg", "angle grad", "units angle must be `deg` or `rad`, got `grad`");
    bad_asf(
        "length 0.45",
        "length -1",
        "units length: `-1` is outside the plausible range [0.001, 1000]",
    );
}

#[test]
fn asf_limits_must_match_dof() {
    // Reported at the bone's `begin`, 8 lines above.
    bad_asf_at("(-inf inf)", "", -8, "bone `ltibia` has 2 limits for 3 dof");
}
