//! The BVH text reader: HIERARCHY (word by word, iteratively, so deep nesting cannot overflow
//! the stack) then MOTION (line by line: one frame a line, one value per channel).

use super::{Bvh, BvhJoint, Channel};
use crate::bounds::{self, Bound};
use crate::error::{quote, Error, Result};
use crate::words::{self, NumberedLines, Words};
use glam::DVec3;
use std::collections::HashMap;

/// Joint names already read, with their index: one hash lookup per joint, not a scan.
type Names<'a> = HashMap<&'a str, usize>;

/// Parses a single-root BVH file. `file` names it in messages (`file:line: what was expected`).
///
/// # Errors
/// `Error::Parse` naming the file and line of the first thing that is not BVH: a missing
/// keyword, a brace, a number, a channel, a second root, a frame count or a short frame line.
pub fn parse(text: &str, file: &str) -> Result<Bvh> {
    let mut words = Words::new(words::strip_bom(text));
    let mut joints: Vec<BvhJoint> = Vec::new();
    let mut names = Names::new();
    match words.next() {
        None => return Err(Error::parse(file, 1, "empty file: expected `HIERARCHY`")),
        Some((_, w)) if w.eq_ignore_ascii_case("HIERARCHY") => {}
        Some((l, w)) => {
            return Err(Error::parse(file, l, format!("expected `HIERARCHY`, got `{}`", quote(w))))
        }
    }
    let (root_line, _) = keyword(&mut words, file, "ROOT")?;
    let mut channel_count = 0;
    let mut at =
        Joints { joints: &mut joints, names: &mut names, channel_count: &mut channel_count };
    read_joint_header(&mut words, file, root_line, None, &mut at)?;
    read_children(&mut words, file, &mut at)?;
    if channel_count == 0 {
        return Err(Error::parse(file, root_line, "the HIERARCHY declares no channels"));
    }
    match words.next() {
        Some((_, w)) if w.eq_ignore_ascii_case("MOTION") => {}
        Some((l, w)) if w.eq_ignore_ascii_case("ROOT") => {
            return Err(Error::parse(
                file,
                l,
                "a second ROOT: only one skeleton per file is supported",
            ))
        }
        Some((l, w)) => {
            return Err(Error::parse(
                file,
                l,
                format!("expected `MOTION` after the root's closing `}}`, got `{}`", quote(w)),
            ))
        }
        None => return Err(Error::parse(file, words.line(), "file ends before `MOTION`")),
    }
    if let Some(w) = words.rest_of_line() {
        return Err(Error::parse(
            file,
            words.line(),
            format!("unexpected `{}` after `MOTION`", quote(w)),
        ));
    }
    let mut lines = words.into_lines();
    let (frames_line, frame_count) = read_frames_header(&mut lines, file)?;
    let frame_time = read_frame_time(&mut lines, file)?;
    let (values, frame_lines) =
        read_frames(&mut lines, file, &joints, channel_count, frame_count, frames_line)?;
    Ok(Bvh { file: file.to_string(), joints, frame_time, values, channel_count, frame_lines })
}

fn keyword<'a>(words: &mut Words<'a>, file: &str, expected: &str) -> Result<(usize, &'a str)> {
    match words.next() {
        Some((l, w)) if w.eq_ignore_ascii_case(expected) => Ok((l, w)),
        Some((l, w)) => {
            Err(Error::parse(file, l, format!("expected `{expected}`, got `{}`", quote(w))))
        }
        None => Err(Error::parse(
            file,
            words.line(),
            format!("file ends where `{expected}` was expected"),
        )),
    }
}

/// Three positions (OFFSET, End Site), each within `bounds::POSITION`.
fn vec3(words: &mut Words, file: &str, what: &str) -> Result<DVec3> {
    let mut v = [0.0; 3];
    for (k, slot) in v.iter_mut().enumerate() {
        let (l, w) = words
            .next()
            .ok_or_else(|| Error::parse(file, words.line(), format!("file ends inside {what}")))?;
        *slot = bounds::POSITION.read(file, l, w, &format!("{what} value {}", k + 1))?;
    }
    Ok(DVec3::from_array(v))
}

