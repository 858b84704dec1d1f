//! The sampler arguments `generate` and `metrics` share (seed, alpha, threshold, dims and the
//! GA's init, mutation, reach and evaluation budget), turned into the core's `Params`.

use eigengait_core::fuzzy::{DEFAULT_ALPHA, DEFAULT_DIMS};
use eigengait_core::ga::{Init, Mutation, DEFAULT_REACH, DEFAULT_THRESHOLD};
use eigengait_core::sampler::Params;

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
    /// Default parameters with these eight set (the rest are each command's own).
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

/// A whole number >= 1, for the options where 0 would mean "do nothing" (clap names the option).
pub fn at_least_one(word: &str) -> Result<usize, String> {
    match word.parse::<usize>() {
        Ok(0) => Err("must be a whole number >= 1 (got 0)".into()),
        Ok(n) => Ok(n),
        Err(e) => Err(format!("must be a whole number >= 1 ({e})")),
    }
}
