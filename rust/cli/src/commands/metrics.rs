//! `eigengait metrics`: naturalness figures (`metrics::measure`) averaged over groups of
//! motions: the data's own samples, GA output, direct-sampler output and the sigma-multiplier
//! sampler at k = 1..5 (moved from every sample along each of the first `dims` components).
//!
//! Each generated group is `count` individuals picked evenly through a run of `pool`
//! individuals (so early and late generations both count), reconstructed with their winning
//! sample's higher components (the mean's when Y = 0). A table, or `--json`.

use super::CmdResult;
use crate::model_file::{load_model, model_path};
use crate::rule_args::{at_least_one, RuleArgs};
use eigengait_core::ga::MAX_TARGET;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{self, Base};
use eigengait_core::sampler::{Generator, Method, Params, SigmaFrom};
use serde_json::{Map, Value};
use std::fmt::Write as _;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct MetricsArgs {
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Motions measured per generated group.
    #[arg(long, default_value_t = 200, value_parser = at_least_one)]
    pub count: usize,
    /// Size of the runs they are picked from.
    #[arg(long, default_value_t = 10_000, value_parser = at_least_one)]
    pub pool: usize,
    #[command(flatten)]
    pub rules: RuleArgs,
    /// One JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// One group's motions: scores, winning sample, Y.
type Group = Vec<(Vec<f64>, Option<usize>, f64)>;

fn sampled(model: &Model, p: Params, count: usize) -> Result<Group, Box<dyn std::error::Error>> {
    let mut g = Generator::from_model(model, p)?;
    g.run()?;
    let set = g.set();
    let n = set.len();
    Ok((0..count.min(n))
        .map(|c| c * n / count.min(n))
        .map(|i| (set.row(i).to_vec(), set.sample(i), set.y()[i]))
        .collect())
}

/// Mean of every numeric field of the figures over a group (field names as `metrics` gives them).
fn measure(model: &Model, group: &Group) -> Result<Map<String, Value>, Box<dyn std::error::Error>> {
    let mut sums: Vec<(String, f64)> = vec![];
    for (scores, sample, _) in group {
        let x = reconstruct::features(model, scores, Base::winner(*sample))?;
        let Value::Object(fields) =
            serde_json::to_value(eigengait_core::metrics::measure(model, &x)?)?
        else {
            return Err("metrics: figures are not an object".into());
        };
        for (name, v) in fields.iter().filter_map(|(k, v)| v.as_f64().map(|v| (k, v))) {
            match sums.iter_mut().find(|(n, _)| n == name) {
                Some(s) => s.1 += v,
                None => sums.push((name.clone(), v)),
            }
        }
    }
    let n = group.len().max(1) as f64;
    let mut out = Map::new();
    out.insert("motions".into(), group.len().into());
    out.insert("mean_y".into(), (group.iter().map(|g| g.2).sum::<f64>() / n).into());
    for (name, s) in sums {
        out.insert(name, (s / n).into());
    }
    Ok(out)
}

/// `--pool` against `--count` before any work: every group must hold exactly `count` motions.
fn check_counts(count: usize, pool: usize) -> CmdResult {
    if pool < count {
        return Err(
            format!("parameter --pool: must be at least --count = {count} (got {pool})").into()
        );
    }
    Ok(())
}

pub fn run(args: MetricsArgs) -> CmdResult {
    check_counts(args.count, args.pool)?;
    let model = load_model(&model_path(args.model.clone()))?;
    let (m, k) = (model.sample_count(), model.component_count());
    let base = args.rules.params();
    let dims = base.dims;
    // The sigma groups list every sample, component and sign: m x dims x 2 motions.
    let listed = m * dims.min(k) * 2;
    if args.count > listed {
        return Err(format!(
            "parameter --count: must be in 1..={listed} (the sigma groups list {m} samples x {} components x 2 signs; got {})",
            dims.min(k),
            args.count
        )
        .into());
    }
    let data: Group =
        (0..m).map(|j| (model.sample_scores(j)[..dims.min(k)].to_vec(), Some(j), 1.0)).collect();
    let mut groups: Vec<(String, Group)> = vec![("data samples".into(), data)];
    for method in [Method::Ga, Method::Direct] {
        let p = Params { method, target: args.pool, ..base.clone() };
        groups.push((
            format!("{} (Y >= {})", method.name(), base.threshold),
            sampled(&model, p, args.count)?,
        ));
    }
    for sk in 1..=5 {
        // Every sample, every component, both signs: m x dims x 2 individuals, all listed.
        let p = Params {
            method: Method::Sigma,
            sigma_k: sk as f64,
            sigma_from: SigmaFrom::Samples,
            target: MAX_TARGET,
            ..base.clone()
        };
        groups.push((format!("sigma k = {sk}"), sampled(&model, p, args.count)?));
    }
    let mut rows = vec![];
    for (name, g) in &groups {
        rows.push((name.clone(), measure(&model, g)?));
    }
    // Written in one piece, so that nothing is half printed when standard output fails.
    let mut text = String::new();
    if args.json {
        let obj: Map<String, Value> =
            rows.into_iter().map(|(n, r)| (n, Value::Object(r))).collect();
        writeln!(text, "{}", Value::Object(obj))?;
    } else {
        let cols: Vec<String> = rows[0].1.keys().cloned().collect();
        write!(text, "{:<18}", "group")?;
        for c in &cols {
            write!(text, " {:>w$}", c, w = c.len().max(9))?;
        }
        writeln!(text)?;
        for (name, r) in &rows {
            write!(text, "{name:<18}")?;
            for c in &cols {
                let v = r.get(c).and_then(Value::as_f64).unwrap_or(f64::NAN);
                write!(text, " {:>w$}", format!("{v:.3}"), w = c.len().max(9))?;
            }
            writeln!(text)?;
        }
    }
    crate::output::print(&text)
}
