//! What an animator picks when exporting a gait (frame rate, what resampling keeps, cycles,
//! units, root handling, foot lock, rest-pose frame, file format), validated before anything is
//! built.
//!
//! JSON (the app's export dialog, a set's manifest): every key optional, names in camelCase
//! (`fps`, `keep`, `cycles`, `units`, `inPlace`, `straight`, `footLock`, `tpose`, `format`); the
//! snake_case spellings (`in_place`, `foot_lock`) are accepted too, and an unknown key is refused.
//! Serialised (the manifest) in camelCase.

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Frame rates an export may have (frames per second, whole numbers).
pub const FPS_RANGE: std::ops::RangeInclusive<u32> = 1..=240;
/// Cycles an export may hold.
pub const CYCLES_RANGE: std::ops::RangeInclusive<u32> = 1..=100;
pub const DEFAULT_FPS: u32 = 30;
pub const DEFAULT_CYCLES: u32 = 1;

/// Length unit of everything written (offsets, root positions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Units {
    /// Metres (the core's own unit).
    #[default]
    M,
    /// Centimetres (MotionBuilder, Maya, Unreal).
    Cm,
}

impl Units {
    /// Length units per metre.
    pub fn per_metre(self) -> f64 {
        match self {
            Units::M => 1.0,
            Units::Cm => 100.0,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Units::M => "m",
            Units::Cm => "cm",
        }
    }
    /// "m" or "cm".
    ///
    /// # Errors
    /// `Error::Param` for anything else.
    pub fn parse(s: &str) -> Result<Units> {
        match s {
            "m" => Ok(Units::M),
            "cm" => Ok(Units::Cm),
            _ => Err(Error::param("units", format!("must be \"m\" or \"cm\" (got \"{s}\")"))),
        }
    }
}

/// What resampling to a whole number of frames keeps when it changes the cycle's duration (by
/// at most half a frame): speed = stride / duration, so only one of the two can stay.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Keep {
    /// The stride: feet land where they landed; the speed changes by at most 0.5 / frames per
    /// cycle.
    #[default]
    Stride,
    /// The gait's speed: the forward travel is scaled by the duration's change, so the planted
    /// foot slides by the stride's change (what `foot_lock` pins).
    Speed,
}

impl Keep {
    pub fn name(self) -> &'static str {
        match self {
            Keep::Stride => "stride",
            Keep::Speed => "speed",
        }
    }
    /// "stride" or "speed".
    ///
    /// # Errors
    /// `Error::Param` for anything else.
    pub fn parse(s: &str) -> Result<Keep> {
        match s {
            "stride" => Ok(Keep::Stride),
            "speed" => Ok(Keep::Speed),
            _ => {
                Err(Error::param("keep", format!("must be \"stride\" or \"speed\" (got \"{s}\")")))
            }
        }
    }
}

/// File format. The core writes BVH (`bvh::write`); GLB is written by the glTF writer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    #[default]
    Bvh,
    Glb,
}

impl Format {
    pub fn name(self) -> &'static str {
        match self {
            Format::Bvh => "bvh",
            Format::Glb => "glb",
        }
    }
    /// File extension, without the dot.
    pub fn extension(self) -> &'static str {
        self.name()
    }
    /// "bvh" or "glb".
    ///
    /// # Errors
    /// `Error::Param` for anything else.
    pub fn parse(s: &str) -> Result<Format> {
        match s {
            "bvh" => Ok(Format::Bvh),
            "glb" => Ok(Format::Glb),
            _ => Err(Error::param("format", format!("must be \"bvh\" or \"glb\" (got \"{s}\")"))),
        }
    }
}

/// Validated export options (see the module doc for the JSON names). Build one with
/// `ExportOptions::default()` and field updates, then `validate()`, or from JSON with
/// `ExportOptions::from_json` / serde, which validates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawOptions", rename_all = "camelCase")]
pub struct ExportOptions {
    /// Frames per second, whole, 1..=240. Default 30.
    pub fps: u32,
    /// What resampling keeps exactly, the stride or the speed. Default the stride.
    pub keep: Keep,
    /// Gait cycles in the file, 1..=100. Default 1.
    pub cycles: u32,
    pub units: Units,
    /// Horizontal root travel removed (the character walks on the spot).
    pub in_place: bool,
    /// Heading change per cycle removed (a straight path).
    pub straight: bool,
    /// Planted feet pinned by two-bone IK at detected contacts.
    pub foot_lock: bool,
    /// A rest-pose (calibration, near T-pose) frame before the motion.
    pub tpose: bool,
    pub format: Format,
}

