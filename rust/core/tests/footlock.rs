//! Foot lock against the bars, on every sample of the committed model and on 200 gaits
//! of a GA run: every pinned joint-frame within 5 mm of its pin, no ankle or toe below the
//! floor, less toe travel and less skate than unlocked, no new hitch, the loop still a loop;
//! and the two-bone IK it is built on.

use eigengait_core::cycles::Looped;
use eigengait_core::export::resample::resample;
use eigengait_core::features;
use eigengait_core::footlock::check::{check, Check};
use eigengait_core::footlock::{self, FLOOR};
use eigengait_core::model::Model;
use eigengait_core::reconstruct::{self, Base};
use eigengait_core::sampler::{Generator, Params};
use eigengait_core::skeleton::{self, FEET, SOFT_FROM};
use glam::DVec3;

mod model_support;
use eigengait_core::dataset;
use eigengait_core::metrics::samples::per_sample;
use model_support::{committed, data};

/// The loop of sample `j` (all its components) at `fps`.
fn sample_loop(model: &Model, j: usize, fps: u32) -> Looped {
    let x = reconstruct::features(model, &[], Base::Sample(j)).unwrap();
    resample(&Looped::from_cycle(&features::decode(&x).unwrap()), fps)
}

/// The loops of the 200 gaits `eigengait sliding footlock` measures (a GA run, default
/// parameters, seed 1) at `fps`.
fn generated_loops(model: &Model, fps: u32) -> Vec<Looped> {
    let mut g =
        Generator::from_model(model, Params { target: 200, seed: 1, ..Params::default() }).unwrap();
    g.run().unwrap();
    let set = g.set();
    (0..set.len())
        .map(|i| {
            let x = reconstruct::features(model, set.row(i), Base::winner(set.sample(i))).unwrap();
            resample(&Looped::from_cycle(&features::decode(&x).unwrap()), fps)
        })
        .collect()
}

/// Every sample at 30 and 120 fps, checked.
fn sample_checks(model: &Model) -> Vec<(usize, u32, Check)> {
    let mut out = Vec::new();
    for fps in [30, 120] {
        for j in 0..model.sample_count() {
            let c = check(&sample_loop(model, j, fps), model.skeleton());
            out.push((j, fps, c.unwrap_or_else(|e| panic!("sample {j} at {fps} fps: {e}"))));
        }
    }
    out
}

#[test]
fn every_pinned_joint_frame_is_within_5_mm_of_its_pin_and_no_foot_goes_below_the_floor() {
    let (_, model) = committed();
    let mut checks: Vec<(String, Check)> = sample_checks(&model)
        .into_iter()
        .map(|(j, fps, c)| (format!("sample {j} at {fps} fps"), c))
        .collect();
    for (i, l) in generated_loops(&model, 30).iter().enumerate() {
        checks.push((format!("gait {i}"), check(l, model.skeleton()).unwrap()));
    }
    let (mut pinned, mut planted, mut worst, mut worst_planted, mut lowest) =
        (0, 0, 0.0f64, 0.0f64, f64::INFINITY);
    for (name, c) in &checks {
        assert!(c.locked.contacts.iter().all(|f| !f.is_empty()), "{name}");
        assert!(
            c.pin_miss < 0.005,
            "{name}: a pinned joint {:.1} mm from its pin",
            1000.0 * c.pin_miss
        );
        // Heights: on the frames where the gait's own joint is within 5 mm of its planted
        // height, the joint is on its pin in 3D too (settled, and pitched rather than raised
        // where the toe would dip under the floor).
        assert!(
            c.planted_miss < 0.005,
            "{name}: a planted joint {:.1} mm from its pin",
            1000.0 * c.planted_miss
        );
        assert!(
            c.lowest >= FLOOR - 1e-9,
            "{name}: an ankle or toe {:.2} mm below the floor",
            -1000.0 * c.lowest
        );
        pinned += c.pinned_frames;
        planted += c.planted_frames;
        worst = worst.max(c.pin_miss);
        worst_planted = worst_planted.max(c.planted_miss);
        lowest = lowest.min(c.lowest);
    }
    eprintln!(
        "{} locked loops: {pinned} pinned joint-frames, all within {:.2} mm of their pins horizontally; the {planted} of them on their planted height within {:.2} mm in 3D; lowest ankle or toe {:.3} mm above the floor",
        checks.len(),
        1000.0 * worst,
        1000.0 * worst_planted,
        (1000.0 * lowest * 1000.0).round() / 1000.0 + 0.0
    );
}

