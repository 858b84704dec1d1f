//! `eigengait sliding samples|generated`: foot-sliding tables (`metrics::sliding`).
//!
//! samples: every sample of the model against the raw capture it was cut from, both at the
//! capture's rate; the checks are issue 7's rebuilt <= raw and the older <= raw x 1.25 + 1 cm,
//! on both measures, against the raw as captured and levelled (`metrics::samples`).
//! generated: gaits of a GA run exported with and without `--foot-lock`.

use super::CmdResult;
use crate::model_file::load_model;
use crate::output::say;
use eigengait_core::dataset;
use eigengait_core::export::{self, ExportOptions, Keep};
use eigengait_core::metrics::acceleration::Peak;
use eigengait_core::metrics::samples::{
    no_more_than_raw, per_sample, within_raw, SampleSliding, SLOW_FPS,
};
use eigengait_core::metrics::sliding;
use eigengait_core::metrics::sliding::Sliding;
use eigengait_core::reconstruct::{self, Base};
use eigengait_core::sampler::{Generator, Params};
use eigengait_core::skeleton::JOINTS;
use std::path::Path;

pub fn samples(model: &Path, data: &Path, json: bool, baseline: Option<&Path>) -> CmdResult {
    let trials = dataset::list(data)?;
    let rows = per_sample(&trials, &load_model(model)?)?;
    let before = match baseline {
        Some(b) => Some(per_sample(&trials, &load_model(b)?)?),
        None => None,
    };
    if let Some(b) = &before {
        if b.len() != rows.len() || b.iter().zip(&rows).any(|(x, y)| x.source != y.source) {
            return Err(format!(
                "--baseline {}: its samples are not the model's ({} against {})",
                baseline.unwrap_or(model).display(),
                b.len(),
                rows.len()
            )
            .into());
        }
    }
    if json {
        say!("{}", serde_json::to_string(&rows)?);
        return Ok(());
    }
    let fps: Vec<u32> = rows.iter().map(|r| r.fps).collect();
    say!(
        "centimetres per cycle, all at the capture's rate ({}-{} fps); raw as captured, levelled on its floor plane{}",
        fps.iter().min().unwrap_or(&0),
        fps.iter().max().unwrap_or(&0),
        if before.is_some() { "; before = the baseline model, after = this one" } else { "" }
    );
    let cols = if before.is_some() { "before | after" } else { "rebuilt" };
    let rule = if before.is_some() { "---:|---:" } else { "---:" };
    say!(
        "| sample | toe travel: raw | levelled | {cols} | skate: raw | levelled | {cols} | planted slip: raw | {cols} |"
    );
    say!("|---|---:|---:|{rule}|---:|---:|{rule}|---:|{rule}|");
    for (i, r) in rows.iter().enumerate() {
        let cell = |f: &dyn Fn(&SampleSliding) -> f64| {
            let after = format!("{:.1}", 100.0 * f(r));
            match &before {
                Some(b) => format!("{:.1} | {after}", 100.0 * f(&b[i])),
                None => after,
            }
        };
        say!(
            "| {} | {:.1} | {:.1} | {} | {:.1} | {:.1} | {} | {:.1} | {} |",
            r.source,
            100.0 * r.raw.toe_travel,
            100.0 * r.raw_levelled.toe_travel,
            cell(&|s| s.rebuilt.toe_travel),
            100.0 * r.raw.skate,
            100.0 * r.raw_levelled.skate,
            cell(&|s| s.rebuilt.skate),
            100.0 * r.raw_stance,
            cell(&|s| s.rebuilt_stance)
        );
    }
    say!();
    let mut sets: Vec<(&str, &[SampleSliding])> = vec![("", &rows)];
    if let Some(b) = &before {
        sets = vec![("before: ", b), ("after: ", &rows)];
    }
    for (name, set) in sets {
        for (bar, test) in [
            ("no more than raw", no_more_than_raw as fn(f64, f64) -> bool),
            ("within raw x 1.25 + 1 cm", within_raw),
        ] {
            for (against, raw) in [
                ("as captured", (|r: &SampleSliding| r.raw) as fn(&SampleSliding) -> Sliding),
                ("levelled", |r: &SampleSliding| r.raw_levelled),
            ] {
                let count =
                    |f: fn(&Sliding) -> f64| passing(set, |r| test(f(&r.rebuilt), f(&raw(r))));
                say!(
                    "- {name}{bar}, raw {against}: toe travel {}; skate {}",
                    count(|s| s.toe_travel),
                    count(|s| s.skate)
                );
            }
        }
        say!(
            "- {name}planted slip no more than raw: {}",
            passing(set, |r| no_more_than_raw(r.rebuilt_stance, r.raw_stance))
        );
        // The first rate is each capture's own: one figure where they all share it.
        let capture = if fps.iter().all(|&f| f == fps[0]) {
            format!("{} fps", fps[0])
        } else {
            "the capture's rate".to_string()
        };
        for (i, rate) in [(0, capture), (1, format!("{SLOW_FPS} fps"))] {
            say!(
                "- {name}largest joint acceleration no more than raw's, {rate}: {}; {}",
                passing(set, |r| no_more_than_raw(r.rebuilt_peak[i].value, r.raw_peak[i].value)),
                peaks(set, i)
            );
        }
    }
    let median = |f: &dyn Fn(&SampleSliding) -> f64| 100.0 * sorted(rows.iter().map(f)).median;
    say!(
        "- median per cycle: toe travel raw {:.1} cm (levelled {:.1}), rebuilt {:.1} cm; skate raw {:.1} cm (levelled {:.1}), rebuilt {:.1} cm; planted slip raw {:.1} cm, rebuilt {:.1} cm",
        median(&|r| r.raw.toe_travel),
        median(&|r| r.raw_levelled.toe_travel),
        median(&|r| r.rebuilt.toe_travel),
        median(&|r| r.raw.skate),
        median(&|r| r.raw_levelled.skate),
        median(&|r| r.rebuilt.skate),
        median(&|r| r.raw_stance),
        median(&|r| r.rebuilt_stance)
    );
    Ok(())
}

