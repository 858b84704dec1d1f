//! The gait model and its file format (public/models/gait.egm).
//!
//! File layout (docs/CONTRACTS.md), little-endian: `b"EGM2"`, u32 header length H, H bytes of
//! UTF-8 JSON (`Header`), zero padding to a multiple of 4, then the f32 arrays in the order
//! `Header::arrays` lists them: mean (d), components (k x d, row-major, natural units),
//! eigenvalues (k), sigma (k), scores (m x k, row-major), then a u32 CRC-32 (IEEE) of every
//! byte before it. The bytes depend only on the data: serde writes struct fields in
//! declaration order and floats in their shortest form.
//!
//! A Fourier or wavelet model (header `features`, absent for the time domain) stores its mean
//! and components as coefficients (d = `FeatureKind::len`, layout in `features::FeatureKind`),
//! a quarter of the size or less; loading maps them back to the time-domain layout, so every
//! reader of `mean()` and `component(i)` sees the same 4,611 values per vector whatever the kind.

use crate::dataset::Label;
use crate::features::{FeatureKind, Transform, FRAMES, LEN, PER_FRAME};
use crate::skeleton::{Skeleton, JOINTS, JOINT_COUNT};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

pub mod build;
mod check;

pub const MAGIC: &[u8; 4] = b"EGM2";
/// The magic of the format before the checksum, named in the message for such files.
const OLD_MAGIC: &[u8; 4] = b"EGM1";
/// Bytes of the trailing checksum.
const CHECKSUM_LEN: usize = 4;

/// The checksum the file ends with: CRC-32 (IEEE) of every byte before it. A single flipped
/// bit anywhere, or any burst of up to 32, always changes it.
pub fn checksum(body: &[u8]) -> u32 {
    crc32fast::hash(body)
}

/// One sample of the model: a gait cycle of a real trial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// The trial's file, e.g. `07_01.bvh`.
    pub source: String,
    pub subject: String,
    pub trial: String,
    pub label: Label,
    /// The cycle's first and last source motion frame (0-based, after any T-pose).
    pub start_frame: usize,
    pub end_frame: usize,
    /// The clip was too short for two left strikes: the cycle runs from its left strike to
    /// `end_frame` past the clip's end, completed from one cycle earlier (`cycles::extract`).
    pub wrapped: bool,
}

/// The feature-vector layout this model was built with (must match this build's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Layout {
    pub frames_per_cycle: usize,
    pub joint_count: usize,
    pub values_per_frame: usize,
    pub feature_len: usize,
    pub scalars: Vec<String>,
}

impl Layout {
    pub fn current() -> Layout {
        Layout {
            frames_per_cycle: FRAMES,
            joint_count: JOINT_COUNT,
            values_per_frame: PER_FRAME,
            feature_len: LEN,
            scalars: ["forward_displacement_m", "duration_s", "heading_change_rad"]
                .map(String::from)
                .to_vec(),
        }
    }
}

/// Per-block PCA weights (see `Weights::standard` for why these values).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Weights {
    pub root_position: f64,
    pub root_rotation: f64,
    pub joint_rotation: f64,
    /// forward displacement, duration, heading change.
    pub scalars: [f64; 3],
}

impl Weights {
    /// A metre of root translation counts as a radian of joint rotation (a radian turns a
    /// limb of about a metre by about a metre). Each per-cycle scalar is weighted by
    /// sqrt(64) = 8, so it counts as much as one channel present in all 64 frames; unweighted,
    /// 3 values among 4611 would barely move the components.
    pub fn standard() -> Weights {
        let s = (FRAMES as f64).sqrt();
        Weights { root_position: 1.0, root_rotation: 1.0, joint_rotation: 1.0, scalars: [s, s, s] }
    }

    /// One weight per feature (d values).
    pub fn per_feature(&self) -> Vec<f64> {
        let mut w = Vec::with_capacity(LEN);
        for _ in 0..FRAMES {
            w.extend([self.root_position; 3]);
            w.extend([self.root_rotation; 3]);
            w.extend(std::iter::repeat_n(self.joint_rotation, PER_FRAME - 6));
        }
        w.extend(self.scalars);
        w
    }
}

/// What the data itself says is normal, for `metrics`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ranges {
    /// Per joint (23) and axis: min and max of the rotation-vector components over every
    /// sample's frames, radians; index 3 * joint + axis.
    pub rotation_min: Vec<f64>,
    pub rotation_max: Vec<f64>,
    /// Height above the floor (metres) of a planted ankle and toe joint, on the model's skeleton.
    pub planted_ankle: f64,
    pub planted_toe: f64,
}

