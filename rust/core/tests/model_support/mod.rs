//! Shared by the model pipeline's integration tests: where the raw CMU data is, if anywhere.

use std::path::Path;

pub const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/cmu");

/// The data folder, or None after saying clearly that the real-data checks are skipped.
pub fn data() -> Option<&'static Path> {
    let p = Path::new(DATA);
    p.is_dir().then_some(p).or_else(|| {
        eprintln!("SKIPPED: {DATA} is absent, the real-data checks did not run");
        None
    })
}
