//! Seeded mutations of motion files, shared by the reader fuzzing (parse_fuzz.rs) and the
//! whole-pipeline fuzzing (build_fuzz.rs).
#![allow(dead_code)]

use rand::seq::SliceRandom;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

const GARBAGE: [&str; 16] = [
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e400",
    "-1e400",
    "x",
    "1.2.3",
    "--5",
    "{",
    "1e308",
    "-1e200",
    "3e38",
    "1e-300",
    "\u{1b}[31m",
    "\u{feff}7",
];
/// Longest message a mutant may get: quoted input is cut at 60 characters, names included.
pub const MAX_MESSAGE: usize = 400;

pub fn mutate(text: &str, rng: &mut ChaCha8Rng) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for _ in 0..rng.gen_range(1..=3) {
        if lines.is_empty() {
            break;
        }
        let n = rng.gen_range(0..lines.len());
        match rng.gen_range(0..8) {
            0 => {
                lines.remove(n);
            }
            1 => {
                let copy = lines[n].clone();
                lines.insert(n, copy);
            }
            2 => {
                let m = rng.gen_range(0..lines.len());
                lines.swap(n, m);
            }
            3 => {
                let brace = if rng.gen_bool(0.5) { "{" } else { "}" };
                lines.insert(n, brace.to_string());
            }
            4 => {
                let mut words: Vec<String> =
                    lines[n].split_whitespace().map(String::from).collect();
                let numeric: Vec<usize> =
                    (0..words.len()).filter(|&i| words[i].parse::<f64>().is_ok()).collect();
                if let Some(&i) = numeric.choose(rng) {
                    words[i] = GARBAGE.choose(rng).unwrap().to_string();
                    lines[n] = words.join(" ");
                }
            }
            5 => {
                // A long token or a control character inside a line.
                let word =
                    if rng.gen_bool(0.5) { "z".repeat(100_000) } else { "\u{7}\r\u{0}".into() };
                let at = rng.gen_range(0..=lines[n].len());
                if lines[n].is_char_boundary(at) {
                    lines[n].insert_str(at, &word);
                }
            }
            6 => {
                // A byte-order mark (accepted at the start) or CRLF line ends (accepted anywhere).
                if rng.gen_bool(0.5) {
                    lines[0].insert(0, '\u{feff}');
                } else {
                    lines.iter_mut().for_each(|l| l.push('\r'));
                }
            }
            _ => {
                let joined = lines.join("\n");
                let mut cut = rng.gen_range(0..=joined.len());
                while !joined.is_char_boundary(cut) {
                    cut -= 1;
                }
                lines = joined[..cut].lines().map(String::from).collect();
            }
        }
    }
    lines.join("\n")
}
