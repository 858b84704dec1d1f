//! Foot contacts, one gait cycle from a left heel strike to the next, resampled to 64 frames.
//!
//! Works on a canonical motion in metres. A trial is first turned so that the plane through its
//! planted feet is level (`floor`); its floor is then its lowest foot joint. A foot is in
//! contact while its ankle or toe is near its own planted height and slow (`contacts`); a heel
//! strike is the first frame of a contact. Each cycle is closed into a seamless loop (`seam`),
//! and keeps its subject's feet as captured (`plant::FootPaths`) for retargeting
//! (`plant::onto`).

use crate::skeleton::{Motion, Pose};
use crate::{Error, Result};
use glam::{DQuat, DVec3};
use seam::Seam;

mod contacts;
pub mod floor;
mod looped;
pub mod plant;
mod seam;
pub use contacts::{contacts, lift_offs, strikes, Contacts};
pub(crate) use contacts::{CONTACT_HEIGHT, CONTACT_SPEED, MIN_CONTACT, MIN_SWING};
pub use looped::Looped;
pub use plant::FootPaths;

/// Frames per cycle (the paper's 64): every cycle is resampled to this many poses.
pub const FRAMES: usize = 64;

/// Metres above the clip's lowest foot joint within which a toe counts as on the floor, and
/// above its own lowest height within which a foot joint does: the bands of the sliding
/// measures (`metrics::sliding`), which the pipeline keeps its corrections above (`plant`).
pub const TOE_BAND: f64 = 0.05;
pub const GROUND_BAND: f64 = 0.05;

/// The easing 3x^2 - 2x^3 of x clamped to 0..=1 (flat at both ends).
pub fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// Which percentile of a joint's height stands for "on the ground" (robust to a few spikes).
pub const LOW_PERCENTILE: f64 = 0.02;
/// A joint's planted height is its lowest within this many seconds either side: long enough to
/// hold a full cycle, so each foot is planted somewhere in the window.
pub(crate) const FLOOR_WINDOW: f64 = 0.7;
/// A clean cycle lasts between these (seconds) and moves the root at least `MIN_TRAVEL` m.
const MIN_DURATION: f64 = 0.3;
const MAX_DURATION: f64 = 2.0;
const MIN_TRAVEL: f64 = 0.3;

/// One gait cycle in the cycle's frame (docs/CONTRACTS.md): 64 poses, root at x = z = 0 at
/// frame 0, travel along +Z, y = root height above the floor (metres).
#[derive(Debug, Clone, PartialEq)]
pub struct Cycle {
    pub frames: Vec<Pose>,
    /// Metres along +Z from frame 0 to frame 64 (the next cycle's frame 0).
    pub forward_displacement: f64,
    /// Seconds.
    pub duration: f64,
    /// Change of the hips' facing over the cycle, radians about +Y.
    pub heading_change: f64,
}

/// A cycle with where it came from in the source (motion frames, 0-based, after any T-pose).
#[derive(Debug, Clone)]
pub struct Found {
    pub start_frame: usize,
    /// May lie past the clip's end when `wrapped`.
    pub end_frame: usize,
    /// Completed from one cycle earlier (see `extract`).
    pub wrapped: bool,
    pub cycle: Cycle,
    /// The subject's own feet over the cycle as captured, before the loop is closed.
    pub feet: FootPaths,
}

/// Every complete clean cycle (`all`) or the one nearest the middle of the trial. `Err` says
/// why a trial has none.
///
/// A clip too short for two left strikes (the CMU runs: 1.1-1.4 s, a run cycle is 0.7 s)
/// still holds a period r0..r1 (right strike to right strike, or toe-off to toe-off) with a left strike L inside. Since a cycle
/// repeats, L..r1 followed by r0..L moved on by one cycle (the rigid motion of the root from
/// r0 to r1) is a left-to-left cycle; it is taken only when no direct one is clean, and its
/// `Found::wrapped` says so.
///
/// # Errors
/// `Error::Data` when the motion is too short or blank, or holds no clean cycle (the
/// message gives the heel strikes found and why each candidate failed).
pub fn extract(motion: &Motion, all: bool) -> Result<Vec<Found>> {
    let (first, trimmed) = captured(motion)?;
    let trimmed = floor::level(&trimmed);
    let mut found = extract_from(&trimmed, all)?;
    for f in &mut found {
        f.start_frame += first;
        f.end_frame += first;
    }
    Ok(found)
}