/// What the hierarchy reader builds up: the joints, their names and the channels so far.
struct Joints<'j, 'a> {
    joints: &'j mut Vec<BvhJoint>,
    names: &'j mut Names<'a>,
    channel_count: &'j mut usize,
}

/// After `ROOT`/`JOINT`: name, `{`, `OFFSET x y z`, `CHANNELS n names...`.
fn read_joint_header<'a>(
    words: &mut Words<'a>,
    file: &str,
    line: usize,
    parent: Option<usize>,
    at: &mut Joints<'_, 'a>,
) -> Result<()> {
    let (name_line, name) = words
        .next()
        .ok_or_else(|| Error::parse(file, line, "file ends where a joint name was expected"))?;
    if name == "{" {
        return Err(Error::parse(file, name_line, "joint without a name before `{`"));
    }
    if let Some(&other) = at.names.get(name) {
        return Err(Error::parse(
            file,
            name_line,
            format!("joint `{}` already defined on line {}", quote(name), at.joints[other].line),
        ));
    }
    let shown = quote(name);
    if at.joints.len() == bounds::MAX_JOINTS {
        return Err(Error::parse(
            file,
            line,
            format!("more than {} joints (a full-body rig has a few hundred)", bounds::MAX_JOINTS),
        ));
    }
    keyword(words, file, "{")?;
    keyword(words, file, "OFFSET")?;
    let offset = vec3(words, file, &format!("OFFSET of `{shown}`"))?;
    let (cl, _) = keyword(words, file, "CHANNELS")?;
    let (nl, nw) =
        words.next().ok_or_else(|| Error::parse(file, cl, "file ends after `CHANNELS`"))?;
    let n = words::count(file, nl, nw, "channel count")?;
    if n > 6 {
        return Err(Error::parse(file, nl, format!("channel count must be 0..=6, got {n}")));
    }
    let mut channels = Vec::with_capacity(n);
    for _ in 0..n {
        let (l, w) =
            words.next().ok_or_else(|| Error::parse(file, nl, "file ends inside CHANNELS"))?;
        let c = Channel::from_name(w).ok_or_else(|| {
            Error::parse(
                file,
                l,
                format!("unknown channel `{}` (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)", quote(w)),
            )
        })?;
        if channels.contains(&c) {
            return Err(Error::parse(file, l, format!("channel `{w}` listed twice for `{shown}`")));
        }
        channels.push(c);
    }
    let first_channel = *at.channel_count;
    *at.channel_count += n;
    at.names.insert(name, at.joints.len());
    at.joints.push(BvhJoint {
        name: name.to_string(),
        parent,
        offset,
        channels,
        first_channel,
        end_site: None,
        line,
    });
    Ok(())
}

/// Reads joint bodies until the root's closing brace, keeping the open joints on a stack no
/// deeper than `bounds::MAX_DEPTH`.
fn read_children<'a>(words: &mut Words<'a>, file: &str, at: &mut Joints<'_, 'a>) -> Result<()> {
    let mut open = vec![0usize];
    while let Some(&current) = open.last() {
        let (l, w) = words.next().ok_or_else(|| {
            Error::parse(
                file,
                words.line(),
                format!(
                    "file ends inside joint `{}`: missing `}}`",
                    quote(&at.joints[current].name)
                ),
            )
        })?;
        if w == "}" {
            open.pop();
        } else if w.eq_ignore_ascii_case("JOINT") {
            if open.len() == bounds::MAX_DEPTH {
                return Err(Error::parse(
                    file,
                    l,
                    format!(
                        "joints nest more than {} deep (a human skeleton is about 10): unbalanced braces?",
                        bounds::MAX_DEPTH
                    ),
                ));
            }
            read_joint_header(words, file, l, Some(current), at)?;
            open.push(at.joints.len() - 1);
        } else if w.eq_ignore_ascii_case("End") {
            keyword(words, file, "Site")?;
            if at.joints[current].end_site.is_some() {
                return Err(Error::parse(
                    file,
                    l,
                    format!("a second End Site in `{}`", quote(&at.joints[current].name)),
                ));
            }
            keyword(words, file, "{")?;
            keyword(words, file, "OFFSET")?;
            at.joints[current].end_site = Some(vec3(words, file, "End Site OFFSET")?);
            keyword(words, file, "}")?;
        } else if w.eq_ignore_ascii_case("ROOT") {
            return Err(Error::parse(
                file,
                l,
                "a second ROOT inside the hierarchy (unbalanced braces?)",
            ));
        } else {
            return Err(Error::parse(
                file,
                l,
                format!(
                    "expected `JOINT`, `End Site` or `}}` in `{}`, got `{}`",
                    quote(&at.joints[current].name),
                    quote(w)
                ),
            ));
        }
    }
    Ok(())
}

