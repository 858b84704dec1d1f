//! Where one foot's ankle goes on every frame of the loop, and the foot's pitch: held still
//! in its contacts, eased into and out of them, and carried from one contact's correction to
//! the next while the foot is in the air.
//!
//! The correction is horizontal: a planted foot's drift is horizontal, and the height stays
//! the gait's (the foot rolls from heel to toe and peels off as the gait has it), settled onto
//! the planted height (`pins::settle`) and kept off the floor: by pitching the foot up about a
//! held heel, by raising it elsewhere.

use super::clock;
use super::contacts::Contact;
use super::pins::{approach, held, offset, pins_of, place, settle, Planted};
use super::span::Span;
use super::{Pin, FLOOR};
use crate::cycles::smoothstep;
use crate::skeleton::FEET;
use glam::DVec3;

/// Seconds over which a foot leaving its pin speeds up from rest and catches up with the
/// gait (`clock::lift_off`), so it does not start moving in one frame: four frames at 120 fps;
/// at 30 fps one, which leaves the foot on the gait's own clock from its first free frame.
/// Longer eases jerk more at 30 fps: with the clock then ending half the ease behind, 0.05 s
/// (two frames) put a run's (09_06) held-back foot out of the leg's reach while its toe pushed
/// off, and its knee snapped back (144 m/s^2 against the unlocked samples' 134); with the
/// catch-up, 0.05 s gives the samples' largest 102 against 85 (`docs/figures-model.md`).
pub const EASE: f64 = 0.034;
/// Seconds over which a landing foot slows to rest before a contact (`clock::Landing`: the
/// terminal swing's own deceleration, made to end at the pin instead of sliding on); fewer
/// frames where that would leave the foot more than LANDING_LAG short of the gait's landing.
pub const LANDING: f64 = 0.2;
/// Metres, horizontally, at most between where a slowed landing foot comes to rest along
/// its own path and where the gait's lands (the slowed clock ends LANDING / 2 behind it; the
/// rest of the way is carried in the air, `pins::place`). A run's foot comes down fast: 2.5
/// frames before 09_10's left foot lands at 30 fps it is about 25 cm back, and carried in the
/// air that put its swinging ankle 28 cm ahead of the gait's, folding the leg (knee 23 cm
/// higher, 104 m/s^2 at the knee against 49 unlocked; with this bound 20 cm and 87 m/s^2).
/// Such a landing slows over fewer frames instead; the sliding figures of `eigengait sliding
/// footlock` did not change (what is given up happens in the air).
pub const LANDING_LAG: f64 = 0.2;
/// Seconds over which a pitch the heel needed eases out once the toe is held.
const ROLL_PITCH: f64 = 0.1;
/// Seconds over which, at the least, the correction is carried from one contact to the next:
/// where the foot is in the air only briefly, the carry spreads into the frames around it.
const CARRY: f64 = 0.2;
/// Metres over which the floor's lift fades in, so a foot that grazes the floor is raised
/// smoothly rather than with a kink.
const FLOOR_SOFT: f64 = 0.003;

/// One foot's plan: the ankle's target per loop frame (loop coordinates), whether the foot is
/// pinned there, and its pins.
pub struct FootPlan {
    pub targets: Vec<DVec3>,
    /// Per loop frame, the foot's pitch (radians, toe up, about its lateral axis) over the
    /// gait's, set after the leg reaches its target (`ik::pitch`).
    pub pitch: Vec<f64>,
    pub pinned: Vec<bool>,
    pub pins: Vec<Pin>,
}

