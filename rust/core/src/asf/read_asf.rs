//! The ASF parser: an Acclaim skeleton file split into `:keyword` sections, then `:units`,
//! `:root` and `:hierarchy` read here and `:bonedata` in `bonedata`.

use super::bonedata::bonedata;
use super::{Asf, AsfBone, AsfRoot};
use crate::bounds::{self, Bound};
use crate::bvh::Channel;
use crate::error::{quote, Error, Result};
use crate::words;
use glam::DVec3;
use std::collections::HashMap;

/// Where a section's lines start and which section it is.
pub(super) struct Section<'a> {
    name: &'a str,
    pub(super) line: usize,
    pub(super) body: Vec<(usize, Vec<&'a str>)>,
}

/// Splits the file into `:keyword` sections of tokenised, non-blank, non-comment lines.
fn sections<'a>(text: &'a str, file: &str) -> Result<Vec<Section<'a>>> {
    let mut out: Vec<Section> = Vec::new();
    for (i, raw) in words::strip_bom(text).lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("");
        let words: Vec<&str> = line.split_whitespace().collect();
        let Some(first) = words.first() else { continue };
        if let Some(name) = first.strip_prefix(':') {
            out.push(Section { name, line: i + 1, body: vec![(i + 1, words[1..].to_vec())] });
        } else if let Some(s) = out.last_mut() {
            s.body.push((i + 1, words));
        } else {
            return Err(Error::parse(
                file,
                i + 1,
                format!("expected a `:section` keyword, got `{}`", quote(first)),
            ));
        }
    }
    Ok(out)
}

/// Parses an ASF file. Angles are converted to radians; lengths are kept in CMU's ASF units
/// (inches * 0.45), i.e. scaled by 0.45 / `:units length` so that a file with another length
/// scale reads in the same units as the CMU BVH conversion.
///
/// # Errors
/// `Error::Parse` naming the file and line: an empty file, a line outside a section, a
/// missing or repeated `:root`, `:bonedata` or `:hierarchy`, a malformed field in one, a value
/// outside its plausible bound (`bounds`), or a hierarchy deeper than `bounds::MAX_DEPTH`.
pub fn parse_asf(text: &str, file: &str) -> Result<Asf> {
    let sections = sections(text, file)?;
    // Where a missing section is reported: the end of the file.
    let last_line = text.lines().count().max(1);
    if sections.is_empty() {
        return Err(Error::parse(
            file,
            1,
            "empty file: expected ASF sections (`:root`, `:bonedata`, `:hierarchy`)",
        ));
    }
    let find = |name: &str| -> Result<&Section> {
        let mut it = sections.iter().filter(|s| s.name.eq_ignore_ascii_case(name));
        let s = it
            .next()
            .ok_or_else(|| Error::parse(file, last_line, format!("no `:{name}` section")))?;
        if let Some(again) = it.next() {
            return Err(Error::parse(
                file,
                again.line,
                format!("a second `:{name}` section (first on line {})", s.line),
            ));
        }
        Ok(s)
    };
    let units = match sections.iter().find(|s| s.name.eq_ignore_ascii_case("units")) {
        Some(s) => units(s, file)?,
        None => Units { scale: 1.0, degrees: true },
    };
    let root = root(find("root")?, file, units)?;
    let mut bones = bonedata(find("bonedata")?, file, units)?;
    let root_children = hierarchy(find("hierarchy")?, file, &mut bones)?;
    Ok(Asf {
        file: file.to_string(),
        root,
        bones,
        root_children,
        degrees: units.degrees,
        length_scale: units.scale,
    })
}

/// What `:units` says: the length multiplier into CMU units and the angle unit.
#[derive(Clone, Copy)]
pub(super) struct Units {
    pub(super) scale: f64,
    pub(super) degrees: bool,
}

impl Units {
    /// Reads three angles in the file's unit (within its plausible bound) as radians.
    pub(super) fn angles(
        self,
        words: &[&str],
        file: &str,
        line: usize,
        what: &str,
    ) -> Result<DVec3> {
        let v = vec3(words, file, line, what, bounds::angle(self.degrees))?;
        Ok(if self.degrees { v.map(f64::to_radians) } else { v })
    }
}

fn units(s: &Section, file: &str) -> Result<Units> {
    let mut units = Units { scale: 1.0, degrees: true };
    for (l, w) in s.body.iter().skip(1) {
        match w.as_slice() {
            [k, v] if k.eq_ignore_ascii_case("length") => {
                units.scale = 0.45 / bounds::UNITS.read(file, *l, v, "units length")?;
            }
            [k, v] if k.eq_ignore_ascii_case("angle") => {
                units.degrees = match v.to_ascii_lowercase().as_str() {
                    "deg" | "degree" | "degrees" => true,
                    "rad" | "radian" | "radians" => false,
                    _ => {
                        return Err(Error::parse(
                            file,
                            *l,
                            format!("units angle must be `deg` or `rad`, got `{}`", quote(v)),
                        ))
                    }
                }
            }
            [k, v] if k.eq_ignore_ascii_case("mass") => {
                bounds::UNITS.read(file, *l, v, "units mass")?;
            }
            _ => {
                return Err(Error::parse(
                    file,
                    *l,
                    format!("expected `mass|length|angle <value>`, got `{}`", quote(&w.join(" "))),
                ))
            }
        }
    }
    Ok(units)
}

