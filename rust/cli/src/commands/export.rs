//! `eigengait export`: individuals of a set file (from `eigengait generate --out`) as BVH or
//! GLB, with the export options (`export::ExportOptions`): one individual (`--index`, `--out`
//! a file) or the whole set (`--out` a folder: one file per individual and a manifest.json that
//! records the options and each file's fps, frame count and speed).
//!
//! Reconstruction: the individual's scores plus its winning sample's higher components
//! (`reconstruct::Base::winner`); an individual without a winner (Y = 0, sigma sampler) is
//! rebuilt from the mean. Written by the core's export (`export::prepare`, `export::encode`),
//! the same code as the app's export dialog.

use super::CmdResult;
use crate::model_file::load_model;
use crate::output::say;
use crate::set_file::{Individual, SetFile};
use eigengait_core::export::{self, ExportOptions, Prepared};
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{self, Base};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct ExportArgs {
    #[arg(long)]
    pub model: Option<PathBuf>,
    #[arg(long)]
    pub set: PathBuf,
    /// One individual (0-based); without it, every individual of the set into the --out folder.
    #[arg(long)]
    pub index: Option<usize>,
    /// The file (with --index) or the folder (without) to write.
    #[arg(long)]
    pub out: PathBuf,
    /// Frames per second, a whole number in 1..=240 (each cycle gets round(duration x fps) frames).
    #[arg(long, default_value = "30")]
    pub fps: String,
    /// What resampling keeps exactly: stride (feet land where they landed; the speed moves by
    /// at most half a frame's share) or speed (the gait's; the stride moves instead).
    #[arg(long, default_value = "stride")]
    pub keep: String,
    /// Gait cycles in each file, 1..=100.
    #[arg(long, default_value = "1")]
    pub cycles: String,
    /// Length unit: m or cm (GLB: m only).
    #[arg(long, default_value = "m")]
    pub units: String,
    /// Remove the horizontal root travel (the speed goes into the manifest).
    #[arg(long)]
    pub in_place: bool,
    /// Remove the heading change per cycle (a straight path).
    #[arg(long)]
    pub straight: bool,
    /// Pin planted feet by two-bone IK at detected contacts.
    #[arg(long)]
    pub foot_lock: bool,
    /// Put a rest-pose (T-pose) frame first.
    #[arg(long)]
    pub tpose: bool,
    /// bvh or glb.
    #[arg(long, default_value = "bvh")]
    pub format: String,
}

impl ExportArgs {
    /// The options, checked by the core so the messages are the app's: "parameter fps: ...".
    pub fn options(&self) -> Result<ExportOptions, Box<dyn std::error::Error>> {
        let number = |name: &str, text: &str| -> Result<Value, String> {
            text.trim()
                .parse::<f64>()
                .map(Value::from)
                .map_err(|_| format!("parameter {name}: must be a whole number (got \"{text}\")"))
        };
        let raw = json!({
            "fps": number("fps", &self.fps)?,
            "keep": self.keep,
            "cycles": number("cycles", &self.cycles)?,
            "units": self.units,
            "inPlace": self.in_place,
            "straight": self.straight,
            "footLock": self.foot_lock,
            "tpose": self.tpose,
            "format": self.format,
        });
        Ok(ExportOptions::from_json(&raw.to_string())?)
    }
}

pub fn run(args: ExportArgs, model: &Path) -> CmdResult {
    let options = args.options()?;
    let set = &args.set;
    let text = std::fs::read_to_string(set).map_err(|e| format!("{}: {e}", set.display()))?;
    let set_file: SetFile = serde_json::from_str(&text)
        .map_err(|e| format!("{}: not a set file: {}", set.display(), crate::output::clip(&e)))?;
    let model = load_model(model)?;
    let n = set_file.individuals.len();
    let Some(index) = args.index else {
        return write_set(&model, &set_file, set, &options, &args.out);
    };
    let ind = set_file.individuals.get(index).ok_or_else(|| {
        format!("parameter index: must be in 0..{n} for {} (got {index})", set.display())
    })?;
    let prepared = prepare(&model, ind, index, set, &options)?;
    write(&args.out, &export::encode(&prepared)?)?;
    report(&prepared, &args.out)?;
    Ok(())
}

fn prepare(
    model: &Model,
    ind: &Individual,
    index: usize,
    set: &Path,
    options: &ExportOptions,
) -> Result<Prepared, Box<dyn std::error::Error>> {
    let x = reconstruct::features(model, &ind.scores, Base::winner(ind.sample))
        .map_err(|e| format!("{} individual {index}: {e}", set.display()))?;
    let name = format!("individual {index}");
    let prepared = export::prepare_features(model, &x, &name, options)
        .map_err(|e| format!("{} individual {index}: {e}", set.display()))?;
    Ok(prepared)
}

fn write(path: &Path, bytes: &[u8]) -> CmdResult {
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}

fn report(p: &Prepared, path: &Path) -> CmdResult {
    for w in &p.warnings {
        eprintln!("warning: {w}");
    }
    say!(
        "wrote {}: {} frames at {} fps ({} per cycle, {:.4} s), {:.3} m/s, {}, {} kept",
        path.display(),
        p.frames,
        p.fps,
        p.frames_per_cycle,
        p.cycle_duration,
        p.speed,
        p.options.units.name(),
        p.options.keep.name()
    );
    Ok(())
}

/// Every individual into `dir` (created), numbered from 001, and `manifest.json`.
fn write_set(
    model: &Model,
    set_file: &SetFile,
    set: &Path,
    options: &ExportOptions,
    dir: &Path,
) -> CmdResult {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut motions = Vec::new();
    for (i, ind) in set_file.individuals.iter().enumerate() {
        let prepared = prepare(model, ind, i, set, options)?;
        let file = format!("{:03}-individual-{i}.{}", i + 1, options.format.extension());
        write(&dir.join(&file), &export::encode(&prepared)?)?;
        for w in &prepared.warnings {
            eprintln!("warning: {w}");
        }
        motions.push(json!({
            "file": file,
            "individual": i,
            "fps": prepared.fps,
            "frames": prepared.frames,
            "frames_per_cycle": prepared.frames_per_cycle,
            "cycle_duration_s": prepared.cycle_duration,
            "speed_m_per_s": prepared.speed,
            "warnings": prepared.warnings,
            "scores": ind.scores,
            "y": ind.y,
            "sample": ind.sample,
        }));
    }
    let manifest = json!({
        "format": "eigengait-set",
        "version": 2,
        "name": set.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default(),
        "export": options,
        "files": {
            "units": if options.units == export::Units::Cm { "centimetres" } else { "metres" },
            "up": "+Y",
            "forward": "+Z",
            "cycles": options.cycles,
            "root": if options.in_place {
                "in place: the horizontal root travel is removed; speed_m_per_s is the speed to move the character at"
            } else {
                "root motion kept: the character travels at speed_m_per_s"
            },
        },
        "seed": set_file.seed,
        "motions": motions,
    });
    let path = dir.join("manifest.json");
    write(&path, serde_json::to_string_pretty(&manifest)?.as_bytes())?;
    say!(
        "wrote {} files and manifest.json into {} ({} fps, {})",
        set_file.individuals.len(),
        dir.display(),
        options.fps,
        options.units.name()
    );
    Ok(())
}