/// The plan for foot `foot` (index into `FEET`) with contacts `contacts`; `air`: per loop
/// frame, whether the foot is in the air (`Span::air`).
pub fn foot(span: &Span, foot: usize, contacts: &[Contact], air: &[bool]) -> FootPlan {
    let (leg, toe) = FEET[foot];
    let n = span.n;
    // Frames of easing out of each contact: a share of the gap after it.
    let m = contacts.len();
    let ease = |gap: i64| ((EASE / span.dt).round() as i64).min(gap / 3);
    // Frames of slowing into each contact: LANDING (at most a third of the gap before it),
    // fewer where the landing joint would come to rest more than LANDING_LAG short.
    let landing = |c: &Contact, gap: i64| {
        let s = c.start as i64;
        let joint = if c.toe_from > c.start { leg.ankle } else { toe };
        let lag = |e: i64| {
            let d = span.at(s, joint) - span.at_time(clock::rest(s, e), joint);
            d.x.hypot(d.z)
        };
        let most = ((LANDING / span.dt).round() as i64).min(gap / 3);
        (0..=most).rev().find(|&e| lag(e) <= LANDING_LAG).unwrap_or(0)
    };
    let mut planted: Vec<Planted> = (0..m)
        .map(|i| {
            let before = contacts[(i + m - 1) % m].end as i64 - if i == 0 { n } else { 0 };
            let ease_in = landing(&contacts[i], contacts[i].start as i64 - before);
            place(span, foot, &contacts[i], ease_in, air)
        })
        .collect();
    // The first contact again one cycle on: the last gap's neighbour.
    let first = planted[0];
    let shift = |p: Option<DVec3>| p.map(|p| span.shifted(p, 1));
    planted.push(Planted {
        start: first.start + n,
        end: first.end + n,
        toe_from: first.toe_from + n,
        ease_in: first.ease_in,
        heel: shift(first.heel),
        ball: shift(first.ball),
    });
    let mut targets = vec![DVec3::ZERO; n as usize];
    let mut pitch = vec![0.0; n as usize];
    // The ankle's target at frame k from where it is held horizontally, how far it settles,
    // and how the foot keeps its toe off the floor (`Hold`); returns the foot's pitch.
    let aim = |k: i64, horizontal: DVec3, down: f64, hold: Hold| -> (DVec3, f64) {
        let gait = span.at(k, leg.ankle);
        let off = offset(span, foot, k);
        match hold {
            Hold::Heel => {
                let mut ankle = DVec3::new(horizontal.x, gait.y + down, horizontal.z);
                ankle.y += soft_lift(FLOOR - ankle.y);
                let toe_y = ankle.y + off.y;
                (ankle, tilt(off, toe_y + soft_lift(FLOOR - toe_y) - ankle.y))
            }
            Hold::Toe(theta) => {
                let toe_y = gait.y + off.y + down;
                let at = DVec3::new(horizontal.x + off.x, 0.0, horizontal.z + off.z);
                let mut ankle =
                    at + DVec3::Y * (toe_y + soft_lift(FLOOR - toe_y)) - turned(off, theta);
                ankle.y += soft_lift(FLOOR - ankle.y);
                (ankle, theta)
            }
            Hold::Free(theta) => {
                let mut ankle = DVec3::new(horizontal.x, gait.y + down, horizontal.z);
                let low = ankle.y.min(ankle.y + off.y);
                ankle.y += soft_lift(FLOOR - low);
                (ankle, theta)
            }
        }
    };
    let mut set = |k: i64, (ankle, theta): (DVec3, f64)| {
        targets[k.rem_euclid(n) as usize] = span.back(k, ankle);
        pitch[k.rem_euclid(n) as usize] = theta;
        theta
    };
    // The pitch a contact lands with (its heel held at its first frame).
    let landing_pitch = |c: &Planted| match c.heel {
        Some(_) => {
            aim(c.start, held(span, foot, c, c.start), settle(span, foot, c, c.start), Hold::Heel).1
        }
        None => 0.0,
    };
    let roll = ((ROLL_PITCH / span.dt).round() as i64).max(1);
    let mut pins = Vec::new();
    let mut pinned = vec![false; n as usize];
    for w in planted.windows(2) {
        let (p, next) = (w[0], w[1]);
        for k in p.start - approach(air, n, p.start)..p.end {
            pinned[k.rem_euclid(n) as usize] = true;
        }
        // On the heel the foot pitches up where its toe would dip under the floor; once the
        // toe is held, that pitch eases out over ROLL_PITCH, the foot turning about its toe.
        let (mut heel_pitch, mut theta) = (0.0, 0.0);
        for k in p.start..p.end {
            let hold = if p.heel.is_some() && (k < p.toe_from || p.ball.is_none()) {
                Hold::Heel
            } else {
                Hold::Toe(
                    heel_pitch
                        * (1.0 - smoothstep((k - p.toe_from + 1) as f64 / (roll + 1) as f64)),
                )
            };
            theta = set(k, aim(k, held(span, foot, &p, k), settle(span, foot, &p, k), hold));
            if matches!(hold, Hold::Heel) {
                heel_pitch = theta;
            }
        }
        pins.extend(pins_of(&p, foot));
        let gap = next.start - p.end;
        let (ease_out, ease_in) = (ease(gap), next.ease_in);
        // The joint each side holds (the toe at lift-off, unless the contact never got onto
        // it; the ankle at landing, unless it lands on the toe) and where it is held.
        let lift = if p.ball.is_some() { toe } else { leg.ankle };
        let land = if next.heel.is_some() { leg.ankle } else { toe };
        let held_at = |c: &Planted, j: usize, k: i64| {
            held(span, foot, c, k) + if j == toe { offset(span, foot, k) } else { DVec3::ZERO }
        };
        // Each side follows the gait along its own path on a warped clock (`clock`): at
        // lift-off the held joint starts from rest and catches up with the gait's clock, at
        // landing it slows to rest (ease_in / 2 frames short of where the gait would be, made
        // up in the air). `c_out`/`c_in` put each on its pin.
        let clock_out = |k: i64| clock::lift_off(p.end - 1, ease_out, k);
        let landing_clock = clock::Landing::new(span, land, next.start, ease_in);
        let clock_in = |k: i64| landing_clock.at(k);
        let reference = |j: usize, t: f64, k: i64| {
            span.at_time(t, j) - if j == toe { offset(span, foot, k) } else { DVec3::ZERO }
        };
        let c_out = held_at(&p, lift, p.end - 1) - span.at(p.end - 1, lift);
        let c_in = held_at(&next, land, next.start) - span.at_time(clock_in(next.start), land);
        let carried = ((CARRY / span.dt).round() as i64).max(1);
        let (from, to) = carry(air, n, p.end + ease_out, next.start - ease_in, carried);
        // Each side's target less the gait's ankle: the leaving side's is its pin's
        // correction once it has caught up with the gait's clock, the landing side's leads the
        // gait by the ease_in / 2 frames of the gait's pace it slowed away, which changes fast
        // in the swing. Blended frame by frame (one path, then the other) such differences
        // moved a walk's swinging foot 15 cm within five frames, a hitch; so in the air the
        // difference goes from the leaving side's to the landing side's along one cubic
        // (Hermite, matching both sides' values and rates at its ends).
        let gait = |k: i64| span.at(k, leg.ankle);
        let off_out = |k: i64| reference(lift, clock_out(k), k) + c_out - gait(k);
        let off_in = |k: i64| reference(land, clock_in(k), k) + c_in - gait(k);
        let (k0, k1) = (from - 1, to);
        let ends = [
            (off_out(k0), off_out(k0) - off_out(k0 - 1)),
            (off_in(k1), off_in(k1 + 1) - off_in(k1)),
        ];
        for k in p.end..next.start {
            let u = (k - k0) as f64 / (k1 - k0) as f64;
            let horizontal = if u <= 0.0 {
                off_out(k)
            } else if u >= 1.0 {
                off_in(k)
            } else {
                hermite(ends, u, (k1 - k0) as f64)
            } + gait(k);
            // The settling fades out over the lift-off and in over the landing.
            let w_out = smoothstep(1.0 - (k - p.end + 1) as f64 / (ease_out + 1) as f64);
            let w_in = smoothstep(1.0 - (next.start - k) as f64 / (ease_in + 1) as f64);
            let down = settle(span, foot, &p, p.end - 1) * w_out
                + settle(span, foot, &next, next.start) * w_in;
            let theta = theta * w_out + landing_pitch(&next) * w_in;
            set(k, aim(k, horizontal, down, Hold::Free(theta)));
        }
    }
    FootPlan { targets, pinned, pitch, pins }
}

