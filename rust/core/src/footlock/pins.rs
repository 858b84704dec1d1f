//! Where a contact's pins go: the heel's (the ankle, until the foot is flat) and the toe's
//! (from then on, where the roll puts it), placed along the foot's drift over the contact
//! where the leg can reach them, with the least root drop.

use super::contacts::Contact;
use super::span::Span;
use super::{pelvis, Pin, FLOOR};
use crate::cycles::smoothstep;
use crate::skeleton::FEET;
use glam::DVec3;

/// Where along a contact's drift the pin is first tried: the middle halves the largest
/// correction; the others are tried when the leg cannot reach it.
const PIN_PLACES: [f64; 5] = [0.5, 0.25, 0.75, 0.0, 1.0];
/// Metres of extra root drop a pin place may need over the best place and still be taken.
const DROP_TOLERANCE: f64 = 0.001;
/// Metres: a held joint this close above its planted height is settled onto it (`settle`).
const SETTLE: f64 = 0.0025;
/// Seconds either side of the roll from heel to toe over which their settling blends.
const ROLL: f64 = 0.05;

/// A contact with its pins, in the coordinates of the endless loop (frames may pass the cycle).
#[derive(Clone, Copy)]
pub struct Planted {
    pub start: i64,
    pub end: i64,
    /// First frame the toe carries the foot.
    pub toe_from: i64,
    /// Frames over which the foot slows into the contact.
    pub ease_in: i64,
    /// Pins: the ankle while on the heel, the toe while on the toe; x and z where they hold
    /// the joint, y its planted height (its lowest over the phase, never below the floor).
    pub heel: Option<DVec3>,
    pub ball: Option<DVec3>,
}

/// Where `p`'s pins hold the ankle at frame `k` (horizontally; y unused): on the toe's pin
/// from `toe_from` on (or always, for a contact on the toe alone), else on the heel's.
pub fn held(span: &Span, foot: usize, p: &Planted, k: i64) -> DVec3 {
    match (p.heel, p.ball) {
        (Some(a), None) => a,
        (Some(a), Some(_)) if k < p.toe_from => a,
        (_, Some(b)) => b - offset(span, foot, k),
        (None, None) => span.at(k, FEET[foot].0.ankle),
    }
}

/// The foot's toe from its ankle at frame `k` (world, metres).
pub fn offset(span: &Span, foot: usize, k: i64) -> DVec3 {
    let (leg, toe) = FEET[foot];
    span.at(k, toe) - span.at(k, leg.ankle)
}

