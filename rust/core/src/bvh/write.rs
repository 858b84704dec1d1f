//! The BVH writer: one ROOT with `Xposition Yposition Zposition Zrotation Yrotation Xrotation`,
//! every other joint `Zrotation Yrotation Xrotation` (degrees), End Sites where the motion has
//! them, Y up, lengths in whatever unit the `SourceMotion` holds (the app passes metres).
//!
//! No units comment is written: BVH has no comment syntax, three.js's BVHLoader stops parsing
//! when the first line is not `HIERARCHY`, and Blender's importer reads every line after
//! `Frame Time:` as a frame, so neither a leading nor a trailing note is safe. The unit is
//! documented instead (README and the callers' docs).

use crate::motion::SourceMotion;
use glam::{DMat3, DQuat};
use std::fmt::Write;

/// Decimals written for positions and angles: 1e-6 degrees and 1e-6 length units (a micrometre
/// in metres) keep a write -> read round trip well inside 1e-4 degrees.
const DECIMALS: usize = 6;

/// Writes `motion` as BVH text, joints depth-first from the root (children in index order),
/// each frame on one line in that joint order.
pub fn write(motion: &SourceMotion) -> String {
    let order = depth_first(motion);
    let mut out = String::with_capacity(
        200 * motion.joints.len() + 24 * 3 * motion.joints.len() * motion.frames.len(),
    );
    out.push_str("HIERARCHY\n");
    write_hierarchy(motion, &order, &mut out);
    let _ =
        writeln!(out, "MOTION\nFrames: {}\nFrame Time: {}", motion.frames.len(), motion.frame_time);
    for frame in &motion.frames {
        let p = frame.root_position;
        let mut values = vec![p.x, p.y, p.z];
        for &(j, _) in &order {
            values.extend(zyx_degrees(frame.rotations[j]));
        }
        let line: Vec<String> = values.iter().map(|v| format_number(*v)).collect();
        out.push_str(&line.join(" "));
        out.push('\n');
    }
    out
}

/// Joints in depth-first order with their depth, children in index order.
fn depth_first(motion: &SourceMotion) -> Vec<(usize, usize)> {
    let mut order = Vec::with_capacity(motion.joints.len());
    let mut stack = vec![(0usize, 0usize)];
    while let Some((j, depth)) = stack.pop() {
        order.push((j, depth));
        let children =
            motion.joints.iter().enumerate().filter(|(_, c)| c.parent == Some(j)).map(|(i, _)| i);
        let children: Vec<usize> = children.collect();
        stack.extend(children.into_iter().rev().map(|c| (c, depth + 1)));
    }
    order
}

fn write_hierarchy(motion: &SourceMotion, order: &[(usize, usize)], out: &mut String) {
    let tabs = |n: usize| "\t".repeat(n);
    let v3 = |v: glam::DVec3| {
        format!("{} {} {}", format_number(v.x), format_number(v.y), format_number(v.z))
    };
    let mut open: Vec<usize> = Vec::new();
    for &(j, depth) in order {
        while open.len() > depth {
            open.pop();
            let _ = writeln!(out, "{}}}", tabs(open.len()));
        }
        let joint = &motion.joints[j];
        let (keyword, channels) = if depth == 0 {
            ("ROOT", "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation")
        } else {
            ("JOINT", "CHANNELS 3 Zrotation Yrotation Xrotation")
        };
        let t = tabs(depth);
        let _ = writeln!(
            out,
            "{t}{keyword} {}\n{t}{{\n{t}\tOFFSET {}\n{t}\t{channels}",
            joint.name,
            v3(joint.offset)
        );
        if let Some(end) = joint.end_site {
            let _ = writeln!(out, "{t}\tEnd Site\n{t}\t{{\n{t}\t\tOFFSET {}\n{t}\t}}", v3(end));
        }
        open.push(j);
    }
    while !open.is_empty() {
        open.pop();
        let _ = writeln!(out, "{}}}", tabs(open.len()));
    }
}

/// Fixed decimals, without a negative zero.
fn format_number(v: f64) -> String {
    let s = format!("{v:.DECIMALS$}");
    if s.trim_start_matches('-').trim_start_matches(['0', '.']).is_empty() {
        format!("{:.DECIMALS$}", 0.0)
    } else {
        s
    }
}

/// Angles (z, y, x) in degrees with `q` = Rz(z) * Ry(y) * Rx(x), y in [-90, 90].
///
/// Near gimbal lock (y = +-90 degrees) z and x are not separately defined: z is taken from the
/// first column when it has any length and set to 0 otherwise, and y and x are then read from
/// what is left after undoing z, so the three angles always rebuild `q` to rounding error.
pub fn zyx_degrees(q: DQuat) -> [f64; 3] {
    let m = DMat3::from_quat(q.normalize());
    let (r00, r10) = (m.x_axis.x, m.x_axis.y);
    let z = if r00.hypot(r10) > 1e-12 { r10.atan2(r00) } else { 0.0 };
    // What is left, Ry(y) * Rx(x) = [[cy, sy sx, sy cx], [0, cx, -sx], [-sy, cy sx, cy cx]].
    let rest = DMat3::from_rotation_z(-z) * m;
    let y = (-rest.x_axis.z).atan2(rest.x_axis.x);
    let x = (-rest.z_axis.y).atan2(rest.y_axis.y);
    [z.to_degrees(), y.to_degrees(), x.to_degrees()]
}
