//! One closed 64-frame channel as a real Fourier series, in an orthonormal basis (rustfft).
//!
//! With N = 64 frames and x[f] the channel at frame f, the coefficients are, in this order,
//!   c_0        = sum_f x[f] / sqrt(N)                       (mean level)
//!   a_h, b_h   = sqrt(2/N) sum_f x[f] cos(2 pi h f / N), ... sin(...)   for h = 1..N/2-1
//!   c_N/2      = sum_f x[f] (-1)^f / sqrt(N)                (Nyquist; only with all harmonics)
//! so that x[f] = c_0 / sqrt(N) + sum_h sqrt(2/N) (a_h cos + b_h sin) + c_N/2 (-1)^f / sqrt(N).
//! The basis is orthonormal, so a PCA of the coefficients under per-channel weights is the PCA
//! of the low-passed channels, and keeping the first 2H + 1 coefficients keeps harmonics 1..H.
//! The series is a continuous periodic function of the phase: `evaluate` samples it anywhere.

use super::{FRAMES, LEN, PER_FRAME};
use crate::{Error, Result};
use rustfft::algorithm::Radix4;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftDirection};
use serde::Serialize;
use std::f64::consts::PI;

/// Harmonics of a 64-frame cycle: 1..=32 (32 keeps every coefficient, Nyquist included).
pub const MAX_HARMONICS: usize = FRAMES / 2;

/// `model build --features fourier` without `--harmonics` (chosen in docs/figures-model.md).
pub const DEFAULT_HARMONICS: usize = 8;

/// Coefficients per channel when harmonics 1..=h are kept.
pub fn coefficient_count(h: usize) -> usize {
    (2 * h + 1).min(FRAMES)
}

/// The forward and inverse FFTs of one channel (N = 64, a power of 4: rustfft's Radix4).
/// A complex FFT of the real channel: at N = 64 the halving a real FFT saves is not worth the
/// planner that rustfft's real-FFT companion crate links into the WebAssembly module.
pub struct Fourier {
    forward: Radix4<f64>,
    inverse: Radix4<f64>,
}

impl Default for Fourier {
    fn default() -> Self {
        Self::new()
    }
}

impl Fourier {
    pub fn new() -> Fourier {
        Fourier {
            forward: Radix4::new(FRAMES, FftDirection::Forward),
            inverse: Radix4::new(FRAMES, FftDirection::Inverse),
        }
    }

    /// All N orthonormal coefficients of a channel of N frames, in the order of the module doc.
    pub fn analyse(&self, channel: &[f64]) -> Vec<f64> {
        let mut spectrum: Vec<Complex<f64>> =
            channel.iter().map(|&x| Complex::new(x, 0.0)).collect();
        self.forward.process(&mut spectrum);
        let n = FRAMES as f64;
        let (edge, pair) = (1.0 / n.sqrt(), (2.0 / n).sqrt());
        let mut c = Vec::with_capacity(FRAMES);
        c.push(spectrum[0].re * edge);
        for s in &spectrum[1..MAX_HARMONICS] {
            c.extend([s.re * pair, -s.im * pair]);
        }
        c.push(spectrum[MAX_HARMONICS].re * edge);
        c
    }

    /// The channel (N frames) of the first `coefficients.len()` coefficients, the rest zero.
    pub fn synthesise(&self, coefficients: &[f64]) -> Vec<f64> {
        let n = FRAMES as f64;
        let at = |i: usize| coefficients.get(i).copied().unwrap_or(0.0);
        // Undo the scaling: the unnormalised inverse sums the full spectrum, hence the 1 / N.
        let (edge, pair) = (n.sqrt() / n, (n / 2.0).sqrt() / n);
        let mut spectrum = vec![Complex::new(0.0, 0.0); FRAMES];
        spectrum[0] = Complex::new(at(0) * edge, 0.0);
        for h in 1..MAX_HARMONICS {
            let x = Complex::new(at(2 * h - 1) * pair, -at(2 * h) * pair);
            spectrum[h] = x;
            spectrum[FRAMES - h] = x.conj();
        }
        spectrum[MAX_HARMONICS] = Complex::new(at(FRAMES - 1) * edge, 0.0);
        self.inverse.process(&mut spectrum);
        spectrum.iter().map(|x| x.re).collect()
    }
}

