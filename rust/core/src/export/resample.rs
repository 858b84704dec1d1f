//! Resampling a loop to a whole number of frames at a chosen frame rate.
//!
//! The cycle gets n = round(duration * fps) frames (at least 2), so its duration becomes
//! n / fps: changed by at most half a frame. The stride is kept exactly (feet land where they
//! landed), so the speed changes by the same factor as the duration, at most 0.5 / n.
//! Interpolation is periodic Catmull-Rom through the loop (the neighbours of the first and last
//! frames come from the previous and next cycle), on root positions and on quaternions
//! (hemisphere-aligned, renormalised), so upsampling has no velocity kinks at the source frames
//! and the frame after the last is exactly the next cycle's first.

use crate::cycles::Looped;
use crate::skeleton::Pose;
use glam::DQuat;
use std::ops::{Add, Mul, Sub};

/// Frames per cycle at `fps` for a cycle of `duration` seconds.
pub fn frames_per_cycle(duration: f64, fps: u32) -> usize {
    ((duration * fps as f64).round() as usize).max(2)
}

/// `source` resampled to `fps` (frames per second).
pub fn resample(source: &Looped, fps: u32) -> Looped {
    let n = frames_per_cycle(source.duration, fps);
    let m = source.len() as f64;
    let frames = (0..n)
        .map(|j| {
            let u = j as f64 * m / n as f64;
            let i = u.floor() as i64;
            let t = u - i as f64;
            let p: Vec<Pose> = (i - 1..=i + 2).map(|k| source.at(k)).collect();
            interpolate(&p, t)
        })
        .collect();
    Looped { frames, duration: n as f64 / fps as f64, ..source.clone() }
}

/// Catmull-Rom between p[1] (t = 0) and p[2] (t = 1).
fn interpolate(p: &[Pose], t: f64) -> Pose {
    let root_position = catmull_rom(
        p[0].root_position,
        p[1].root_position,
        p[2].root_position,
        p[3].root_position,
        t,
    );
    let rotations = (0..p[1].rotations.len())
        .map(|j| {
            let q1 = p[1].rotations[j];
            let align = |q: DQuat| if q.dot(q1) < 0.0 { -q } else { q };
            let (q0, q2) = (align(p[0].rotations[j]), align(p[2].rotations[j]));
            let q3 = if p[3].rotations[j].dot(q2) < 0.0 {
                -p[3].rotations[j]
            } else {
                p[3].rotations[j]
            };
            let v = catmull_rom(q0, q1, q2, q3, t);
            v.normalize()
        })
        .collect();
    Pose { root_position, rotations }
}

/// Uniform Catmull-Rom between p1 (t = 0) and p2 (t = 1): reproduces straight lines exactly.
fn catmull_rom<T>(p0: T, p1: T, p2: T, p3: T, t: f64) -> T
where
    T: Copy + Add<Output = T> + Sub<Output = T> + Mul<f64, Output = T>,
{
    let (t2, t3) = (t * t, t * t * t);
    (p1 * 2.0
        + (p2 - p0) * t
        + (p0 * 2.0 - p1 * 5.0 + p2 * 4.0 - p3) * t2
        + (p1 * 3.0 - p0 - p2 * 3.0 + p3) * t3)
        * 0.5
}
