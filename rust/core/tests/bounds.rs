//! Issue 9's reproducers for the motion readers: finite but absurd values refused with file,
//! line and bound; a UTF-8 byte-order mark and CRLF accepted; messages that quote at most ~60
//! characters with control characters escaped; invalid UTF-8 located; deep or huge hierarchies
//! refused at once. Fixtures always; the real CMU files (07_01) too when they are present.

use eigengait_core::bounds::{self, MAX_DEPTH, MAX_JOINTS};
use eigengait_core::error::QUOTE_CHARS;
use eigengait_core::{asf, bvh, dataset, Error};
use std::path::Path;

mod hierarchy_support;
use hierarchy_support::hierarchy;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures");
const CMU: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/cmu");

fn fixture(p: &str) -> String {
    std::fs::read_to_string(Path::new(FIXTURES).join(p)).unwrap()
}

fn real(p: &str) -> Option<String> {
    let path = Path::new(CMU).join(p);
    let text = std::fs::read_to_string(&path).ok();
    if text.is_none() {
        println!("SKIPPED the real-data case: {} is absent", path.display());
    }
    text
}

/// The parse error of `r`, checked to name `file` and `line` and to say `says`.
fn refused<T>(r: Result<T, Error>, file: &str, line: usize, says: &[&str]) -> String {
    let e = match r {
        Ok(_) => panic!("accepted; expected {file}:{line} saying {says:?}"),
        Err(e) => e,
    };
    let Error::Parse { at, message } = &e else { panic!("not a parse error: {e}") };
    assert_eq!((at.file.as_str(), at.line), (file, line), "{e}");
    for s in says {
        assert!(message.contains(s), "`{e}` does not say `{s}`");
    }
    e.to_string()
}

/// Every motion line of a BVH with value `column` (0-based) replaced by `v`; the first
/// motion line's number.
fn bvh_column(text: &str, column: usize, v: &str, only_frame: Option<usize>) -> (String, usize) {
    let lines: Vec<&str> = text.lines().collect();
    let first = lines.iter().position(|l| l.starts_with("Frame Time")).unwrap() + 1;
    let out: Vec<String> = lines
        .iter()
        .enumerate()
        .map(|(i, l)| {
            if i < first || only_frame.is_some_and(|f| f != i - first) {
                return l.to_string();
            }
            let mut w: Vec<&str> = l.split_whitespace().collect();
            w[column] = v;
            w.join(" ")
        })
        .collect();
    (out.join("\n"), first + 1 + only_frame.unwrap_or(0))
}

#[test]
fn absurd_root_height_in_every_frame_is_refused() {
    let (text, line) = bvh_column(&fixture("bvh/orders.bvh"), 1, "1e308", None);
    let says = [
        "`1e308` is outside the plausible range [-1000000, 1000000] length units",
        "Pelvis Yposition",
    ];
    refused(bvh::parse(&text, "o.bvh"), "o.bvh", line, &says);
    if let Some(t) = real("07_01.bvh") {
        let (text, line) = bvh_column(&t, 1, "1e308", None);
        refused(bvh::read_cmu(&text, "07_01.bvh"), "07_01.bvh", line, &["Hips Yposition"]);
    }
}

#[test]
fn absurd_value_in_one_frame_is_refused_with_its_line() {
    for v in ["1e200", "1e300", "-2e6"] {
        let (text, line) = bvh_column(&fixture("bvh/orders.bvh"), 2, v, Some(1));
        refused(
            bvh::parse(&text, "o.bvh"),
            "o.bvh",
            line,
            &["frame 2, value 3", "plausible range"],
        );
    }
    if let Some(t) = real("07_01.bvh") {
        let (text, line) = bvh_column(&t, 1, "1e200", Some(100));
        refused(bvh::read_cmu(&text, "07_01.bvh"), "07_01.bvh", line, &["frame 101, value 2"]);
    }
}

#[test]
fn absurd_rotation_is_refused_in_bvh_and_amc() {
    let (text, line) = bvh_column(&fixture("bvh/orders.bvh"), 4, "1e308", Some(2));
    let says = ["plausible range [-36000, 36000] degrees", "Pelvis Yrotation"];
    refused(bvh::parse(&text, "o.bvh"), "o.bvh", line, &says);
    // Unwrapped angles of a few turns stay fine.
    let (text, _) = bvh_column(&fixture("bvh/orders.bvh"), 4, "1440", None);
    bvh::parse(&text, "o.bvh").unwrap();
    let asf_text = fixture("asf/tiny.asf");
    let amc = fixture("asf/tiny.amc").replace("lfemur 90", "lfemur 1e308");
    let line = amc.lines().position(|l| l == "lfemur 1e308").unwrap() + 1;
    let r = asf::read(&asf_text, "t.asf", &amc, "t.amc");
    refused(r, "t.amc", line, &["`lfemur` Xrotation: `1e308`", "[-36000, 36000] degrees"]);
}