fn read_frames_header(lines: &mut NumberedLines, file: &str) -> Result<(usize, usize)> {
    let (l, line) = lines
        .next_nonblank()
        .ok_or_else(|| Error::parse(file, lines.last, "file ends before `Frames:`"))?;
    let words: Vec<&str> = line.split_whitespace().collect();
    match words.as_slice() {
        [k, n] if k.eq_ignore_ascii_case("Frames:") => Ok((l, words::count(file, l, n, "Frames")?)),
        _ => Err(Error::parse(
            file,
            l,
            format!("expected `Frames: <count>`, got `{}`", quote(line.trim())),
        )),
    }
}

fn read_frame_time(lines: &mut NumberedLines, file: &str) -> Result<f64> {
    let (l, line) = lines
        .next_nonblank()
        .ok_or_else(|| Error::parse(file, lines.last, "file ends before `Frame Time:`"))?;
    let words: Vec<&str> = line.split_whitespace().collect();
    match words.as_slice() {
        [a, b, t] if a.eq_ignore_ascii_case("Frame") && b.eq_ignore_ascii_case("Time:") => {
            bounds::FRAME_TIME.read(file, l, t, "Frame Time")
        }
        _ => Err(Error::parse(
            file,
            l,
            format!("expected `Frame Time: <seconds>`, got `{}`", quote(line.trim())),
        )),
    }
}

fn read_frames(
    lines: &mut NumberedLines,
    file: &str,
    joints: &[BvhJoint],
    channel_count: usize,
    frame_count: usize,
    frames_line: usize,
) -> Result<(Vec<f64>, Vec<usize>)> {
    // The declared count is untrusted: grow as lines arrive instead of reserving it.
    let mut values = Vec::new();
    let column_bounds: Vec<Bound> = joints
        .iter()
        .flat_map(|j| &j.channels)
        .map(|c| if c.is_rotation() { bounds::DEGREES } else { bounds::POSITION })
        .collect();
    let mut frame_lines = Vec::new();
    while let Some((l, line)) = lines.next_nonblank() {
        let f = frame_lines.len();
        if f == frame_count {
            return Err(Error::parse(
                file,
                l,
                format!("more frame lines than the {frame_count} that `Frames:` (line {frames_line}) declares"),
            ));
        }
        let got = line.split_whitespace().count();
        if got != channel_count {
            return Err(Error::parse(
                file,
                l,
                format!(
                    "frame {} has {got} values, expected {channel_count} (one per channel)",
                    f + 1
                ),
            ));
        }
        for (k, w) in line.split_whitespace().enumerate() {
            let v = column_bounds[k]
                .read(file, l, w, &format!("frame {}, value {}", f + 1, k + 1))
                .map_err(|e| name_channel(e, joints, k))?;
            values.push(v);
        }
        frame_lines.push(l);
    }
    if frame_lines.len() < frame_count {
        return Err(Error::parse(
            file,
            lines.last,
            format!(
                "file ends after {} of the {frame_count} frames that `Frames:` (line {frames_line}) declares (truncated MOTION block?)",
                frame_lines.len()
            ),
        ));
    }
    Ok((values, frame_lines))
}

/// Adds which joint and channel a bad value belongs to.
fn name_channel(e: Error, joints: &[BvhJoint], k: usize) -> Error {
    let Error::Parse { at, message } = e else {
        return e;
    };
    let owner =
        joints.iter().find(|j| (j.first_channel..j.first_channel + j.channels.len()).contains(&k));
    let message = match owner {
        Some(j) => {
            format!("{message} ({} {})", quote(&j.name), j.channels[k - j.first_channel].name())
        }
        None => message,
    };
    Error::Parse { at, message }
}
