//! Foot lock: the planted feet of a looping gait held where they stand, by two-bone IK.
//!
//! Each foot's contacts are found on the loop (`contacts`). Within a contact the foot first
//! stands on its heel (the ankle is held), then rolls onto its toe (the toe is held where the
//! roll puts it), keeping the world orientation the gait gives it, so only the leg above the
//! ankle changes (`pins`, `plan`). A pin holds its joint's horizontal position; its height is
//! the gait's, settled onto the planted height where the gait is within a few millimetres of
//! it, and no ankle or toe goes below the floor (y = 0, the cycle frame's floor): a held heel
//! pitches the foot up where its toe would dip under, anything else is raised. The landing foot
//! slows to rest along its own path over `LANDING`, the lifting one speeds up from rest and
//! catches up with the gait over `EASE` (`clock`), and the rest of the correction (the drift a
//! pin took out) is carried from one contact to the next while the foot is in the air, where
//! neither sliding measure counts it.
//! Each pin is placed along the contact's drift where the leg can reach it, and where a
//! straight leg still falls short the root comes down, smoothly (`pelvis`); the knee bends
//! about its hinge, softly near full extension (`ik`). The loop stays a loop: everything is
//! planned on the endless loop and each frame's result moved back into the cycle. `check`
//! measures what a lock did.

pub mod check;
mod clock;
mod contacts;
mod ik;
mod pelvis;
mod pins;
mod plan;
mod span;

use crate::skeleton::FEET;
pub use contacts::Contact;
pub use ik::reach;
pub use plan::{EASE, LANDING};

use crate::cycles::Looped;
use crate::skeleton::{Skeleton, LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE};
use crate::{Error, Result};
use glam::DVec3;
use span::Span;

/// Height of the floor in the cycle's frame, metres.
pub const FLOOR: f64 = 0.0;

const FOOT_NAMES: [&str; 2] = ["left", "right"];

/// Where a joint was pinned: `joint` (an ankle or a toe) held at `point`'s horizontal position
/// over frames `frames` of the endless loop (a range that may pass the cycle's end). `point.y`
/// is its planted height: its lowest over those frames in the gait, never below the floor.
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
    /// Metres the root was lowered on each loop frame (>= 0) so the legs reach their pins.
    pub root_drop: Vec<f64>,
}

/// `looped` (on `skeleton`) with its planted feet pinned. An error names the foot whose
/// contacts could not be found (never planted, or never lifted).
///
/// # Errors
/// `Error::Data` naming the foot whose contacts could not be found.
pub fn lock(looped: &Looped, skeleton: &Skeleton) -> Result<Locked> {
    let span = Span::new(looped, skeleton);
    let n = span.n;
    let feet = [LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE];
    let mut found: [Vec<Contact>; 2] = [Vec::new(), Vec::new()];
    let mut targets: [Vec<DVec3>; 2] = [Vec::new(), Vec::new()];
    let mut pinned: [Vec<bool>; 2] = [Vec::new(), Vec::new()];
    let mut pitch: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    let mut pins = Vec::new();
    for (foot, &(leg, toe)) in FEET.iter().enumerate() {
        let track = |j: usize| (-1..=n).map(|k| span.at(k, j)).collect::<Vec<_>>();
        let contacts =
            contacts::find(&track(leg.ankle), &track(toe), span.dt).ok_or_else(|| {
                Error::Data(format!(
                    "no foot contacts found for the {} foot (it never plants, or never lifts)",
                    FOOT_NAMES[foot]
                ))
            })?;
        let planned = plan::foot(&span, foot, &contacts, &span.air(leg.ankle, toe, &feet));
        targets[foot] = planned.targets;
        pinned[foot] = planned.pinned;
        pitch[foot] = planned.pitch;
        pins.extend(planned.pins);
        found[foot] = contacts;
    }
    let wanted: Vec<f64> = (0..n)
        .map(|i| {
            (0..2)
                .filter(|&f| pinned[f][i as usize])
                .map(|f| pelvis::needed(&span, i, FEET[f].0, targets[f][i as usize]))
                .fold(0.0, f64::max)
        })
        .collect();
    let root_drop = pelvis::smooth(&wanted, span.dt);
    let mut out = looped.clone();
    for (i, pose) in out.frames.iter_mut().enumerate() {
        pose.root_position.y -= root_drop[i];
        let (pos, rot) = skeleton.world(pose);
        for (foot, &(leg, toe)) in FEET.iter().enumerate() {
            reach(skeleton, pose, leg, targets[foot][i], &pos, &rot);
            ik::pitch(skeleton, pose, leg, toe, pitch[foot][i]);
        }
    }
    Ok(Locked { looped: out, contacts: found, pins, root_drop })
}
