//! The loop's world poses over three cycles (the one before, the cycle itself and the one
//! after, in the first cycle's coordinates), so that a contact, its blends and its neighbours
//! can be read across the seam; and where each foot is in the air.

use crate::cycles::Looped;
use crate::cycles::{GROUND_BAND, TOE_BAND};
use crate::skeleton::Skeleton;
use glam::{DQuat, DVec3};

/// Metres above the sliding measures' bands that a foot must be to count as in the air here:
/// room for the few millimetres the lock moves a foot up.
const AIR_MARGIN: f64 = 0.003;
/// Frames kept beyond the three cycles on either side, for interpolating at their edges.
const PAD: i64 = 3;

pub struct Span<'a> {
    pub looped: &'a Looped,
    pub skeleton: &'a Skeleton,
    /// Frames per cycle.
    pub n: i64,
    /// Seconds per frame.
    pub dt: f64,
    /// World positions and rotations of frames -n - PAD..2n + PAD of the endless loop.
    world: Vec<(Vec<DVec3>, Vec<DQuat>)>,
}

impl<'a> Span<'a> {
    pub fn new(looped: &'a Looped, skeleton: &'a Skeleton) -> Span<'a> {
        let n = looped.len() as i64;
        let world = (-n - PAD..2 * n + PAD).map(|k| skeleton.world(&looped.at(k))).collect();
        Span { looped, skeleton, n, dt: looped.duration / n as f64, world }
    }

    /// World position of joint `j` at frame `k` (-n - PAD <= k < 2n + PAD) of the endless loop.
    pub fn at(&self, k: i64, j: usize) -> DVec3 {
        self.world[(k + self.n + PAD) as usize].0[j]
    }

    /// World position of joint `j` at fractional frame `t`: Catmull-Rom through the frames
    /// either side, so a foot slowed or sped along its own path keeps a smooth velocity.
    pub fn at_time(&self, t: f64, j: usize) -> DVec3 {
        let i = t.floor() as i64;
        let u = t - i as f64;
        let p: Vec<DVec3> = (i - 1..=i + 2).map(|k| self.at(k, j)).collect();
        let (u2, u3) = (u * u, u * u * u);
        (p[1] * 2.0
            + (p[2] - p[0]) * u
            + (p[0] * 2.0 - p[1] * 5.0 + p[2] * 4.0 - p[3]) * u2
            + (p[1] * 3.0 - p[0] - p[2] * 3.0 + p[3]) * u3)
            * 0.5
    }

    /// A point at frame `k` of the endless loop in the coordinates of loop frame k mod n.
    pub fn back(&self, k: i64, p: DVec3) -> DVec3 {
        let (turn, origin) = self.looped.transform(k.div_euclid(self.n));
        turn.inverse() * (p - origin)
    }

    /// `p` (in cycle 0's coordinates) moved `cycles` cycles on.
    pub fn shifted(&self, p: DVec3, cycles: i64) -> DVec3 {
        let (turn, origin) = self.looped.transform(cycles);
        origin + turn * p
    }

    /// Per loop frame, whether the foot with ankle `ankle` and toe `toe` is in the air: high
    /// enough that neither sliding measure (`metrics::sliding`) counts it, its toe clear of the
    /// loop's lowest foot joint and its ankle or toe clear of its own lowest. `feet`: all four
    /// foot joints, whose lowest is the floor the toe is measured from.
    pub fn air(&self, ankle: usize, toe: usize, feet: &[usize]) -> Vec<bool> {
        let frames = 0..self.n;
        let lowest =
            |j: usize| frames.clone().map(|k| self.at(k, j).y).fold(f64::INFINITY, f64::min);
        let floor = feet.iter().map(|&j| lowest(j)).fold(f64::INFINITY, f64::min);
        let (own_ankle, own_toe) = (lowest(ankle), lowest(toe));
        let clear = |y: f64, low: f64, band: f64| y - low >= band + AIR_MARGIN;
        frames
            .map(|k| {
                let (a, t) = (self.at(k, ankle).y, self.at(k, toe).y);
                clear(t, floor, TOE_BAND)
                    && (clear(a, own_ankle, GROUND_BAND) || clear(t, own_toe, GROUND_BAND))
            })
            .collect()
    }
}
