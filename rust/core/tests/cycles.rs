//! Gait cycles found in the real trials: heel strikes, the cycle's frame, durations, the closed loop seam.

use eigengait_core::cycles::{extract, Found};
use eigengait_core::dataset::{self, Label};
use eigengait_core::features::{playback, FRAMES};
use eigengait_core::metrics::second_difference;
use eigengait_core::motion::CMU_UNITS_TO_METRES;
use eigengait_core::skeleton::{retarget, JOINT_COUNT, LEFT_TOE, RIGHT_TOE};
use glam::DVec3;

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
        assert!(
            found.windows(2).all(|w| w[0].start_frame < w[1].start_frame),
            "{}: one cycle per left strike",
            t.source
        );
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
            let step = c
                .frames
                .windows(2)
                .flat_map(|w| {
                    let turns = w[0]
                        .rotations
                        .iter()
                        .zip(&w[1].rotations)
                        .map(|(a, b)| a.angle_between(*b).to_degrees());
                    turns
                        .enumerate()
                        .filter(|(j, _)| *j != LEFT_TOE && *j != RIGHT_TOE)
                        .map(|(_, d)| d)
                })
                .fold(0.0, f64::max);
            let worst = if f.wrapped { &mut worst_step[1] } else { &mut worst_step[0] };
            *worst = worst.max(step);
            assert!(first.x.abs() < 1e-9 && first.z.abs() < 1e-9, "starts at the origin");
            // The last frame is 63/64 of the way along +Z, close to the travel line.
            assert!(last.z > 0.8 * c.forward_displacement && last.x.abs() < 0.1);
            let (lo, hi) = match t.label {
                Label::Walk => (0.8, 1.9),
                Label::Run => (0.5, 0.9),
            };
            assert!((lo..hi).contains(&c.duration), "{} cycle lasts {} s", t.source, c.duration);
            assert!(first.y > 0.7 && first.y < 1.2, "root height {} m above the floor", first.y);
        }
    }
    eprintln!("cycles from {walks_with_cycle} of {walks} walks, {runs_with_cycle} of {runs} runs; largest joint turn in one frame {:.1} degrees in direct cycles, {:.1} in wrapped ones", worst_step[0], worst_step[1]);
    assert!(
        worst_step[1] <= worst_step[0],
        "the seam of a wrapped cycle jumps more than any real frame step"
    );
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

