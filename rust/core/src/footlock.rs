//! Foot lock: the planted feet of a looping gait pinned where they stand, by two-bone IK.
//!
//! Each foot's contacts are found on the loop (`contacts`). Within a contact the foot first
//! stands on its heel (the ankle is pinned at its mean position over that phase), then rolls
//! onto its toe (the toe is pinned where it landed), the foot keeping the world orientation
//! the gait gives it, so only the leg above the ankle changes. The pin blends in over up to
//! `BLEND` seconds before the contact and out over as long after it (smoothstep, never more
//! than half the swing), and no ankle or toe goes below the floor (y = 0, the cycle frame's
//! floor, where a planted toe stands). The loop stays a loop: a contact that runs over the
//! cycle's end is pinned in the next cycle's frame and moved back by the cycle's transform.

mod contacts;
mod ik;

pub use contacts::Contact;
pub use ik::{reach, Leg};

use crate::cycles::Looped;
use crate::skeleton::{Pose, Skeleton, LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE};
use crate::{Error, Result};
use glam::{DQuat, DVec3};

/// Longest blend into and out of a pin, seconds.
pub const BLEND: f64 = 0.1;
/// Height of the floor in the cycle's frame, metres.
pub const FLOOR: f64 = 0.0;

/// The left and right leg and toe, canonical indices.
pub const FEET: [(Leg, usize); 2] = [
    (Leg { hip: 1, knee: 2, ankle: LEFT_ANKLE }, LEFT_TOE),
    (Leg { hip: 5, knee: 6, ankle: RIGHT_ANKLE }, RIGHT_TOE),
];
const FOOT_NAMES: [&str; 2] = ["left", "right"];

