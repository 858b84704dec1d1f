//! The periodic orthonormal wavelet transform of one 64-frame channel inverts exactly.

use eigengait_core::features::wavelet::{analyse, coefficient_count, synthesise, Wavelet};
use eigengait_core::features::FRAMES;

fn rough(seed: u64) -> Vec<f64> {
    let mut s = seed ^ 0x9E37_79B9_7F4A_7C15;
    (0..FRAMES)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}

#[test]
fn the_transform_inverts_exactly_and_keeps_the_energy() {
    for wavelet in [Wavelet::Haar, Wavelet::Db2] {
        for seed in 0..20 {
            let x = rough(seed);
            let c = analyse(wavelet, &x);
            assert_eq!(c.len(), FRAMES);
            let back = synthesise(wavelet, &c);
            let worst = x.iter().zip(&back).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(worst < 1e-14, "{wavelet:?} seed {seed}: inverse off by {worst}");
            let (ex, ec): (f64, f64) =
                (x.iter().map(|v| v * v).sum(), c.iter().map(|v| v * v).sum());
            assert!((ex - ec).abs() < 1e-12 * ex, "{wavelet:?}: energy {ex} vs {ec}");
        }
    }
}

#[test]
fn kept_levels_are_a_prefix_coarse_to_fine() {
    for wavelet in [Wavelet::Haar, Wavelet::Db2] {
        // A signal made of the 4 coarsest levels only comes back whole from 16 coefficients.
        let mut c = analyse(wavelet, &rough(3));
        c[coefficient_count(4)..].iter_mut().for_each(|v| *v = 0.0);
        let x = synthesise(wavelet, &c);
        let again = analyse(wavelet, &x);
        let kept = synthesise(wavelet, &again[..coefficient_count(4)]);
        let worst = x.iter().zip(&kept).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-14, "{wavelet:?}: {worst}");
        // The coarsest coefficient is the channel's mean level times sqrt(64).
        let flat = analyse(wavelet, &[0.25; FRAMES]);
        assert!((flat[0] - 2.0).abs() < 1e-14 && flat[1..].iter().all(|v| v.abs() < 1e-14));
    }
}
