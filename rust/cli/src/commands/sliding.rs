//! `eigengait sliding samples|generated`: foot-sliding tables (`metrics::sliding`).
//!
//! samples: every sample of the model against the raw capture it was cut from; the check is
//! rebuilt <= raw x 1.25 + 1 cm, on both measures.
//! generated: gaits of a GA run exported with and without `--foot-lock`.

use super::evaluate::load_model;
use super::CmdResult;
use eigengait_core::dataset;
use eigengait_core::metrics::samples::{per_sample, within_raw, SampleSliding};
use eigengait_core::metrics::sliding::Sliding;
use std::path::Path;

pub fn samples(model: &Path, data: &Path, json: bool) -> CmdResult {
    let model = load_model(model)?;
    let rows = per_sample(&dataset::list(data)?, &model)?;
    if json {
        println!("{}", serde_json::to_string(&rows)?);
        return Ok(());
    }
    println!("| sample | toe travel cm, raw | rebuilt | skate cm, raw | rebuilt | skate ratio, raw | rebuilt |");
    println!("|---|---:|---:|---:|---:|---:|---:|");
    for r in &rows {
        println!(
            "| {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.3} | {:.3} |",
            r.source,
            100.0 * r.raw.toe_travel,
            100.0 * r.rebuilt.toe_travel,
            100.0 * r.raw.skate,
            100.0 * r.rebuilt.skate,
            r.raw.skate_ratio,
            r.rebuilt.skate_ratio
        );
    }
    let pass = |f: fn(&Sliding) -> f64| {
        let ok: Vec<&SampleSliding> =
            rows.iter().filter(|r| within_raw(f(&r.rebuilt), f(&r.raw))).collect();
        let failed: Vec<&str> = rows
            .iter()
            .filter(|r| !within_raw(f(&r.rebuilt), f(&r.raw)))
            .map(|r| r.source.as_str())
            .collect();
        (ok.len(), failed.join(" "))
    };
    let n = rows.len();
    let (toe, toe_failed) = pass(|s| s.toe_travel);
    let (skate, skate_failed) = pass(|s| s.skate);
    println!();
    println!("within raw x 1.25 + 1 cm: toe travel {toe}/{n} (not: {toe_failed}); skate {skate}/{n} (not: {skate_failed})");
    let median = |f: fn(&SampleSliding) -> f64| {
        let mut v: Vec<f64> = rows.iter().map(f).collect();
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    println!(
        "median per cycle: toe travel raw {:.1} cm, rebuilt {:.1} cm; skate raw {:.1} cm, rebuilt {:.1} cm",
        100.0 * median(|r| r.raw.toe_travel),
        100.0 * median(|r| r.rebuilt.toe_travel),
        100.0 * median(|r| r.raw.skate),
        100.0 * median(|r| r.rebuilt.skate)
    );
    Ok(())
}