#[test]
fn absurd_amc_root_translation_is_refused() {
    let asf_text = fixture("asf/tiny.asf");
    let amc = fixture("asf/tiny.amc").replace("root 1 2 3", "root 1 1e308 3");
    let line = amc.lines().position(|l| l.starts_with("root 1 1e308")).unwrap() + 1;
    let says = ["`root` Yposition: `1e308` is outside the plausible range"];
    refused(asf::read(&asf_text, "t.asf", &amc, "t.amc"), "t.amc", line, &says);
    if let (Some(a), Some(m)) = (real("asfamc/07.asf"), real("asfamc/07_01.amc")) {
        let lines: Vec<String> = m
            .lines()
            .map(|l| match l.strip_prefix("root ") {
                Some(rest) => {
                    let mut w: Vec<&str> = rest.split_whitespace().collect();
                    w[1] = "1e308";
                    format!("root {}", w.join(" "))
                }
                None => l.to_string(),
            })
            .collect();
        let line = lines.iter().position(|l| l.starts_with("root")).unwrap() + 1;
        let r = asf::read(&a, "07.asf", &lines.join("\n"), "07_01.amc");
        refused(r, "07_01.amc", line, &["`root` Yposition"]);
    }
}

#[test]
fn every_other_field_has_its_bound() {
    let bvh_text = fixture("bvh/orders.bvh");
    let bvh_cases = [
        ("OFFSET 0 2 0", "OFFSET 0 2e300 0", "OFFSET of `Chest` value 2"),
        ("OFFSET 2 0 0", "OFFSET 2 0 -1e7", "End Site OFFSET value 3"),
        ("Frame Time: 0.0333333", "Frame Time: 1e-300", "Frame Time: `1e-300`"),
    ];
    for (from, to, says) in bvh_cases {
        let text = bvh_text.replacen(from, to, 1);
        let line = text.lines().position(|l| l.trim() == to).unwrap() + 1;
        refused(bvh::parse(&text, "o.bvh"), "o.bvh", line, &[says, "plausible range"]);
    }
    let asf_text = fixture("asf/tiny.asf");
    let amc = fixture("asf/tiny.amc");
    let asf_cases = [
        ("length 2", "length 1e308", "bone length: `1e308`"),
        ("length 2", "length -2", "bone length: `-2`"),
        ("direction 0 -1 0", "direction 0 -5 0", "bone direction length: 5 is"),
        ("axis 0 0 90  XYZ", "axis 0 1e308 90  XYZ", "bone axis: `1e308`"),
        ("position 0 0 0", "position 0 1e9 0", "root position: `1e9`"),
        ("orientation 0 0 0", "orientation 0 0 -1e5", "root orientation: `-1e5`"),
        ("mass 1.0", "mass 1e308", "units mass: `1e308`"),
    ];
    for (from, to, says) in asf_cases {
        let text = asf_text.replacen(from, to, 1);
        let line = text.lines().position(|l| l.trim() == to).unwrap() + 1;
        let r = asf::read(&text, "t.asf", &amc, "t.amc");
        refused(r, "t.asf", line, &[says, "plausible range"]);
    }
    // In radians the rotation bound is 200 pi.
    let radians = asf_text.replace("angle deg", "angle rad").replace("axis 0 0 90", "axis 0 0 1.5");
    let amc_rad = amc.replace(":DEGREES", ":RADIANS").replace("lfemur 90", "lfemur 700");
    let line = amc_rad.lines().position(|l| l == "lfemur 700").unwrap() + 1;
    let r = asf::read(&radians, "t.asf", &amc_rad, "t.amc");
    refused(r, "t.amc", line, &["[-628.319, 628.319] radians"]);
    assert_eq!(bounds::RADIANS.max, 200.0 * std::f64::consts::PI);
}

#[test]
fn a_byte_order_mark_and_crlf_are_accepted() {
    let crlf = |t: &str| t.replace('\n', "\r\n");
    let bom = |t: &str| format!("\u{feff}{t}");
    let bvh_text = fixture("bvh/orders.bvh");
    let plain = bvh::parse(&bvh_text, "o.bvh").unwrap();
    assert_eq!(bvh::parse(&bom(&bvh_text), "o.bvh").unwrap(), plain);
    assert_eq!(bvh::parse(&bom(&crlf(&bvh_text)), "o.bvh").unwrap(), plain);
    let (asf_text, amc) = (fixture("asf/tiny.asf"), fixture("asf/tiny.amc"));
    let plain = asf::read(&asf_text, "t.asf", &amc, "t.amc").unwrap();
    let marked = asf::read(&bom(&crlf(&asf_text)), "t.asf", &bom(&crlf(&amc)), "t.amc").unwrap();
    assert_eq!(marked, plain);
    // A mark anywhere else is not whitespace; the message shows it.
    let e = refused(bvh::parse(&format!("\u{feff}\u{feff}{bvh_text}"), "o.bvh"), "o.bvh", 1, &[]);
    assert!(e.contains("got `\\u{feff}HIERARCHY`"), "{e}");
}

