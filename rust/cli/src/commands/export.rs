//! `eigengait export`: one individual of a set file (from `eigengait generate --out`) as BVH.
//!
//! Reconstruction: the individual's scores plus its winning sample's higher components
//! (`reconstruct::Mode::Sample`); an individual without a winner (Y = 0, sigma sampler) is
//! rebuilt from the mean. One cycle, which loops, written by the core's export (`export::prepare`,
//! `export::encode`), the same code as the app's export dialog.

use super::evaluate::load_model;
use super::generate::SetFile;
use super::CmdResult;
use eigengait_core::export;
use eigengait_core::reconstruct::{self, Mode};
use std::path::Path;

pub fn run(model: &Path, set: &Path, index: usize, out: &Path) -> CmdResult {
    let text = std::fs::read_to_string(set).map_err(|e| format!("{}: {e}", set.display()))?;
    let set_file: SetFile = serde_json::from_str(&text)
        .map_err(|e| format!("{}: not a set file: {e}", set.display()))?;
    let n = set_file.individuals.len();
    let ind = set_file.individuals.get(index).ok_or_else(|| {
        format!("parameter index: must be in 0..{n} for {} (got {index})", set.display())
    })?;
    let model = load_model(model)?;
    let mode = if ind.sample.is_some() { Mode::Sample } else { Mode::Mean };
    let x = reconstruct::features(&model, &ind.scores, ind.sample, mode)
        .map_err(|e| format!("{} individual {index}: {e}", set.display()))?;
    // The default export options until the flags arrive: 30 fps, one cycle, metres, BVH.
    let options = export::ExportOptions::default();
    let prepared = export::prepare_features(&model, &x, &format!("individual {index}"), &options)?;
    let bytes = export::encode(&prepared)?;
    std::fs::write(out, bytes).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(())
}
