//! Retargeting a cycle onto another skeleton with the subject's feet kept where they were: the
//! contact cleanup of the data set build.
//!
//! A cycle moved onto longer or shorter legs cannot keep both its joint angles and its
//! footprints: with the angles kept the feet slide (they travel with the new legs' stride,
//! not the root's), with the root's travel scaled by leg length the feet travel further than
//! the subject's did. So the cycle keeps the subject's stride and footprints and the legs give
//! way: the root travels as the subject did (its height above the floor scaled by leg length,
//! lowered where a leg would have to be straighter than the subject's), each toe joint follows
//! the subject's toe as captured (`FootPaths`, before the loop was closed), the ankle stands at
//! its captured height with the new foot's length between them (a steep foot, as a run's hangs
//! in the swing, pointing the captured way instead: `foot_along`), and two-bone IK of hip and
//! knee (`bend`, its knee kept on the side the captured knee bends to) puts the ankle there
//! (`leg`).
//! How straight the new leg may be eases towards straight rather than being clamped (`soft`):
//! near straight the knee moves fastest for a change of reach.
//!
//! Planted feet: while a foot is in contact (found on the capture, `cycles::contacts`), the
//! point it stands on (the slower of ankle and toe: heel, then ball) is held still; the
//! capture's own slip there (mocap noise, the foot settling) is taken out.
//!
//! Closing the loop: one stride of a person does not end exactly where the next begins, so
//! each foot's path misses its own start, one cycle on, by a few millimetres to centimetres
//! (plus the slip taken out). That mismatch is taken off while that foot is in the air and
//! high (both its ankle and its toe above the 5 cm bands within which the sliding measures
//! count a foot as on the floor, or as high as the swing goes where it goes no higher),
//! weighted by how high, so planted feet do not move and the correction is not on the floor
//! (`closing`).

mod closing;
mod leg;

use crate::skeleton::{rotation_vector, soft, Leg, Pose, Skeleton, FEET};
use closing::{coming_down, correction, shares};
use glam::{DQuat, DVec3};
use leg::{bend, foot_along};

use super::{Cycle, FRAMES};

/// The straightest a retargeted leg is asked to be (hip-to-ankle over thigh + shin): a fully
/// straight leg has no knee direction left for the IK.
const STRAIGHTEST: f64 = 0.999;
/// Where the subject's leg was bent more than this, the new leg may still be this straight:
/// the two skeletons' hips stand apart by their pelvises, so matching a bent leg's extension
/// exactly sinks the hips where the pelvis puts the new hip further from the foot.
const LEAST_STRAIGHT: f64 = 0.95;

/// The subject's feet over one cycle as captured, in the cycle's frame (metres, y above the
/// floor): for frames 0..=FRAMES (the last is where the next cycle begins, as captured), per
/// side (left, right), the toe joint's position, the ankle's and the foot's world rotation.
#[derive(Debug, Clone, PartialEq)]
pub struct FootPaths {
    pub toe: [Vec<DVec3>; 2],
    pub ankle: [Vec<DVec3>; 2],
    pub foot: [Vec<DQuat>; 2],
    /// Hip-to-ankle distance over the leg's length (thigh + shin), 0..=1: how straight it is.
    pub extension: [Vec<f64>; 2],
    /// Whether the foot is in contact (`cycles::contacts` on the capture).
    pub contact: [Vec<bool>; 2],
}

/// Per side (left, right): its ankle and toe, and its leg.
const SIDES: [(usize, usize); 2] = [(FEET[0].0.ankle, FEET[0].1), (FEET[1].0.ankle, FEET[1].1)];
const LEGS: [Leg; 2] = [FEET[0].0, FEET[1].0];

