//! Every malformed BVH case gets an `Error::Parse` naming the file, the line and what was
//! expected. Inputs are the committed fixture `orders.bvh` with one thing broken.

use eigengait_core::{bvh, Error};
use std::path::Path;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/bvh");
const FILE: &str = "broken.bvh";

fn fixture() -> String {
    std::fs::read_to_string(Path::new(FIXTURES).join("orders.bvh")).unwrap()
}

/// The fixture with line `n` (1-based) replaced by `with` (which may hold several lines or none).
fn replace_line(n: usize, with: &str) -> String {
    let mut lines: Vec<String> = fixture().lines().map(String::from).collect();
    lines[n - 1] = with.to_string();
    lines.join("\n") + "\n"
}

fn line_of(text: &str, start: &str) -> usize {
    text.lines().position(|l| l.trim_start().starts_with(start)).unwrap() + 1
}

fn expect_error(text: &str, line: usize, says: &str) {
    let err = match bvh::parse(text, FILE).and_then(|b| b.to_source_motion(0)) {
        Ok(_) => panic!("accepted; expected an error at line {line} saying `{says}`"),
        Err(e) => e,
    };
    let Error::Parse { at, message } = &err else { panic!("not a parse error: {err}") };
    assert_eq!(at.file, FILE, "{err}");
    assert_eq!(at.line, line, "{err}");
    assert!(message.contains(says), "`{err}` does not say `{says}`");
    assert!(err.to_string().starts_with(&format!("{FILE}:{line}: ")) || line == 0, "{err}");
}

#[test]
fn fixture_itself_reads() {
    assert_eq!(bvh::parse(&fixture(), FILE).unwrap().frame_count(), 3);
}

#[test]
fn truncated_motion_block() {
    let f = fixture();
    let text: Vec<&str> = f.lines().collect();
    let cut = text[..text.len() - 1].join("\n");
    expect_error(&cut, text.len() - 1, "file ends after 2 of the 3 frames");
}

#[test]
fn wrong_number_of_values_on_a_frame_line() {
    let f = fixture();
    let last = f.lines().count();
    let short = f.lines().last().unwrap().rsplit_once(' ').unwrap().0.to_string();
    expect_error(&replace_line(last, &short), last, "frame 3 has 15 values, expected 16");
}

#[test]
fn non_numeric_value() {
    let n = line_of(&fixture(), "1.5 -2");
    expect_error(
        &replace_line(n, "1.5 -2 0.25 10 20 x3 -40 50 -60 0.5 70 -80 89 15 -25 35"),
        n,
        "value 6: expected a number, got `x3` (Pelvis Zrotation)",
    );
}

#[test]
fn nan_inf_and_overflow_values() {
    let n = line_of(&fixture(), "1.5 -2");
    for bad in ["nan", "inf", "-infinity", "1e400"] {
        let line = format!("1.5 -2 0.25 10 20 30 -40 50 -60 0.5 70 -80 89 15 {bad} 35");
        expect_error(
            &replace_line(n, &line),
            n,
            &format!("`{bad}` is not a finite number (Leg Zrotation)"),
        );
    }
}

#[test]
fn missing_frame_time() {
    let n = line_of(&fixture(), "Frame Time:");
    expect_error(&replace_line(n, ""), n + 1, "expected `Frame Time: <seconds>`");
}

#[test]
fn frame_time_must_be_plausible() {
    let n = line_of(&fixture(), "Frame Time:");
    let says = "Frame Time: `0` is outside the plausible range [0.0001, 1] seconds";
    expect_error(&replace_line(n, "Frame Time: 0"), n, says);
    expect_error(&replace_line(n, "Frame Time: 30"), n, "plausible range");
}

#[test]
fn unknown_channel_name() {
    let n = line_of(&fixture(), "CHANNELS 3 Yrotation");
    expect_error(
        &replace_line(n, "CHANNELS 3 Yrotation Xrotation Wrotation"),
        n,
        "unknown channel `Wrotation`",
    );
}