/// Mean (and worst) per cycle of toe travel and skate, unlocked then locked.
fn table(name: &str, checks: &[&Check]) -> [[f64; 2]; 2] {
    let n = checks.len() as f64;
    let mean = |lock: usize, f: fn(&eigengait_core::metrics::sliding::Sliding) -> f64| {
        checks.iter().map(|c| f(&c.sliding[lock])).sum::<f64>() / n
    };
    let means = [0, 1].map(|lock| [mean(lock, |s| s.toe_travel), mean(lock, |s| s.skate)]);
    let worse = checks
        .iter()
        .filter(|c| {
            c.sliding[1].toe_travel > c.sliding[0].toe_travel
                || c.sliding[1].skate > c.sliding[0].skate
        })
        .count();
    eprintln!(
        "{name}: toe travel {:.1} -> {:.1} cm, skate {:.1} -> {:.1} cm per cycle (mean); {worse} of {} slide more by either measure locked",
        100.0 * means[0][0],
        100.0 * means[1][0],
        100.0 * means[0][1],
        100.0 * means[1][1],
        checks.len()
    );
    means
}

#[test]
fn foot_lock_reduces_toe_travel_and_skate_over_the_samples_and_200_generated_gaits() {
    let (_, model) = committed();
    let samples: Vec<Check> = (0..model.sample_count())
        .map(|j| check(&sample_loop(&model, j, 30), model.skeleton()).unwrap())
        .collect();
    let generated: Vec<Check> =
        generated_loops(&model, 30).iter().map(|l| check(l, model.skeleton()).unwrap()).collect();
    for (name, set) in
        [("87 samples at 30 fps", &samples), ("200 generated gaits at 30 fps", &generated)]
    {
        let m = table(name, &set.iter().collect::<Vec<_>>());
        assert!(m[1][0] < m[0][0], "{name}: toe travel {} m locked against {} m", m[1][0], m[0][0]);
        assert!(m[1][1] < m[0][1], "{name}: skate {} m locked against {} m", m[1][1], m[0][1]);
    }
}

