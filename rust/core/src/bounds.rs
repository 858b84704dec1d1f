//! Plausibility bounds on every value the motion readers take from a file (docs/CONTRACTS.md).
//!
//! A value can be a valid finite number and still nonsense for human motion capture: a root
//! height of 1e308 overflows later arithmetic and yields a model whose sample stands at 0 m.
//! Each bound is far outside what any capture could hold (the CMU data stays below 60 length
//! units of root travel, 8 units of bone length and 510 degrees of rotation), so only broken
//! or hostile files meet them; each is refused with the file, the line and the bound.

use crate::error::{quote, Error, Result};
use crate::words;
use std::fmt;

/// A closed range of plausible values with its unit, for messages.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
}

/// Positions, offsets and root translations, in the file's own length unit: a kilometre in
/// millimetres, 56 km in CMU units (inches * 0.45).
pub const POSITION: Bound = Bound { min: -1e6, max: 1e6, unit: "length units" };
/// ASF bone lengths, in the file's length unit.
pub const BONE_LENGTH: Bound = Bound { min: 0.0, max: 1e6, unit: "length units" };
/// Rotation angles: 100 full turns either way, room for unwrapped angles of long spinning clips.
pub const DEGREES: Bound = Bound { min: -36_000.0, max: 36_000.0, unit: "degrees" };
pub const RADIANS: Bound = Bound {
    min: -200.0 * std::f64::consts::PI,
    max: 200.0 * std::f64::consts::PI,
    unit: "radians",
};
/// Seconds per frame: 10 kHz to 1 Hz.
pub const FRAME_TIME: Bound = Bound { min: 1e-4, max: 1.0, unit: "seconds" };
/// ASF `:units length` and `mass` multipliers (CMU: 0.45 and 1).
pub const UNITS: Bound = Bound { min: 1e-3, max: 1e3, unit: "" };
/// Length of an ASF bone `direction`, which Acclaim defines as a unit vector.
pub const DIRECTION_LENGTH: Bound = Bound { min: 0.99, max: 1.01, unit: "" };

/// Joints nested inside one another (BVH) or bones below root (ASF): a human skeleton with
/// every finger joint is about 10 deep; deeper files are refused before any per-joint work.
pub const MAX_DEPTH: usize = 256;
/// Joints (BVH) or bones (ASF) in one skeleton: a full-body rig with fingers and face has a
/// few hundred. Every frame holds a rotation per joint, so without this bound a few megabytes
/// of joints with no channels would become gigabytes of frames.
pub const MAX_JOINTS: usize = 1000;

/// Longest bone of a retargeted skeleton, metres (a human's is under 0.6 m).
pub const BONE_METRES: f64 = 10.0;
/// Hips height above the floor in a gait cycle, metres: either way, beyond any stairs or stage.
pub const ROOT_HEIGHT_METRES: f64 = 50.0;
/// Characters of a trial's file, subject or trial name (they become the model's sample names).
pub const NAME_CHARS: usize = 64;

/// A name as the model stores it: 1 to `NAME_CHARS` printable characters.
pub fn is_plausible_name(name: &str) -> bool {
    let n = name.chars().count();
    (1..=NAME_CHARS).contains(&n) && name.chars().all(crate::error::is_printable)
}

impl Bound {
    pub fn contains(&self, v: f64) -> bool {
        (self.min..=self.max).contains(&v)
    }

    /// Parses `word` as a finite number within the bound; `what` names the field.
    ///
    /// # Errors
    /// `Error::Parse` at `file:line` when `word` is not a finite number or lies outside.
    pub fn read(&self, file: &str, line: usize, word: &str, what: &str) -> Result<f64> {
        let v = words::number(file, line, word, what)?;
        self.check(file, line, v, &format!("`{}`", quote(word)), what)
    }

    /// Checks a value already read; `shown` is how the message writes it.
    ///
    /// # Errors
    /// `Error::Parse` at `file:line` naming `what`, the value and the bound when it lies outside.
    pub fn check(&self, file: &str, line: usize, v: f64, shown: &str, what: &str) -> Result<f64> {
        if self.contains(v) {
            Ok(v)
        } else {
            Err(Error::parse(
                file,
                line,
                format!("{what}: {shown} is outside the plausible range {self}"),
            ))
        }
    }
}

impl fmt::Display for Bound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (lo, hi) = (crate::error::number(self.min), crate::error::number(self.max));
        if self.unit.is_empty() {
            write!(f, "[{lo}, {hi}]")
        } else {
            write!(f, "[{lo}, {hi}] {}", self.unit)
        }
    }
}

/// The rotation bound for angles in degrees or in radians.
pub fn angle(degrees: bool) -> Bound {
    if degrees {
        DEGREES
    } else {
        RADIANS
    }
}