impl FootPaths {
    /// The feet of `poses` on `skeleton`, one entry a pose (a cycle's FRAMES + 1, or the two
    /// poses either side of a wrapped period's end that `carry` reads).
    pub fn of(skeleton: &Skeleton, poses: &[Pose]) -> FootPaths {
        let mut paths = FootPaths {
            toe: [Vec::new(), Vec::new()],
            ankle: [Vec::new(), Vec::new()],
            foot: [Vec::new(), Vec::new()],
            extension: [Vec::new(), Vec::new()],
            contact: [vec![false; poses.len()], vec![false; poses.len()]],
        };
        for p in poses {
            let (pos, rot) = skeleton.world(p);
            for (s, &(ankle, toe)) in SIDES.iter().enumerate() {
                paths.toe[s].push(pos[toe]);
                paths.ankle[s].push(pos[ankle]);
                paths.foot[s].push(rot[ankle]);
                let (hip, knee) = (LEGS[s].hip, LEGS[s].knee);
                let length = skeleton.offset(knee).length() + skeleton.offset(ankle).length();
                paths.extension[s].push((pos[ankle] - pos[hip]).length() / length);
            }
        }
        paths
    }

    /// Frame `f` moved on by what `ends` (two frames of feet) changes from its second frame to
    /// its first: positions shifted across the floor, the foot turned. Heights stay as
    /// captured: a footprint one stride on can stand a few centimetres higher or lower, and
    /// carried up it would hold a planted foot that far off the floor (08_07's left, 5 cm);
    /// the seam closing brings heights together in the air. The leg's extension stays as
    /// captured too: it only caps how straight the new leg may be, which matters where a leg
    /// is straight (landing, pushing off), and carried it would step there, at the loop's ends.
    pub(crate) fn carry(&mut self, f: usize, ends: &FootPaths) {
        for s in 0..2 {
            self.toe[s][f] += (ends.toe[s][0] - ends.toe[s][1]).with_y(0.0);
            self.ankle[s][f] += (ends.ankle[s][0] - ends.ankle[s][1]).with_y(0.0);
            let turn = ends.foot[s][0] * ends.foot[s][1].inverse();
            self.foot[s][f] = (turn * self.foot[s][f]).normalize();
        }
    }
}

/// How high (metres above the floor) a foot's ankle and toe joints stand when planted: the
/// `cycles::LOW_PERCENTILE` of their heights over a cycle. Skeletons put these joints at
/// different heights above the sole (a subject's ankle marker, an AMC foot bone), so a cycle
/// moved onto another skeleton keeps its feet's heights relative to these.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Planted {
    pub ankle: f64,
    pub toe: f64,
}

impl Planted {
    /// The mean of several (the model's, from its samples'); zero for none.
    pub fn mean(all: &[Planted]) -> Planted {
        let n = all.len().max(1) as f64;
        Planted {
            ankle: all.iter().map(|p| p.ankle).sum::<f64>() / n,
            toe: all.iter().map(|p| p.toe).sum::<f64>() / n,
        }
    }
}

impl FootPaths {
    /// This cycle's planted heights, both feet.
    pub fn planted(&self) -> Planted {
        let low = |paths: &[Vec<DVec3>; 2]| {
            let y = paths.iter().flat_map(|p| p[..FRAMES].iter().map(|v| v.y)).collect();
            super::percentile(y, super::LOW_PERCENTILE)
        };
        Planted { ankle: low(&self.ankle), toe: low(&self.toe) }
    }
}

