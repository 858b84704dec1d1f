//! Foot sliding of any played motion, measured from world joint positions (metres, Y up) the
//! way an animator's tool would see it in the written file, two ways:
//!
//! - toe travel (issue 7's measure): a toe joint within `TOE_BAND` of the clip's lowest foot
//!   joint (ankles and toes, both feet, over the whole clip) is on the floor; its horizontal
//!   travel between two such frames is summed over the clip.
//! - skate (the conventional one, as `metrics::measure` counts it): a foot whose ankle and toe
//!   are both within `GROUND_BAND` of their own lowest height in the clip skates when even the
//!   slower of the two moves faster than `SKATE_SPEED` horizontally (a planted foot rolls over
//!   its heel or its toe, so one of them stands still); the skate distance is that joint's
//!   horizontal travel, the skate ratio the share of steps in which a foot skates.
//!
//! Per cycle: divided by the number of gait cycles the clip's steps cover.

use crate::skeleton::{LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE};
use glam::DVec3;
use serde::Serialize;

use crate::cycles::{GROUND_BAND, TOE_BAND};
/// Metres per second above which a foot joint on the floor skates.
pub const SKATE_SPEED: f64 = 0.5;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sliding {
    /// Toe travel on the floor per cycle, metres (both toes).
    pub toe_travel: f64,
    /// Skate distance per cycle, metres (both feet).
    pub skate: f64,
    /// Share of steps (frame to next frame) in which some foot joint skates, 0..=1.
    pub skate_ratio: f64,
}

/// Sliding of a clip: `world[f]` are frame f's joint positions (canonical indices, metres),
/// `frame_time` seconds per frame, `cycles` the gait cycles its `world.len() - 1` steps cover.
pub fn measure(world: &[Vec<DVec3>], frame_time: f64, cycles: f64) -> Sliding {
    let feet = [LEFT_ANKLE, LEFT_TOE, RIGHT_ANKLE, RIGHT_TOE];
    let steps = world.len().saturating_sub(1);
    if steps == 0 || cycles <= 0.0 {
        return Sliding { toe_travel: 0.0, skate: 0.0, skate_ratio: 0.0 };
    }
    let lowest = |j: usize| world.iter().map(|w| w[j].y).fold(f64::INFINITY, f64::min);
    let own: Vec<f64> = feet.iter().map(|&j| lowest(j)).collect();
    let floor = own.iter().copied().fold(f64::INFINITY, f64::min);
    let horizontal = |a: DVec3, b: DVec3| (b.x - a.x).hypot(b.z - a.z);
    let (mut toe_travel, mut skate, mut skating_steps) = (0.0, 0.0, 0usize);
    for f in 0..steps {
        let (a, b) = (&world[f], &world[f + 1]);
        for toe in [LEFT_TOE, RIGHT_TOE] {
            if a[toe].y - floor < TOE_BAND && b[toe].y - floor < TOE_BAND {
                toe_travel += horizontal(a[toe], b[toe]);
            }
        }
        let mut skated = false;
        for foot in [[0, 1], [2, 3]] {
            let low = foot.iter().all(|&k| a[feet[k]].y - own[k] < GROUND_BAND);
            let d = foot
                .iter()
                .map(|&k| horizontal(a[feet[k]], b[feet[k]]))
                .fold(f64::INFINITY, f64::min);
            if low && d / frame_time > SKATE_SPEED {
                skate += d;
                skated = true;
            }
        }
        skating_steps += skated as usize;
    }
    Sliding {
        toe_travel: toe_travel / cycles,
        skate: skate / cycles,
        skate_ratio: skating_steps as f64 / steps as f64,
    }
}

/// Planted slip per cycle (metres, both feet): over the steps in which a foot is in contact at
/// both ends (`contact[f]`: left, right), the horizontal travel of the slower of its ankle and
/// toe, the point it stands on (a foot rolls over its heel, then its toe). What an animator
/// sees as a sliding foot, without the swing that the two measures above also count when it
/// passes low. `world` and `contact` have one entry per frame.
pub fn stance_slip(world: &[Vec<DVec3>], contact: &[[bool; 2]], cycles: f64) -> f64 {
    let horizontal = |a: DVec3, b: DVec3| (b.x - a.x).hypot(b.z - a.z);
    let steps = world.len().min(contact.len()).saturating_sub(1);
    if cycles <= 0.0 {
        return 0.0;
    }
    let mut slip = 0.0;
    for f in 0..steps {
        for (side, joints) in [[LEFT_ANKLE, LEFT_TOE], [RIGHT_ANKLE, RIGHT_TOE]].iter().enumerate()
        {
            if contact[f][side] && contact[f + 1][side] {
                slip += joints
                    .iter()
                    .map(|&j| horizontal(world[f][j], world[f + 1][j]))
                    .fold(f64::INFINITY, f64::min);
            }
        }
    }
    slip / cycles
}
