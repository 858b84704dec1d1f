//! [`Generator`]: the one entry point the CLI and the WebAssembly facade use for every sampler
//! (the GA, the direct sampler, the sigma multiplier), advanced in steps so a worker can report
//! progress and cancel. Its parameters are in `params`, the sigma sampler in `sigma`; the
//! walk-run blend is in `blend`.

mod params;
mod sigma;

pub use params::{Method, Params, SigmaFrom, BUDGET_PER_TARGET, DEFAULT_BUDGET};

use crate::accepted::{check_target, Accepted};
use crate::blend::Blend;
use crate::direct::Direct;
use crate::fuzzy::Kernel;
use crate::fuzzy::Rules;
use crate::ga::{Ga, GaParams, Report};
use crate::model::Model;
use crate::streams::Workers;
use crate::{Error, Result};
use sigma::sigma_set;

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
    ///
    /// # Errors
    /// `Error::Param` naming the first parameter out of its range (see `Params`).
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
    ///
    /// # Errors
    /// As `new`.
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
    ///
    /// # Errors
    /// `Error::Data` once the evaluation budget is spent short of the target.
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
    ///
    /// # Errors
    /// As `step`.
    pub fn run(&mut self) -> Result<()> {
        while !self.step(1 << 16)? {}
        Ok(())
    }

    /// Runs the sampler's chunks on `threads` worker threads natively (the sigma sampler has
    /// none; WebAssembly has one). The set does not depend on it.
    ///
    /// # Errors
    /// `Error::Param` when `threads` is 0 or over 1024, or the threads cannot be started.
    pub fn set_threads(&mut self, threads: usize) -> Result<()> {
        match &mut self.inner {
            Inner::Ga(g) => g.set_workers(Workers::new(threads)?),
            Inner::Direct(d) => d.set_workers(Workers::new(threads)?),
            // No chunks to share out: the count is still checked, as for the others.
            Inner::Sigma { .. } => Workers::new(threads).map(|_| ())?,
        }
        Ok(())
    }

    /// Chooses the evaluation's search kernel (for benchmarks and tests: the set does not
    /// depend on it; the fastest one the CPU has is the default).
    ///
    /// # Errors
    /// `Error::Param` when this CPU cannot run `kernel`.
    pub fn set_kernel(&mut self, kernel: Kernel) -> Result<()> {
        match &mut self.inner {
            Inner::Ga(g) => g.rules_mut().set_kernel(kernel),
            Inner::Direct(d) => d.rules_mut().set_kernel(kernel),
            Inner::Sigma { rules, .. } => rules.set_kernel(kernel),
        }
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
