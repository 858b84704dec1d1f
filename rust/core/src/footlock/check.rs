//! What a lock did to a loop, measured the way its file will be seen: both sliding measures
//! before and after, the largest joint acceleration (a new hitch would show there), how far the
//! pinned joints stray from their pins and how far the root came down.

use super::{lock, Locked};
use crate::cycles::Looped;
use crate::metrics::acceleration;
use crate::metrics::sliding::{self, Sliding};
use crate::skeleton::Skeleton;
use crate::skeleton::FEET;
use crate::Result;
use glam::DVec3;

/// Metres within which a joint counts as on its planted height (the pin's `point.y`).
pub const PLANTED: f64 = 0.005;

#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    pub locked: Locked,
    /// Sliding of one cycle (its frames and the next cycle's first), unlocked and locked.
    pub sliding: [Sliding; 2],
    /// The largest second difference of any joint's world position over the endless loop
    /// (the seam included), divided by the frame time squared: m/s^2, unlocked and locked.
    pub acceleration: [f64; 2],
    /// The largest horizontal distance of a pinned joint from its pin over its pinned frames
    /// (metres), and the largest 3D distance on the frames where the gait's own joint is within
    /// PLANTED of the pin's planted height.
    pub pin_miss: f64,
    pub planted_miss: f64,
    /// Pinned joint-frames, and how many of them are on their planted height.
    pub pinned_frames: usize,
    pub planted_frames: usize,
    /// The lowest ankle or toe over the locked loop (metres; the floor is 0).
    pub lowest: f64,
}

/// `looped` locked and measured.
///
/// # Errors
/// `lock`'s: a foot whose contacts cannot be found.
pub fn check(looped: &Looped, skeleton: &Skeleton) -> Result<Check> {
    let locked = lock(looped, skeleton)?;
    let n = looped.len() as i64;
    let dt = looped.duration / n as f64;
    let world = |l: &Looped, from: i64, to: i64| -> Vec<Vec<DVec3>> {
        (from..to).map(|k| skeleton.world(&l.at(k)).0).collect()
    };
    let sliding = [looped, &locked.looped].map(|l| sliding::measure(&world(l, 0, n + 1), dt, 1.0));
    let acceleration =
        [looped, &locked.looped].map(|l| acceleration::largest(&world(l, -1, n + 1), dt));
    let (mut pin_miss, mut planted_miss, mut pinned_frames, mut planted_frames) =
        (0.0f64, 0.0f64, 0, 0);
    for pin in &locked.pins {
        for k in pin.frames.clone() {
            let p = skeleton.world(&locked.looped.at(k)).0[pin.joint];
            let d = p - pin.point;
            pin_miss = pin_miss.max(d.x.hypot(d.z));
            pinned_frames += 1;
            let gait = skeleton.world(&looped.at(k)).0[pin.joint];
            if gait.y - pin.point.y < PLANTED {
                planted_miss = planted_miss.max(d.length());
                planted_frames += 1;
            }
        }
    }
    let lowest = locked
        .looped
        .frames
        .iter()
        .flat_map(|pose| {
            let w = skeleton.world(pose).0;
            FEET.map(|(leg, toe)| w[leg.ankle].y.min(w[toe].y))
        })
        .fold(f64::INFINITY, f64::min);
    Ok(Check {
        locked,
        sliding,
        acceleration,
        pin_miss,
        planted_miss,
        pinned_frames,
        planted_frames,
        lowest,
    })
}
