//! Gait cycles found in the real trials: heel strikes, the cycle's frame, durations.

use eigengait_core::cycles::{extract, Found};
use eigengait_core::dataset::{self, Label};
use eigengait_core::features::FRAMES;
use eigengait_core::motion::CMU_UNITS_TO_METRES;
use eigengait_core::skeleton::{retarget, LEFT_TOE, RIGHT_TOE};

mod model_support;
use model_support::data;

#[test]
fn every_run_and_nearly_every_walk_yields_a_normalised_cycle() {
    let Some(dir) = data() else { return };
    let (mut walks, mut walks_with_cycle, mut runs, mut runs_with_cycle) = (0, 0, 0, 0);
    // Largest joint turn in one frame, direct cycles and wrapped ones (degrees).
    let mut worst_step = [0.0f64; 2];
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
            // No frame-to-frame jump across the seam of a wrapped cycle beyond what real frames
            // show. Toe rotations are left out: CMU's toes flick by up to ~40 degrees a frame.
            let step = c.frames.windows(2)
                .flat_map(|w| {
                    let turns = w[0].rotations.iter().zip(&w[1].rotations).map(|(a, b)| a.angle_between(*b).to_degrees());
                    turns.enumerate().filter(|(j, _)| *j != LEFT_TOE && *j != RIGHT_TOE).map(|(_, d)| d)
                })
                .fold(0.0, f64::max);
            let worst = if f.wrapped { &mut worst_step[1] } else { &mut worst_step[0] };
            *worst = worst.max(step);
            assert!(first.x.abs() < 1e-9 && first.z.abs() < 1e-9, "starts at the origin");
            // The last frame is 63/64 of the way along +Z, close to the travel line.
            assert!(last.z > 0.8 * c.forward_displacement && last.x.abs() < 0.1);
            let (lo, hi) = match t.label { Label::Walk => (0.8, 1.9), Label::Run => (0.5, 0.9) };
            assert!((lo..hi).contains(&c.duration), "{} cycle lasts {} s", t.source, c.duration);
            assert!(first.y > 0.7 && first.y < 1.2, "root height {} m above the floor", first.y);
        }
    }
    eprintln!("cycles from {walks_with_cycle} of {walks} walks, {runs_with_cycle} of {runs} runs; largest joint turn in one frame {:.1} degrees in direct cycles, {:.1} in wrapped ones", worst_step[0], worst_step[1]);
    assert!(worst_step[1] <= worst_step[0], "the seam of a wrapped cycle jumps more than any real frame step");
    assert!(walks_with_cycle * 10 >= walks * 9, "{walks_with_cycle} of {walks} walks gave a cycle");
    assert_eq!(runs_with_cycle, runs, "every run clip, short as they are, gives a cycle");
}

#[test]
fn blank_frames_at_the_start_are_skipped_and_counted_in_the_frame_numbers() {
    let Some(dir) = data() else { return };
    let t = dataset::list(dir).unwrap().into_iter().find(|t| t.source == "07_01.bvh").unwrap();
    let motion = retarget(&t.load().unwrap(), CMU_UNITS_TO_METRES).unwrap();
    let plain = extract(&motion, true).unwrap();
    let mut padded = motion.clone();
    let mut blank = motion.frames[0].clone();
    blank.root_position = glam::DVec3::ZERO;
    blank.rotations.iter_mut().for_each(|q| *q = glam::DQuat::IDENTITY);
    padded.frames.splice(0..0, std::iter::repeat_n(blank.clone(), 4));
    let shifted = extract(&padded, true).unwrap();
    assert_eq!(plain.len(), shifted.len());
    for (a, b) in plain.iter().zip(&shifted) {
        assert_eq!((a.start_frame + 4, a.end_frame + 4), (b.start_frame, b.end_frame));
        assert!((a.cycle.forward_displacement - b.cycle.forward_displacement).abs() < 1e-12);
    }
    padded.frames.insert(100, blank);
    let err = extract(&padded, false).unwrap_err().to_string();
    assert!(err.contains("motion frame 101 is blank"), "{err}");
}
