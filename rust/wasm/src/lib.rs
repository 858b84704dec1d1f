//! WebAssembly facade over `eigengait-core`: one long-lived handle, batched calls, typed arrays.
//!
//! The API is docs/CONTRACTS.md's, class for class. Every typed array returned is a copy.
//! Buffer layouts (m samples, k components, F = 64 frames, P = 72 values a frame, d = F P + 3):
//! * `GaitModel.features` -> Float32Array of d: the feature vector in natural units (frame f's
//!   block at f P: root position m, root rotation vector rad, 22 joint rotation vectors rad;
//!   then forward displacement m, duration s, heading change rad).
//! * `GaitModel.poseBasis(dims)` -> Float32Array of (m + 1 + dims) F P, row-major, row r at
//!   r F P: rows 0..m the per-sample bases mean + sum_{i>=dims} a_ij c_i, row m the mean,
//!   rows m+1.. the components 0..dims (per-frame part only).
//! * `GaitModel.scalarBasis(dims)` -> Float32Array of (m + 1 + dims) 3: the same rows' three
//!   trailing scalars.
//! * `GaitModel.evaluate(scores, alpha, dims)`: scores is count x dims row-major (score units);
//!   returns Float64Array of 2 count, [y0, s0, y1, s1, ...], s = winning sample or -1.
//! * `GaitModel.export(scores, sample, mode, name, optionsJson)` -> `Export`: `bytes()`
//!   Uint8Array (BVH text as UTF-8, or GLB), `text()` for BVH, and fps, frames,
//!   framesPerCycle, cycleDuration (s), speed (m/s), warnings(), optionsJson().
//! * `GaitModel.inferenceJson(scores, alpha, dims)`: one vector of dims scores; JSON with
//!   `memberships` m x dims row-major (rule j at j dims), `mu` m, `y`, `winner` j or null.
//! * `Generator.scores()` Float64Array accepted x dims row-major (`scoresSince(from)` only the
//!   rows after the first `from`); `y()` Float64Array accepted;
//!   `sample()` Int32Array accepted (winning sample, -1 when none).
//!
//! Errors become JavaScript `Error`s whose message starts with `eigengait: ` (module `error`).

pub mod args;
mod error;
mod export;
mod generator;
mod model;

pub use export::Export;
pub use generator::Generator;
pub use model::GaitModel;
