//! `eigengait export`: one individual of a set file (from `eigengait generate --out`) as BVH.
//!
//! Reconstruction: the individual's scores plus its winning sample's higher components
//! (`reconstruct::Base::winner`); an individual without a winner (Y = 0, sigma sampler) is
//! rebuilt from the mean. One cycle, which loops.

use super::CmdResult;
use crate::model_file::load_model;
use crate::set_file::SetFile;
use eigengait_core::reconstruct::{self, Base};
use std::path::Path;

pub fn run(model: &Path, set: &Path, index: usize, out: &Path) -> CmdResult {
    let text = std::fs::read_to_string(set).map_err(|e| format!("{}: {e}", set.display()))?;
    let set_file: SetFile = serde_json::from_str(&text)
        .map_err(|e| format!("{}: not a set file: {}", set.display(), crate::output::clip(&e)))?;
    let n = set_file.individuals.len();
    let ind = set_file.individuals.get(index).ok_or_else(|| {
        format!("parameter index: must be in 0..{n} for {} (got {index})", set.display())
    })?;
    let model = load_model(model)?;
    let x = reconstruct::features(&model, &ind.scores, Base::winner(ind.sample))
        .map_err(|e| format!("{} individual {index}: {e}", set.display()))?;
    let motion = reconstruct::motion(&model, &x, 1)
        .map_err(|e| format!("{} individual {index}: {e}", set.display()))?;
    let bvh = eigengait_core::bvh::write(&reconstruct::to_source(
        &motion,
        &format!("eigengait individual {index}"),
    ));
    crate::output::write_file(out, bvh.as_bytes())
}
