//! `GaitModel`: the model file's bytes turned into one long-lived handle.

use crate::args;
use crate::error::{js, JsResult};
use crate::export::Export;
use eigengait_core::features::{fourier, PER_FRAME};
use eigengait_core::model::Model;
use eigengait_core::{basis, metrics, reconstruct};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
pub struct GaitModel {
    pub(crate) model: Model,
}

#[wasm_bindgen]
impl GaitModel {
    /// `bytes`: the .egm file.
    #[wasm_bindgen(constructor)]
    pub fn new(bytes: &[u8]) -> JsResult<GaitModel> {
        Ok(GaitModel { model: Model::from_bytes(bytes).map_err(js)? })
    }

    /// The same object as `eigengait model info --json`.
    #[wasm_bindgen(js_name = summaryJson)]
    pub fn summary_json(&self) -> JsResult<String> {
        serde_json::to_string(&self.model.summary()).map_err(js)
    }

    /// {"joints":[{"name","parent","offset","end_site"}]}, metres, parent -1 for the root.
    #[wasm_bindgen(js_name = skeletonJson)]
    pub fn skeleton_json(&self) -> JsResult<String> {
        serde_json::to_string(&self.model.skeleton()).map_err(js)
    }

    #[wasm_bindgen(getter, js_name = sampleCount)]
    pub fn sample_count(&self) -> usize {
        self.model.sample_count()
    }
    #[wasm_bindgen(getter, js_name = componentCount)]
    pub fn component_count(&self) -> usize {
        self.model.component_count()
    }
    #[wasm_bindgen(getter, js_name = framesPerCycle)]
    pub fn frames_per_cycle(&self) -> usize {
        self.model.layout().frames_per_cycle
    }
    #[wasm_bindgen(getter, js_name = jointCount)]
    pub fn joint_count(&self) -> usize {
        self.model.layout().joint_count
    }

    /// Feature vector (d values, natural units) of an individual; see `reconstruct::features`.
    pub fn features(&self, scores: &[f64], sample: f64, mode: &str) -> JsResult<Vec<f32>> {
        let base = args::base(&self.model, sample, mode).map_err(js)?;
        reconstruct::features(&self.model, scores, base).map_err(js)
    }

    /// The individual as an export file: `options_json` holds the export options (fps, keep,
    /// cycles, units, inPlace, straight, footLock, tpose, format; every key optional, an unknown
    /// one refused); `name` names the gait in the file and in warnings.
    pub fn export(
        &self,
        scores: &[f64],
        sample: f64,
        mode: &str,
        name: &str,
        options_json: &str,
    ) -> JsResult<Export> {
        let base = args::base(&self.model, sample, mode).map_err(js)?;
        let (prepared, bytes) =
            args::export(&self.model, scores, base, name, options_json).map_err(js)?;
        Ok(Export { prepared, bytes })
    }

    /// The individual's naturalness figures (`metrics::Metrics` as JSON; units in its field names).
    #[wasm_bindgen(js_name = metricsJson)]
    pub fn metrics_json(&self, scores: &[f64], sample: f64, mode: &str) -> JsResult<String> {
        let x = self.features(scores, sample, mode)?;
        let figures = metrics::measure(&self.model, &x).map_err(js)?;
        serde_json::to_string(&figures).map_err(js)
    }

    /// GPU pose basis (`basis::pose_basis`); layout in the crate doc.
    #[wasm_bindgen(js_name = poseBasis)]
    pub fn pose_basis(&self, dims: f64) -> JsResult<Vec<f32>> {
        let dims = args::basis_dims(&self.model, dims).map_err(js)?;
        basis::pose_basis(&self.model, dims).map_err(js)
    }

    /// The bases' trailing scalars (`basis::scalar_basis`); layout in the crate doc.
    #[wasm_bindgen(js_name = scalarBasis)]
    pub fn scalar_basis(&self, dims: f64) -> JsResult<Vec<f32>> {
        let dims = args::basis_dims(&self.model, dims).map_err(js)?;
        basis::scalar_basis(&self.model, dims).map_err(js)
    }

    /// One channel of an individual's cycle with its first harmonics (`features::fourier::
    /// spectrum` as JSON, plus `kind` and `kept`: the model's features and the harmonics it
    /// holds, null for a wavelet model).
    #[wasm_bindgen(js_name = spectrumJson)]
    pub fn spectrum_json(
        &self,
        scores: &[f64],
        sample: f64,
        mode: &str,
        channel: f64,
        first: f64,
    ) -> JsResult<String> {
        // Ranges as `fourier::spectrum` checks them; whole numbers first, so nothing wraps.
        let channel = args::whole("channel", channel, 0..=PER_FRAME - 1).map_err(js)?;
        let first = args::whole("first", first, 0..=fourier::MAX_HARMONICS).map_err(js)?;
        let x = self.features(scores, sample, mode)?;
        let s = fourier::spectrum(&x, channel, first).map_err(js)?;
        let kind = self.model.features();
        let out = serde_json::json!({
            "values": s.values, "amplitudes": s.amplitudes, "harmonics": s.harmonics,
            "kind": kind.describe(), "kept": kind.harmonics_kept(),
        });
        Ok(out.to_string())
    }

    /// Paper eqs. 6-9 on count x dims scores: [y0, s0, y1, s1, ...], s = -1 when Y = 0.
    pub fn evaluate(&self, scores: &[f64], alpha: f64, dims: f64) -> JsResult<Vec<f64>> {
        args::evaluate(&self.model, scores, alpha, dims).map_err(js)
    }

    /// Every step of eqs. 6-9 for one vector of `dims` scores, as JSON (`fuzzy::Inference`):
    /// `{"memberships": m x dims row-major, "mu": m, "y", "winner": j | null}`.
    #[wasm_bindgen(js_name = inferenceJson)]
    pub fn inference_json(&self, scores: &[f64], alpha: f64, dims: f64) -> JsResult<String> {
        let inference = args::inference(&self.model, scores, alpha, dims).map_err(js)?;
        serde_json::to_string(&inference).map_err(js)
    }
}