/// `motion` without the blank frames some captures start or end with (every channel 0: 07_12
/// starts with one, 09_10 with four), which would put the floor a metre low and are not part of
/// the motion, and the index of its first frame in `motion`.
///
/// # Errors
/// `Error::Data` when every frame is blank, or a blank frame lies between captured ones.
pub(crate) fn captured(motion: &Motion) -> Result<(usize, Motion)> {
    let blank: Vec<bool> = motion.frames.iter().map(is_blank).collect();
    let first = blank
        .iter()
        .position(|b| !b)
        .ok_or_else(|| Error::Data("every frame is blank (all channels 0)".into()))?;
    let last = blank.iter().rposition(|b| !b).unwrap_or(first);
    if let Some(f) = (first..=last).find(|&f| blank[f]) {
        return Err(Error::Data(format!(
            "motion frame {} is blank (all channels 0): a gap in the capture",
            f + 1
        )));
    }
    let frames = motion.frames[first..=last].to_vec();
    Ok((first, Motion { skeleton: motion.skeleton.clone(), frame_time: motion.frame_time, frames }))
}

/// A frame with the root at the origin and every rotation the identity: no data.
pub(crate) fn is_blank(pose: &Pose) -> bool {
    pose.root_position == DVec3::ZERO && pose.rotations.iter().all(|q| *q == DQuat::IDENTITY)
}

fn extract_from(motion: &Motion, all: bool) -> Result<Vec<Found>> {
    let c = contacts(motion)?;
    let left = strikes(&c.left);
    let right = strikes(&c.right);
    let mut reasons = Vec::new();
    let direct: Vec<Window> = left.windows(2).map(|w| (w[0], w[1], None)).collect();
    let mut found = clean(motion, &c, &direct, &right, &mut reasons);
    if found.is_empty() {
        // One period between two like events (right strikes, or either foot's toe-offs).
        let periods = [right.clone(), lift_offs(&c.left), lift_offs(&c.right)];
        let wrapped: Vec<_> = periods
            .iter()
            .flat_map(|events| events.windows(2))
            .filter_map(|w| {
                let inside: Vec<&usize> = left.iter().filter(|&&l| l > w[0] && l < w[1]).collect();
                (inside.len() == 1)
                    .then(|| (*inside[0], inside[0] + w[1] - w[0], Some((w[0], w[1]))))
            })
            .collect();
        found = clean(motion, &c, &wrapped, &right, &mut reasons);
        // Several periods can wrap the same left strike: keep the first (right strikes first).
        found.sort_by_key(|f| f.start_frame);
        found.dedup_by_key(|f| f.start_frame);
    }
    if found.is_empty() {
        return Err(Error::Data(format!(
            "no clean cycle ({} left and {} right heel strikes){}{}",
            left.len(),
            right.len(),
            if reasons.is_empty() { "" } else { ": " },
            reasons.join("; ")
        )));
    }
    if !all {
        let middle = motion.frames.len() as f64 / 2.0;
        let off = |f: &Found| ((f.start_frame + f.end_frame) as f64 / 2.0 - middle).abs();
        let best = (0..found.len()).min_by(|&a, &b| off(&found[a]).total_cmp(&off(&found[b])));
        found = vec![found.swap_remove(best.unwrap_or(0))];
    }
    Ok(found)
}

/// A candidate cycle: start and end frame times, and the period (a, b) it wraps around, if any.
type Window = (usize, usize, Option<(usize, usize)>);

