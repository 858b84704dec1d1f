//! What the PCA runs on: the time-domain frames, or each channel's Fourier or wavelet
//! coefficients; and the linear map between such a coefficient vector and the time-domain
//! feature layout that everything after the model uses.
//!
//! A channel is one value of the per-frame block (c in 0..PER_FRAME) over the 64 frames of the
//! closed cycle. Coefficient layout (PER_FRAME * n + 3 values, n per channel): channel c's n
//! coefficients at c * n, then the three per-cycle scalars as they are (forward displacement,
//! duration and heading change are not periodic). Both transforms are orthonormal, so with a
//! weight per channel the PCA of the coefficients is the PCA of the band-limited channels, with
//! the same eigenvalues and scores; mapping its mean and components back gives a model in the
//! time-domain layout.

use super::fourier::{self, Fourier, MAX_HARMONICS};
use super::wavelet::{self, Wavelet, MAX_LEVELS};
use super::{FRAMES, LEN, PER_FRAME, SCALARS_AT};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// The features of a model and their parameters (stored in the model file's header).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum FeatureKind {
    /// The 64 frames of each channel as they are.
    #[default]
    Time,
    /// Each channel's Fourier series up to harmonic `harmonics` (1..=32).
    Fourier { harmonics: usize },
    /// Each channel's periodic wavelet transform, its `levels` coarsest levels (1..=6) kept:
    /// 2^levels coefficients a channel.
    Wavelet { wavelet: Wavelet, levels: usize },
}

impl FeatureKind {
    pub const NAMES: &'static str = "time, fourier, wavelet";

    pub fn is_time(&self) -> bool {
        *self == FeatureKind::Time
    }

    pub fn name(&self) -> &'static str {
        match self {
            FeatureKind::Time => "time",
            FeatureKind::Fourier { .. } => "fourier",
            FeatureKind::Wavelet { .. } => "wavelet",
        }
    }

    /// Checks the parameters.
    ///
    /// # Errors
    /// `Error::Param` naming `harmonics` (1..=32) or `levels` (1..=6) when out of range.
    pub fn validate(&self) -> Result<()> {
        match *self {
            FeatureKind::Time => Ok(()),
            FeatureKind::Fourier { harmonics } if !(1..=MAX_HARMONICS).contains(&harmonics) => {
                Err(Error::param(
                    "harmonics",
                    format!("must be in 1..={MAX_HARMONICS} (got {harmonics})"),
                ))
            }
            FeatureKind::Wavelet { levels, .. } if !(1..=MAX_LEVELS).contains(&levels) => {
                Err(Error::param("levels", format!("must be in 1..={MAX_LEVELS} (got {levels})")))
            }
            _ => Ok(()),
        }
    }

    /// Values kept per channel (64 for the time domain).
    pub fn per_channel(&self) -> usize {
        match *self {
            FeatureKind::Time => FRAMES,
            FeatureKind::Fourier { harmonics } => fourier::coefficient_count(harmonics),
            FeatureKind::Wavelet { levels, .. } => wavelet::coefficient_count(levels),
        }
    }

    /// Harmonics the model's cycles can hold: 32 in the time domain (64 frames), H for a
    /// Fourier model; None for a wavelet model, whose levels are not a harmonic cut.
    pub fn harmonics_kept(&self) -> Option<usize> {
        match *self {
            FeatureKind::Time => Some(MAX_HARMONICS),
            FeatureKind::Fourier { harmonics } => Some(harmonics),
            FeatureKind::Wavelet { .. } => None,
        }
    }

    /// Length of the vector the PCA runs on (and the model file stores).
    pub fn len(&self) -> usize {
        PER_FRAME * self.per_channel() + (LEN - SCALARS_AT)
    }

    /// Never true; there for clippy's `len` rule.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// One line for people, e.g. "fourier, harmonics 1-8 (17 coefficients a channel)".
    pub fn describe(&self) -> String {
        match *self {
            FeatureKind::Time => format!("time, {FRAMES} frames a channel"),
            FeatureKind::Fourier { harmonics } => format!(
                "fourier, harmonics 1-{harmonics} ({} coefficients a channel)",
                self.per_channel()
            ),
            FeatureKind::Wavelet { wavelet, levels } => format!(
                "wavelet {wavelet:?}, {levels} coarsest of {MAX_LEVELS} levels ({} coefficients a channel)",
                self.per_channel()
            )
            .to_lowercase(),
        }
    }

    /// The PCA weights of the coefficients from the time-domain ones (LEN values, equal within
    /// a channel, as `Weights::per_feature` gives them).
    pub fn weights(&self, time: &[f64]) -> Vec<f64> {
        if self.is_time() {
            return time.to_vec();
        }
        let n = self.per_channel();
        let mut w: Vec<f64> =
            (0..PER_FRAME).flat_map(|c| std::iter::repeat_n(time[c], n)).collect();
        w.extend_from_slice(&time[SCALARS_AT..]);
        w
    }
}