/// What `Model::summary` gives; `scores` has one row of k scores per sample.
#[derive(Debug, Clone, Serialize)]
pub struct Summary<'a> {
    /// What the PCA ran on, with its parameters.
    pub features: FeatureKind,
    /// Values per mean or component in the file (4,611 for the time domain).
    pub stored_feature_len: usize,
    pub frames_per_cycle: usize,
    pub joint_count: usize,
    pub feature_len: usize,
    pub sample_count: usize,
    pub component_count: usize,
    pub samples: &'a [Sample],
    pub weights: &'a Weights,
    pub eigenvalues: &'a [f64],
    pub sigma: &'a [f64],
    pub explained_variance_ratio: Vec<f64>,
    pub scores: Vec<&'a [f64]>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArrayShape {
    pub name: String,
    pub shape: Vec<usize>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Header {
    format: String,
    layout: Layout,
    #[serde(default, skip_serializing_if = "FeatureKind::is_time")]
    features: FeatureKind,
    skeleton: Skeleton,
    samples: Vec<Sample>,
    weights: Weights,
    ranges: Ranges,
    arrays: Vec<ArrayShape>,
}

/// The PCA gait model: m samples, k = m - 1 components of d = 4611 features.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    skeleton: Skeleton,
    samples: Vec<Sample>,
    layout: Layout,
    features: FeatureKind,
    weights: Weights,
    ranges: Ranges,
    /// The file's mean and components where they are coefficients (not the time domain).
    stored: Option<Stored>,
    /// d, natural units.
    mean: Vec<f32>,
    /// k x d row-major, natural units.
    components: Vec<f32>,
    eigenvalues: Vec<f64>,
    sigma: Vec<f64>,
    /// m x k row-major.
    scores: Vec<f64>,
}

/// A frequency-domain model's mean (d_c) and components (k x d_c), as its file holds them.
#[derive(Debug, Clone, PartialEq)]
struct Stored {
    mean: Vec<f32>,
    components: Vec<f32>,
}

/// The file's arrays as the model keeps them: (what to write back, time-domain mean,
/// time-domain components). Coefficients are mapped in f64 and rounded to f32 once, the same
/// at build and at load, so that a loaded model equals the built one.
fn unpack(features: FeatureKind, file: Stored) -> (Option<Stored>, Vec<f32>, Vec<f32>) {
    if features.is_time() {
        return (None, file.mean, file.components);
    }
    let (mean, components) = to_time(features, &file);
    (Some(file), mean, components)
}

fn to_time(features: FeatureKind, stored: &Stored) -> (Vec<f32>, Vec<f32>) {
    let transform = Transform::new(features);
    let map = |v: &[f32]| {
        let wide: Vec<f64> = v.iter().map(|&x| x as f64).collect();
        transform.inverse(&wide).into_iter().map(|x| x as f32)
    };
    let d = features.len();
    let mean = map(&stored.mean).collect();
    let components = stored.components.chunks(d).flat_map(map).collect();
    (mean, components)
}