/// Reads channel names such as `TX` or `rz` (Acclaim spelling) into BVH channels.
pub(super) fn acclaim_channels(
    words: &[&str],
    file: &str,
    line: usize,
    what: &str,
) -> Result<Vec<Channel>> {
    let mut out = Vec::with_capacity(words.len());
    for w in words {
        let c = match w.to_ascii_lowercase().as_str() {
            "tx" => Channel::Xposition,
            "ty" => Channel::Yposition,
            "tz" => Channel::Zposition,
            "rx" => Channel::Xrotation,
            "ry" => Channel::Yrotation,
            "rz" => Channel::Zrotation,
            _ => {
                return Err(Error::parse(
                    file,
                    line,
                    format!("{what}: unknown channel `{}` (expected tx ty tz rx ry rz)", quote(w)),
                ))
            }
        };
        if out.contains(&c) {
            return Err(Error::parse(file, line, format!("{what}: channel `{w}` listed twice")));
        }
        out.push(c);
    }
    Ok(out)
}

/// An axis order such as `XYZ` as rotation channels.
pub(super) fn axis_order(word: &str, file: &str, line: usize) -> Result<Vec<Channel>> {
    let letters: Vec<String> = word.chars().map(|c| format!("r{c}")).collect();
    let refs: Vec<&str> = letters.iter().map(|s| s.as_str()).collect();
    let order = acclaim_channels(&refs, file, line, "axis order")?;
    if order.len() != 3 {
        return Err(Error::parse(
            file,
            line,
            format!("axis order must name X, Y and Z once each, got `{}`", quote(word)),
        ));
    }
    Ok(order)
}

/// Three numbers, each within `bound`.
pub(super) fn vec3(
    words: &[&str],
    file: &str,
    line: usize,
    what: &str,
    bound: Bound,
) -> Result<DVec3> {
    if words.len() != 3 {
        return Err(Error::parse(
            file,
            line,
            format!("{what}: expected 3 numbers, got {}", words.len()),
        ));
    }
    let mut v = [0.0; 3];
    for (k, w) in words.iter().enumerate() {
        v[k] = bound.read(file, line, w, what)?;
    }
    Ok(DVec3::from_array(v))
}

fn root(s: &Section, file: &str, units: Units) -> Result<AsfRoot> {
    let (mut order, mut axis, mut position, mut orientation) =
        (None, None, DVec3::ZERO, DVec3::ZERO);
    for (l, w) in s.body.iter().skip(1) {
        let (key, rest) = (w[0].to_ascii_lowercase(), &w[1..]);
        match key.as_str() {
            "order" => order = Some(acclaim_channels(rest, file, *l, "root order")?),
            "axis" if rest.len() == 1 => axis = Some(axis_order(rest[0], file, *l)?),
            "position" => {
                position = vec3(rest, file, *l, "root position", bounds::POSITION)? * units.scale
            }
            "orientation" => orientation = units.angles(rest, file, *l, "root orientation")?,
            _ => {
                return Err(Error::parse(
                    file,
                    *l,
                    format!("unexpected `{}` in :root", quote(&w.join(" "))),
                ))
            }
        }
    }
    let order = order.ok_or_else(|| Error::parse(file, s.line, ":root has no `order` line"))?;
    let axis = axis.ok_or_else(|| Error::parse(file, s.line, ":root has no `axis` line"))?;
    Ok(AsfRoot { order, axis, position, orientation, line: s.line })
}

/// Links bones to their parents; returns the bones hanging off root, in file order.
fn hierarchy(s: &Section, file: &str, bones: &mut [AsfBone]) -> Result<Vec<usize>> {
    let body: Vec<_> = s.body.iter().skip(1).collect();
    let inner = match body.as_slice() {
        [(_, b), inner @ .., (_, e)] if b == &["begin"] && e == &["end"] => inner,
        _ => {
            return Err(Error::parse(
                file,
                s.line,
                ":hierarchy must be `begin`, parent-child lines, `end`",
            ))
        }
    };
    let by_name: HashMap<String, usize> =
        bones.iter().enumerate().map(|(i, b)| (b.name.clone(), i)).collect();
    let index = |name: &str, l: usize| {
        by_name.get(name).copied().ok_or_else(|| {
            Error::parse(file, l, format!("`{}` is not a bone of :bonedata", quote(name)))
        })
    };
    let mut attached = vec![false; bones.len()];
    let mut root_children = Vec::new();
    for (l, w) in inner {
        let parent = if w[0].eq_ignore_ascii_case("root") { None } else { Some(index(w[0], *l)?) };
        for child in &w[1..] {
            let c = index(child, *l)?;
            if attached[c] {
                return Err(Error::parse(
                    file,
                    *l,
                    format!("bone `{}` has a parent already", quote(child)),
                ));
            }
            attached[c] = true;
            bones[c].parent = parent;
            match parent {
                Some(p) => bones[p].children.push(c),
                None => root_children.push(c),
            }
        }
    }
    // Walking down from root finds every bone exactly once unless a bone is left out or the
    // parent links form a loop.
    let mut reached = vec![false; bones.len()];
    let mut stack: Vec<(usize, usize)> = root_children.iter().map(|&b| (b, 1)).collect();
    while let Some((b, depth)) = stack.pop() {
        if depth > bounds::MAX_DEPTH {
            return Err(Error::parse(
                file,
                s.line,
                format!(
                    "bone `{}` (line {}) lies more than {} bones below root (a human skeleton is about 10)",
                    quote(&bones[b].name),
                    bones[b].line,
                    bounds::MAX_DEPTH
                ),
            ));
        }
        reached[b] = true;
        stack.extend(bones[b].children.iter().map(|&c| (c, depth + 1)));
    }
    if let Some(b) = reached.iter().position(|r| !r) {
        return Err(Error::parse(
            file,
            s.line,
            format!(
                "bone `{}` (line {}) is not connected to root in :hierarchy",
                quote(&bones[b].name),
                bones[b].line
            ),
        ));
    }
    Ok(root_children)
}
