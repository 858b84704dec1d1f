//! Gait cycles found in the real trials: heel strikes, the cycle's frame, durations.

use eigengait_core::cycles::{extract, Found};
use eigengait_core::dataset::{self, Label};
use eigengait_core::features::FRAMES;
use eigengait_core::motion::CMU_UNITS_TO_METRES;
use eigengait_core::skeleton::retarget;

mod model_support;
use model_support::data;

#[test]
fn nearly_every_walk_and_run_yields_a_normalised_cycle() {
    let Some(dir) = data() else { return };
    let (mut walks, mut walks_with_cycle, mut runs, mut runs_with_cycle) = (0, 0, 0, 0);
    for t in dataset::list(dir).unwrap().iter() {
        let motion = retarget(&t.load().unwrap(), CMU_UNITS_TO_METRES).unwrap();
        walks += (t.label == Label::Walk) as usize;
        runs += (t.label == Label::Run) as usize;
        let found: Vec<Found> = match extract(&motion, true) {
            Ok(f) => f,
            Err(e) => {
                eprintln!("{} left out: {e}", t.source);
                assert!(e.to_string().contains("strike") || e.to_string().contains("cycle"));
                continue;
            }
        };
        walks_with_cycle += (t.label == Label::Walk) as usize;
        runs_with_cycle += (t.label == Label::Run) as usize;
        assert!(found.windows(2).all(|w| w[0].start_frame < w[1].start_frame), "{}: one cycle per left strike", t.source);
        for f in &found {
            let c = &f.cycle;
            let first = c.frames[0].root_position;
            let last = c.frames[FRAMES - 1].root_position;
            eprintln!(
                "{} {:?} frames {}-{}: {:.2} s, {:.2} m, heading {:.1} deg, height {:.2} m, last x {:.3}",
                t.source, t.label, f.start_frame, f.end_frame, c.duration, c.forward_displacement,
                c.heading_change.to_degrees(), first.y, last.x
            );
            assert_eq!(c.frames.len(), FRAMES);
            assert!(first.x.abs() < 1e-9 && first.z.abs() < 1e-9, "starts at the origin");
            // The last frame is 63/64 of the way along +Z, close to the travel line.
            assert!(last.z > 0.8 * c.forward_displacement && last.x.abs() < 0.1);
            let (lo, hi) = match t.label { Label::Walk => (0.8, 1.9), Label::Run => (0.5, 0.9) };
            assert!((lo..hi).contains(&c.duration), "{} cycle lasts {} s", t.source, c.duration);
            assert!(first.y > 0.7 && first.y < 1.2, "root height {} m above the floor", first.y);
        }
    }
    eprintln!("cycles from {walks_with_cycle} of {walks} walks, {runs_with_cycle} of {runs} runs");
    assert!(walks_with_cycle * 10 >= walks * 9, "{walks_with_cycle} of {walks} walks gave a cycle");
    assert!(runs_with_cycle * 10 >= runs * 8, "{runs_with_cycle} of {runs} runs gave a cycle");
}
