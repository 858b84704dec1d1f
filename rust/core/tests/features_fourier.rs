//! The orthonormal Fourier series of one 64-frame channel: exact inversion, truncation,
//! evaluation between frames.

use eigengait_core::features::fourier::{self, coefficient_count, Fourier, MAX_HARMONICS};
use eigengait_core::features::FRAMES;
use std::f64::consts::PI;

/// A deterministic, rough test channel (every harmonic present).
fn rough(seed: u64) -> Vec<f64> {
    let mut s = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    (0..FRAMES)
        .map(|_| {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}

#[test]
fn all_harmonics_invert_exactly_and_keep_the_energy() {
    let f = Fourier::new();
    for seed in 0..20 {
        let x = rough(seed);
        let c = f.analyse(&x);
        assert_eq!(c.len(), FRAMES);
        let back = f.synthesise(&c);
        let worst = x.iter().zip(&back).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-14, "seed {seed}: inverse off by {worst}");
        let (ex, ec): (f64, f64) = (x.iter().map(|v| v * v).sum(), c.iter().map(|v| v * v).sum());
        assert!((ex - ec).abs() < 1e-12 * ex, "orthonormal: energy {ex} vs {ec}");
    }
}

#[test]
fn a_truncated_series_keeps_exactly_the_harmonics_it_holds() {
    let f = Fourier::new();
    // Harmonics 0, 2 and 5 only: kept whole with H >= 5, the 5th lost with H = 4.
    let x: Vec<f64> = (0..FRAMES)
        .map(|t| {
            let u = 2.0 * PI * t as f64 / FRAMES as f64;
            0.3 + 0.7 * (2.0 * u).cos() - 0.2 * (5.0 * u + 0.4).sin()
        })
        .collect();
    let c = f.analyse(&x);
    let keep = |h: usize| f.synthesise(&c[..coefficient_count(h)]);
    let off = |y: Vec<f64>| x.iter().zip(&y).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(off(keep(5)) < 1e-14);
    assert!(off(keep(4)) > 0.19, "dropping harmonic 5 must lose its 0.2 amplitude");
    let a = fourier::amplitudes(&c);
    assert!((a[0] - 0.3).abs() < 1e-12 && (a[2] - 0.7).abs() < 1e-12 && (a[5] - 0.2).abs() < 1e-12);
    assert!(a[1] < 1e-12 && a[3] < 1e-12);
    assert_eq!(coefficient_count(MAX_HARMONICS), FRAMES);
}

#[test]
fn evaluation_at_the_frames_matches_synthesis_and_between_them_the_sinusoids() {
    let f = Fourier::new();
    let x = rough(7);
    let c = f.analyse(&x);
    for (t, v) in x.iter().enumerate() {
        assert!((fourier::evaluate(&c, t as f64) - v).abs() < 1e-13, "frame {t}");
    }
    let pure: Vec<f64> =
        (0..FRAMES).map(|t| (2.0 * PI * 3.0 * t as f64 / FRAMES as f64 + 1.0).cos()).collect();
    let p = f.analyse(&pure);
    for u in [0.25, 10.5, 63.9, 64.0 + 3.3] {
        let want = (2.0 * PI * 3.0 * u / FRAMES as f64 + 1.0).cos();
        assert!((fourier::evaluate(&p[..7], u) - want).abs() < 1e-13, "phase {u}");
    }
}

#[test]
fn a_channels_harmonics_add_up_to_the_channel() {
    use eigengait_core::features::{LEN, PER_FRAME};
    let noise = rough(11);
    let x: Vec<f32> = (0..LEN).map(|i| noise[i % FRAMES] as f32 + (i % PER_FRAME) as f32).collect();
    let s = fourier::spectrum(&x, 9, MAX_HARMONICS + 1).unwrap_err().to_string();
    assert!(s.contains("first: must be in 0..=32"), "{s}");
    let s = fourier::spectrum(&x, 9, MAX_HARMONICS).unwrap();
    assert_eq!(s.amplitudes.len(), MAX_HARMONICS + 1);
    assert!((s.amplitudes[0] - s.values.iter().sum::<f64>() / FRAMES as f64).abs() < 1e-12);
    // Harmonics 0..31 and the Nyquist remainder: add the last one back from the full series.
    let nyquist =
        s.values.iter().enumerate().map(|(f, v)| if f % 2 == 0 { *v } else { -v }).sum::<f64>()
            / FRAMES as f64;
    for f in 0..FRAMES {
        let sum: f64 = s.harmonics.iter().map(|h| h[f]).sum::<f64>()
            + nyquist * if f % 2 == 0 { 1.0 } else { -1.0 };
        assert!((sum - s.values[f]).abs() < 1e-12, "frame {f}: {sum} vs {}", s.values[f]);
    }
    assert!(fourier::spectrum(&x, PER_FRAME, 3).unwrap_err().to_string().contains("channel"));
}
