//! The export transform: whole frames per cycle, a seamless loop, speed and stride kept,
//! straight and in-place paths, the rest-pose frame, units, and the foot-lock warning.

use eigengait_core::cycles::Cycle;
use eigengait_core::cycles::Looped;
use eigengait_core::export::resample::resample;
use eigengait_core::export::{self, frames_per_cycle, ExportOptions, Keep, Prepared, Units};
use eigengait_core::features;
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{self, Base};
use glam::{DQuat, DVec3};

mod model_support;
use model_support::committed;

fn sample_cycle(model: &Model, j: usize) -> Cycle {
    let x = reconstruct::features(model, &[], Base::Sample(j)).unwrap();
    features::decode(&x).unwrap()
}

fn prepare(model: &Model, cycle: &Cycle, options: ExportOptions) -> Prepared {
    export::prepare(cycle, model.skeleton(), "sample", &options).unwrap()
}

/// World positions (metres) of every frame of a prepared export, the closing frame last.
fn world(p: &Prepared) -> Vec<Vec<DVec3>> {
    let k = 1.0 / p.options.units.per_metre();
    let mut m = p.motion.clone();
    m.frames.push(p.closing.clone());
    (0..m.frames.len()).map(|f| m.world_positions(f).into_iter().map(|v| v * k).collect()).collect()
}

fn horizontal(v: DVec3) -> f64 {
    v.x.hypot(v.z)
}

#[test]
fn every_cycle_gets_round_duration_times_fps_frames_within_half_a_frame() {
    let (_, model) = committed();
    for j in 0..model.sample_count() {
        let cycle = sample_cycle(&model, j);
        for fps in [24, 30, 60, 120, 1, 240] {
            let p = prepare(&model, &cycle, ExportOptions { fps, cycles: 3, ..Default::default() });
            let n = (cycle.duration * fps as f64).round().max(2.0) as usize;
            assert_eq!(p.frames_per_cycle, n);
            assert_eq!(frames_per_cycle(cycle.duration, fps), n);
            assert_eq!(p.frames, 3 * n);
            assert!((p.motion.frame_time - 1.0 / fps as f64).abs() < 1e-15);
            assert!((p.cycle_duration - n as f64 / fps as f64).abs() < 1e-12);
            if n > 2 {
                assert!((p.cycle_duration - cycle.duration).abs() <= 0.5 / fps as f64 + 1e-12);
            }
        }
    }
}

#[test]
fn resampling_keeps_the_stride_and_the_speed_within_half_a_frame_and_1_percent_from_50_frames() {
    let (_, model) = committed();
    let mut worst = [0.0f64; 4];
    for j in 0..model.sample_count() {
        let cycle = sample_cycle(&model, j);
        let speed = cycle.forward_displacement / cycle.duration;
        for (i, fps) in [24, 30, 60, 120].into_iter().enumerate() {
            let p = prepare(&model, &cycle, ExportOptions { fps, cycles: 2, ..Default::default() });
            let w = world(&p);
            // The stride: the root one cycle on, measured on the file's own frames.
            let stride = horizontal(w[p.frames_per_cycle][0] - w[0][0]);
            assert!((stride - cycle.forward_displacement).abs() < 1e-6, "{stride}");
            let err = (p.speed / speed - 1.0).abs();
            assert!(err <= 0.5 / p.frames_per_cycle as f64 + 1e-9, "fps {fps}: {err}");
            // Within 1 % wherever a cycle has 50 frames or more (120 fps: every sample).
            if p.frames_per_cycle >= 50 {
                assert!(err < 0.01, "sample {j} at {fps} fps: speed off by {:.2}%", 100.0 * err);
            }
            worst[i] = worst[i].max(err);
        }
    }
    eprintln!("worst speed change at 24/30/60/120 fps: {:.2?} %", worst.map(|e| 100.0 * e));
}