impl Model {
    /// What the PCA ran on (time domain, Fourier or wavelet coefficients) and its parameters.
    pub fn features(&self) -> FeatureKind {
        self.features
    }
    /// Values per mean or component in the model file (`FeatureKind::len`).
    pub fn stored_feature_len(&self) -> usize {
        self.features.len()
    }
    pub fn skeleton(&self) -> &Skeleton {
        &self.skeleton
    }
    pub fn layout(&self) -> &Layout {
        &self.layout
    }
    pub fn weights(&self) -> &Weights {
        &self.weights
    }
    /// Joint rotation ranges and planted foot heights over the samples.
    pub fn ranges(&self) -> &Ranges {
        &self.ranges
    }
    /// d, natural units.
    pub fn mean(&self) -> &[f32] {
        &self.mean
    }
    /// k x d row-major, natural units: component i at `i * d..(i + 1) * d`.
    pub fn components(&self) -> &[f32] {
        &self.components
    }
    /// k eigenvalues, largest first.
    pub fn eigenvalues(&self) -> &[f64] {
        &self.eigenvalues
    }
    pub fn sample_count(&self) -> usize {
        self.samples.len()
    }
    pub fn component_count(&self) -> usize {
        self.eigenvalues.len()
    }
    pub fn feature_len(&self) -> usize {
        self.mean.len()
    }
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }
    /// Per sample, whether it is a run (what the walk-run blend needs).
    pub fn is_run(&self) -> Vec<bool> {
        self.samples.iter().map(|s| s.label == Label::Run).collect()
    }
    /// m x k row-major: sample j's score on component i at `j * k + i`.
    pub fn scores(&self) -> &[f64] {
        &self.scores
    }
    /// Sample j's scores on every component.
    pub fn sample_scores(&self, j: usize) -> &[f64] {
        let k = self.component_count();
        &self.scores[j * k..(j + 1) * k]
    }
    /// k: standard deviation of the samples' scores on each component (m - 1 denominator).
    pub fn sigma(&self) -> &[f64] {
        &self.sigma
    }
    pub fn component(&self, i: usize) -> &[f32] {
        let d = self.feature_len();
        &self.components[i * d..(i + 1) * d]
    }
    pub fn explained_variance_ratio(&self) -> Vec<f64> {
        let total: f64 = self.eigenvalues.iter().sum();
        self.eigenvalues.iter().map(|l| l / total).collect()
    }

    /// The model's summary: `eigengait model info --json` and the WebAssembly `summaryJson()`.
    pub fn summary(&self) -> Summary<'_> {
        let k = self.component_count().max(1);
        Summary {
            features: self.features,
            stored_feature_len: self.stored_feature_len(),
            frames_per_cycle: self.layout.frames_per_cycle,
            joint_count: self.layout.joint_count,
            feature_len: self.layout.feature_len,
            sample_count: self.sample_count(),
            component_count: self.component_count(),
            samples: &self.samples,
            weights: &self.weights,
            eigenvalues: &self.eigenvalues,
            sigma: &self.sigma,
            explained_variance_ratio: self.explained_variance_ratio(),
            scores: self.scores.chunks(k).collect(),
        }
    }

    pub fn to_bytes(&self) -> Vec<u8> {
        let (m, k, d) = (self.sample_count(), self.component_count(), self.stored_feature_len());
        let (mean, components) = match &self.stored {
            Some(s) => (&s.mean, &s.components),
            None => (&self.mean, &self.components),
        };
        let shape = |name: &str, shape: Vec<usize>| ArrayShape { name: name.into(), shape };
        let header = Header {
            format: String::from_utf8_lossy(MAGIC).into_owned(),
            layout: self.layout.clone(),
            features: self.features,
            skeleton: self.skeleton.clone(),
            samples: self.samples.clone(),
            weights: self.weights.clone(),
            ranges: self.ranges.clone(),
            arrays: vec![
                shape("mean", vec![d]),
                shape("components", vec![k, d]),
                shape("eigenvalues", vec![k]),
                shape("sigma", vec![k]),
                shape("scores", vec![m, k]),
            ],
        };
        let json = serde_json::to_vec(&header).expect("the header is plain data");
        let mut out = Vec::with_capacity(20 + json.len() + 4 * (d + k * d + 2 * k + m * k));
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&(json.len() as u32).to_le_bytes());
        out.extend_from_slice(&json);
        while out.len() % 4 != 0 {
            out.push(0);
        }
        let mut put = |v: f32| out.extend_from_slice(&v.to_le_bytes());
        mean.iter().for_each(|&v| put(v));
        components.iter().for_each(|&v| put(v));
        for v in self.eigenvalues.iter().chain(&self.sigma).chain(&self.scores) {
            put(*v as f32);
        }
        let sum = checksum(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Reads a model written by `to_bytes`, checking everything that later code relies on.
    ///
    /// # Errors
    /// `Error::Model` saying what is wrong: not EGM2 (an EGM1 file is told to rebuild), a
    /// checksum that does not match, a header that runs past the end or is not JSON, another
    /// format, layout or skeleton, array shapes or a length that do not match, a non-finite
    /// value, or an implausible one (`check`: names, weights, sigma, eigenvalues, scores).
    pub fn from_bytes(file: &[u8]) -> Result<Model> {
        let bad = |m: String| Error::Model(m);
        if file.starts_with(OLD_MAGIC) {
            return Err(bad("an EGM1 model from an earlier build, without a checksum: rebuild it with `eigengait model build`".into()));
        }
        if file.len() < 8 + CHECKSUM_LEN || &file[..4] != MAGIC {
            return Err(bad("not an Eigengait model (the file does not start with EGM2)".into()));
        }
        let (bytes, tail) = file.split_at(file.len() - CHECKSUM_LEN);
        let stored = u32::from_le_bytes([tail[0], tail[1], tail[2], tail[3]]);
        let computed = checksum(bytes);
        if stored != computed {
            return Err(bad(format!(
                "checksum mismatch (the file ends with {stored:08x}, its bytes give {computed:08x}): \
                 the file is damaged or was edited; rebuild it with `eigengait model build` or fetch it again"
            )));
        }
        let h = u32::from_le_bytes([bytes[4], bytes[5], bytes[6], bytes[7]]) as usize;
        if h > bytes.len() - 8 {
            return Err(bad(format!(
                "header length {h} runs past the end of the file ({} bytes)",
                file.len()
            )));
        }
        let text = std::str::from_utf8(&bytes[8..8 + h])
            .map_err(|e| bad(format!("header is not UTF-8: {e}")))?;
        let header: Header = serde_json::from_str(text).map_err(|e| {
            bad(format!(
                "header JSON: {}",
                crate::error::clip(&e.to_string(), crate::error::MESSAGE_CHARS)
            ))
        })?;
        if header.format.as_bytes() != MAGIC {
            return Err(bad(format!(
                "header format `{}` is not {}",
                crate::error::quote(&header.format),
                String::from_utf8_lossy(MAGIC)
            )));
        }
        let layout = Layout::current();
        if header.layout != layout {
            return Err(bad(format!(
                "layout {:?} differs from this build's {:?}: rebuild the model",
                header.layout, layout
            )));
        }
        check_skeleton(&header.skeleton)?;
        let features = header.features;
        features.validate().map_err(|e| bad(format!("features {features:?}: {e}")))?;
        let (m, d) = (header.samples.len(), features.len());
        let k = header
            .arrays
            .iter()
            .find(|a| a.name == "sigma")
            .and_then(|a| a.shape.first().copied())
            .unwrap_or(0);
        if m < 3 || k == 0 || k >= m {
            return Err(bad(format!("{m} samples and {k} components: needs m >= 3 and 0 < k < m")));
        }
        let expected = [
            ("mean", vec![d]),
            ("components", vec![k, d]),
            ("eigenvalues", vec![k]),
            ("sigma", vec![k]),
            ("scores", vec![m, k]),
        ];
        let listed: Vec<(&str, &[usize])> =
            header.arrays.iter().map(|a| (a.name.as_str(), a.shape.as_slice())).collect();
        if listed.len() != expected.len()
            || listed.iter().zip(&expected).any(|(a, e)| a.0 != e.0 || a.1 != e.1.as_slice())
        {
            return Err(bad(format!("arrays {listed:?} are not mean, components, eigenvalues, sigma, scores of {m} samples, {k} components, {d} features")));
        }
        let ranges_len = 3 * JOINT_COUNT;
        if header.ranges.rotation_min.len() != ranges_len
            || header.ranges.rotation_max.len() != ranges_len
        {
            return Err(bad(format!("joint ranges must hold {ranges_len} values each")));
        }
        let start = (8 + h).div_ceil(4) * 4;
        // Checked: m and k come from the file, and usize is 32 bits in WebAssembly.
        let expected_len = (k + 1)
            .checked_mul(d)
            .and_then(|n| m.checked_add(2)?.checked_mul(k)?.checked_add(n))
            .and_then(|count| count.checked_mul(4)?.checked_add(start));
        if expected_len != Some(bytes.len()) {
            let expected = expected_len
                .map_or("more than fits in memory".to_string(), |n| (n + CHECKSUM_LEN).to_string());
            return Err(bad(format!("{} bytes, expected {expected} for these arrays", file.len())));
        }
        let values: Vec<f32> = bytes[start..]
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect();
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!("array value {i} is not finite ({})", values[i])));
        }
        let (mean, rest) = values.split_at(d);
        let (components, rest) = rest.split_at(k * d);
        let (eigenvalues, rest) = rest.split_at(k);
        let (sigma, scores) = rest.split_at(k);
        let wide = |v: &[f32]| v.iter().map(|&x| x as f64).collect::<Vec<f64>>();
        let coefficients = Stored { mean: mean.to_vec(), components: components.to_vec() };
        let (stored, mean, components) = unpack(features, coefficients);
        let model = Model {
            skeleton: header.skeleton,
            samples: header.samples,
            layout,
            features,
            weights: header.weights,
            ranges: header.ranges,
            stored,
            mean,
            components,
            eigenvalues: wide(eigenvalues),
            sigma: wide(sigma),
            scores: wide(scores),
        };
        check::plausible(&model)?;
        Ok(model)
    }
}

fn check_skeleton(s: &Skeleton) -> Result<()> {
    let names: Vec<&str> = s.joints.iter().map(|j| j.name.as_str()).collect();
    let want: Vec<&str> = JOINTS.iter().map(|j| j.0).collect();
    if names != want {
        return Err(Error::Model(format!(
            "skeleton joints {names:?} are not the canonical {want:?}"
        )));
    }
    for (j, joint) in s.joints.iter().enumerate() {
        let parent = JOINTS[j].1.map_or(-1, |p| p as i32);
        let finite =
            joint.offset.iter().chain(joint.end_site.iter().flatten()).all(|v| v.is_finite());
        if joint.parent != parent || !finite {
            return Err(Error::Model(format!(
                "skeleton joint {} has a wrong parent or a non-finite offset",
                joint.name
            )));
        }
    }
    Ok(())
}
