//! `eigengait sliding samples|generated`: foot-sliding tables (`metrics::sliding`).
//!
//! samples: every sample of the model against the raw capture it was cut from; the check is
//! rebuilt <= raw x 1.25 + 1 cm, on both measures.
//! generated: gaits of a GA run exported with and without `--foot-lock`.

use super::CmdResult;
use crate::model_file::load_model;
use eigengait_core::dataset;
use eigengait_core::export::{self, ExportOptions};
use eigengait_core::metrics::samples::{per_sample, within_raw, SampleSliding};
use eigengait_core::metrics::sliding;
use eigengait_core::metrics::sliding::Sliding;
use eigengait_core::reconstruct::{self, Base};
use eigengait_core::sampler::{Generator, Params};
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

/// Sliding of one exported file, measured on what it holds: its frames and the closing frame
/// (the next cycle's first), lengths back in metres.
fn of_export(p: &export::Prepared) -> Sliding {
    let mut motion = p.motion.clone();
    motion.frames.push(p.closing.clone());
    let k = 1.0 / p.options.units.per_metre();
    let world: Vec<_> = (0..motion.frames.len())
        .map(|f| motion.world_positions(f).into_iter().map(|v| v * k).collect())
        .collect();
    sliding::measure(&world, 1.0 / p.fps as f64, p.options.cycles as f64)
}

/// `count` gaits of a GA run (default parameters, `seed`), each exported at `fps` without and
/// with foot lock: mean and median of both measures, and how many could not be locked.
pub fn generated(model: &Path, count: usize, seed: u64, fps: u32) -> CmdResult {
    let model = load_model(model)?;
    let params = Params { target: count, seed, ..Params::default() };
    let mut g = Generator::from_model(&model, params)?;
    g.run()?;
    let set = g.set();
    let mut rows: [Vec<Sliding>; 2] = [Vec::new(), Vec::new()];
    let mut unlocked = Vec::new();
    for i in 0..set.len() {
        let x = reconstruct::features(&model, set.row(i), Base::winner(set.samples()[i]))?;
        for (lock, out) in rows.iter_mut().enumerate() {
            let options = ExportOptions { fps, foot_lock: lock == 1, ..ExportOptions::default() };
            let p = export::prepare_features(&model, &x, &format!("gait {i}"), &options)?;
            unlocked.extend(p.warnings.iter().cloned());
            out.push(of_export(&p));
        }
    }
    let stats = |v: &[Sliding], f: fn(&Sliding) -> f64| {
        let mut x: Vec<f64> = v.iter().map(f).collect();
        x.sort_by(f64::total_cmp);
        (x.iter().sum::<f64>() / x.len() as f64, x[x.len() / 2])
    };
    println!(
        "{} GA gaits (seed {seed}), exported at {fps} fps, one cycle each; mean (median) per cycle",
        set.len()
    );
    println!("| export | toe travel, cm | skate, cm | skate ratio |");
    println!("|---|---:|---:|---:|");
    for (name, v) in ["unlocked", "--foot-lock"].iter().zip(&rows) {
        let (tm, td) = stats(v, |s| 100.0 * s.toe_travel);
        let (sm, sd) = stats(v, |s| 100.0 * s.skate);
        let (rm, rd) = stats(v, |s| s.skate_ratio);
        println!("| {name} | {tm:.1} ({td:.1}) | {sm:.1} ({sd:.1}) | {rm:.3} ({rd:.3}) |");
    }
    println!("could not be locked (exported unlocked with a warning): {}", unlocked.len());
    for w in &unlocked {
        println!("  {w}");
    }
    Ok(())
}