#[test]
fn keeping_the_speed_makes_it_the_gaits_to_rounding_and_moves_the_stride_instead() {
    let (_, model) = committed();
    let (mut worst, mut worst_cm) = ([0.0f64; 4], [0.0f64; 4]);
    for j in 0..model.sample_count() {
        let cycle = sample_cycle(&model, j);
        let speed = cycle.forward_displacement / cycle.duration;
        for (i, fps) in [24, 30, 60, 120].into_iter().enumerate() {
            let options = ExportOptions { fps, cycles: 2, keep: Keep::Speed, ..Default::default() };
            let p = prepare(&model, &cycle, options);
            let w = world(&p);
            // Measured on the file's own frames: the root one cycle and two cycles on.
            let stride = horizontal(w[p.frames_per_cycle][0] - w[0][0]);
            let err = (stride / p.cycle_duration / speed - 1.0).abs();
            assert!(err < 1e-9, "sample {j} at {fps} fps: speed off by {err:e}");
            assert!((p.speed / speed - 1.0).abs() < 1e-9, "the manifest's speed: {}", p.speed);
            let expected = cycle.forward_displacement * p.cycle_duration / cycle.duration;
            assert!((stride - expected).abs() < 1e-9, "sample {j} at {fps} fps: stride {stride}");
            let second = horizontal(w[2 * p.frames_per_cycle][0] - w[p.frames_per_cycle][0]);
            assert!((second - stride).abs() < 1e-9, "the next cycle's stride: {second}");
            worst[i] = worst[i].max((stride / cycle.forward_displacement - 1.0).abs());
            worst_cm[i] = worst_cm[i].max(100.0 * (stride - cycle.forward_displacement).abs());
        }
    }
    eprintln!(
        "worst stride change keeping the speed at 24/30/60/120 fps: {:.2?} %, {:.1?} cm",
        worst.map(|e| 100.0 * e),
        worst_cm
    );
}

#[test]
fn keeping_the_stride_is_the_default_and_keeping_the_speed_changes_only_the_root_travel() {
    let (_, model) = committed();
    let cycle = sample_cycle(&model, 0);
    let stride = prepare(&model, &cycle, ExportOptions { fps: 24, ..Default::default() });
    let explicit = ExportOptions { fps: 24, keep: Keep::Stride, ..Default::default() };
    assert_eq!(prepare(&model, &cycle, explicit), stride);
    let speed = ExportOptions { fps: 24, keep: Keep::Speed, ..Default::default() };
    let p = prepare(&model, &cycle, speed);
    assert_eq!(p.frames, stride.frames);
    // Frame i of n moves by i / n of the stride's change, along the travel: frame 0 stays, the
    // closing frame (the next cycle's first) moves by all of it.
    let n = p.frames_per_cycle as f64;
    let change = p.closing.root_position - stride.closing.root_position;
    assert!(change.y.abs() < 1e-12 && change.length() > 1e-4, "{change}");
    let expected = cycle.forward_displacement * (p.cycle_duration / cycle.duration - 1.0);
    assert!((change.length() - expected.abs()).abs() < 1e-9, "{change} against {expected}");
    for (i, (a, b)) in p.motion.frames.iter().zip(&stride.motion.frames).enumerate() {
        assert_eq!(a.rotations, b.rotations);
        let want = b.root_position + change * (i as f64 / n);
        assert!((a.root_position - want).length() < 1e-12, "frame {i}: {a:?} against {want}");
    }
}

/// Per joint of a played clip (`w`: world positions, `q`: local rotations, frame f to f + 1
/// for f < n, frame n the next cycle's first): the seam step (n - 1 to n) over the largest
/// ordinary step inside the cycle, in position and in rotation.
fn seam_ratios(w: &[Vec<DVec3>], q: &dyn Fn(usize, usize) -> DQuat, n: usize) -> Vec<(f64, f64)> {
    (0..w[0].len())
        .map(|j| {
            let step = |f: usize| (w[f + 1][j] - w[f][j]).length();
            let turn = |f: usize| q(f, j).angle_between(q(f + 1, j));
            let ratio = |g: &dyn Fn(usize) -> f64| {
                let ordinary = (0..n - 1).map(g).fold(0.0, f64::max);
                if ordinary < 1e-9 {
                    0.0
                } else {
                    g(n - 1) / ordinary
                }
            };
            (ratio(&step), ratio(&turn))
        })
        .collect()
}