#[test]
fn the_loop_seam_is_as_smooth_as_the_frames_inside_the_cycle() {
    let Some(dir) = data() else { return };
    // Per sample: the seam (f = 63: 62, 63 -> the next loop's 0; f = 64: 63 -> 0, 1) and the
    // mean and worst of the other frames (f = 1..=62), each as (cm, degrees).
    let mut seam = Vec::new();
    let mut inside_mean = Vec::new();
    let mut inside_worst = Vec::new();
    for t in dataset::list(dir).unwrap().iter() {
        let motion = retarget(&t.load().unwrap(), CMU_UNITS_TO_METRES).unwrap();
        let Ok(found) = extract(&motion, false) else { continue };
        let played = playback(&found[0].cycle, &motion.skeleton, 2);
        let world: Vec<Vec<DVec3>> =
            played.frames.iter().map(|p| motion.skeleton.world(p).0).collect();
        let d: Vec<(f64, f64)> =
            (1..=FRAMES).map(|f| second_difference(&played, &world, f)).collect();
        let inside = &d[..FRAMES - 2];
        let n = inside.len() as f64;
        seam.push([d[FRAMES - 2], d[FRAMES - 1]]);
        inside_mean.push((
            inside.iter().map(|x| x.0).sum::<f64>() / n,
            inside.iter().map(|x| x.1).sum::<f64>() / n,
        ));
        inside_worst
            .push(inside.iter().fold((0.0f64, 0.0f64), |w, x| (w.0.max(x.0), w.1.max(x.1))));
        let [s63, s64] = seam[seam.len() - 1];
        let w = inside_worst[inside_worst.len() - 1];
        eprintln!(
            "{}: seam {:.2} cm / {:.2} deg, {:.2} cm / {:.2} deg; inside worst {:.2} cm / {:.2} deg",
            t.source, s63.0, s63.1, s64.0, s64.1, w.0, w.1
        );
    }
    let m = seam.len() as f64;
    let mean = |v: &mut dyn Iterator<Item = f64>| v.sum::<f64>() / m;
    let seam63 = (mean(&mut seam.iter().map(|s| s[0].0)), mean(&mut seam.iter().map(|s| s[0].1)));
    let seam64 = (mean(&mut seam.iter().map(|s| s[1].0)), mean(&mut seam.iter().map(|s| s[1].1)));
    let ordinary =
        (mean(&mut inside_mean.iter().map(|s| s.0)), mean(&mut inside_mean.iter().map(|s| s.1)));
    let worst =
        (mean(&mut inside_worst.iter().map(|s| s.0)), mean(&mut inside_worst.iter().map(|s| s.1)));
    eprintln!(
        "{m} samples, means: seam at frame 63 {:.2} cm / {:.2} deg, at frame 64 {:.2} cm / {:.2} deg; \
         other frames {:.2} cm / {:.2} deg (each sample's worst other frame {:.2} cm / {:.2} deg)",
        seam63.0, seam63.1, seam64.0, seam64.1, ordinary.0, ordinary.1, worst.0, worst.1
    );
    // Left open, the seam averaged 3.9 cm / 12.5 degrees, above each sample's worst ordinary
    // frame in position. Closed, what is left is the two strides' different speeds at the strike.
    for s in [seam63, seam64] {
        assert!(
            s.0 < 1.5 * ordinary.0 && s.1 < 1.5 * ordinary.1,
            "seam {s:?} against ordinary frames {ordinary:?}"
        );
        assert!(
            s.0 < 0.5 * worst.0 && s.1 < 0.5 * worst.1,
            "seam {s:?} against each sample's worst frame {worst:?}"
        );
    }
}

#[test]
fn closing_the_loop_moves_no_joint_more_than_its_own_seam_mismatch() {
    let Some(dir) = data() else { return };
    let (mut checked, mut worst_mismatch) = (0, 0.0f64);
    for t in dataset::list(dir).unwrap().iter() {
        let motion = retarget(&t.load().unwrap(), CMU_UNITS_TO_METRES).unwrap();
        let Ok(found) = extract(&motion, false) else { continue };
        let f = &found[0];
        // A wrapped cycle's source times are not a straight line from start to end frame.
        if f.wrapped {
            continue;
        }
        let (s0, s1) = (f.start_frame, f.end_frame);
        let source = |t: f64, j: usize| {
            let i = t.floor() as usize;
            motion.frames[i].rotations[j].slerp(motion.frames[i + 1].rotations[j], t - i as f64)
        };
        for j in 1..JOINT_COUNT {
            let mismatch =
                motion.frames[s1].rotations[j].angle_between(motion.frames[s0].rotations[j]);
            worst_mismatch = worst_mismatch.max(mismatch);
            for (k, pose) in f.cycle.frames.iter().enumerate() {
                let moved = pose.rotations[j].angle_between(source(
                    s0 as f64 + k as f64 * (s1 - s0) as f64 / FRAMES as f64,
                    j,
                ));
                // 1e-6 rad: angle_between's acos is that coarse near 0.
                assert!(
                    moved <= mismatch + 1e-6,
                    "{} joint {j} frame {k}: moved {moved} rad, mismatch {mismatch}",
                    t.source
                );
                // The share grows with the frame: none at the strike, nearly all of it at the end.
                let share = k as f64 / FRAMES as f64;
                assert!(
                    (moved - share * mismatch).abs() < 1e-6,
                    "{} joint {j} frame {k}: moved {moved} rad of {mismatch}",
                    t.source
                );
            }
        }
        checked += 1;
    }
    eprintln!("{checked} direct cycles: no joint moved by more than its seam mismatch (worst mismatch {:.1} degrees)", worst_mismatch.to_degrees());
    assert!(checked > 50);
}
