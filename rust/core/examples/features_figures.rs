//! Figures of the three model kinds (docs/figures-model.md): feature length, file size, PCA
//! time, variance explained, joint-position error rebuilt from the mean, loop seam, and how
//! close each kind's samples come to the time-domain model's.
//! Usage: `cargo run --release -p eigengait-core --example features_figures [-- DATA]`.

use eigengait_core::features::wavelet::Wavelet;
use eigengait_core::features::FeatureKind;
use eigengait_core::metrics::seam_profile;
use eigengait_core::model::{build, Model};
use eigengait_core::reconstruct::{self, Base};
use eigengait_core::skeleton::JOINTS;
use std::time::Instant;

const KS: [usize; 5] = [1, 5, 10, 20, 40];

/// The worst joint-position error (metres) between two feature vectors and where: (error,
/// joint, frame), over one cycle on `model`'s skeleton.
fn worst_joint(
    model: &Model,
    a: &[f32],
    b: &[f32],
) -> Result<(f64, usize, usize), Box<dyn std::error::Error>> {
    let (ma, mb) = (reconstruct::motion(model, a, 1)?, reconstruct::motion(model, b, 1)?);
    let mut worst = (0.0, 0, 0);
    for (f, (pa, pb)) in ma.frames.iter().zip(&mb.frames).enumerate() {
        let (wa, wb) = (model.skeleton().world(pa).0, model.skeleton().world(pb).0);
        for (j, (x, y)) in wa.iter().zip(&wb).enumerate() {
            let e = (*x - *y).length();
            if e > worst.0 {
                worst = (e, j, f);
            }
        }
    }
    Ok(worst)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let data = std::env::args().nth(1).unwrap_or_else(|| "../shared/data/cmu".into());
    let t0 = Instant::now();
    let (_, cycles, _) = build::collect(std::path::Path::new(&data), false)?;
    println!("reading, retargeting and cutting the cycles: {:.2} s", t0.elapsed().as_secs_f64());
    let kinds = [
        FeatureKind::Time,
        FeatureKind::Fourier { harmonics: 4 },
        FeatureKind::Fourier { harmonics: 8 },
        FeatureKind::Fourier { harmonics: 12 },
        FeatureKind::Fourier { harmonics: 16 },
        FeatureKind::Fourier { harmonics: 24 },
        FeatureKind::Fourier { harmonics: 31 },
        FeatureKind::Fourier { harmonics: 32 },
        FeatureKind::Wavelet { wavelet: Wavelet::Db2, levels: 4 },
        FeatureKind::Wavelet { wavelet: Wavelet::Db2, levels: 5 },
        FeatureKind::Wavelet { wavelet: Wavelet::Haar, levels: 5 },
    ];
    let time = build::fit(&cycles)?;
    println!(
        "\n| features | values a vector | model file, bytes | fit (PCA and mapping back), s | variance at K = {} | rebuilt from the mean at K = {} (mean / worst cm, against the data) | all components against the time model (mean / worst mm) | seam at 63, 64 / inside mean (cm; deg) | samples with a joint > 1 cm off; the worst: sample, joint, frame |",
        KS.map(|k| k.to_string()).join(", "),
        KS[1..].iter().map(|k| k.to_string()).collect::<Vec<_>>().join(", ")
    );
    println!("|---|---:|---:|---:|---|---|---|---|---|");
    for kind in kinds {
        let t = Instant::now();
        let model = build::fit_features(&cycles, kind)?;
        let fit = t.elapsed().as_secs_f64();
        let bytes = model.to_bytes();
        assert!(Model::from_bytes(&bytes)?.to_bytes() == bytes, "{kind:?} does not round-trip");
        let ratio = model.explained_variance_ratio();
        let variance: Vec<String> =
            KS.iter().map(|&k| format!("{:.1}%", 100.0 * ratio[..k].iter().sum::<f64>())).collect();
        let mut errors = Vec::new();
        for &k in &KS[1..] {
            let (mut sum, mut worst) = (0.0, 0.0f64);
            for j in 0..model.sample_count() {
                let data = reconstruct::features(&time, &[], Base::Sample(j))?;
                let rebuilt = reconstruct::sample_from_mean(&model, j, k)?;
                let (mean, max) = reconstruct::position_error(&time, &data, &rebuilt)?;
                sum += mean;
                worst = worst.max(max);
            }
            let m = model.sample_count() as f64;
            errors.push(format!("{:.2} / {:.1}", 100.0 * sum / m, 100.0 * worst));
        }
        let (mut full_sum, mut full_worst) = (0.0, 0.0f64);
        let (mut seam, mut inside) = ([0.0; 4], [0.0; 2]);
        let (mut off, mut where_) = (0, (0.0, 0, 0, 0));
        for j in 0..model.sample_count() {
            let own = reconstruct::features(&model, &[], Base::Sample(j))?;
            let data = reconstruct::features(&time, &[], Base::Sample(j))?;
            let (mean, max) = reconstruct::position_error(&time, &data, &own)?;
            full_sum += mean;
            full_worst = full_worst.max(max);
            let (e, joint, frame) = worst_joint(&time, &data, &own)?;
            off += (e > 0.01) as usize;
            if e > where_.0 {
                where_ = (e, j, joint, frame);
            }
            let p = seam_profile(&model, &own)?;
            for (s, v) in seam.iter_mut().zip([p.seam[0].0, p.seam[1].0, p.seam[0].1, p.seam[1].1])
            {
                *s += v;
            }
            inside[0] += p.inside_mean.0;
            inside[1] += p.inside_mean.1;
        }
        let m = model.sample_count() as f64;
        println!(
            "| {} | {} | {} | {fit:.2} | {} | {} | {:.2} / {:.2} | {:.2}, {:.2} / {:.2}; {:.2}, {:.2} / {:.2} | {off}; {} {}, {} |",
            kind.describe(),
            model.stored_feature_len(),
            bytes.len(),
            variance.join(", "),
            errors.join(", "),
            1000.0 * full_sum / m,
            1000.0 * full_worst,
            seam[0] / m,
            seam[1] / m,
            inside[0] / m,
            seam[2] / m,
            seam[3] / m,
            inside[1] / m,
            model.samples()[where_.1].source,
            JOINTS[where_.2].0,
            where_.3
        );
    }
    Ok(())
}