#[test]
fn messages_quote_a_bounded_and_escaped_part_of_the_input() {
    let bvh_text = fixture("bvh/orders.bvh");
    let token = "x".repeat(1 << 20);
    let e =
        refused(bvh::parse(&bvh_text.replacen("HIERARCHY", &token, 1), "o.bvh"), "o.bvh", 1, &[]);
    assert!(e.len() < 200, "{} characters: {}", e.len(), &e[..200]);
    assert!(e.contains(&format!("{}... (1048576 bytes)", "x".repeat(QUOTE_CHARS))), "{e}");
    let ansi = bvh_text.replacen("OFFSET 0 2 0", "OFFSET 0 \u{1b}[2J\u{1b}[31m 0", 1);
    let line = ansi.lines().position(|l| l.contains('\u{1b}')).unwrap() + 1;
    let e = refused(bvh::parse(&ansi, "o.bvh"), "o.bvh", line, &["`\\u{1b}[2J\\u{1b}[31m`"]);
    assert!(!e.chars().any(char::is_control), "{e:?}");
    // A joint name is input too.
    let long_name =
        bvh_text.replace("Chest", &"C".repeat(5000)).replacen("OFFSET 0 2 0", "OFFSET 0 x 0", 1);
    let line = long_name.lines().position(|l| l.trim() == "OFFSET 0 x 0").unwrap() + 1;
    let e = refused(bvh::parse(&long_name, "o.bvh"), "o.bvh", line, &["5000 bytes"]);
    assert!(e.len() < 300, "{e}");
    let asf_text =
        fixture("asf/tiny.asf").replace("name lfemur", &format!("name {}", "\u{7}".repeat(100)));
    let r = asf::read(&asf_text, "t.asf", &fixture("asf/tiny.amc"), "t.amc");
    let e = r.unwrap_err().to_string();
    assert!(!e.chars().any(char::is_control) && e.len() < 600, "{e:?}");
}

#[test]
fn invalid_utf8_is_refused_with_its_line() {
    let dir = std::env::temp_dir().join(format!("eigengait-utf8-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("INDEX.tsv"), "file\tsubject\ttrial\tlabel\nx.bvh\t01\t01\twalk\n")
        .unwrap();
    let mut bytes = fixture("bvh/orders.bvh").into_bytes();
    let at = bytes.iter().enumerate().filter(|(_, b)| **b == b'\n').nth(6).unwrap().0 + 3;
    bytes[at] = 0xff;
    std::fs::write(dir.join("x.bvh"), &bytes).unwrap();
    let trials = dataset::list(&dir).unwrap();
    let r = trials[0].load();
    std::fs::remove_dir_all(&dir).unwrap();
    refused(r, "x.bvh", 8, &["not UTF-8 text: byte 0xff at column 3"]);
}

#[test]
fn deep_or_huge_hierarchies_are_refused_at_once() {
    // Issue 9: 100,000 nested joints took 83 s (a scan of every earlier name per joint).
    let line = 2 + 4 * MAX_DEPTH;
    let says = format!("joints nest more than {MAX_DEPTH} deep");
    refused(bvh::parse(&hierarchy(100_000, true), "d.bvh"), "d.bvh", line, &[&says]);
    let line = 1 + 5 * MAX_JOINTS;
    let says = format!("more than {MAX_JOINTS} joints");
    refused(bvh::parse(&hierarchy(100_000, false), "w.bvh"), "w.bvh", line, &[&says]);
    assert_eq!(
        bvh::parse(&hierarchy(MAX_DEPTH - 1, true), "d.bvh").unwrap().joints.len(),
        MAX_DEPTH
    );
    assert_eq!(
        bvh::parse(&hierarchy(MAX_JOINTS - 1, false), "w.bvh").unwrap().joints.len(),
        MAX_JOINTS
    );
}

#[test]
fn deep_asf_hierarchies_are_refused() {
    let n = MAX_DEPTH + 1;
    let mut asf_text = String::from(":units\n  length 0.45\n  angle deg\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n:bonedata\n");
    for i in 0..n {
        asf_text.push_str(&format!(
            "begin\nname b{i}\ndirection 0 1 0\nlength 1\naxis 0 0 0 XYZ\nend\n"
        ));
    }
    asf_text.push_str(":hierarchy\nbegin\nroot b0\n");
    for i in 1..n {
        asf_text.push_str(&format!("b{} b{i}\n", i - 1));
    }
    asf_text.push_str("end\n");
    let line = asf_text.lines().position(|l| l == ":hierarchy").unwrap() + 1;
    let says = format!(
        "bone `b{MAX_DEPTH}` (line {}) lies more than {MAX_DEPTH} bones below root",
        8 + 6 * MAX_DEPTH
    );
    refused(asf::parse_asf(&asf_text, "d.asf"), "d.asf", line, &[&says]);
}
