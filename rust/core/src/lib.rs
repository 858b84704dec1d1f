//! Eigengait core: real gait cycles to a PCA model, a fuzzy evaluation of score space and a
//! genetic algorithm that fills it. Pure Rust; nothing here knows about JavaScript.
//!
//! The flow is one-way, one module a step:
//! motion files (`bvh`, `asf`, found by `dataset`) -> `motion` (one source representation) ->
//! `skeleton` (canonical skeleton, retargeting, forward kinematics) -> `cycles` (gait cycles,
//! 64 frames) -> `features` -> `pca` -> `model` (the file in `public/models/`) -> `fuzzy` ->
//! `ga` / `direct` / `sampler` (sharing `accepted` and `blend`) -> `reconstruct` (and `basis`, its GPU form)
//! -> `metrics` and `export` (a cycle as an animator's file: `footlock` pins its feet; `glb`
//! and `bvh::write` serialise it).

#![warn(clippy::missing_errors_doc)]

pub mod bounds;
pub mod error;
pub mod motion;
pub(crate) mod words;

pub mod asf;
pub mod bvh;
pub mod dataset;

pub mod cycles;
pub mod features;
pub mod footlock;
pub mod skeleton;

pub mod model;
pub mod pca;

pub mod accepted;
pub mod blend;
pub mod direct;
pub mod fuzzy;
pub mod ga;
pub mod sampler;
pub mod streams;

pub mod basis;
pub mod export;
pub mod glb;
pub mod mannequin;
pub mod metrics;
pub mod reconstruct;

pub use error::{Error, Result};
