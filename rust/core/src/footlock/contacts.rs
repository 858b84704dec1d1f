//! Foot contacts of a looping gait: per frame, whether each foot is planted and which of its
//! joints (ankle or toe) carries it. Works on one cycle of a loop, wrapping around its ends.

use crate::cycles::{CONTACT_HEIGHT, CONTACT_SPEED, MIN_CONTACT, MIN_SWING};
use glam::DVec3;

/// A toe within this (metres) of its lowest in a contact is down: the foot is flat.
const TOE_FLAT: f64 = 0.01;

/// One contact of a foot: frames `start..end` of the loop (end may pass the cycle's length:
/// the contact runs on into the next cycle), and the first frame from which the toe carries
/// the foot: the frame it is down, the foot flat (`start` when it lands on the toe).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Contact {
    pub start: usize,
    pub end: usize,
    pub toe_from: usize,
}

/// The contacts of one foot. `ankle[i]`, `toe[i]`: that joint's world position at loop frame
/// i - 1 for i in 0..n + 2 (the previous cycle's last frame first, the next cycle's first
/// last, all in this cycle's frame), `dt` seconds per frame. None when the foot is never
/// planted or never lifts.
pub fn find(ankle: &[DVec3], toe: &[DVec3], dt: f64) -> Option<Vec<Contact>> {
    let n = ankle.len() - 2;
    let planted = |track: &[DVec3]| -> Vec<bool> {
        let low = track[1..=n].iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
        (0..n)
            .map(|k| {
                let (a, b) = (track[k], track[k + 2]);
                let speed = (b.x - a.x).hypot(b.z - a.z) / (2.0 * dt);
                track[k + 1].y - low < CONTACT_HEIGHT && speed < CONTACT_SPEED
            })
            .collect()
    };
    let (on_ankle, on_toe) = (planted(ankle), planted(toe));

    let mut on: Vec<bool> = (0..n).map(|k| on_ankle[k] || on_toe[k]).collect();
    let frames = |t: f64| (t / dt).ceil() as usize;
    clean_runs(&mut on, false, frames(MIN_SWING));
    clean_runs(&mut on, true, frames(MIN_CONTACT));
    if on.iter().all(|&x| x) || !on.iter().any(|&x| x) {
        return None;
    }
    // Contacts start where the previous frame (wrapping) is off.
    let starts = (0..n).filter(|&k| on[k] && !on[(k + n - 1) % n]);
    let contacts = starts
        .map(|start| {
            let mut end = start;
            while on[end % n] {
                end += 1;
            }
            // The foot is flat once the toe is down: within TOE_FLAT of its lowest in the contact.
            let height = |k: usize| toe[k % n + 1].y;
            let lowest = (start..end).map(height).fold(f64::INFINITY, f64::min);
            let toe_from = (start..end).find(|&k| height(k) < lowest + TOE_FLAT).unwrap_or(end);
            Contact { start, end, toe_from }
        })
        .collect();
    Some(contacts)
}

/// Flips runs of `value` shorter than `min` frames, around the loop.
fn clean_runs(flags: &mut [bool], value: bool, min: usize) {
    let n = flags.len();
    let Some(edge) = (0..n).find(|&k| flags[k] != flags[(k + n - 1) % n]) else { return };
    let mut k = edge;
    let mut runs = Vec::new();
    while k < edge + n {
        let start = k;
        while k < edge + n && flags[k % n] == flags[start % n] {
            k += 1;
        }
        runs.push((start, k));
    }
    for (s, e) in runs {
        if flags[s % n] == value && e - s < min {
            (s..e).for_each(|k| flags[k % n] = !value);
        }
    }
}