/// `cycle` (on `from`, the subject's skeleton) on `to`, its feet following `feet` with the
/// loop closed in the air, their joints as high above their planted heights as captured, over
/// `planted` (the heights the joints of `to` stand at). Returns the cycle and the worst
/// distance (metres) by which a toe missed its target (a leg too short to reach).
pub fn onto(
    cycle: &Cycle,
    feet: &FootPaths,
    (from, to): (&Skeleton, &Skeleton),
    planted: Planted,
) -> (Cycle, f64) {
    let k = to.leg_length() / from.leg_length();
    let step = DQuat::from_rotation_y(cycle.heading_change);
    let displacement = DVec3::new(0.0, 0.0, cycle.forward_displacement);
    let floor = (0..2)
        .flat_map(|s| feet.toe[s].iter().chain(&feet.ankle[s]))
        .map(|p| p.y)
        .fold(f64::INFINITY, f64::min);
    let own = feet.planted();
    let raise = |(toe, ankle): (Vec<DVec3>, Vec<DVec3>)| {
        let up = |v: Vec<DVec3>, by: f64| -> Vec<DVec3> {
            v.into_iter().map(|p| p + DVec3::Y * by).collect()
        };
        (up(toe, planted.toe - own.toe), up(ankle, planted.ankle - own.ankle))
    };
    let swing: Vec<Vec<f64>> =
        (0..2).map(|s| shares(&feet.toe[s], &feet.ankle[s], floor)).collect();
    let paths = [raise(pinned(feet, 0, &swing[0])), raise(pinned(feet, 1, &swing[1]))];
    // Per side: the share of the seam's mismatch taken off by each frame, and the mismatch of
    // toe and ankle.
    let closing: Vec<(Vec<f64>, DVec3, DVec3, DVec3)> = (0..2)
        .map(|s| {
            let (toe, ankle) = &paths[s];
            let miss = |p: &[DVec3]| p[FRAMES] - (displacement + step * p[0]);
            let turn = rotation_vector(feet.foot[s][FRAMES] * (step * feet.foot[s][0]).inverse());
            (swing[s].clone(), miss(toe), miss(ankle), turn)
        })
        .collect();
    // Per side, where the loop starts with the toe in the air (the left foot's heel strike):
    // the share of the toe's height mismatch still on the start, falling as the toe comes down.
    let landing: Vec<Option<Vec<f64>>> =
        (0..2).map(|s| coming_down(&paths[s].0, planted.toe)).collect();
    let offsets = SIDES.map(|(_, toe)| to.offset(toe));
    let mut worst = 0.0f64;
    let frames = cycle
        .frames
        .iter()
        .enumerate()
        .map(|(f, p)| {
            let mut pose = p.clone();
            let mut targets = [DVec3::ZERO; 2];
            let mut ankles = [DVec3::ZERO; 2];
            let mut rotations = [DQuat::IDENTITY; 2];
            for s in 0..2 {
                let (w, toe_miss, ankle_miss, turn) = &closing[s];
                let captured =
                    (DQuat::from_scaled_axis(-w[f] * *turn) * feet.foot[s][f]).normalize();
                targets[s] = paths[s].0[f] + correction(*toe_miss, w[f]);
                if let Some(fade) = &landing[s] {
                    // The end's toe height kept and the start's moved onto it while the toe
                    // is still coming down, instead of the swing's end brought onto the start:
                    // that lowered a landing foot's last few centimetres above the floor (by
                    // 7 mm on 35_11), where a foot counts as skating.
                    targets[s].y = paths[s].0[f].y + toe_miss.y * fade[f];
                }
                let ankle = paths[s].1[f] + correction(*ankle_miss, w[f]);
                let length = offsets[s].length();
                let along = foot_along(targets[s] - ankle, length, captured * offsets[s]);
                ankles[s] = targets[s] - along * length;
                let now = (captured * offsets[s]).normalize();
                rotations[s] = (DQuat::from_rotation_arc(now, along) * captured).normalize();
            }
            // The hips as high as leg length scales them, lowered where a leg would have to be
            // straighter than the subject's was.
            let highest = (0..2)
                .map(|s| {
                    let hip = pose.rotations[0] * to.offset(LEGS[s].hip);
                    let across = (pose.root_position + hip - ankles[s]).with_y(0.0).length();
                    let length =
                        to.offset(LEGS[s].knee).length() + to.offset(LEGS[s].ankle).length();
                    // Eased towards straight, not clamped: near straight the knee moves
                    // fastest for a change of reach, and a leg held at the clamp that then
                    // follows the subject's bending jerked the knee (09_11, early swing).
                    let share = soft(feet.extension[s][f].max(LEAST_STRAIGHT), STRAIGHTEST);
                    let reach = share * length;
                    ankles[s].y - hip.y + (reach * reach - across * across).max(0.0).sqrt()
                })
                .fold(f64::INFINITY, f64::min);
            pose.root_position.y = (pose.root_position.y * k).min(highest);
            let (pos, rot) = to.world(&pose);
            for s in 0..2 {
                bend(to, &mut pose, LEGS[s], ankles[s], rotations[s], (&pos, &rot));
            }
            let (after, _) = to.world(&pose);
            for (s, &(_, toe)) in SIDES.iter().enumerate() {
                worst = worst.max((after[toe] - targets[s]).length());
            }
            pose
        })
        .collect();
    (Cycle { frames, ..cycle.clone() }, worst)
}

