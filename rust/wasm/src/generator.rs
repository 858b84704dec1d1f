//! `Generator`: one sampler run, advanced in steps so that a worker can report and cancel.

use crate::args;
use crate::error::{js, JsResult};
use crate::model::GaitModel;
use eigengait_core::sampler::{self, Params};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
pub struct Generator {
    inner: sampler::Generator,
    /// Seconds spent inside `step`, the figure `reportJson` reports.
    seconds: f64,
}

/// Wall clock in seconds (`performance.now()` where it exists, else `Date.now()`).
fn now() -> f64 {
    let performance = js_sys::Reflect::get(&js_sys::global(), &"performance".into()).ok();
    if let Some(p) = performance.filter(|p| p.is_object()) {
        if let Ok(f) =
            js_sys::Reflect::get(&p, &"now".into()).and_then(|f| f.dyn_into::<js_sys::Function>())
        {
            if let Some(ms) = f.call0(&p).ok().and_then(|v| v.as_f64()) {
                return ms / 1000.0;
            }
        }
    }
    js_sys::Date::now() / 1000.0
}

#[wasm_bindgen]
impl Generator {
    /// `params_json`: see docs/CONTRACTS.md (`method`, `target`, `seed`, `alpha`, `threshold`,
    /// `dims`, `blend`, `sigma_k`, `sigma_components`, `sigma_from`, and for the GA `population`,
    /// `rho`, `init` ("grouped" | "samples"), `mutation` ("local" | "uniform") and `reach` in
    /// (0, 1], a share of alpha sigma_i); every key optional, an unknown key refused.
    #[wasm_bindgen(constructor)]
    pub fn new(model: &GaitModel, params_json: &str) -> JsResult<Generator> {
        let params = Params::from_json(params_json).map_err(js)?;
        let inner = sampler::Generator::from_model(&model.model, params).map_err(js)?;
        Ok(Generator { inner, seconds: 0.0 })
    }

    /// Judges about `max_evaluations` candidates (GA: whole generations); true when finished.
    /// Throws once the run's evaluation budget (`max_evaluations` in the params) is spent short
    /// of the target.
    pub fn step(&mut self, max_evaluations: f64) -> JsResult<bool> {
        let max_evaluations = args::step_evaluations(max_evaluations).map_err(js)?;
        let start = now();
        let done = self.inner.step(max_evaluations);
        self.seconds += now() - start;
        done.map_err(js)
    }

    #[wasm_bindgen(getter)]
    pub fn accepted(&self) -> usize {
        self.inner.set().len()
    }
    #[wasm_bindgen(getter)]
    pub fn generations(&self) -> usize {
        self.inner.generations()
    }
    #[wasm_bindgen(getter)]
    pub fn evaluations(&self) -> usize {
        self.inner.evaluations()
    }
    /// The evaluation's search kernel: "simd128" in the SIMD build, "tiled" in the scalar one
    /// (the set does not depend on it; tests check the builds agree).
    #[wasm_bindgen(getter)]
    pub fn kernel(&self) -> String {
        self.inner.rules().kernel().name().into()
    }

    /// accepted x dims, row-major, score units.
    pub fn scores(&self) -> Vec<f64> {
        self.inner.set().scores().to_vec()
    }
    /// Only the individuals accepted since the first `from`: (accepted - from) x dims,
    /// row-major, score units. A progress report asks for what is new, not the whole set.
    #[wasm_bindgen(js_name = scoresSince)]
    pub fn scores_since(&self, from: usize) -> JsResult<Vec<f64>> {
        let set = self.inner.set();
        if from > set.len() {
            return Err(js(eigengait_core::Error::param(
                "from",
                format!("must be in 0..={} (got {from})", set.len()),
            )));
        }
        Ok(set.scores()[from * set.dims()..].to_vec())
    }
    pub fn y(&self) -> Vec<f64> {
        self.inner.set().y().to_vec()
    }
    /// Winning sample per individual, -1 when none.
    pub fn sample(&self) -> Vec<i32> {
        self.inner.set().samples().map(|s| s.map_or(-1, |j| j as i32)).collect()
    }

    /// The same keys as `eigengait generate` prints.
    #[wasm_bindgen(js_name = reportJson)]
    pub fn report_json(&self) -> JsResult<String> {
        serde_json::to_string(&self.inner.report(self.seconds)).map_err(js)
    }
}
