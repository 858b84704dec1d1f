//! Shared by the model pipeline's integration tests: where the raw CMU data and the committed
//! model are. Each test crate uses only some of it.
#![allow(dead_code)]

use eigengait_core::model::Model;
use std::path::Path;

pub const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/cmu");
pub const COMMITTED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../public/models/gait.egm");

/// The data folder, or None after saying clearly that the real-data checks are skipped.
pub fn data() -> Option<&'static Path> {
    let p = Path::new(DATA);
    p.is_dir().then_some(p).or_else(|| {
        eprintln!("SKIPPED: {DATA} is absent, the real-data checks did not run");
        None
    })
}

/// The committed model file's bytes and the model they hold.
pub fn committed() -> (Vec<u8>, Model) {
    let bytes = std::fs::read(COMMITTED).expect("the committed model public/models/gait.egm");
    let model = Model::from_bytes(&bytes).expect("the committed model loads");
    (bytes, model)
}