/// The candidate windows that make clean cycles; why the others do not.
fn clean(
    motion: &Motion,
    c: &Contacts,
    windows: &[Window],
    right: &[usize],
    reasons: &mut Vec<String>,
) -> Vec<Found> {
    let mut found = Vec::new();
    for &(s0, s1, wrap) in windows {
        let duration = (s1 - s0) as f64 * motion.frame_time;
        let rights = match wrap {
            Some(_) => 1,
            None => right.iter().filter(|&&r| r > s0 && r < s1).count(),
        };
        let timeline = Timeline::new(motion, c.floor, wrap.unwrap_or((s0, s1)), wrap.is_some());
        let (cycle, mut feet) = resample(&timeline, s0, s1);
        feet.contact = contact_by_phase(c, s0, s1, wrap);
        let problem = if !(MIN_DURATION..=MAX_DURATION).contains(&duration) {
            Some(format!("lasts {duration:.2} s"))
        } else if rights != 1 {
            Some(format!("has {rights} right heel strikes"))
        } else if cycle.forward_displacement < MIN_TRAVEL {
            Some(format!("travels {:.2} m", cycle.forward_displacement))
        } else {
            None
        };
        match problem {
            Some(p) => reasons.push(format!("frames {s0}-{s1} {p}")),
            None => {
                let wrapped = wrap.is_some();
                found.push(Found { start_frame: s0, end_frame: s1, wrapped, cycle, feet })
            }
        }
    }
    found
}

/// The motion as a function of (fractional) frame time, looping over the source period a..b:
/// every pose has its share of the period's seam taken off (`seam::Seam`), and when
/// `wrapped`, the motion past `b` is the period's start moved on by one period.
struct Timeline<'a> {
    motion: &'a Motion,
    floor: f64,
    period: (usize, usize),
    wrapped: bool,
    /// The rigid motion of the root over the period: a turn about +Y, from a's root to b's.
    turn: DQuat,
    from: DVec3,
    to: DVec3,
    seam: Seam,
}

impl<'a> Timeline<'a> {
    fn new(motion: &'a Motion, floor: f64, (a, b): (usize, usize), wrapped: bool) -> Self {
        let (fa, fb) = (&motion.frames[a], &motion.frames[b]);
        let turn = DQuat::from_rotation_y(facing(fb.rotations[0]) - facing(fa.rotations[0]));
        // The start as the next loop plays it: turned with the root's heading.
        let mut start = fa.clone();
        start.rotations[0] = turn * start.rotations[0];
        let seam =
            Seam::between(fb, fb.root_position.y - floor, &start, fa.root_position.y - floor);
        Timeline {
            motion,
            floor,
            period: (a, b),
            wrapped,
            turn,
            from: fa.root_position,
            to: fb.root_position,
            seam,
        }
    }

    /// The pose (world root) and the floor height at frame time `t`; `closed`: with its share
    /// of the seam taken off.
    fn at(&self, t: f64, closed: bool) -> (Pose, f64) {
        self.at_as(t, closed, self.wrapped && t > self.period.1 as f64)
    }

    /// As `at`, `moved` saying whether `t` is taken from one period earlier, moved on.
    fn at_as(&self, t: f64, closed: bool, moved: bool) -> (Pose, f64) {
        let (a, b) = self.period;
        let t = if moved { t - (b - a) as f64 } else { t };
        let last = self.motion.frames.len() - 1;
        let i = (t.floor() as usize).min(last);
        let (j, u) = ((i + 1).min(last), t - i as f64);
        let (p, q) = (&self.motion.frames[i], &self.motion.frames[j]);
        let rotations = p.rotations.iter().zip(&q.rotations).map(|(x, y)| x.slerp(*y, u)).collect();
        let mut pose = Pose { root_position: p.root_position.lerp(q.root_position, u), rotations };
        if closed {
            self.seam.close(&mut pose, (t - a as f64) / (b - a) as f64);
        }
        if moved {
            let shifted = self.to + self.turn * (pose.root_position - self.from);
            pose.root_position = DVec3::new(shifted.x, pose.root_position.y, shifted.z);
            pose.rotations[0] = self.turn * pose.rotations[0];
        }
        (pose, self.floor)
    }
}

