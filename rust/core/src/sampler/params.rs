//! Every sampler's parameters in one struct ([`Params`], the JSON the WebAssembly `Generator`
//! takes), with the method and the sigma sampler's origin, and the evaluation budget that stops a
//! run which cannot reach its target.

use crate::fuzzy::{DEFAULT_ALPHA, DEFAULT_DIMS};
use crate::ga::{
    Init, Mutation, DEFAULT_POPULATION, DEFAULT_REACH, DEFAULT_RHO, DEFAULT_THRESHOLD,
};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    Ga,
    Direct,
    Sigma,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Ga => "ga",
            Method::Direct => "direct",
            Method::Sigma => "sigma",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SigmaFrom {
    Mean,
    Samples,
}

/// Every sampler's parameters, as the WebAssembly `Generator` takes them in JSON.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    pub method: Method,
    pub target: usize,
    pub seed: u64,
    pub alpha: f64,
    pub threshold: f64,
    pub dims: usize,
    /// Walk-run blend b in [0, 1] (ga and direct; ignored by sigma); `None` for the plain sampler.
    pub blend: Option<f64>,
    /// Sigma multiplier k in [0, 5].
    pub sigma_k: f64,
    /// Components moved by the sigma sampler; empty means all `dims`.
    pub sigma_components: Vec<usize>,
    pub sigma_from: SigmaFrom,
    /// GA population size N.
    pub population: usize,
    /// GA mutation rate rho (paper: 0.1).
    pub rho: f64,
    /// GA generation 0: "grouped" by rule (default) or "samples" (literal eq. 12 plus the samples).
    pub init: Init,
    /// GA mutation: "local" step (default) or "uniform" redraw in eq. 12's range.
    pub mutation: Mutation,
    /// GA reach in (0, 1]: grouped draws and local steps span +- reach alpha sigma_i.
    pub reach: f64,
    /// Evaluations after which a run that has not reached its target gives up with an error
    /// (a threshold near 1 can make the acceptance region too small to hit); `None` means
    /// `max(DEFAULT_BUDGET, BUDGET_PER_TARGET * target)`.
    pub max_evaluations: Option<usize>,
}

/// Evaluations a run may spend before giving up, at the least (about 10 s natively) ...
pub const DEFAULT_BUDGET: usize = 10_000_000;
/// ... and per individual asked for (the defaults accept about 99 of 100 candidates).
pub const BUDGET_PER_TARGET: usize = 200;

impl Default for Params {
    fn default() -> Params {
        Params {
            method: Method::Ga,
            target: 1000,
            seed: 1,
            alpha: DEFAULT_ALPHA,
            threshold: DEFAULT_THRESHOLD,
            dims: DEFAULT_DIMS,
            blend: None,
            sigma_k: 1.0,
            sigma_components: vec![],
            sigma_from: SigmaFrom::Mean,
            population: DEFAULT_POPULATION,
            rho: DEFAULT_RHO,
            init: Init::default(),
            mutation: Mutation::default(),
            reach: DEFAULT_REACH,
            max_evaluations: None,
        }
    }
}

impl Params {
    /// Parses the JSON form, naming the offending field.
    ///
    /// # Errors
    /// `Error::Param` ("params") naming the unknown field or the bad value, or saying that the
    /// JSON is not an object.
    pub fn from_json(json: &str) -> Result<Params> {
        // serde would also read a struct from an array (`[]` = all defaults): only an object
        // names its keys, so anything else is refused.
        let value: serde_json::Value =
            serde_json::from_str(json).map_err(|e| Error::param("params", json_error(e)))?;
        if !value.is_object() {
            return Err(Error::param(
                "params",
                format!("must be a JSON object such as {{\"target\": 100}} (got {})", kind(&value)),
            ));
        }
        serde_json::from_value(value).map_err(|e| Error::param("params", json_error(e)))
    }
}

/// serde's message, which quotes the offending text (a megabyte string, say), kept short.
fn json_error(e: serde_json::Error) -> String {
    crate::error::clip(&e.to_string(), crate::error::MESSAGE_CHARS)
}

/// What kind of JSON value a caller passed, for messages.
fn kind(v: &serde_json::Value) -> &'static str {
    match v {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "a boolean",
        serde_json::Value::Number(_) => "a number",
        serde_json::Value::String(_) => "a string",
        serde_json::Value::Array(_) => "an array",
        serde_json::Value::Object(_) => "an object",
    }
}
