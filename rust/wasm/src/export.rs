//! `Export`: one individual's export file (BVH text or GLB bytes) and what a manifest records
//! about it, from `GaitModel.export`.

use crate::error::{js, JsResult};
use eigengait_core::export::{Format, Prepared};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
pub struct Export {
    pub(crate) prepared: Prepared,
    pub(crate) bytes: Vec<u8>,
}

#[wasm_bindgen]
impl Export {
    /// "bvh" or "glb".
    #[wasm_bindgen(getter)]
    pub fn format(&self) -> String {
        self.prepared.options.format.name().to_string()
    }
    /// File extension without the dot.
    #[wasm_bindgen(getter)]
    pub fn extension(&self) -> String {
        self.prepared.options.format.extension().to_string()
    }
    /// Frames per second of the file.
    #[wasm_bindgen(getter)]
    pub fn fps(&self) -> u32 {
        self.prepared.fps
    }
    /// Frames in the file (the rest-pose frame included when asked for; a GLB's closing key,
    /// which repeats frame 0 of the next cycle, not counted).
    #[wasm_bindgen(getter)]
    pub fn frames(&self) -> usize {
        self.prepared.frames
    }
    #[wasm_bindgen(getter, js_name = framesPerCycle)]
    pub fn frames_per_cycle(&self) -> usize {
        self.prepared.frames_per_cycle
    }
    /// Seconds per cycle after resampling.
    #[wasm_bindgen(getter, js_name = cycleDuration)]
    pub fn cycle_duration(&self) -> f64 {
        self.prepared.cycle_duration
    }
    /// Horizontal speed along the path, metres per second (with in-place: the speed removed).
    #[wasm_bindgen(getter)]
    pub fn speed(&self) -> f64 {
        self.prepared.speed
    }
    /// Things the animator should know, each naming the gait.
    pub fn warnings(&self) -> Vec<String> {
        self.prepared.warnings.clone()
    }
    /// The options as validated, with every default filled in (camelCase JSON, for a manifest).
    #[wasm_bindgen(js_name = optionsJson)]
    pub fn options_json(&self) -> JsResult<String> {
        serde_json::to_string(&self.prepared.options).map_err(js)
    }
    /// The file's bytes (a copy).
    pub fn bytes(&self) -> Vec<u8> {
        self.bytes.clone()
    }
    /// The file as text: BVH only.
    pub fn text(&self) -> JsResult<String> {
        match self.prepared.options.format {
            Format::Bvh => String::from_utf8(self.bytes.clone()).map_err(js),
            Format::Glb => Err(js("a glb export is binary: use bytes()")),
        }
    }
}
