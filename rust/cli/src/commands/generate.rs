//! `eigengait generate`: one sampler run (GA, direct, sigma multiplier; optional walk-run blend)
//! over the model's scores; prints the run's figures as one JSON object and writes the set.
//!
//! The set file: `{"params": {"alpha", "threshold", "dims", "method", "blend"}, "seed",
//! "individuals": [{"scores": [dims numbers, score units], "y", "sample": j | null}]}`.

use super::evaluate::load_model;
use super::CmdResult;
use eigengait_core::fuzzy::{DEFAULT_ALPHA, DEFAULT_DIMS};
use eigengait_core::ga::{
    Init, Mutation, DEFAULT_POPULATION, DEFAULT_REACH, DEFAULT_RHO, DEFAULT_THRESHOLD,
};
use eigengait_core::sampler::{Generator, Method, Params, SigmaFrom};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args)]
pub struct GenerateArgs {
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// How many distinct accepted individuals.
    #[arg(long)]
    pub target: usize,
    #[command(flatten)]
    pub rules: RuleArgs,
    #[arg(long, value_enum, default_value_t = MethodArg::Ga)]
    pub method: MethodArg,
    /// Walk-run blend b in [0, 1] (ga and direct).
    #[arg(long)]
    pub blend: Option<f64>,
    /// GA population size N.
    #[arg(long, default_value_t = DEFAULT_POPULATION)]
    pub population: usize,
    /// GA mutation rate rho in [0, 1] (paper: 0.1).
    #[arg(long, default_value_t = DEFAULT_RHO)]
    pub rho: f64,
    /// Sigma sampler: multiplier k in [0, 5], from the mean or from every sample.
    #[arg(long, default_value_t = 1.0)]
    pub sigma_k: f64,
    #[arg(long)]
    pub sigma_from_samples: bool,
    /// Write the set here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The arguments every sampler shares (`generate` and `metrics`; init and mutation are the GA's).
#[derive(clap::Args, Clone)]
pub struct RuleArgs {
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Membership half-width factor (paper: 2).
    #[arg(long, default_value_t = DEFAULT_ALPHA)]
    pub alpha: f64,
    /// Selection keeps Y >= threshold (paper: 0.01), in (0, 1).
    #[arg(long, default_value_t = DEFAULT_THRESHOLD)]
    pub threshold: f64,
    /// Principal components the rules and individuals cover (paper: 20).
    #[arg(long, default_value_t = DEFAULT_DIMS)]
    pub dims: usize,
    /// GA generation 0: grouped by rule, or the literal eq. 12 draws plus the samples.
    #[arg(long, value_enum, default_value_t = InitArg::Grouped)]
    pub init: InitArg,
    /// GA mutation: local step within alpha sigma, or uniform redraw in eq. 12's range.
    #[arg(long, value_enum, default_value_t = MutationArg::Local)]
    pub mutation: MutationArg,
    /// GA reach in (0, 1]: grouped draws and local steps span +- reach alpha sigma_i.
    #[arg(long, default_value_t = DEFAULT_REACH)]
    pub reach: f64,
    /// Give up with an error after this many evaluations short of the target
    /// (default: max(10,000,000, 200 x target)).
    #[arg(long, value_parser = at_least_one)]
    pub max_evaluations: Option<usize>,
}

/// A whole number >= 1, for the options where 0 would mean "do nothing" (clap names the option).
pub fn at_least_one(word: &str) -> Result<usize, String> {
    match word.parse::<usize>() {
        Ok(0) => Err("must be a whole number >= 1 (got 0)".into()),
        Ok(n) => Ok(n),
        Err(e) => Err(format!("must be a whole number >= 1 ({e})")),
    }
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum InitArg {
    Grouped,
    Samples,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum MutationArg {
    Local,
    Uniform,
}

impl RuleArgs {
    /// Default parameters with these four set.
    pub fn params(&self) -> Params {
        let init = match self.init {
            InitArg::Grouped => Init::Grouped,
            InitArg::Samples => Init::Samples,
        };
        let mutation = match self.mutation {
            MutationArg::Local => Mutation::Local,
            MutationArg::Uniform => Mutation::Uniform,
        };
        Params {
            seed: self.seed,
            alpha: self.alpha,
            threshold: self.threshold,
            dims: self.dims,
            init,
            mutation,
            reach: self.reach,
            max_evaluations: self.max_evaluations,
            ..Params::default()
        }
    }
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum MethodArg {
    Ga,
    Direct,
    Sigma,
}

/// One individual of a set file.
#[derive(Serialize, Deserialize)]
pub struct Individual {
    pub scores: Vec<f64>,
    pub y: f64,
    pub sample: Option<usize>,
}

#[derive(Serialize, Deserialize)]
pub struct SetParams {
    pub alpha: f64,
    pub threshold: f64,
    pub dims: usize,
    pub method: String,
    #[serde(default)]
    pub blend: Option<f64>,
}

#[derive(Serialize, Deserialize)]
pub struct SetFile {
    pub params: SetParams,
    pub seed: u64,
    pub individuals: Vec<Individual>,
}

impl GenerateArgs {
    pub fn params(&self) -> Params {
        let method = match self.method {
            MethodArg::Ga => Method::Ga,
            MethodArg::Direct => Method::Direct,
            MethodArg::Sigma => Method::Sigma,
        };
        Params {
            method,
            target: self.target,
            blend: self.blend,
            sigma_k: self.sigma_k,
            sigma_from: if self.sigma_from_samples { SigmaFrom::Samples } else { SigmaFrom::Mean },
            population: self.population,
            rho: self.rho,
            ..self.rules.params()
        }
    }
}

/// The set file of a finished run.
pub fn set_file(g: &Generator) -> SetFile {
    let p = g.params();
    let set = g.set();
    SetFile {
        params: SetParams {
            alpha: p.alpha,
            threshold: p.threshold,
            dims: p.dims,
            method: p.method.name().into(),
            blend: p.blend,
        },
        seed: p.seed,
        individuals: (0..set.len())
            .map(|i| Individual { scores: set.row(i).to_vec(), y: set.y[i], sample: set.sample[i] })
            .collect(),
    }
}

pub fn run(args: GenerateArgs) -> CmdResult {
    let model = load_model(&crate::model_path(args.model.clone()))?;
    let mut g = Generator::from_model(&model, args.params())?;
    let start = Instant::now();
    g.run()?;
    let report = g.report(start.elapsed().as_secs_f64());
    if let Some(out) = &args.out {
        let text = serde_json::to_string(&set_file(&g))?;
        super::output::write_file(out, text.as_bytes())?;
    }
    super::output::print(&format!("{}\n", serde_json::to_string(&report)?))
}