#[test]
fn the_loop_seam_is_no_larger_than_an_ordinary_frame_step() {
    let (_, model) = committed();
    let mut worst = 0.0f64;
    for j in 0..model.sample_count() {
        let cycle = sample_cycle(&model, j);
        // The cycle itself, played twice: where the data's own loop is not as smooth as its
        // frames (a joint whose seam step is the largest), resampling may not make it worse
        // (25 % slack: a finer or coarser grid lands on other points of the same curve).
        let played = features::playback(&cycle, model.skeleton(), 2);
        let sw: Vec<_> = played.frames.iter().map(|p| model.skeleton().world(p).0).collect();
        let source = seam_ratios(&sw, &|f, j| played.frames[f].rotations[j], features::FRAMES);
        for (fps, keep) in
            [24, 30, 60, 120].into_iter().flat_map(|f| [(f, Keep::Stride), (f, Keep::Speed)])
        {
            let options = ExportOptions { fps, cycles: 2, keep, ..Default::default() };
            let p = prepare(&model, &cycle, options);
            let q = |f: usize, j: usize| {
                if f < p.frames {
                    p.motion.frames[f].rotations[j]
                } else {
                    p.closing.rotations[j]
                }
            };
            let out = seam_ratios(&world(&p), &q, p.frames_per_cycle);
            for (joint, (o, s)) in out.iter().zip(&source).enumerate() {
                assert!(
                    o.0 <= s.0.max(1.0) * 1.25,
                    "sample {j} joint {joint} at {fps} fps keeping {keep:?}: {o:?} (source {s:?})"
                );
                worst = worst.max(o.0);
            }
        }
    }
    eprintln!("worst seam step over the largest ordinary step (positions): {worst:.2}");
}

#[test]
fn the_seam_step_is_the_step_a_loop_started_half_a_cycle_later_takes_mid_cycle() {
    // The loop started at frame 32 instead of 0: with an even frame count its output grid is
    // the same shifted by n / 2, so the step across the original seam is an ordinary step of
    // the shifted loop. Equal to rounding: the resampler treats the seam as any other frame.
    let (_, model) = committed();
    for j in 0..model.sample_count() {
        let cycle = sample_cycle(&model, j);
        let mut shifted = cycle.clone();
        shifted.frames.rotate_left(features::FRAMES / 2);
        for fps in [24, 30, 60, 120] {
            let n = frames_per_cycle(cycle.duration, fps);
            if n % 2 == 1 {
                continue;
            }
            let a = resample(&Looped::from_cycle(&cycle), fps);
            let b = resample(&Looped::from_cycle(&shifted), fps);
            for joint in 1..a.frames[0].rotations.len() {
                let turn = |l: &Looped, f: i64| {
                    l.at(f).rotations[joint].angle_between(l.at(f + 1).rotations[joint])
                };
                let (seam, inside) = (turn(&a, n as i64 - 1), turn(&b, n as i64 / 2 - 1));
                assert!(
                    (seam - inside).abs() < 1e-9,
                    "sample {j} joint {joint}: {seam} vs {inside}"
                );
            }
        }
    }
}

