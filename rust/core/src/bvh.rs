//! BVH reading and writing (the CMU MotionBuilder-friendly conversion and our own output).
//!
//! `parse` gives the raw file (`Bvh`); `Bvh::to_source_motion` turns it into a `SourceMotion`
//! (rotation channels are degrees, composed in channel order: `Zrotation Yrotation Xrotation`
//! is Rz * Ry * Rx, as BVH and three.js's BVHLoader read it); `read_cmu` does both for the CMU
//! files, dropping the converter's T-pose frame; `write` produces a BVH from a `SourceMotion`.

mod parse;
mod write;

pub use parse::parse;
pub use write::{write, zyx_degrees};

use crate::error::{Error, Result};
use crate::motion::{SourceFrame, SourceJoint, SourceMotion};
use crate::words;
use glam::{DQuat, DVec3};

/// One BVH channel. Positions are in the file's length unit, rotations in degrees.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    Xposition,
    Yposition,
    Zposition,
    Xrotation,
    Yrotation,
    Zrotation,
}

impl Channel {
    pub const ALL: [Channel; 6] = [
        Channel::Xposition,
        Channel::Yposition,
        Channel::Zposition,
        Channel::Xrotation,
        Channel::Yrotation,
        Channel::Zrotation,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Channel::Xposition => "Xposition",
            Channel::Yposition => "Yposition",
            Channel::Zposition => "Zposition",
            Channel::Xrotation => "Xrotation",
            Channel::Yrotation => "Yrotation",
            Channel::Zrotation => "Zrotation",
        }
    }

    /// Case-insensitive, as most readers accept it.
    pub fn from_name(word: &str) -> Option<Channel> {
        Channel::ALL.into_iter().find(|c| c.name().eq_ignore_ascii_case(word))
    }

    pub fn is_rotation(self) -> bool {
        matches!(self, Channel::Xrotation | Channel::Yrotation | Channel::Zrotation)
    }

    /// The unit axis the channel moves along or turns about.
    pub fn axis(self) -> DVec3 {
        match self {
            Channel::Xposition | Channel::Xrotation => DVec3::X,
            Channel::Yposition | Channel::Yrotation => DVec3::Y,
            Channel::Zposition | Channel::Zrotation => DVec3::Z,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct BvhJoint {
    pub name: String,
    /// Index into `Bvh::joints`; parents come before children (file order).
    pub parent: Option<usize>,
    pub offset: DVec3,
    /// In file order.
    pub channels: Vec<Channel>,
    /// Index of this joint's first channel within a frame's values.
    pub first_channel: usize,
    pub end_site: Option<DVec3>,
    /// Line of the `ROOT`/`JOINT` keyword, for messages.
    pub line: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Bvh {
    /// The name the caller gave, used in every message.
    pub file: String,
    pub joints: Vec<BvhJoint>,
    /// Seconds per frame.
    pub frame_time: f64,
    /// Channel values, row-major: frame f's values are `values[f * channel_count ..][..channel_count]`,
    /// in the joints' file order, each joint's channels in its `channels` order.
    pub values: Vec<f64>,
    pub channel_count: usize,
    /// Line number of each frame, for messages.
    pub frame_lines: Vec<usize>,
}

impl Bvh {
    pub fn frame_count(&self) -> usize {
        self.frame_lines.len()
    }

    pub fn frame(&self, f: usize) -> &[f64] {
        &self.values[f * self.channel_count..(f + 1) * self.channel_count]
    }

    /// Converts to a `SourceMotion`, leaving out the first `skip_frames` frames.
    /// Position channels of non-root joints can only be kept if they are constant over the kept
    /// frames (they are then added to the joint's offset, as BVHLoader adds them); otherwise
    /// this is an error, since `SourceMotion` has no per-frame joint translation.
    ///
    /// # Errors
    /// `Error::Parse` naming the file and line when no frame is left after `skip_frames`,
    /// or a non-root joint's position channels change.
    pub fn to_source_motion(&self, skip_frames: usize) -> Result<SourceMotion> {
        let n = self.frame_count();
        if skip_frames >= n {
            let line = self.frame_lines.last().copied().unwrap_or(0);
            return Err(Error::parse(
                &self.file,
                line,
                format!(
                    "no motion frames left: the file has {n} frames and {skip_frames} are skipped"
                ),
            ));
        }
        let kept = skip_frames..n;
        let mut joints = Vec::with_capacity(self.joints.len());
        for (i, j) in self.joints.iter().enumerate() {
            let mut offset = j.offset;
            if i != 0 {
                offset += self.constant_translation(j, kept.clone())?;
            }
            joints.push(SourceJoint {
                name: j.name.clone(),
                parent: j.parent,
                offset,
                end_site: j.end_site,
            });
        }
        let frames = kept
            .map(|f| {
                let values = self.frame(f);
                let root_position = translation(&self.joints[0], values);
                let rotations = self.joints.iter().map(|j| rotation(j, values)).collect();
                SourceFrame { root_position, rotations }
            })
            .collect();
        Ok(SourceMotion {
            source: words::file_name(&self.file),
            joints,
            frame_time: self.frame_time,
            frames,
        })
    }

    fn constant_translation(&self, j: &BvhJoint, kept: std::ops::Range<usize>) -> Result<DVec3> {
        let first = translation(j, self.frame(kept.start));
        for f in kept {
            let t = translation(j, self.frame(f));
            if t != first {
                return Err(Error::parse(
                    &self.file,
                    self.frame_lines[f],
                    format!(
                        "joint `{}` (line {}) has position channels that change from frame to frame; \
                         only the root may translate",
                        crate::error::quote(&j.name),
                        j.line
                    ),
                ));
            }
        }
        Ok(first)
    }
}

/// Sum of a joint's position channels in one frame.
fn translation(j: &BvhJoint, values: &[f64]) -> DVec3 {
    j.channels
        .iter()
        .enumerate()
        .filter(|(_, c)| !c.is_rotation())
        .map(|(k, c)| c.axis() * values[j.first_channel + k])
        .sum()
}

/// Product of a joint's rotation channels in file order (degrees).
fn rotation(j: &BvhJoint, values: &[f64]) -> DQuat {
    j.channels
        .iter()
        .enumerate()
        .filter(|(_, c)| c.is_rotation())
        .fold(DQuat::IDENTITY, |q, (k, c)| {
            q * DQuat::from_axis_angle(c.axis(), values[j.first_channel + k].to_radians())
        })
}

/// Reads a CMU MotionBuilder-friendly BVH: parse, then drop frame 1 (the converter's T-pose).
///
/// # Errors
/// `Error::Parse` naming the file and line, as `parse` and `Bvh::to_source_motion`.
pub fn read_cmu(text: &str, file: &str) -> Result<SourceMotion> {
    parse(text, file)?.to_source_motion(1)
}