impl Default for ExportOptions {
    fn default() -> Self {
        ExportOptions {
            fps: DEFAULT_FPS,
            keep: Keep::default(),
            cycles: DEFAULT_CYCLES,
            units: Units::M,
            in_place: false,
            straight: false,
            foot_lock: false,
            tpose: false,
            format: Format::Bvh,
        }
    }
}

impl ExportOptions {
    /// Checks the numeric ranges (the enums are valid by construction).
    ///
    /// # Errors
    /// `Error::Param` naming the option and its range.
    pub fn validate(&self) -> Result<()> {
        if !FPS_RANGE.contains(&self.fps) {
            return Err(fps_error(&self.fps.to_string()));
        }
        if !CYCLES_RANGE.contains(&self.cycles) {
            return Err(cycles_error(&self.cycles.to_string()));
        }
        // glTF 2.0 defines its unit as the metre; a file in centimetres would import 100x too big.
        if self.format == Format::Glb && self.units != Units::M {
            return Err(Error::param(
                "units",
                "a GLB is always in metres (glTF 2.0 defines the unit); cm is for BVH",
            ));
        }
        Ok(())
    }

    /// Options from a JSON object (the export dialog's). Errors name the option and its range.
    ///
    /// # Errors
    /// `Error::Param` naming the option (or "export options" for JSON that does not parse).
    pub fn from_json(text: &str) -> Result<ExportOptions> {
        serde_json::from_str(text).map_err(|e| {
            // Our own check's message comes back inside serde's, with a position added.
            let m = e.to_string();
            let ours = m.strip_prefix("parameter ").and_then(|rest| rest.split_once(": "));
            match ours {
                Some((name, message)) => {
                    let message = message.rsplit_once(" at line ").map_or(message, |(m, _)| m);
                    Error::param(name, message)
                }
                None => Error::param("export options", format!("not valid options JSON: {m}")),
            }
        })
    }
}

fn fps_error(got: &str) -> Error {
    Error::param(
        "fps",
        format!(
            "must be a whole number of frames per second in {}..={} (got {got})",
            FPS_RANGE.start(),
            FPS_RANGE.end()
        ),
    )
}

fn cycles_error(got: &str) -> Error {
    Error::param(
        "cycles",
        format!(
            "must be a whole number of cycles in {}..={} (got {got})",
            CYCLES_RANGE.start(),
            CYCLES_RANGE.end()
        ),
    )
}

/// The JSON as written, before validation: numbers as f64 so that 30.5 gets our message, not
/// serde's.
#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct RawOptions {
    fps: Option<f64>,
    keep: Option<String>,
    cycles: Option<f64>,
    units: Option<String>,
    #[serde(alias = "in_place")]
    in_place: Option<bool>,
    straight: Option<bool>,
    #[serde(alias = "foot_lock")]
    foot_lock: Option<bool>,
    tpose: Option<bool>,
    format: Option<String>,
}

/// A whole number in `range`, or the option's error.
fn whole(v: f64, range: &std::ops::RangeInclusive<u32>, err: fn(&str) -> Error) -> Result<u32> {
    let ok =
        v.is_finite() && v.fract() == 0.0 && v >= *range.start() as f64 && v <= *range.end() as f64;
    if ok {
        Ok(v as u32)
    } else {
        // 1e300 written out in full would be a 300-digit message.
        let shown = if v.abs() < 1e15 { v.to_string() } else { format!("{v:e}") };
        Err(err(&shown))
    }
}

impl TryFrom<RawOptions> for ExportOptions {
    type Error = Error;
    fn try_from(raw: RawOptions) -> Result<ExportOptions> {
        let d = ExportOptions::default();
        let options = ExportOptions {
            fps: raw.fps.map_or(Ok(d.fps), |v| whole(v, &FPS_RANGE, fps_error))?,
            keep: raw.keep.as_deref().map_or(Ok(d.keep), Keep::parse)?,
            cycles: raw.cycles.map_or(Ok(d.cycles), |v| whole(v, &CYCLES_RANGE, cycles_error))?,
            units: raw.units.as_deref().map_or(Ok(d.units), Units::parse)?,
            in_place: raw.in_place.unwrap_or(d.in_place),
            straight: raw.straight.unwrap_or(d.straight),
            foot_lock: raw.foot_lock.unwrap_or(d.foot_lock),
            tpose: raw.tpose.unwrap_or(d.tpose),
            format: raw.format.as_deref().map_or(Ok(d.format), Format::parse)?,
        };
        options.validate()?;
        Ok(options)
    }
}
