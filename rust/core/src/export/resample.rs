//! Resampling a loop to a whole number of frames at a chosen frame rate.
//!
//! The cycle gets n = round(duration * fps) frames (at least 2), so its duration becomes
//! n / fps: changed by at most half a frame. `resample` keeps the stride exactly (feet land
//! where they landed), so the speed changes by the same factor as the duration, at most 0.5 / n;
//! `keep_speed` then scales the forward travel by that factor instead, so the speed is the
//! gait's and the stride changes (the export option `keep`).
//! Interpolation is periodic Catmull-Rom through the loop (the neighbours of the first and last
//! frames come from the previous and next cycle), on root positions and on quaternions
//! (hemisphere-aligned, renormalised), so upsampling has no velocity kinks at the source frames
//! and the frame after the last is exactly the next cycle's first.

use super::Keep;
use crate::cycles::Looped;
use crate::skeleton::Pose;
use glam::{DQuat, DVec3};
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

/// `source` resampled to `fps` keeping what `keep` names exactly (the export's first step).
pub fn resample_keeping(source: &Looped, fps: u32, keep: Keep) -> Looped {
    let looped = resample(source, fps);
    match keep {
        Keep::Stride => looped,
        Keep::Speed => keep_speed(&looped, source),
    }
}

/// `resampled` (from `resample(source, ..)`) with its forward travel scaled so that its speed is
/// `source`'s: stride' = stride x new duration / old duration. The root's steady travel along
/// the cycle's displacement (frame i of n at i / n of it) is scaled and its sway and surge about
/// that are left as they were; frame 0 does not move, so the frame after the last is still the
/// next cycle's first and the loop stays seamless.
pub fn keep_speed(resampled: &Looped, source: &Looped) -> Looped {
    let scale = resampled.duration / source.duration;
    let d = resampled.displacement;
    let extra = DVec3::new(d.x, 0.0, d.z) * (scale - 1.0);
    let n = resampled.len() as f64;
    let mut out = resampled.clone();
    for (i, pose) in out.frames.iter_mut().enumerate() {
        pose.root_position += extra * (i as f64 / n);
    }
    out.displacement += extra;
    out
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