#[test]
fn a_second_root() {
    let f = fixture();
    let motion = line_of(&f, "MOTION");
    let extra = "ROOT Other\n{\n\tOFFSET 0 0 0\n\tCHANNELS 1 Xrotation\n}\nMOTION";
    expect_error(&replace_line(motion, extra), motion, "a second ROOT");
}

#[test]
fn missing_closing_brace() {
    let f = fixture();
    let motion = line_of(&f, "MOTION");
    // Dropping the root's `}` makes MOTION appear inside the root.
    expect_error(
        &replace_line(motion - 1, ""),
        motion,
        "expected `JOINT`, `End Site` or `}` in `Pelvis`, got `MOTION`",
    );
}

#[test]
fn extra_closing_brace() {
    let motion = line_of(&fixture(), "MOTION");
    expect_error(
        &replace_line(motion, "}\nMOTION"),
        motion,
        "expected `MOTION` after the root's closing `}`, got `}`",
    );
}

#[test]
fn file_ends_inside_the_hierarchy() {
    let f = fixture();
    let cut: String = f.lines().take(9).collect::<Vec<_>>().join("\n");
    expect_error(&cut, 9, "file ends inside joint `Chest`");
}

#[test]
fn negative_frame_count() {
    let n = line_of(&fixture(), "Frames:");
    expect_error(&replace_line(n, "Frames: -3"), n, "Frames must be >= 0, got -3");
}

#[test]
fn more_frames_than_declared() {
    let n = line_of(&fixture(), "Frames:");
    let last = fixture().lines().count();
    expect_error(
        &replace_line(n, "Frames: 2"),
        last,
        "more frame lines than the 2 that `Frames:` (line 31) declares",
    );
}

#[test]
fn empty_file() {
    expect_error("", 1, "empty file: expected `HIERARCHY`");
    expect_error("\n  \n", 1, "empty file");
}

#[test]
fn not_a_bvh_file() {
    expect_error("# a comment\nHIERARCHY\n", 1, "expected `HIERARCHY`, got `#`");
}

#[test]
fn duplicate_joint_name() {
    let n = line_of(&fixture(), "JOINT Leg");
    expect_error(&replace_line(n, "\tJOINT Chest"), n, "joint `Chest` already defined on line 6");
}

#[test]
fn bad_offset() {
    let n = line_of(&fixture(), "OFFSET 0 2 0");
    expect_error(
        &replace_line(n, "\t\tOFFSET 0 two 0"),
        n,
        "OFFSET of `Chest` value 2: expected a number, got `two`",
    );
}

#[test]
fn too_many_channels() {
    let n = line_of(&fixture(), "CHANNELS 3 Yrotation");
    expect_error(&replace_line(n, "CHANNELS 7 Yrotation"), n, "channel count must be 0..=6, got 7");
}

#[test]
fn varying_position_on_a_non_root_joint() {
    let f = fixture();
    let n = line_of(&f, "-3 4 5");
    // Arm's Yposition is the 10th value: 0.5 in the other frames, 0.75 here.
    expect_error(
        &replace_line(n, "-3 4 5 -170 85 100 45 -89.9 45 0.75 179 1 -1 -90 90 -90"),
        n,
        "joint `Arm` (line 10) has position channels that change",
    );
}

#[test]
fn no_frames_left_after_skipping() {
    let f = fixture();
    let n = line_of(&f, "Frames:");
    let mut lines: Vec<&str> = f.lines().collect();
    lines[n - 1] = "Frames: 1";
    lines.truncate(n + 2);
    let text = lines.join("\n");
    let err = bvh::read_cmu(&text, FILE).unwrap_err();
    assert!(
        err.to_string().starts_with(&format!("{FILE}:{}: no motion frames left", n + 2)),
        "{err}"
    );
}
