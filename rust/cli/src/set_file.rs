//! The set file `eigengait generate --out` writes and `eigengait export` reads:
//! `{"params": {"alpha", "threshold", "dims", "method", "blend"}, "seed",
//! "individuals": [{"scores": [dims numbers, score units], "y", "sample": j | null}]}`.

use eigengait_core::sampler::Generator;
use serde::{Deserialize, Serialize};

/// One individual of a set file.
#[derive(Serialize, Deserialize)]
pub struct Individual {
    pub scores: Vec<f64>,
    pub y: f64,
    pub sample: Option<usize>,
}

#[derive(Serialize, Deserialize)]
pub struct SetParams {
    pub alpha: f64,
    pub threshold: f64,
    pub dims: usize,
    pub method: String,
    #[serde(default)]
    pub blend: Option<f64>,
}

#[derive(Serialize, Deserialize)]
pub struct SetFile {
    pub params: SetParams,
    pub seed: u64,
    pub individuals: Vec<Individual>,
}

/// The set file of a finished run.
pub fn set_file(g: &Generator) -> SetFile {
    let p = g.params();
    let set = g.set();
    SetFile {
        params: SetParams {
            alpha: p.alpha,
            threshold: p.threshold,
            dims: p.dims,
            method: p.method.name().into(),
            blend: p.blend,
        },
        seed: p.seed,
        individuals: (0..set.len())
            .map(|i| Individual {
                scores: set.row(i).to_vec(),
                y: set.y()[i],
                sample: set.sample(i),
            })
            .collect(),
    }
}
