//! The warped clocks a held joint follows along the gait's own path as it leaves a pin and as
//! it comes down onto the next: for each loop frame, the gait time (fractional frames) whose
//! position the joint takes, so the path keeps its shape and only its pace changes.

use super::span::Span;
use glam::DVec3;

/// Points per frame of the gait's path over which a landing's distance is summed.
const STEPS_PER_FRAME: f64 = 16.0;

/// The lift-off clock at frame `k` for a joint last held at frame `last`, easing out over
/// `ease` frames: from rest, it catches up with the gait's clock by the ease's end (at most
/// 4/3 of the gait's pace, two thirds of the way), and from then on is the gait's.
///
/// It used to end the ease half of it behind the gait, the rest made up in the air: at 30 fps
/// (one frame of ease) that left a walk's lifting toe 3-4 cm behind the gait's in its first
/// frames of swing, stepping back in one frame, and 02_02's knee took 94 m/s^2 at lift-off
/// against the gait's 58. A foot that catches up has no such step.
pub fn lift_off(last: i64, ease: i64, k: i64) -> f64 {
    let u = (k - last) as f64 / ease.max(1) as f64;
    if ease == 0 || u >= 1.0 {
        k as f64
    } else if u <= 0.0 {
        last as f64
    } else {
        last as f64 + ease as f64 * u * u * (2.0 - u)
    }
}

/// Gait time at which a landing over `ease` frames into a contact starting at `start` comes to
/// rest: half the ease short of the gait's landing (`pins::place` puts the pin there).
pub fn rest(start: i64, ease: i64) -> f64 {
    start as f64 - ease as f64 / 2.0
}

/// A landing joint slowing to rest along the gait's path over the `ease` frames before a
/// contact at `start`, ending where the gait's joint is at `rest(start, ease)`.
///
/// The slowing is paced by distance along the path, horizontally: leaving the gait's pace at
/// the ease's start, the joint covers the distance to rest on a cubic in time that meets the
/// gait's speed there and rest at the contact (an even slowing where the gait's own speed
/// holds). A clock whose rate merely fell evenly slowed a run's foot twice over, since the
/// gait's own foot is already braking there: 09_10's left toe lost 2.9 m/s in its first frame
/// of landing (91 m/s^2, against the gait's 62 there). Where the gait's path is too short or
/// too long for such a cubic to keep moving forward, the even rate is kept.
pub struct Landing {
    from: f64,
    ease: f64,
    /// Distance along the path from `from` (metres) at each step, and the speed there (metres
    /// a frame); `None` where the even rate is used.
    path: Option<(Vec<f64>, f64)>,
}

impl Landing {
    pub fn new(span: &Span, joint: usize, start: i64, ease: i64) -> Landing {
        let (from, e) = ((start - ease) as f64, ease as f64);
        let flat = |t: f64| {
            let p = span.at_time(t, joint);
            DVec3::new(p.x, 0.0, p.z)
        };
        let steps = (STEPS_PER_FRAME * e / 2.0).ceil().max(1.0) as usize;
        let time = |i: usize| from + e / 2.0 * i as f64 / steps as f64;
        let mut along = vec![0.0; steps + 1];
        for i in 1..=steps {
            along[i] = along[i - 1] + (flat(time(i)) - flat(time(i - 1))).length();
        }
        let h = 0.5 / STEPS_PER_FRAME;
        let speed = (flat(from + h) - flat(from - h)).length() / (2.0 * h);
        let distance = along[steps];
        let forward =
            ease > 0 && distance > 0.0 && (1.0..=2.0).contains(&(3.0 * distance / (speed * e)));
        Landing { from, ease: e, path: forward.then_some((along, speed)) }
    }

    /// The gait time whose position the landing joint takes at frame `k`.
    pub fn at(&self, k: i64) -> f64 {
        let u = (k as f64 - self.from) / self.ease.max(1.0);
        if self.ease == 0.0 || u <= 0.0 {
            return k as f64;
        }
        let u = u.min(1.0);
        let Some((along, speed)) = &self.path else {
            return self.from + self.ease * (u - u * u / 2.0);
        };
        let distance = along[along.len() - 1];
        let d = speed * self.ease * u * (1.0 - u) * (1.0 - u) + distance * u * u * (3.0 - 2.0 * u);
        let i = along.partition_point(|&a| a < d).clamp(1, along.len() - 1);
        let f =
            ((d - along[i - 1]) / (along[i] - along[i - 1]).max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
        let steps = (along.len() - 1) as f64;
        self.from + self.ease / 2.0 * ((i - 1) as f64 + f) / steps
    }
}
