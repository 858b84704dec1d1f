//! Eigengait core: real gait cycles to a PCA model, a fuzzy evaluation of score space and a
//! genetic algorithm that fills it. Pure Rust; nothing here knows about JavaScript.
//!
//! The flow is one-way, one module a step:
//! motion files (`bvh`, `asf`) -> `motion` (one source representation) -> `skeleton`
//! (canonical skeleton, retargeting, forward kinematics) -> `cycles` (gait cycles, 64 frames)
//! -> `features` -> `pca` -> `model` (the file in `public/models/`) -> `fuzzy` -> `ga` / `direct`
//! / `sampler` -> `reconstruct` -> `metrics`.

pub mod error;
pub mod motion;

pub use error::{Error, Result};