#[test]
fn straight_removes_the_heading_change_and_in_place_the_travel() {
    let (_, model) = committed();
    let j = (0..model.sample_count())
        .max_by(|&a, &b| {
            sample_cycle(&model, a)
                .heading_change
                .abs()
                .total_cmp(&sample_cycle(&model, b).heading_change.abs())
        })
        .unwrap();
    let cycle = sample_cycle(&model, j);
    assert!(cycle.heading_change.abs() > 0.03, "a turning sample ({})", cycle.heading_change);
    let facing = |q: DQuat| eigengait_core::cycles::facing(q);
    let base = ExportOptions { cycles: 4, ..Default::default() };
    let turning = prepare(&model, &cycle, base.clone());
    let n = turning.frames_per_cycle;
    let yaw = |p: &Prepared, f: usize| facing(p.motion.frames[f].rotations[0]);
    assert!((yaw(&turning, 3 * n) - yaw(&turning, 0) - 3.0 * cycle.heading_change).abs() < 1e-6);
    let straight = prepare(&model, &cycle, ExportOptions { straight: true, ..base.clone() });
    for c in 1..4 {
        assert!((yaw(&straight, c * n) - yaw(&straight, 0)).abs() < 1e-9, "cycle {c}");
        let p = straight.motion.frames[c * n].root_position;
        assert!(p.x.abs() < 1e-9, "straight path: x {}", p.x);
    }
    let still = prepare(&model, &cycle, ExportOptions { in_place: true, ..base });
    assert!((still.speed - turning.speed).abs() < 1e-12, "the manifest keeps the speed");
    let w = world(&still);
    let travel = horizontal(w[4 * n][0] - w[0][0]);
    let sway = (0..=4 * n).map(|f| horizontal(w[f][0] - w[0][0])).fold(0.0, f64::max);
    assert!(travel < 1e-9, "in place: the root ends where it began ({travel} m)");
    assert!(sway < 0.25, "only sway and surge are left ({sway} m)");
}

#[test]
fn tpose_puts_the_rest_pose_first_and_units_scale_lengths_only() {
    let (_, model) = committed();
    let cycle = sample_cycle(&model, 0);
    let m = prepare(&model, &cycle, ExportOptions::default());
    let t = prepare(
        &model,
        &cycle,
        ExportOptions { tpose: true, units: Units::Cm, ..Default::default() },
    );
    assert_eq!(t.frames, m.frames + 1);
    assert!(t.motion.frames[0].rotations.iter().all(|q| *q == DQuat::IDENTITY));
    let lowest = |w: &[DVec3]| w.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
    let rest = lowest(&t.motion.world_positions(0)) / 100.0;
    let floor =
        (0..m.frames).map(|f| lowest(&m.motion.world_positions(f))).fold(f64::INFINITY, f64::min);
    assert!((rest - floor).abs() < 1e-9, "the rest pose stands on the motion's floor");
    for (a, b) in m.motion.joints.iter().zip(&t.motion.joints) {
        assert!((a.offset * 100.0 - b.offset).length() < 1e-9);
    }
    for (a, b) in m.motion.frames.iter().zip(&t.motion.frames[1..]) {
        assert!((a.root_position * 100.0 - b.root_position).length() < 1e-9);
        assert_eq!(a.rotations, b.rotations);
    }
}

#[test]
fn a_gait_whose_contacts_cannot_be_found_exports_unlocked_with_a_warning_naming_it() {
    let (_, model) = committed();
    let mut cycle = sample_cycle(&model, 0);
    // Three times the stride with the same legs: no foot ever stands still.
    for p in &mut cycle.frames {
        p.root_position.z *= 3.0;
    }
    cycle.forward_displacement *= 3.0;
    let options = ExportOptions { foot_lock: true, ..Default::default() };
    let p = export::prepare(&cycle, model.skeleton(), "individual 480", &options).unwrap();
    assert_eq!(p.warnings.len(), 1, "{:?}", p.warnings);
    assert!(
        p.warnings[0].starts_with("individual 480: exported without foot lock"),
        "{}",
        p.warnings[0]
    );
    let unlocked = prepare(&model, &cycle, ExportOptions::default());
    assert_eq!(p.motion.frames, unlocked.motion.frames);
}
