//! The largest joint acceleration of a played motion: where a hitch or a jump shows (an
//! animator sees a joint that changes speed abruptly), and what the pipeline adds to a capture.

use glam::DVec3;

/// The largest |p[k+1] - 2 p[k] + p[k-1]| / dt^2 (m/s^2) over joints and frames 1..len-1 of
/// `world` (each frame's joint positions, metres), with its joint and frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Peak {
    pub value: f64,
    pub joint: usize,
    pub frame: usize,
}

/// The peak of `world` sampled every `dt` seconds.
pub fn peak(world: &[Vec<DVec3>], dt: f64) -> Peak {
    let mut best = Peak::default();
    for (k, w) in world.windows(3).enumerate() {
        for (j, &p) in w[1].iter().enumerate() {
            let a = (w[2][j] - 2.0 * p + w[0][j]).length();
            if a > best.value {
                best = Peak { value: a, joint: j, frame: k + 1 };
            }
        }
    }
    Peak { value: best.value / (dt * dt), ..best }
}

/// Only the value of `peak`.
pub fn largest(world: &[Vec<DVec3>], dt: f64) -> f64 {
    peak(world, dt).value
}
