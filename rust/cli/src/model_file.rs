//! Where the CLI finds its files by default, and the model file read with its path named in
//! every error: what every command that takes `--model` shares.

use eigengait_core::model::Model;
use std::path::{Path, PathBuf};

/// The committed model's path, relative to the project root.
pub const DEFAULT_MODEL: &str = "public/models/gait.egm";
/// The raw CMU data, relative to the project root.
pub const DEFAULT_DATA: &str = "../shared/data/cmu";

/// `--model`, or the committed model when it is not given.
pub fn model_path(p: Option<PathBuf>) -> PathBuf {
    p.unwrap_or_else(|| PathBuf::from(DEFAULT_MODEL))
}

/// Reads a model file, naming the path on failure.
pub fn load_model(path: &Path) -> Result<Model, Box<dyn std::error::Error>> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    Model::from_bytes(&bytes).map_err(|e| format!("{}: {e}", path.display()).into())
}