/// The largest and median peak acceleration of the set's raw segments and rebuilt samples at
/// rate `i` (`SampleSliding::raw_peak`), the largest named by sample, joint and frame.
fn peaks(set: &[SampleSliding], i: usize) -> String {
    let side = |f: &dyn Fn(&SampleSliding) -> Peak| {
        let v = sorted(set.iter().map(|r| f(r).value));
        let top = set.iter().max_by(|a, b| f(a).value.total_cmp(&f(b).value));
        let at = top.map_or(String::new(), |r| {
            let p = f(r);
            format!(" at {} {} frame {}", r.source, JOINTS[p.joint].0, p.frame)
        });
        format!("largest {:.0} m/s^2{at}, median {:.0}", v.largest, v.median)
    };
    format!("raw {}; rebuilt {}", side(&|r| r.raw_peak[i]), side(&|r| r.rebuilt_peak[i]))
}

/// "passed/all (not: the samples that fail)", samples named without their file extension.
fn passing(set: &[SampleSliding], passes: impl Fn(&SampleSliding) -> bool) -> String {
    let failed: Vec<&str> = set
        .iter()
        .filter(|r| !passes(r))
        .map(|r| r.source.trim_end_matches(".bvh").trim_end_matches(".amc"))
        .collect();
    format!("{}/{} (not: {})", set.len() - failed.len(), set.len(), failed.join(" "))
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

/// `count` gaits of a GA run (default parameters, `seed`), each exported at `fps` keeping `keep`,
/// without and with foot lock: mean and median of both measures, and how many could not be
/// locked.
pub fn generated(model: &Path, count: usize, seed: u64, fps: u32, keep: Keep) -> CmdResult {
    let model = load_model(model)?;
    let params = Params { target: count, seed, ..Params::default() };
    let mut g = Generator::from_model(&model, params)?;
    g.run()?;
    let set = g.set();
    let mut rows: [Vec<Sliding>; 2] = [Vec::new(), Vec::new()];
    let mut unlocked = Vec::new();
    for i in 0..set.len() {
        let x = reconstruct::features(&model, set.row(i), Base::winner(set.sample(i)))?;
        for (lock, out) in rows.iter_mut().enumerate() {
            let options =
                ExportOptions { fps, keep, foot_lock: lock == 1, ..ExportOptions::default() };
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
    say!(
        "{} GA gaits (seed {seed}), exported at {fps} fps keeping the {}, one cycle each; mean (median) per cycle",
        set.len(),
        keep.name()
    );
    say!("| export | toe travel, cm | skate, cm | skate ratio |");
    say!("|---|---:|---:|---:|");
    for (name, v) in ["unlocked", "--foot-lock"].iter().zip(&rows) {
        let (tm, td) = stats(v, |s| 100.0 * s.toe_travel);
        let (sm, sd) = stats(v, |s| 100.0 * s.skate);
        let (rm, rd) = stats(v, |s| s.skate_ratio);
        say!("| {name} | {tm:.1} ({td:.1}) | {sm:.1} ({sd:.1}) | {rm:.3} ({rd:.3}) |");
    }
    say!("could not be locked (exported unlocked with a warning): {}", unlocked.len());
    for w in &unlocked {
        say!("  {w}");
    }
    Ok(())
}

/// The largest and the median of some figures (NaN for none, so an empty set prints as such).
struct Spread {
    largest: f64,
    median: f64,
}

fn sorted(figures: impl Iterator<Item = f64>) -> Spread {
    let mut v: Vec<f64> = figures.collect();
    v.sort_by(f64::total_cmp);
    Spread {
        largest: v.last().copied().unwrap_or(f64::NAN),
        median: v.get(v.len() / 2).copied().unwrap_or(f64::NAN),
    }
}
