//! `eigengait model build|info` and `eigengait reconstruct`.

use super::CmdResult;
use crate::model_file::load_model;
use crate::output::{print, warn, write_file};
use eigengait_core::dataset::Label;
use eigengait_core::features::{fourier, wavelet, FeatureKind};
use eigengait_core::model::{build::build_features, Model};
use eigengait_core::{bvh, reconstruct};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

/// Samples per subject and label, e.g. `07 walk 11`.
fn by_subject(model: &Model) -> BTreeMap<(String, Label), usize> {
    let mut count = BTreeMap::new();
    for s in model.samples() {
        *count.entry((s.subject.clone(), s.label)).or_insert(0) += 1;
    }
    count
}

/// `model build`'s choice of features.
#[derive(clap::Args, Debug)]
pub struct FeatureArgs {
    /// What the PCA runs on: time (the 64 frames), fourier (each channel's Fourier series) or
    /// wavelet (each channel's periodic wavelet transform).
    #[arg(long, default_value = "time")]
    features: String,
    /// Fourier: harmonics kept, 1..=32 (2H + 1 coefficients a channel).
    #[arg(long)]
    harmonics: Option<usize>,
    /// Wavelet: coarsest levels kept, 1..=6 (2^L coefficients a channel).
    #[arg(long)]
    levels: Option<usize>,
    /// Wavelet family: haar or db2.
    #[arg(long)]
    wavelet: Option<String>,
}

impl FeatureArgs {
    /// The kind, refusing parameters that belong to another kind and values out of range.
    pub fn kind(&self) -> Result<FeatureKind, String> {
        let only = |flag: &str, set: bool, kind: &str| {
            if set && self.features != kind {
                Err(format!(
                    "--{flag} applies to --features {kind} (got --features {})",
                    self.features
                ))
            } else {
                Ok(())
            }
        };
        only("harmonics", self.harmonics.is_some(), "fourier")?;
        only("levels", self.levels.is_some(), "wavelet")?;
        only("wavelet", self.wavelet.is_some(), "wavelet")?;
        let kind = match self.features.as_str() {
            "time" => FeatureKind::Time,
            "fourier" => FeatureKind::Fourier {
                harmonics: self.harmonics.unwrap_or(fourier::DEFAULT_HARMONICS),
            },
            "wavelet" => {
                let name = self.wavelet.as_deref().unwrap_or("db2");
                let wavelet = wavelet::Wavelet::parse(name).ok_or_else(|| {
                    format!("--wavelet must be one of {} (got {name})", wavelet::Wavelet::NAMES)
                })?;
                FeatureKind::Wavelet {
                    wavelet,
                    levels: self.levels.unwrap_or(wavelet::DEFAULT_LEVELS),
                }
            }
            other => {
                return Err(format!(
                    "--features must be one of {} (got {other})",
                    FeatureKind::NAMES
                ))
            }
        };
        kind.validate().map_err(|e| e.to_string())?;
        Ok(kind)
    }
}

pub fn build(data: &Path, out: &Path, all: bool, features: &FeatureArgs) -> CmdResult {
    let kind = features.kind()?;
    let started = std::time::Instant::now();
    let built = build_features(data, all, kind)?;
    let seconds = started.elapsed().as_secs_f64();
    let model = &built.model;
    for l in &built.left_out {
        warn(&format!("left out {}: {}", l.source, l.reason));
    }
    let bytes = model.to_bytes();
    write_file(out, &bytes)?;
    let walks = model.samples().iter().filter(|s| s.label == Label::Walk).count();
    let mut text = String::new();
    writeln!(
        text,
        "data {}: {} trials, {} left out; {} samples ({walks} walk, {} run), {} per trial",
        data.display(),
        built.trials.len(),
        built.left_out.len(),
        model.sample_count(),
        model.sample_count() - walks,
        if all { "every clean cycle" } else { "one cycle" }
    )?;
    let wrapped: Vec<&str> =
        model.samples().iter().filter(|s| s.wrapped).map(|s| s.source.as_str()).collect();
    if !wrapped.is_empty() {
        writeln!(
            text,
            "cycles completed from one cycle earlier (clip too short): {}",
            wrapped.join(" ")
        )?;
    }
    let per: Vec<String> =
        by_subject(model).iter().map(|((s, l), n)| format!("{s} {l:?} {n}")).collect();
    writeln!(text, "by subject: {} (the paper used 64 walk and 20 run CMU files)", per.join(", "))?;
    writeln!(
        text,
        "features: {} ({} values a vector); {} components; built in {seconds:.2} s; wrote {} ({} bytes)",
        kind.describe(),
        model.stored_feature_len(),
        model.component_count(),
        out.display(),
        bytes.len()
    )?;
    print(&text)
}

pub fn info(path: &Path, json: bool) -> CmdResult {
    let model = load_model(path)?;
    if json {
        return print(&format!("{}\n", serde_json::to_string(&model.summary())?));
    }
    let ratio = model.explained_variance_ratio();
    let mut text = String::new();
    writeln!(
        text,
        "{}: {} samples, {} components, {} features ({} frames x {} values + 3)",
        path.display(),
        model.sample_count(),
        model.component_count(),
        model.feature_len(),
        model.layout().frames_per_cycle,
        model.layout().values_per_frame
    )?;
    writeln!(
        text,
        "  features: {} ({} values per mean or component in the file)",
        model.features().describe(),
        model.stored_feature_len()
    )?;
    for ((s, l), n) in by_subject(&model) {
        writeln!(text, "  subject {s} {l:?}: {n}")?;
    }
    let mut cumulative = 0.0;
    for (i, r) in ratio.iter().enumerate() {
        cumulative += r;
        if [1, 5, 10, 20, 40].contains(&(i + 1)) || i + 1 == ratio.len() {
            writeln!(
                text,
                "  first {:>2} components: {:5.1}% of the variance",
                i + 1,
                100.0 * cumulative
            )?;
        }
    }
    let sigma: Vec<String> = model.sigma().iter().take(5).map(|s| format!("{s:.3}")).collect();
    writeln!(text, "  sigma of components 1-5: {}", sigma.join(" "))?;
    writeln!(
        text,
        "  joint-position error of the samples rebuilt from the mean and their first K components:"
    )?;
    let k = model.component_count();
    for n in [5, 10, 20, 40, k].into_iter().filter(|&n| n <= k) {
        let (mean, worst) = reconstruct::error_from_mean(&model, n)?;
        writeln!(
            text,
            "    K = {n:>2}: mean {:6.2} cm, worst {:6.2} cm",
            100.0 * mean,
            100.0 * worst
        )?;
    }
    print(&text)
}

pub fn reconstruct(path: &Path, sample: usize, components: Option<usize>, out: &Path) -> CmdResult {
    let model = load_model(path)?;
    let k = components.unwrap_or(model.component_count());
    let x = reconstruct::sample_from_mean(&model, sample, k)?;
    let motion = reconstruct::motion(&model, &x, 1)?;
    let s = &model.samples()[sample];
    let source = reconstruct::to_source(&motion, &s.source);
    write_file(out, bvh::write(&source).as_bytes())?;
    print(&format!(
        "sample {sample} ({}, {:?}) from {k} of {} components: wrote {} (metres)\n",
        s.source,
        s.label,
        model.component_count(),
        out.display()
    ))
}