/// `contact`'s pins, placed along the foot's drift over the contact where the leg reaches.
pub fn place(span: &Span, foot: usize, c: &Contact, ease_in: i64, air: &[bool]) -> Planted {
    let (leg, toe) = FEET[foot];
    let (s, e, t) = (c.start as i64, c.end as i64, c.toe_from as i64);
    let offset = |k: i64| span.at(k, toe) - span.at(k, leg.ankle);
    // Where the slowed approach brings the foot (see `foot`'s landing clock).
    let landed = super::clock::rest(s, ease_in);
    let at = |lambda: f64| {
        // lambda 0: the foot lands where the gait's lands; 1: the toe leaves where the gait's
        // leaves. (From where the slowed approach brings the foot instead, a run's pin was
        // placed halfway along a drift that began up to 20 cm back, holding 09_07's foot 7 cm
        // behind the gait's at lift-off, its leg straight: a hitch at the knee as it bent.
        // From the gait's landing, what the slowing leaves short is carried in the air.)
        let (heel, ball) = match (t > s, t < e) {
            (true, true) => {
                let end = span.at(e - 1, toe) - offset(t);
                let a = span.at(s, leg.ankle).lerp(end, lambda);
                (Some(a), Some(a + offset(t)))
            }
            (true, false) => {
                let a = span.at(s, leg.ankle).lerp(span.at(e - 1, leg.ankle), lambda);
                (Some(a), None)
            }
            _ => (None, Some(span.at(s, toe).lerp(span.at(e - 1, toe), lambda))),
        };
        let planted = |p: DVec3, joint: usize, r: std::ops::Range<i64>| {
            let low = r.map(|k| span.at(k, joint).y).fold(f64::INFINITY, f64::min);
            DVec3::new(p.x, low.max(FLOOR), p.z)
        };
        let toe_from = if t > s { t } else { s };
        let heel = heel.map(|a| planted(a, leg.ankle, s..if ball.is_some() { t } else { e }));
        let ball = ball.map(|b| planted(b, toe, toe_from..e));
        Planted { start: s, end: e, toe_from: t, ease_in, heel, ball }
    };
    // The root drop a placement needs over the contact and its approach (carried there by
    // the landing's correction); after lift-off the foot is not held to its target.
    let before = approach(air, span.n, s);
    let drop = |p: &Planted| {
        let land = if p.heel.is_some() { leg.ankle } else { toe };
        let c_in = held(span, foot, p, s) - span.at_time(landed, leg.ankle)
            + if land == toe {
                offset(s) - (span.at_time(landed, toe) - span.at_time(landed, leg.ankle))
            } else {
                DVec3::ZERO
            };
        (s - before..e)
            .map(|k| {
                let h = if k < s { span.at(k, leg.ankle) + c_in } else { held(span, foot, p, k) };
                let target = DVec3::new(h.x, span.at(k, leg.ankle).y, h.z);
                pelvis::needed(span, k, leg, target)
            })
            .fold(0.0, f64::max)
    };
    let tried: Vec<(Planted, f64)> = PIN_PLACES
        .iter()
        .map(|&l| {
            let p = at(l);
            (p, drop(&p))
        })
        .collect();
    let best = tried.iter().map(|x| x.1).fold(f64::INFINITY, f64::min);
    tried.into_iter().find(|x| x.1 <= best + DROP_TOLERANCE).map_or_else(|| at(0.5), |x| x.0)
}

/// Frames before a contact starting at `start` back to the foot's last frame in the air
/// (at most half a cycle): its approach, low over the floor.
pub fn approach(air: &[bool], n: i64, start: i64) -> i64 {
    let limit = n / 2;
    (1..limit).find(|&j| air[(start - j).rem_euclid(n) as usize]).unwrap_or(limit) - 1
}

/// The pins of a placed contact, each with its planted height (the joint's lowest over its
/// phase, never below the floor).
pub fn pins_of(p: &Planted, foot: usize) -> Vec<Pin> {
    let (leg, toe) = FEET[foot];
    let mut pins = Vec::new();
    let toe_from = if p.heel.is_some() { p.toe_from } else { p.start };
    if let Some(a) = p.heel {
        let end = if p.ball.is_some() { p.toe_from } else { p.end };
        pins.push(Pin { foot, joint: leg.ankle, frames: p.start..end, point: a });
    }
    if let Some(b) = p.ball {
        pins.push(Pin { foot, joint: toe, frames: toe_from..p.end, point: b });
    }
    pins
}

/// How far the held joint is brought down toward its planted height at frame `k` (metres,
/// <= 0; the ankle's target moves by it): a joint within a few millimetres of its planted height
/// is settled onto it (C1, the gap h becoming h^2 / 4 SETTLE), one the gait lifts further
/// rises with the gait, SETTLE below it. Across the roll from heel to toe the two blend over
/// ROLL seconds either side of `toe_from`.
pub fn settle(span: &Span, foot: usize, p: &Planted, k: i64) -> f64 {
    let (leg, toe) = FEET[foot];
    let down = |joint: usize, pin: DVec3| {
        let h = span.at(k, joint).y - pin.y;
        if h <= 0.0 {
            0.0
        } else if h < 2.0 * SETTLE {
            h * h / (4.0 * SETTLE) - h
        } else {
            -SETTLE
        }
    };
    match (p.heel, p.ball) {
        (Some(a), None) => down(leg.ankle, a),
        (None, Some(b)) => down(toe, b),
        (Some(a), Some(b)) => {
            let roll = ((ROLL / span.dt).round() as i64).max(1);
            let w = smoothstep((k - (p.toe_from - roll)) as f64 / (2 * roll) as f64);
            down(leg.ankle, a) * (1.0 - w) + down(toe, b) * w
        }
        (None, None) => 0.0,
    }
}
