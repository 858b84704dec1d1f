//! `eigengait generate`: one sampler run (GA, direct, sigma multiplier; optional walk-run blend)
//! over the model's scores; prints the run's figures as one JSON object and writes the set.
//! The set file's format is in `set_file`.

use super::CmdResult;
use crate::model_file::{load_model, model_path};
use crate::rule_args::RuleArgs;
use crate::set_file::set_file;
use eigengait_core::ga::{DEFAULT_POPULATION, DEFAULT_RHO};
use eigengait_core::sampler::{Generator, Method, Params, SigmaFrom};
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

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum MethodArg {
    Ga,
    Direct,
    Sigma,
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

pub fn run(args: GenerateArgs) -> CmdResult {
    let model = load_model(&model_path(args.model.clone()))?;
    let mut g = Generator::from_model(&model, args.params())?;
    let start = Instant::now();
    g.run()?;
    let report = g.report(start.elapsed().as_secs_f64());
    if let Some(out) = &args.out {
        let text = serde_json::to_string(&set_file(&g))?;
        crate::output::write_file(out, text.as_bytes())?;
    }
    crate::output::print(&format!("{}\n", serde_json::to_string(&report)?))
}
