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
/// of landing (91 m/s^2, against the gait's 62 there). The cubic is used only where
/// 1 <= 3d / (v e) (d the distance to rest, v the gait's speed at the ease's start, e the
/// ease): below it the cubic would run backwards along the path before the contact; and where
/// 3d / (v e) <= 2: above it the cubic would speed the foot past the gait's pace it left at.
/// Elsewhere the even rate is kept.
pub struct Landing {
    from: f64,
    ease: f64,
    /// Distance along the path from `from` (metres) at each step, and the speed there (metres
    /// a frame); `None` where the even rate is used.
    path: Option<(Vec<f64>, f64)>,
}

impl Landing {
    pub fn new(span: &Span, joint: usize, start: i64, ease: i64) -> Landing {
        Landing::along(|t| span.at_time(t, joint), start, ease)
    }

    /// The landing along the path `path` (position at a fractional gait time, metres).
    fn along(path: impl Fn(f64) -> DVec3, start: i64, ease: i64) -> Landing {
        let (from, e) = ((start - ease) as f64, ease as f64);
        let flat = |t: f64| {
            let p = path(t);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Largest of `f`'s increments from one frame to the next over `k`.
    fn largest_rate(f: impl Fn(i64) -> f64, k: std::ops::Range<i64>) -> f64 {
        k.map(|k| f(k + 1) - f(k)).fold(f64::MIN, f64::max)
    }

    #[test]
    fn lift_off_starts_at_rest_and_catches_up_with_the_gait_without_passing_it() {
        for (last, ease) in [(0, 1), (7, 2), (-3, 4), (40, 64)] {
            assert_eq!(lift_off(last, ease, last), last as f64);
            assert_eq!(lift_off(last, ease, last - 2), last as f64);
            assert_eq!(lift_off(last, ease, last + ease), (last + ease) as f64);
            assert_eq!(lift_off(last, ease, last + ease + 5), (last + ease + 5) as f64);
            let clock = |k: i64| lift_off(last, ease, k);
            for k in last..last + ease + 3 {
                assert!(clock(k + 1) >= clock(k), "ease {ease}: runs backwards at {k}");
                assert!(clock(k) <= k as f64, "ease {ease}: ahead of the gait at {k}");
            }
            // Never faster than 4/3 of the gait's pace (the cubic's most, two thirds in).
            let most = largest_rate(clock, last - 1..last + ease + 2);
            assert!(most <= 4.0 / 3.0 + 1e-12, "ease {ease}: {most} frames a frame");
        }
        // Over a long ease the first frame moves little (from rest) and the pace passes the
        // gait's by nearly its most, so a clock that merely jumped or ran evenly fails here.
        let clock = |k: i64| lift_off(0, 64, k);
        assert!(clock(1) < 0.04, "{}", clock(1));
        assert!(largest_rate(clock, 0..64) > 1.3);
        assert_eq!(lift_off(5, 0, 5), 5.0);
        assert_eq!(lift_off(5, 0, 6), 6.0);
    }

    /// A path along x: `x(t)` metres at gait time `t`.
    fn landing(x: impl Fn(f64) -> f64, ease: i64) -> Landing {
        Landing::along(|t| DVec3::new(x(t), 0.3, 0.0), 20, ease)
    }

    #[test]
    fn a_landing_leaves_the_gait_at_its_pace_and_comes_to_rest_where_rest_says() {
        // The gait's foot braking evenly to a stop at frame 20 (the contact), from 0.1 m a
        // frame 16 frames before.
        let braking = |t: f64| {
            let left = (20.0 - t).clamp(0.0, 16.0);
            0.8 - 0.1 * left * left / 32.0
        };
        for ease in [1, 3, 6, 12] {
            let l = landing(braking, ease);
            assert!(l.path.is_some(), "ease {ease}: the path's cubic not used");
            assert!((l.at(20 - ease) - (20 - ease) as f64).abs() < 1e-12);
            assert!((l.at(20) - rest(20, ease)).abs() < 1e-9, "ease {ease}: {}", l.at(20));
            assert_eq!(l.at(20 - ease - 1), (20 - ease - 1) as f64);
            for k in 20 - ease - 2..22 {
                assert!(l.at(k + 1) >= l.at(k), "ease {ease}: runs backwards at {k}");
            }
            // Where the foot is at each frame follows the cubic in distance: the gait's speed
            // at the ease's start, at rest at the contact.
            let e = ease as f64;
            let speed = 0.1 * e / 16.0;
            let distance = braking(rest(20, ease)) - braking((20 - ease) as f64);
            for k in 20 - ease..=20 {
                let u = (k - 20 + ease) as f64 / e;
                let want =
                    speed * e * u * (1.0 - u) * (1.0 - u) + distance * u * u * (3.0 - 2.0 * u);
                let got = braking(l.at(k)) - braking((20 - ease) as f64);
                assert!((got - want).abs() < 2e-4, "ease {ease} frame {k}: {got} against {want}");
            }
        }
    }

    #[test]
    fn the_paths_cubic_is_kept_to_paths_it_can_follow_forward() {
        // The ease runs from frame 8 to 20, its distance summed to 14. 3d / (v e): 1.5 at an
        // even pace, 1.2 slowing, 1.8 speeding up keep the cubic; 0.5 (stopping short), 2.25
        // (speeding up fast) and a foot standing still get the even rate.
        let cases: [(&dyn Fn(f64) -> f64, bool); 6] = [
            (&|t| 0.1 * t, true),
            (&|t| 0.1 * t.min(10.0) + 0.07 * (t - 10.0).max(0.0), true),
            (&|t| 0.1 * t.min(10.0) + 0.13 * (t - 10.0).max(0.0), true),
            (&|t| 0.1 * t.min(10.0), false),
            (&|t| 0.1 * t.min(10.0) + 0.175 * (t - 10.0).max(0.0), false),
            (&|_| 0.5, false),
        ];
        for (i, (x, cubic)) in cases.into_iter().enumerate() {
            let l = landing(x, 12);
            assert_eq!(l.path.is_some(), cubic, "path {i}");
            if !cubic {
                let u: f64 = 0.25;
                assert!((l.at(11) - (8.0 + 12.0 * (u - u * u / 2.0))).abs() < 1e-12);
            }
        }
        let l = Landing::along(|t| DVec3::new(0.1 * t, 0.0, 0.0), 20, 0);
        assert!(l.path.is_none());
        for k in 10..25 {
            assert_eq!(l.at(k), k as f64);
        }
    }
}
