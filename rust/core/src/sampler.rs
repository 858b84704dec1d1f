//! The sigma-multiplier sampler (paper section 3) and the walk-run blend, and [`Generator`],
//! the one entry point the CLI and the WebAssembly facade use for every sampler.
//!
//! Sigma multiplier: from an origin (the mean, all scores 0, or each sample's scores a_j), one
//! individual per chosen component i and sign s: x = origin + s k sigma_i e_i, k in [0, 5]
//! (sigma units). Individuals are listed origin by origin, component by component, + before -,
//! and each carries its Y, even Y = 0: the sampler shows where evaluation and motion break
//! down (near 3 sigma in the paper), it does not select.

use crate::accepted::{check_target, Accepted};
use crate::direct::{Blend, Direct};
use crate::fuzzy::{Evaluation, Rules, DEFAULT_ALPHA, DEFAULT_DIMS};
use crate::ga::{
    Ga, GaParams, Init, Mutation, Report, DEFAULT_POPULATION, DEFAULT_REACH, DEFAULT_RHO,
    DEFAULT_THRESHOLD,
};
use crate::model::Model;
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

/// The sigma-multiplier individuals, all listed up front (they are few: origins x components x 2).
fn sigma_set(rules: &Rules, sigma: &[f64], p: &Params) -> Result<Accepted> {
    if !(p.sigma_k.is_finite() && (0.0..=5.0).contains(&p.sigma_k)) {
        return Err(Error::param("sigma_k", format!("must be in [0, 5] (got {})", p.sigma_k)));
    }
    let dims = rules.dims();
    let components: Vec<usize> = if p.sigma_components.is_empty() {
        (0..dims).collect()
    } else {
        p.sigma_components.clone()
    };
    if let Some(&c) = components.iter().find(|&&c| c >= dims) {
        return Err(Error::param(
            "sigma_components",
            format!("each must be in 0..{dims} (got {c})"),
        ));
    }
    let origins: Vec<Vec<f64>> = match p.sigma_from {
        SigmaFrom::Mean => vec![vec![0.0; dims]],
        SigmaFrom::Samples => (0..rules.sample_count()).map(|j| rules.centre(j).to_vec()).collect(),
    };
    let mut set = Accepted::new(dims);
    'all: for o in &origins {
        for &c in &components {
            for s in [1.0, -1.0] {
                if set.len() >= p.target {
                    break 'all;
                }
                let mut x = o.clone();
                x[c] += s * p.sigma_k * sigma[c];
                let e = rules.evaluate(&x)?;
                set.push(&x, e);
            }
        }
    }
    Ok(set)
}

enum Inner {
    Ga(Box<Ga>),
    Direct(Box<Direct>),
    Sigma { rules: Box<Rules>, set: Accepted },
}

/// One run of a sampler over a model's scores, advanced in steps (so a worker can report and cancel).
pub struct Generator {
    params: Params,
    inner: Inner,
}

impl Generator {
    /// `scores` m x k row-major and `sigma` k (score units), `is_run[j]` the label of sample j.
    pub fn new(
        scores: &[f64],
        m: usize,
        k: usize,
        sigma: &[f64],
        is_run: &[bool],
        params: Params,
    ) -> Result<Generator> {
        check_target(params.target)?;
        if params.max_evaluations == Some(0) {
            return Err(Error::param("max_evaluations", "must be at least 1 (got 0)"));
        }
        let rules = Rules::new(scores, m, k, sigma, params.dims, params.alpha)?;
        // Checked for every method; the sigma sampler moves from fixed origins, so it ignores it.
        let blend = params
            .blend
            .map(|b| Blend::new(b, is_run))
            .transpose()?
            .filter(|_| params.method != Method::Sigma);
        let inner = match params.method {
            Method::Ga => {
                let gp = GaParams {
                    target: params.target,
                    seed: params.seed,
                    threshold: params.threshold,
                    population: params.population,
                    rho: params.rho,
                    init: params.init,
                    mutation: params.mutation,
                    reach: params.reach,
                };
                Inner::Ga(Box::new(Ga::new(rules, gp, blend)?))
            }
            Method::Direct => Inner::Direct(Box::new(Direct::new(
                rules,
                params.target,
                params.seed,
                params.threshold,
                blend,
            )?)),
            Method::Sigma => {
                let set = sigma_set(&rules, sigma, &params)?;
                Inner::Sigma { rules: Box::new(rules), set }
            }
        };
        Ok(Generator { params, inner })
    }

    /// A run over a model's scores, sigma and walk/run labels: what the CLI and the facade use.
    pub fn from_model(model: &Model, params: Params) -> Result<Generator> {
        Generator::new(
            model.scores(),
            model.sample_count(),
            model.component_count(),
            model.sigma(),
            &model.is_run(),
            params,
        )
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Judges about `max_evaluations` candidates (whole GA generations); `Ok(true)` when
    /// finished, an error once the run's evaluation budget is spent short of the target, so
    /// that an unreachable threshold stops with a message instead of running for ever.
    pub fn step(&mut self, max_evaluations: usize) -> Result<bool> {
        let done = match &mut self.inner {
            Inner::Ga(g) => g.step(max_evaluations),
            Inner::Direct(d) => d.step(max_evaluations),
            Inner::Sigma { .. } => true,
        };
        let budget = self.budget();
        if !done && self.evaluations() >= budget {
            let p = &self.params;
            return Err(Error::Data(format!(
                "gave up after {} evaluations (max_evaluations {budget}) with {} of {} individuals accepted: \
                 threshold {} is hard to reach at alpha {} and reach {}; lower the threshold or raise alpha",
                self.evaluations(),
                self.set().len(),
                p.target,
                p.threshold,
                p.alpha,
                p.reach
            )));
        }
        Ok(done)
    }

    /// The evaluations this run may spend (see `Params::max_evaluations`).
    pub fn budget(&self) -> usize {
        self.params
            .max_evaluations
            .unwrap_or(DEFAULT_BUDGET.max(BUDGET_PER_TARGET.saturating_mul(self.params.target)))
    }

    /// Runs to the end.
    pub fn run(&mut self) -> Result<()> {
        while !self.step(1 << 16)? {}
        Ok(())
    }

    pub fn rules(&self) -> &Rules {
        match &self.inner {
            Inner::Ga(g) => g.rules(),
            Inner::Direct(d) => d.rules(),
            Inner::Sigma { rules, .. } => rules,
        }
    }

    pub fn set(&self) -> &Accepted {
        match &self.inner {
            Inner::Ga(g) => &g.accepted,
            Inner::Direct(d) => &d.accepted,
            Inner::Sigma { set, .. } => set,
        }
    }

    pub fn generations(&self) -> usize {
        match &self.inner {
            Inner::Ga(g) => g.generations,
            _ => 0,
        }
    }

    pub fn evaluations(&self) -> usize {
        match &self.inner {
            Inner::Ga(g) => g.evaluations,
            Inner::Direct(d) => d.evaluations,
            Inner::Sigma { set, .. } => set.len(),
        }
    }

    /// The run's figures; `seconds` is measured by the caller (there is no clock in bare wasm).
    pub fn report(&self, seconds: f64) -> Report {
        Report::new(
            self.rules(),
            self.set(),
            self.params.target,
            self.generations(),
            self.evaluations(),
            seconds,
        )
    }
}

impl Accepted {
    /// Appends without the distinctness check (the sigma sampler lists what it is asked for).
    pub fn push(&mut self, x: &[f64], e: Evaluation) {
        self.scores.extend_from_slice(x);
        self.y.push(e.y);
        self.sample.push(e.sample);
    }
}
