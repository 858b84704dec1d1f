//! How far the root must come down for the legs to reach their pins, smoothed over the loop:
//! a pin the straight leg cannot reach is met by bending the walk a little lower rather than by
//! leaving the foot short of it.

use super::span::Span;
use crate::skeleton::Leg;
use glam::DVec3;

/// Share of the leg's length (thigh + shin) the lock stretches a pinned leg to at most: the
/// soft IK (`ik::soft`) reaches that within 1.2 mm.
const REACH: f64 = 0.98;
/// Seconds either side over which a drop is spread (and held at its full depth), so the root
/// sinks and rises smoothly.
const SPREAD: f64 = 0.15;

/// Metres the root (and with it the hip) must come down at frame `k` of the endless loop for
/// `leg` to reach `target` (a point in that frame's coordinates); 0 when it reaches already.
pub fn needed(span: &Span, k: i64, leg: Leg, target: DVec3) -> f64 {
    let sk = span.skeleton;
    let hip = span.at(k, leg.hip);
    let length = sk.offset(leg.knee).length() + sk.offset(leg.ankle).length();
    let reach = REACH * length;
    let v = target - hip;
    if v.length() <= reach {
        return 0.0;
    }
    let across = v.x.hypot(v.z).min(reach);
    // The hip lowered by d is reach from the target: (v.y + d)^2 + across^2 = reach^2.
    (-(reach * reach - across * across).sqrt() - v.y).max(0.0)
}

/// The root's drop per loop frame (metres, >= 0): at least `wanted` on every frame, spread
/// smoothly around the loop (held at the deepest value within SPREAD, then averaged over
/// SPREAD with a raised-cosine weight, which keeps it at or above `wanted` and makes it C1).
pub fn smooth(wanted: &[f64], dt: f64) -> Vec<f64> {
    let n = wanted.len() as i64;
    if wanted.iter().all(|&d| d <= 0.0) {
        return vec![0.0; n as usize];
    }
    let h = ((SPREAD / dt).round() as i64).max(1).min((n - 1) / 2);
    let at = |v: &[f64], k: i64| v[k.rem_euclid(n) as usize];
    let held: Vec<f64> =
        (0..n).map(|i| (i - h..=i + h).map(|k| at(wanted, k)).fold(0.0, f64::max)).collect();
    let weight = |j: i64| 1.0 + (std::f64::consts::PI * j as f64 / (h + 1) as f64).cos();
    let total: f64 = (-h..=h).map(weight).sum();
    (0..n).map(|i| (-h..=h).map(|j| weight(j) * at(&held, i + j)).sum::<f64>() / total).collect()
}