/// Frame times s0..s1 resampled to FRAMES poses (slerp rotations, lerp root), closed into a
/// loop by the timeline, and moved into the cycle's frame; with the feet at the same times
/// (and at s1) as captured, in the same frame.
fn resample(timeline: &Timeline, s0: usize, s1: usize) -> (Cycle, FootPaths) {
    let (first, _) = timeline.at(s0 as f64, true);
    let (last, _) = timeline.at(s1 as f64, true);
    let start = first.root_position;
    let travel = DVec3::new(last.root_position.x - start.x, 0.0, last.root_position.z - start.z);
    let to_cycle = DQuat::from_rotation_y(-travel.x.atan2(travel.z));
    let time = |f: usize| s0 as f64 + f as f64 * (s1 - s0) as f64 / FRAMES as f64;
    let in_cycle = |(mut pose, floor): (Pose, f64)| {
        let p = to_cycle * (pose.root_position - start);
        pose.root_position = DVec3::new(p.x, pose.root_position.y - floor, p.z);
        pose.rotations[0] = (to_cycle * pose.rotations[0]).normalize();
        pose
    };
    let pose = |f: usize, closed: bool| in_cycle(timeline.at(time(f), closed));
    let frames = (0..FRAMES).map(|f| pose(f, true)).collect();
    let captured: Vec<Pose> = (0..=FRAMES).map(|f| pose(f, false)).collect();
    let mut feet = FootPaths::of(&timeline.motion.skeleton, &captured);
    if timeline.wrapped {
        // Past the period's end the feet are one period earlier's, moved on: one stride does
        // not end where the next began, so as captured each foot would jump there (a run's
        // swinging toe by centimetres in one frame). The rest of the wrapped cycle continues
        // from where the foot was at the period's end; the loop's ends then miss each other
        // by that much instead, which `plant` closes in the air as it does for any cycle.
        let b = timeline.period.1 as f64;
        let ends = FootPaths::of(
            &timeline.motion.skeleton,
            &[false, true].map(|moved| in_cycle(timeline.at_as(b, false, moved))),
        );
        for f in (0..=FRAMES).filter(|&f| time(f) > b) {
            feet.carry(f, &ends);
        }
    }
    let cycle = Cycle {
        frames,
        forward_displacement: travel.length(),
        duration: (s1 - s0) as f64 * timeline.motion.frame_time,
        heading_change: wrap_angle(facing(last.rotations[0]) - facing(first.rotations[0])),
    };
    (cycle, feet)
}

/// Each foot's contact flags (left, right) at the cycle's FRAMES + 1 frame times, the nearest
/// source frame's; past a wrapped period's end, those one period earlier.
fn contact_by_phase(
    c: &Contacts,
    s0: usize,
    s1: usize,
    wrap: Option<(usize, usize)>,
) -> [Vec<bool>; 2] {
    let frame = |f: usize| {
        let t = (s0 as f64 + f as f64 * (s1 - s0) as f64 / FRAMES as f64).round() as usize;
        match wrap {
            Some((a, b)) if t > b => t - (b - a),
            _ => t,
        }
        .min(c.left.len() - 1)
    };
    [&c.left, &c.right].map(|flags| (0..=FRAMES).map(|f| flags[frame(f)]).collect())
}

/// Yaw (radians about +Y) of a rotation's +Z axis.
pub fn facing(q: DQuat) -> f64 {
    let z = q * DVec3::Z;
    z.x.atan2(z.z)
}

/// The same angle in (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let w = a - tau * (a / tau).round();
    if w <= -std::f64::consts::PI {
        w + tau
    } else {
        w
    }
}

/// The q-quantile (0..=1) of `v` by the nearest rank; 0 for no values.
pub fn percentile(mut v: Vec<f64>, q: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}
