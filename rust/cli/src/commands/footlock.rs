//! `eigengait sliding footlock`: what `--foot-lock` does, measured on every sample of the model
//! and on the gaits of a GA run, each loop as its export would hold it (`footlock::check`).

use super::CmdResult;
use crate::model_file::load_model;
use crate::output::say;
use eigengait_core::cycles::Looped;
use eigengait_core::export::{self, resample::resample_keeping, Keep};
use eigengait_core::footlock::check::{check, Check};
use eigengait_core::metrics::sliding::Sliding;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{self, Base};
use eigengait_core::sampler::{Generator, Params};
use std::path::Path;

/// The loop an export at `fps` keeping `keep` starts from (as `export::prepare_features` builds
/// it).
fn export_loop(model: &Model, x: &[f32], fps: u32, keep: Keep) -> eigengait_core::Result<Looped> {
    let source = Looped::from_cycle(&export::cycle_of(model, x, fps)?);
    Ok(resample_keeping(&source, fps, keep))
}

pub fn run(model: &Path, count: usize, seed: u64, fps: u32, keep: Keep) -> CmdResult {
    let model = load_model(model)?;
    let mut samples = Vec::new();
    for j in 0..model.sample_count() {
        let x = reconstruct::features(&model, &[], Base::Sample(j))?;
        samples.push(check(&export_loop(&model, &x, fps, keep)?, model.skeleton()));
    }
    let mut g = Generator::from_model(&model, Params { target: count, seed, ..Params::default() })?;
    g.run()?;
    let set = g.set();
    let mut generated = Vec::new();
    for i in 0..set.len() {
        let x = reconstruct::features(&model, set.row(i), Base::winner(set.sample(i)))?;
        generated.push(check(&export_loop(&model, &x, fps, keep)?, model.skeleton()));
    }
    let kept = format!("keeping the {}", keep.name());
    report(&format!("{} samples of the model, {kept}", samples.len()), &samples, fps)?;
    report(&format!("{} GA gaits (seed {seed}), {kept}", generated.len()), &generated, fps)?;
    Ok(())
}

fn report(name: &str, checks: &[eigengait_core::Result<Check>], fps: u32) -> CmdResult {
    let unlockable = checks.iter().filter(|c| c.is_err()).count();
    let ok: Vec<&Check> = checks.iter().filter_map(|c| c.as_ref().ok()).collect();
    let n = ok.len() as f64;
    say!("{name}, one cycle each at {fps} fps; mean (worst) per cycle");
    say!(
        "| export | toe travel, cm | skate, cm | skate ratio | largest joint acceleration, m/s^2 |"
    );
    say!("|---|---:|---:|---:|---:|");
    for (lock, row) in ["unlocked", "--foot-lock"].iter().enumerate() {
        let stat = |f: fn(&Sliding) -> f64| {
            let v: Vec<f64> = ok.iter().map(|c| f(&c.sliding[lock])).collect();
            (v.iter().sum::<f64>() / n, v.iter().copied().fold(0.0, f64::max))
        };
        let (tm, tw) = stat(|s| 100.0 * s.toe_travel);
        let (sm, sw) = stat(|s| 100.0 * s.skate);
        let (rm, rw) = stat(|s| s.skate_ratio);
        let acc: Vec<f64> = ok.iter().map(|c| c.acceleration[lock]).collect();
        let (am, aw) = (acc.iter().sum::<f64>() / n, acc.iter().copied().fold(0.0, f64::max));
        say!("| {row} | {tm:.1} ({tw:.1}) | {sm:.1} ({sw:.1}) | {rm:.3} ({rw:.3}) | {am:.0} ({aw:.0}) |");
    }
    let worse =
        |f: fn(&Sliding) -> f64| ok.iter().filter(|c| f(&c.sliding[1]) > f(&c.sliding[0])).count();
    let most = |f: fn(&Check) -> f64| ok.iter().map(|c| f(c)).fold(0.0, f64::max);
    let pinned: usize = ok.iter().map(|c| c.pinned_frames).sum();
    let lowest = ok.iter().map(|c| c.lowest).fold(f64::INFINITY, f64::min);
    say!(
        "locked slides more than unlocked: by toe travel {}, by skate {} of {}; largest acceleration grown at most {:.2}x",
        worse(|s| s.toe_travel),
        worse(|s| s.skate),
        ok.len(),
        most(|c| c.acceleration[1] / c.acceleration[0])
    );
    say!(
        "{pinned} pinned joint-frames, the farthest {:.2} mm from its pin horizontally, {:.1} mm in 3D on the frames where the gait's own joint is within 5 mm of its planted height; lowest ankle or toe {:.3} mm above the floor; root lowered at most {:.1} cm",
        1000.0 * most(|c| c.pin_miss),
        1000.0 * most(|c| c.planted_miss),
        // Rounded first, so a value within half a micrometre below the floor prints as 0.000.
        (1000.0 * lowest * 1000.0).round() / 1000.0 + 0.0,
        100.0 * most(|c| c.locked.root_drop.iter().copied().fold(0.0, f64::max))
    );
    say!("could not be locked (exported unlocked with a warning): {unlockable}");
    say!();
    Ok(())
}
