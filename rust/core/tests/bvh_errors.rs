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

/// One broken input: what it breaks, the text, the line the error must name and what it must say.
struct Case {
    what: &'static str,
    text: String,
    line: usize,
    says: String,
}

fn case(what: &'static str, text: String, line: usize, says: impl Into<String>) -> Case {
    Case { what, text, line, says: says.into() }
}

fn cases() -> Vec<Case> {
    let f = fixture();
    let lines: Vec<&str> = f.lines().collect();
    let last = lines.len();
    let values = line_of(&f, "1.5 -2");
    let frame_time = line_of(&f, "Frame Time:");
    let channels = line_of(&f, "CHANNELS 3 Yrotation");
    let motion = line_of(&f, "MOTION");
    let frames = line_of(&f, "Frames:");
    let short = lines[last - 1].rsplit_once(' ').unwrap().0.to_string();
    let mut out = vec![
        case(
            "truncated motion block",
            lines[..last - 1].join("\n"),
            last - 1,
            "file ends after 2 of the 3 frames",
        ),
        case(
            "wrong number of values on a frame line",
            replace_line(last, &short),
            last,
            "frame 3 has 15 values, expected 16",
        ),
        case(
            "non-numeric value",
            replace_line(values, "1.5 -2 0.25 10 20 x3 -40 50 -60 0.5 70 -80 89 15 -25 35"),
            values,
            "value 6: expected a number, got `x3` (Pelvis Zrotation)",
        ),
        case(
            "missing frame time",
            replace_line(frame_time, ""),
            frame_time + 1,
            "expected `Frame Time: <seconds>`",
        ),
        case(
            "frame time must be plausible",
            replace_line(frame_time, "Frame Time: 0"),
            frame_time,
            "Frame Time: `0` is outside the plausible range [0.0001, 1] seconds",
        ),
        case(
            "frame time of 30 s",
            replace_line(frame_time, "Frame Time: 30"),
            frame_time,
            "plausible range",
        ),
        case(
            "unknown channel name",
            replace_line(channels, "CHANNELS 3 Yrotation Xrotation Wrotation"),
            channels,
            "unknown channel `Wrotation`",
        ),
        case(
            "a second root",
            replace_line(
                motion,
                "ROOT Other\n{\n\tOFFSET 0 0 0\n\tCHANNELS 1 Xrotation\n}\nMOTION",
            ),
            motion,
            "a second ROOT",
        ),
        // Dropping the root's `}` makes MOTION appear inside the root.
        case(
            "missing closing brace",
            replace_line(motion - 1, ""),
            motion,
            "expected `JOINT`, `End Site` or `}` in `Pelvis`, got `MOTION`",
        ),
        case(
            "extra closing brace",
            replace_line(motion, "}\nMOTION"),
            motion,
            "expected `MOTION` after the root's closing `}`, got `}`",
        ),
        case(
            "file ends inside the hierarchy",
            lines[..9].join("\n"),
            9,
            "file ends inside joint `Chest`",
        ),
        case(
            "negative frame count",
            replace_line(frames, "Frames: -3"),
            frames,
            "Frames must be >= 0, got -3",
        ),
        case(
            "more frames than declared",
            replace_line(frames, "Frames: 2"),
            last,
            "more frame lines than the 2 that `Frames:` (line 31) declares",
        ),
        case("empty file", String::new(), 1, "empty file: expected `HIERARCHY`"),
        case("blank file", "\n  \n".into(), 1, "empty file"),
        case(
            "not a BVH file",
            "# a comment\nHIERARCHY\n".into(),
            1,
            "expected `HIERARCHY`, got `#`",
        ),
        case(
            "duplicate joint name",
            replace_line(line_of(&f, "JOINT Leg"), "\tJOINT Chest"),
            line_of(&f, "JOINT Leg"),
            "joint `Chest` already defined on line 6",
        ),
        case(
            "bad offset",
            replace_line(line_of(&f, "OFFSET 0 2 0"), "\t\tOFFSET 0 two 0"),
            line_of(&f, "OFFSET 0 2 0"),
            "OFFSET of `Chest` value 2: expected a number, got `two`",
        ),
        case(
            "too many channels",
            replace_line(channels, "CHANNELS 7 Yrotation"),
            channels,
            "channel count must be 0..=6, got 7",
        ),
        // Arm's Yposition is the 10th value: 0.5 in the other frames, 0.75 here.
        case(
            "varying position on a non-root joint",
            replace_line(
                line_of(&f, "-3 4 5"),
                "-3 4 5 -170 85 100 45 -89.9 45 0.75 179 1 -1 -90 90 -90",
            ),
            line_of(&f, "-3 4 5"),
            "joint `Arm` (line 10) has position channels that change",
        ),
    ];
    for bad in ["nan", "inf", "-infinity", "1e400"] {
        out.push(case(
            "a value that is not finite",
            replace_line(
                values,
                &format!("1.5 -2 0.25 10 20 30 -40 50 -60 0.5 70 -80 89 15 {bad} 35"),
            ),
            values,
            format!("`{bad}` is not a finite number (Leg Zrotation)"),
        ));
    }
    out
}

#[test]
fn fixture_itself_reads() {
    assert_eq!(bvh::parse(&fixture(), FILE).unwrap().frame_count(), 3);
}

#[test]
fn every_broken_case_names_the_file_the_line_and_what_was_expected() {
    for Case { what, text, line, says } in cases() {
        let err = match bvh::parse(&text, FILE).and_then(|b| b.to_source_motion(0)) {
            Ok(_) => panic!("{what}: accepted; expected an error at line {line} saying `{says}`"),
            Err(e) => e,
        };
        let Error::Parse { at, message } = &err else { panic!("{what}: not a parse error: {err}") };
        assert_eq!(at.file, FILE, "{what}: {err}");
        assert_eq!(at.line, line, "{what}: {err}");
        assert!(message.contains(&says), "{what}: `{err}` does not say `{says}`");
        assert!(
            err.to_string().starts_with(&format!("{FILE}:{line}: ")) || line == 0,
            "{what}: {err}"
        );
    }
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