/// The root rotation's yaw component (about +Y) within a frame's block.
pub(crate) const ROOT_YAW: usize = 4;

/// The ramp taken out of channel `c` at frame `f` before the transform: the root's yaw turns
/// by the cycle's heading change from one loop to the next, so without it that channel would
/// jump at the seam and a truncated series would ring there. The ramp is linear in the
/// features (f / 64 of the heading-change scalar) and is added back exactly after the inverse.
fn turn(x: &[f64], c: usize, f: usize) -> f64 {
    if c == ROOT_YAW {
        x[SCALARS_AT + super::HEADING] * f as f64 / FRAMES as f64
    } else {
        0.0
    }
}

/// The map between time-domain features and a kind's coefficients (plans made once).
pub struct Transform {
    kind: FeatureKind,
    fourier: Fourier,
}

impl Transform {
    pub fn new(kind: FeatureKind) -> Transform {
        Transform { kind, fourier: Fourier::new() }
    }

    fn analyse(&self, channel: &[f64]) -> Vec<f64> {
        match self.kind {
            FeatureKind::Wavelet { wavelet, .. } => wavelet::analyse(wavelet, channel),
            _ => self.fourier.analyse(channel),
        }
    }

    fn synthesise(&self, coefficients: &[f64]) -> Vec<f64> {
        match self.kind {
            FeatureKind::Wavelet { wavelet, .. } => wavelet::synthesise(wavelet, coefficients),
            _ => self.fourier.synthesise(coefficients),
        }
    }

    /// Time-domain features (LEN values) to this kind's coefficients (`FeatureKind::len`):
    /// the kept coefficients only, so the higher harmonics or finer levels are dropped.
    pub fn forward(&self, x: &[f64]) -> Vec<f64> {
        if self.kind.is_time() {
            return x.to_vec();
        }
        let n = self.kind.per_channel();
        let mut out = Vec::with_capacity(self.kind.len());
        for c in 0..PER_FRAME {
            let channel: Vec<f64> =
                (0..FRAMES).map(|f| x[f * PER_FRAME + c] - turn(x, c, f)).collect();
            out.extend_from_slice(&self.analyse(&channel)[..n]);
        }
        out.extend_from_slice(&x[SCALARS_AT..]);
        out
    }

    /// This kind's coefficients back to time-domain features (LEN values).
    pub fn inverse(&self, coefficients: &[f64]) -> Vec<f64> {
        if self.kind.is_time() {
            return coefficients.to_vec();
        }
        let n = self.kind.per_channel();
        let mut x = vec![0.0; LEN];
        for c in 0..PER_FRAME {
            for (f, v) in self.synthesise(&coefficients[c * n..(c + 1) * n]).into_iter().enumerate()
            {
                x[f * PER_FRAME + c] = v;
            }
        }
        x[SCALARS_AT..].copy_from_slice(&coefficients[PER_FRAME * n..]);
        for f in 0..FRAMES {
            x[f * PER_FRAME + ROOT_YAW] += turn(&x, ROOT_YAW, f);
        }
        x
    }
}
