//! Closing a retargeted cycle's loop at the feet: how much of each foot's seam mismatch is
//! taken off by each frame (while the foot is high in the air), and how, in height, for a
//! foot that lands at the loop's start.

use crate::cycles::{FRAMES, GROUND_BAND, TOE_BAND};
use glam::DVec3;

/// Where a swing never rises that far, the share of its highest point that counts instead.
const HIGH_SHARE: f64 = 0.6;

/// Toe heights above the planted height under which a toe counts as down, and over which at
/// the loop's start it counts as in the air (metres).
const DOWN: f64 = 0.005;
const IN_THE_AIR: f64 = 0.02;

/// Where a toe `path` (FRAMES + 1 frames) starts in the air, coming down (a heel strike; not a
/// run's other foot, which starts its swing in the air): per frame, how much of its height
/// above the planted height `planted` is left of the start's (1 at frame 0, falling, never
/// rising, 0 from the frame it is down on). None where it starts down or going up.
pub(super) fn coming_down(path: &[DVec3], planted: f64) -> Option<Vec<f64>> {
    let start = path[0].y - planted;
    if start < IN_THE_AIR || path[1].y >= path[0].y {
        return None;
    }
    let mut left = 1.0f64;
    Some(
        path.iter()
            .map(|p| {
                let h = p.y - planted;
                left = if h < DOWN { 0.0 } else { left.min((h - DOWN) / (start - DOWN)) };
                left
            })
            .collect(),
    )
}

/// What a foot's path is moved by at share `w` of its seam mismatch `miss` (the captured end
/// less where the next cycle starts): across the floor, the end is brought onto the start;
/// in height, the higher of the two footprints is brought down onto the lower, so that no
/// planted foot stands higher than captured and the floor stays where the capture had it.
pub(super) fn correction(miss: DVec3, w: f64) -> DVec3 {
    let y = if miss.y > 0.0 { -w * miss.y } else { (1.0 - w) * miss.y };
    DVec3::new(-w * miss.x, y, -w * miss.z)
}

/// For frames 0..FRAMES, the share (0 to 1, rising) of a foot's seam mismatch taken off by
/// then: cumulative over the frames where both its toe (above the floor) and its ankle (above
/// its own lowest) are above the band, weighted by how far above.
pub(super) fn shares(toe: &[DVec3], ankle: &[DVec3], floor: f64) -> Vec<f64> {
    let toe_h: Vec<f64> = toe[..FRAMES].iter().map(|p| p.y - floor).collect();
    let low = ankle[..FRAMES].iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
    let ankle_h: Vec<f64> = ankle[..FRAMES].iter().map(|p| p.y - low).collect();
    let band = |h: &[f64], b: f64| b.min(HIGH_SHARE * h.iter().copied().fold(0.0, f64::max));
    let (bt, ba) = (band(&toe_h, TOE_BAND), band(&ankle_h, GROUND_BAND));
    let weight: Vec<f64> =
        (0..FRAMES).map(|f| (toe_h[f] - bt).min(ankle_h[f] - ba).max(0.0)).collect();
    let total: f64 = weight.iter().sum();
    let mut shares = Vec::with_capacity(FRAMES);
    let mut sum = 0.0;
    for (f, w) in weight.iter().enumerate() {
        // A share reached at the frame's middle: half of its own weight counts.
        let share = if total > 0.0 { (sum + 0.5 * w) / total } else { f as f64 / FRAMES as f64 };
        shares.push(share);
        sum += w;
    }
    shares
}