/// The cubic through `ends` (value and rate per frame at u = 0 and at u = 1) at `u`, over a
/// span of `frames` frames.
fn hermite(ends: [(DVec3, DVec3); 2], u: f64, frames: f64) -> DVec3 {
    let [(p0, m0), (p1, m1)] = ends;
    let (u2, u3) = (u * u, u * u * u);
    p0 * (2.0 * u3 - 3.0 * u2 + 1.0)
        + m0 * frames * (u3 - 2.0 * u2 + u)
        + p1 * (3.0 * u2 - 2.0 * u3)
        + m1 * frames * (u3 - u2)
}

/// How a frame's foot keeps its toe off the floor: held on its heel (it pitches up about the
/// ankle), held on its toe with a pitch easing out (the ankle placed so the toe stays on its
/// pin), or free (the whole foot raised, at a given pitch).
#[derive(Clone, Copy)]
enum Hold {
    Heel,
    Toe(f64),
    Free(f64),
}

/// The pitch (radians, about the foot's lateral axis, toe up) that brings a foot whose toe is
/// `off` from the ankle to a toe `rise` metres above the ankle; 0 when it is there already.
fn tilt(off: DVec3, rise: f64) -> f64 {
    let r = off.length();
    if r == 0.0 || rise <= off.y {
        return 0.0;
    }
    (rise / r).clamp(-1.0, 1.0).asin() - (off.y / r).clamp(-1.0, 1.0).asin()
}