/// The series of `coefficients` (module order) at phase `u` in frames (any real number;
/// period N): exact between frames, which is what resampling to any frame rate needs.
pub fn evaluate(coefficients: &[f64], u: f64) -> f64 {
    let n = FRAMES as f64;
    let (edge, pair) = (1.0 / n.sqrt(), (2.0 / n).sqrt());
    let mut x = coefficients.first().map_or(0.0, |c| c * edge);
    for h in 1..MAX_HARMONICS {
        let (Some(a), b) = (coefficients.get(2 * h - 1), coefficients.get(2 * h)) else { break };
        let (s, c) = (2.0 * PI * h as f64 * u / n).sin_cos();
        x += pair * (a * c + b.copied().unwrap_or(0.0) * s);
    }
    if let Some(c) = coefficients.get(FRAMES - 1) {
        x += edge * c * (PI * u).cos();
    }
    x
}

/// Amplitude of harmonic h (0 = mean level) of one channel, in the channel's units: the
/// size of the sinusoid it adds to the cycle.
pub fn amplitudes(coefficients: &[f64]) -> Vec<f64> {
    let n = FRAMES as f64;
    let at = |i: usize| coefficients.get(i).copied().unwrap_or(0.0);
    let mut out = vec![at(0).abs() / n.sqrt()];
    out.extend((1..MAX_HARMONICS).map(|h| (2.0 / n).sqrt() * at(2 * h - 1).hypot(at(2 * h))));
    out.push(at(FRAMES - 1).abs() / n.sqrt());
    out
}

/// One channel of a cycle taken apart into harmonics, for the teaching view.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectrum {
    /// The channel over the 64 frames (radians, or metres for the root position).
    pub values: Vec<f64>,
    /// Amplitude of harmonics 0 (mean level) to 32, same units.
    pub amplitudes: Vec<f64>,
    /// Harmonics 0..`first` alone, each as 64 values (harmonic 0 is the mean level).
    pub harmonics: Vec<Vec<f64>>,
}

/// Channel `channel` (0..PER_FRAME: value `channel` of each frame's block) of the time-domain
/// feature vector `x`, with its first `first` harmonics (0..=32) apart.
///
/// # Errors
/// `Error::Param` when `x` is not 4,611 values, `channel` is not in 0..72 or `first` is above 32.
pub fn spectrum(x: &[f32], channel: usize, first: usize) -> Result<Spectrum> {
    if x.len() != LEN {
        return Err(Error::param("features", format!("must hold {LEN} values (got {})", x.len())));
    }
    if channel >= PER_FRAME {
        return Err(Error::param("channel", format!("must be in 0..{PER_FRAME} (got {channel})")));
    }
    if first > MAX_HARMONICS {
        return Err(Error::param("first", format!("must be in 0..={MAX_HARMONICS} (got {first})")));
    }
    let values: Vec<f64> = (0..FRAMES).map(|f| x[f * PER_FRAME + channel] as f64).collect();
    let series = Fourier::new();
    let c = series.analyse(&values);
    let harmonics = (0..first)
        .map(|h| {
            let mut only = vec![0.0; FRAMES];
            let at = if h == 0 {
                0..1
            } else if h == MAX_HARMONICS {
                FRAMES - 1..FRAMES
            } else {
                2 * h - 1..2 * h + 1
            };
            only[at.clone()].copy_from_slice(&c[at]);
            series.synthesise(&only)
        })
        .collect();
    Ok(Spectrum { values, amplitudes: amplitudes(&c), harmonics })
}
