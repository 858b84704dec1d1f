//! Feature vectors: no wrap-around jumps, the layout round trip, looped playback.

use eigengait_core::cycles::extract;
use eigengait_core::dataset;
use eigengait_core::features::{
    self, decode, encode, playback, rotation_vector, FRAMES, LEN, PER_FRAME,
};
use eigengait_core::motion::CMU_UNITS_TO_METRES;
use eigengait_core::skeleton::retarget;
use glam::{DQuat, EulerRot};

mod model_support;
use model_support::data;

/// Z-Y-X Euler angles (degrees) as BVH composes them: Rz * Ry * Rx.
fn zyx(z: f64, y: f64, x: f64) -> DQuat {
    DQuat::from_euler(EulerRot::ZYX, z.to_radians(), y.to_radians(), x.to_radians())
}

#[test]
fn euler_angle_crossing_180_degrees_makes_no_spike() {
    // Z sweeps 170 -> 190 (written 170..180, -179..-170) with Y = X = 180: the raw Z channel
    // jumps by 358 degrees, the rotation itself stays within 10 degrees of the identity.
    let zs: Vec<f64> =
        (170..=190).map(|z| if z > 180 { z as f64 - 360.0 } else { z as f64 }).collect();
    let raw_jump = zs.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
    assert!(raw_jump > 300.0, "the test must cross the wrap ({raw_jump})");
    let v: Vec<_> = zs.iter().map(|&z| rotation_vector(zyx(z, 180.0, 180.0))).collect();
    for w in v.windows(2) {
        let step = (w[1] - w[0]).length().to_degrees();
        assert!(step < 1.01, "rotation-vector step {step} degrees for a 1 degree turn");
    }
    assert!(v.iter().all(|r| r.length().to_degrees() < 10.01));
}

#[test]
fn rotation_vector_round_trips_and_takes_the_short_way() {
    for (z, y, x) in
        [(10.0, -20.0, 30.0), (179.0, 5.0, -3.0), (-90.0, 45.0, 170.0), (0.0, 0.0, 0.0)]
    {
        let q = zyx(z, y, x);
        let v = rotation_vector(q);
        assert!(v.length() <= std::f64::consts::PI + 1e-12);
        let back = features::from_rotation_vector(v);
        assert!(back.angle_between(q).to_degrees() < 1e-5, "{z} {y} {x}");
        // -q is the same rotation and must give the same vector.
        assert!((rotation_vector(-q) - v).length() < 1e-12);
    }
}

#[test]
fn real_cycle_encodes_decodes_and_loops_by_its_root_motion() {
    let Some(dir) = data() else { return };
    let t = dataset::list(dir).unwrap().into_iter().find(|t| t.source == "07_01.bvh").unwrap();
    let motion = retarget(&t.load().unwrap(), CMU_UNITS_TO_METRES).unwrap();
    let cycle = extract(&motion, false).unwrap().remove(0).cycle;
    let x = encode(&cycle);
    assert_eq!(x.len(), LEN);
    assert_eq!(LEN, FRAMES * PER_FRAME + 3);
    let back = decode(&x).unwrap();
    for (a, b) in cycle.frames.iter().zip(&back.frames) {
        assert!((a.root_position - b.root_position).length() < 1e-5);
        for (qa, qb) in a.rotations.iter().zip(&b.rotations) {
            assert!(qa.angle_between(*qb) < 1e-5);
        }
    }
    // The root's z in the features has the steady progression removed: it stays small.
    let max_z = (0..FRAMES).map(|f| x[f * PER_FRAME + 2].abs()).fold(0.0, f32::max);
    assert!(max_z < 0.2, "residual forward position {max_z} m");
    let looped = playback(&back, &motion.skeleton, 3);
    assert_eq!(looped.frames.len(), 3 * FRAMES);
    // Cycle 2 starts where cycle 1 would have reached frame 64: one forward displacement on.
    let jump =
        (looped.frames[FRAMES].root_position - looped.frames[FRAMES - 1].root_position).length();
    let step = (looped.frames[FRAMES - 1].root_position - looped.frames[FRAMES - 2].root_position)
        .length();
    assert!(
        jump < 3.0 * step + 0.01,
        "loop seam moves the root {jump} m, a frame step is {step} m"
    );
    assert!((looped.frame_time - cycle.duration / FRAMES as f64).abs() < 1e-7);
}

#[test]
fn decode_rejects_wrong_length_and_non_finite_values() {
    assert!(decode(&[0.0; 10]).unwrap_err().to_string().contains("4611"));
    let mut x = vec![0.0f32; LEN];
    x[7] = f32::NAN;
    assert!(decode(&x).unwrap_err().to_string().contains("value 7"));
}