#[test]
fn blends_add_no_hitch_and_the_loop_stays_a_loop() {
    let (_, model) = committed();
    let sk = model.skeleton();
    let checks = sample_checks(&model);
    // The raw captures' own largest joint acceleration at 120 and 30 fps (`metrics::samples`).
    let raw_largest = data().map(|dir| {
        let rows = per_sample(&dataset::list(dir).unwrap(), &model).unwrap();
        [0, 1].map(|i| rows.iter().map(|r| r.raw_peak[i].value).fold(0.0, f64::max))
    });
    for fps in [30, 120] {
        let at: Vec<&(usize, u32, Check)> = checks.iter().filter(|c| c.1 == fps).collect();
        let largest = |lock: usize| at.iter().map(|c| c.2.acceleration[lock]).fold(0.0, f64::max);
        let (unlocked, locked) = (largest(0), largest(1));
        let ratio =
            at.iter().map(|c| c.2.acceleration[1] / c.2.acceleration[0]).fold(0.0, f64::max);
        eprintln!("{fps} fps: largest joint acceleration {unlocked:.0} m/s^2 unlocked, {locked:.0} locked; at most {ratio:.2}x a sample's own");
        // The lock must add no hitch: at both rates the jerkiest frame of the locked set is
        // within 5 % of the unlocked set's (measured: 85 against 85 m/s^2 at 30 fps, 406
        // against 440 at 120) and no more than the raw captures' own jerkiest (113 m/s^2 at
        // 30 fps, 795 at 120), since a hitch shows as the set's largest acceleration; the
        // hitches this bar caught and how each was taken out are in `docs/figures-model.md`
        // (foot lock). No sample's largest acceleration grows past 2.5 times its own
        // (measured: 1.22x at 30 fps, 2.01x at 120).
        let mut bar = 1.05 * unlocked;
        if let Some(raw) = raw_largest {
            bar = bar.min(raw[usize::from(fps == 30)]);
        }
        assert!(locked <= bar, "{fps} fps: {locked} against {bar} m/s^2 (unlocked {unlocked})");
        assert!(ratio < 2.5, "{fps} fps: a sample's largest acceleration grew {ratio}x");
    }
    for (j, fps, c) in &checks {
        let (before, after) = (sample_loop(&model, *j, *fps), &c.locked.looped);
        // Still the same loop under the same rigid motion; only the legs and the root's height
        // changed, the root coming down by at most 15 cm.
        assert_eq!(
            (after.turn, after.displacement, after.duration),
            (before.turn, before.displacement, before.duration)
        );
        for (i, (a, b)) in after.frames.iter().zip(&before.frames).enumerate() {
            let d = b.root_position - a.root_position;
            assert!(d.x == 0.0 && d.z == 0.0 && (d.y - c.locked.root_drop[i]).abs() < 1e-12);
            assert!(
                (0.0..0.15).contains(&c.locked.root_drop[i]),
                "sample {j}: drop {}",
                c.locked.root_drop[i]
            );
            let legs = [1, 2, 3, 5, 6, 7];
            for (k, (qa, qb)) in a.rotations.iter().zip(&b.rotations).enumerate() {
                assert!(legs.contains(&k) || qa == qb, "sample {j} frame {i}: joint {k} turned");
            }
        }
        // The seam is an ordinary step: frame n (the next cycle's first) follows frame n - 1
        // no further than the largest step within the cycle.
        let n = after.len() as i64;
        let w: Vec<Vec<DVec3>> = (0..=n).map(|k| sk.world(&after.at(k)).0).collect();
        let step = |k: usize| {
            (0..w[k].len()).map(|j| (w[k + 1][j] - w[k][j]).length()).fold(0.0, f64::max)
        };
        let within = (0..n as usize - 1).map(step).fold(0.0, f64::max);
        assert!(
            step(n as usize - 1) <= within + 1e-9,
            "sample {j} at {fps} fps: seam {} m",
            step(n as usize - 1)
        );
    }
}

#[test]
fn two_bone_ik_reaches_a_target_inside_the_leg_and_approaches_one_outside_softly() {
    let (_, model) = committed();
    let sk = model.skeleton();
    let x = reconstruct::features(&model, &[], Base::Sample(0)).unwrap();
    let pose = features::decode(&x).unwrap().frames[10].clone();
    let (pos, rot) = sk.world(&pose);
    let (leg, _) = FEET[0];
    let length = sk.offset(leg.knee).length() + sk.offset(leg.ankle).length();
    for shift in
        [DVec3::new(0.05, 0.0, 0.0), DVec3::new(0.0, 0.08, 0.03), DVec3::new(0.0, 0.0, -0.1)]
    {
        let mut out = pose.clone();
        let target = pos[leg.ankle] + shift;
        assert!((target - pos[leg.hip]).length() < SOFT_FROM * length);
        footlock::reach(sk, &mut out, leg, target, &pos, &rot);
        let (p, r) = sk.world(&out);
        assert!((p[leg.ankle] - target).length() < 1e-9, "{shift}");
        let d = r[leg.ankle].angle_between(rot[leg.ankle]);
        assert!(d < 1e-6, "the foot keeps its world rotation ({d} rad)");
        // The knee still bends forward, about the thigh's lateral axis.
        let bend = (p[leg.knee] - p[leg.hip]).cross(p[leg.ankle] - p[leg.knee]);
        assert!(bend.dot(r[leg.hip] * DVec3::X) > 0.0, "{shift}: the knee bent backwards");
    }
    // Past the leg's reach the ankle goes toward the target, short of it as `soft` says.
    for far in [0.99, 1.1, 5.0] {
        let mut out = pose.clone();
        let dir = (pos[leg.ankle] - pos[leg.hip]).normalize();
        footlock::reach(sk, &mut out, leg, pos[leg.hip] + dir * far * length, &pos, &rot);
        let p = sk.world(&out).0;
        let reached = (p[leg.ankle] - p[leg.hip]).length();
        assert!((reached - skeleton::soft(far * length, length)).abs() < 1e-3, "{far}: {reached}");
        assert!(reached < length);
    }
}