/// `off` (toe from ankle) pitched by `theta` about the foot's lateral axis.
pub fn turned(off: DVec3, theta: f64) -> DVec3 {
    match off.cross(DVec3::Y).try_normalize() {
        Some(axis) if theta != 0.0 => glam::DQuat::from_axis_angle(axis, theta) * off,
        _ => off,
    }
}

/// The frames `from..to` over which the correction is carried from one contact's to the next:
/// the longest run of air frames within `lo..hi`, widened evenly to at least `least` frames
/// where `lo..hi` has room (a foot only briefly clear of the floor still gets a smooth carry),
/// all of `lo..hi` when no frame in it is in the air.
fn carry(air: &[bool], n: i64, lo: i64, hi: i64, least: i64) -> (i64, i64) {
    let is_air = |k: i64| air[k.rem_euclid(n) as usize];
    let (mut best, mut run) = ((lo, lo), lo);
    for k in lo..hi {
        if !is_air(k) {
            run = k + 1;
        } else if k + 1 - run > best.1 - best.0 {
            best = (run, k + 1);
        }
    }
    if best.1 <= best.0 {
        return (lo, hi.max(lo));
    }
    let (mut from, mut to) = best;
    while to - from < least && (from > lo || to < hi) {
        if from > lo {
            from -= 1;
        }
        if to - from < least && to < hi {
            to += 1;
        }
    }
    (from, to)
}

/// How far a foot whose lowest joint is `under` metres below the floor is raised: all of it
/// from FLOOR_SOFT under, nothing from FLOOR_SOFT above, smoothly (C1) in between.
fn soft_lift(under: f64) -> f64 {
    if under >= FLOOR_SOFT {
        under
    } else if under <= -FLOOR_SOFT {
        0.0
    } else {
        (under + FLOOR_SOFT).powi(2) / (4.0 * FLOOR_SOFT)
    }
}