/// Where a joint was pinned: `joint` (an ankle or a toe) at `point` over frames `frames` of the
/// endless loop (a range that may pass the cycle's end).
#[derive(Debug, Clone, PartialEq)]
pub struct Pin {
    pub foot: usize,
    pub joint: usize,
    pub frames: std::ops::Range<i64>,
    /// World position, metres, in the loop's coordinates (those of `Looped::at(k)`).
    pub point: DVec3,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Locked {
    pub looped: Looped,
    /// Each foot's contacts, left then right.
    pub contacts: [Vec<Contact>; 2],
    pub pins: Vec<Pin>,
}

/// `looped` (on `skeleton`) with its planted feet pinned. An error names the foot whose
/// contacts could not be found (never planted, or never lifted).
///
/// # Errors
/// `Error::Data` naming the foot whose contacts could not be found.
pub fn lock(looped: &Looped, skeleton: &Skeleton) -> Result<Locked> {
    let n = looped.len() as i64;
    let dt = looped.duration / n as f64;
    // Frames -n..2n of the endless loop: a contact and its blends reach at most a cycle on.
    let world: Vec<(Vec<DVec3>, Vec<DQuat>)> =
        (-n..2 * n).map(|k| skeleton.world(&looped.at(k))).collect();
    let at = |k: i64, j: usize| world[(k + n) as usize].0[j];
    let blend = (BLEND / dt).round() as i64;
    // Per frame and foot: the ankle's target and, on the toe, the toe's pin (loop coordinates).
    let mut targets: Vec<[Option<Target>; 2]> = vec![[None, None]; n as usize];
    let mut pins = Vec::new();
    let mut found: [Vec<Contact>; 2] = [Vec::new(), Vec::new()];
    for (foot, &(leg, toe)) in FEET.iter().enumerate() {
        let track = |j: usize| (-1..=n).map(|k| at(k, j)).collect::<Vec<_>>();
        let contacts = contacts::find(&track(leg.ankle), &track(toe), dt).ok_or_else(|| {
            Error::Data(format!(
                "no foot contacts found for the {} foot (it never plants, or never lifts)",
                FOOT_NAMES[foot]
            ))
        })?;
        let c = contacts.len();
        for (i, contact) in contacts.iter().enumerate() {
            let (s, e, t) = (contact.start as i64, contact.end as i64, contact.toe_from as i64);
            let next = contacts[(i + 1) % c].start as i64 + if i + 1 == c { n } else { 0 };
            let prev = contacts[(i + c - 1) % c].end as i64 - if i == 0 { n } else { 0 };
            let (b_in, b_out) = (blend.min((s - prev) / 2), blend.min((next - e) / 2));
            let offset = |k: i64| at(k, toe) - at(k, leg.ankle);
            let mean = |j: usize, r: std::ops::Range<i64>| {
                let len = (r.end - r.start) as f64;
                r.map(|k| at(k, j)).sum::<DVec3>() / len
            };
            // The heel's pin stands at the ankle's lowest in the heel phase, so the foot does
            // not hover; a contact on the toe alone pins the toe at its lowest.
            let heel = (t > s).then(|| {
                let m = mean(leg.ankle, s..t);
                let low = (s..t).map(|k| at(k, leg.ankle).y).fold(f64::INFINITY, f64::min);
                DVec3::new(m.x, low, m.z)
            });
            let ball = match heel {
                Some(a) if t < e => Some(a + offset(t)),
                Some(_) => None,
                None => {
                    let m = mean(toe, s..e);
                    let low = (s..e).map(|k| at(k, toe).y).fold(f64::INFINITY, f64::min);
                    Some(DVec3::new(m.x, low, m.z))
                }
            };
            if let Some(a) = heel {
                pins.push(Pin { foot, joint: leg.ankle, frames: s..t, point: a });
            }
            if let Some(b) = ball {
                pins.push(Pin { foot, joint: toe, frames: t.max(s)..e, point: b });
            }
            let pinned_ankle = |k: i64| match (heel, ball) {
                (Some(a), _) if k < t => a,
                (_, Some(b)) => b - offset(k),
                (Some(a), None) => a,
                (None, None) => at(k, leg.ankle),
            };
            // Inside the contact the ankle goes where the pin puts it; in the blends the gait's
            // own motion is kept and the pin's correction at the contact's edge fades.
            let correction = |k: i64| pinned_ankle(k) - at(k, leg.ankle);
            let (first, last) = (correction(s), correction(e - 1));
            for k in s - b_in..e + b_out {
                let shift = if k < s {
                    first * smoothstep(1.0 - (s - k) as f64 / (b_in + 1) as f64)
                } else if k >= e {
                    last * smoothstep(1.0 - (k - e + 1) as f64 / (b_out + 1) as f64)
                } else {
                    correction(k)
                };
                let target = at(k, leg.ankle) + shift;
                let on_toe = ball.filter(|_| k >= t && k < e);
                let (turn, origin) = looped.transform(k.div_euclid(n));
                let back = |p: DVec3| turn.inverse() * (p - origin);
                targets[k.rem_euclid(n) as usize][foot] = Some((back(target), on_toe.map(back)));
            }
        }
        found[foot] = contacts;
    }
    let mut out = looped.clone();
    for (i, pose) in out.frames.iter_mut().enumerate() {
        let (pos, rot) = &world[i + n as usize];
        for (foot, &(leg, toe)) in FEET.iter().enumerate() {
            let (wanted, toe_pin) = targets[i][foot].unwrap_or((pos[leg.ankle], None));
            let mut ankle = above_floor(wanted, pos[toe] - pos[leg.ankle]);
            if let Some(pin) = toe_pin {
                // Past the leg's reach the heel rises further: the foot turns about its toe.
                let turned =
                    pivot(skeleton, leg, pos[leg.hip], ankle, pin, pos[toe] - pos[leg.ankle]);
                ankle = above_floor(turned, pin - turned);
            }
            if targets[i][foot].is_some() || ankle != wanted {
                reach(skeleton, pose, leg, ankle, pos, rot);
                if toe_pin.is_some() {
                    aim(skeleton, pose, leg, toe, toe_pin.unwrap_or_default());
                }
            }
        }
    }
    Ok(Locked { looped: out, contacts: found, pins })
}

/// An ankle's target and, with the foot on its toe, the toe's pin (loop coordinates).
type Target = (DVec3, Option<DVec3>);

/// Share of the leg's full length that a pinned toe may stretch it to.
const REACH: f64 = 0.999;

/// The ankle target `ankle` for a toe pinned at `pin` (the foot `offset` long, ankle to toe),
/// moved where the leg from `hip` reaches, if it does not: the nearest point that keeps the
/// ankle its foot's length from the pin and within REACH of the hip.
fn pivot(
    skeleton: &Skeleton,
    leg: Leg,
    hip: DVec3,
    ankle: DVec3,
    pin: DVec3,
    offset: DVec3,
) -> DVec3 {
    let reach = REACH * (skeleton.offset(leg.knee).length() + skeleton.offset(leg.ankle).length());
    if (ankle - hip).length() <= reach {
        return ankle;
    }
    let (r, to_pin) = (offset.length(), pin - hip);
    let d = to_pin.length();
    let u = to_pin / d;
    if d >= reach + r || d <= (reach - r).abs() {
        return hip + u * reach;
    }
    // The circle where the two spheres (hip: reach, pin: r) meet; its point nearest the target.
    let a = (d * d - r * r + reach * reach) / (2.0 * d);
    let centre = hip + u * a;
    let radius = (reach * reach - a * a).max(0.0).sqrt();
    let v = (ankle - centre) - u * (ankle - centre).dot(u);
    centre + v.try_normalize().unwrap_or_else(|| u.any_orthonormal_vector()) * radius
}

/// Turns the foot (after `reach`) so that its toe points at `pin`.
fn aim(skeleton: &Skeleton, pose: &mut Pose, leg: Leg, toe: usize, pin: DVec3) {
    let (pos, rot) = skeleton.world(pose);
    let (Some(now), Some(wanted)) =
        ((pos[toe] - pos[leg.ankle]).try_normalize(), (pin - pos[leg.ankle]).try_normalize())
    else {
        return;
    };
    let foot = DQuat::from_rotation_arc(now, wanted) * rot[leg.ankle];
    pose.rotations[leg.ankle] = (rot[leg.knee].inverse() * foot).normalize();
}

/// The ankle target raised until neither the ankle nor the toe (at `toe_offset` from it) is
/// below the floor.
fn above_floor(ankle: DVec3, toe_offset: DVec3) -> DVec3 {
    let low = ankle.y.min(ankle.y + toe_offset.y);
    ankle + DVec3::Y * (FLOOR - low).max(0.0)
}

fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}