/// Side `s`'s toe and ankle paths with their planted slip taken out. While the foot is in
/// contact at both ends of a step, the whole foot is moved back by that step's horizontal
/// travel of whichever of ankle and toe moved less (the point it stands on), so that point
/// stands still, where the capture had it at the contact's middle frame (a landing foot still
/// slides a few centimetres before it settles; held where it first touched, the stance would
/// stand that far behind the body). Between contacts the foot goes from one contact's shift to
/// the next one's while it is high (`swing`: the foot's shares, `shares`); the seam closing
/// takes off what is left.
fn pinned(feet: &FootPaths, s: usize, swing: &[f64]) -> (Vec<DVec3>, Vec<DVec3>) {
    let horizontal = |v: DVec3| v.with_y(0.0);
    let contact = &feet.contact[s];
    // The slip gathered so far, taken off: constant between contacts.
    let mut off = vec![DVec3::ZERO];
    for f in 0..FRAMES {
        let mut o = off[f];
        if contact[f] && contact[f + 1] {
            let a = horizontal(feet.ankle[s][f + 1] - feet.ankle[s][f]);
            let t = horizontal(feet.toe[s][f + 1] - feet.toe[s][f]);
            o -= if a.length() < t.length() { a } else { t };
        }
        off.push(o);
    }
    // Each contact (first and last frame) and how far it moves on to its middle frame.
    let mut runs: Vec<(usize, usize, DVec3)> = Vec::new();
    let mut f = 0;
    while f <= FRAMES {
        if contact[f] {
            let start = f;
            while f < FRAMES && contact[f + 1] {
                f += 1;
            }
            runs.push((start, f, off[start] - off[(start + f) / 2]));
        }
        f += 1;
    }
    // The share of the way from one contact's shift to the next at frame f of a gap a..b.
    let share = |f: usize, a: usize, b: usize| {
        let at = |g: usize| swing[g.min(FRAMES - 1)];
        let span = at(b) - at(a);
        if span > 1e-9 {
            ((at(f) - at(a)) / span).clamp(0.0, 1.0)
        } else {
            (f - a) as f64 / (b - a).max(1) as f64
        }
    };
    let shift = |f: usize| -> DVec3 {
        match runs.iter().position(|r| r.1 >= f) {
            None => runs.last().map_or(DVec3::ZERO, |r| r.2),
            Some(i) if runs[i].0 <= f => runs[i].2,
            Some(0) => runs[0].2,
            Some(i) => {
                let (prev, next) = (runs[i - 1], runs[i]);
                prev.2.lerp(next.2, share(f, prev.1, next.0))
            }
        }
    };
    let moved = |path: &[DVec3]| -> Vec<DVec3> {
        (0..=FRAMES).map(|f| path[f] + off[f] + shift(f)).collect()
    };
    (moved(&feet.toe[s]), moved(&feet.ankle[s]))
}
