//! The ASF skeleton reader: `:units`, `:root`, `:bonedata` and `:hierarchy` of an Acclaim file.

use super::{Asf, AsfBone, AsfRoot};
use crate::bounds::{self, Bound};
use crate::bvh::text;
use crate::bvh::Channel;
use crate::error::{quote, Error, Result};
use glam::DVec3;
use std::collections::HashMap;

/// Where a section's lines start and which section it is.
struct Section<'a> {
    name: &'a str,
    line: usize,
    body: Vec<(usize, Vec<&'a str>)>,
}

/// Splits the file into `:keyword` sections of tokenised, non-blank, non-comment lines.
fn sections<'a>(text: &'a str, file: &str) -> Result<Vec<Section<'a>>> {
    let mut out: Vec<Section> = Vec::new();
    for (i, raw) in text::strip_bom(text).lines().enumerate() {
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
struct Units {
    scale: f64,
    degrees: bool,
}

impl Units {
    /// Reads three angles in the file's unit (within its plausible bound) as radians.
    fn angles(self, words: &[&str], file: &str, line: usize, what: &str) -> Result<DVec3> {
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
fn acclaim_channels(words: &[&str], file: &str, line: usize, what: &str) -> Result<Vec<Channel>> {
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
fn axis_order(word: &str, file: &str, line: usize) -> Result<Vec<Channel>> {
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
fn vec3(words: &[&str], file: &str, line: usize, what: &str, bound: Bound) -> Result<DVec3> {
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

fn bonedata(s: &Section, file: &str, units: Units) -> Result<Vec<AsfBone>> {
    let mut bones: Vec<AsfBone> = Vec::new();
    let mut names: HashMap<String, usize> = HashMap::new();
    let mut open: Option<(usize, BoneFields)> = None;
    for (l, w) in s.body.iter().skip(1) {
        let key = w[0].to_ascii_lowercase();
        match (&mut open, key.as_str()) {
            (None, "begin") if bones.len() == bounds::MAX_JOINTS => {
                return Err(Error::parse(
                    file,
                    *l,
                    format!(
                        "more than {} bones (a full-body rig has a few hundred)",
                        bounds::MAX_JOINTS
                    ),
                ))
            }
            (None, "begin") => open = Some((*l, BoneFields::default())),
            (None, _) => {
                return Err(Error::parse(
                    file,
                    *l,
                    format!("expected `begin` in :bonedata, got `{}`", quote(w[0])),
                ))
            }
            (Some(_), "begin") => {
                return Err(Error::parse(file, *l, "`begin` inside a bone: missing `end`"))
            }
            (Some((start, f)), "end") => {
                let bone = f.finish(file, *start, units.scale)?;
                if let Some(&other) = names.get(&bone.name) {
                    return Err(Error::parse(
                        file,
                        *start,
                        format!(
                            "bone `{}` already defined on line {}",
                            quote(&bone.name),
                            bones[other].line
                        ),
                    ));
                }
                names.insert(bone.name.clone(), bones.len());
                bones.push(bone);
                open = None;
            }
            (Some((_, f)), _) => f.field(w, *l, file, units)?,
        }
    }
    if let Some((start, _)) = open {
        return Err(Error::parse(file, start, "bone without `end`"));
    }
    Ok(bones)
}

#[derive(Default)]
struct BoneFields {
    name: Option<String>,
    direction: Option<DVec3>,
    length: Option<f64>,
    axis: Option<(DVec3, Vec<Channel>)>,
    dof: Vec<Channel>,
    limits: usize,
}

impl BoneFields {
    fn field(&mut self, w: &[&str], l: usize, file: &str, units: Units) -> Result<()> {
        let rest = &w[1..];
        match w[0].to_ascii_lowercase().as_str() {
            "id" | "bodymass" | "cofmass" => {}
            "name" if rest.len() == 1 => self.name = Some(rest[0].to_string()),
            "direction" => {
                let d = vec3(rest, file, l, "bone direction", bounds::POSITION)?;
                let shown = crate::error::number(d.length());
                bounds::DIRECTION_LENGTH.check(
                    file,
                    l,
                    d.length(),
                    &shown,
                    "bone direction length",
                )?;
                self.direction = Some(d);
            }
            "length" if rest.len() == 1 => {
                self.length = Some(bounds::BONE_LENGTH.read(file, l, rest[0], "bone length")?)
            }
            "axis" if rest.len() == 4 => {
                let angles = units.angles(&rest[..3], file, l, "bone axis")?;
                self.axis = Some((angles, axis_order(rest[3], file, l)?));
            }
            "dof" => {
                self.dof = acclaim_channels(rest, file, l, "dof")?;
                if let Some(t) = self.dof.iter().find(|c| !c.is_rotation()) {
                    return Err(Error::parse(
                        file,
                        l,
                        format!("dof `{}`: translating bones are not supported", t.name()),
                    ));
                }
            }
            // `limits (lo hi)` then one `(lo hi)` per further dof; only their count is checked.
            "limits" => self.limits += limit_pair(rest, file, l)?,
            _ if w[0].starts_with('(') => self.limits += limit_pair(w, file, l)?,
            _ => {
                return Err(Error::parse(
                    file,
                    l,
                    format!("unexpected `{}` in a bone", quote(&w.join(" "))),
                ))
            }
        }
        Ok(())
    }

    fn finish(&mut self, file: &str, start: usize, scale: f64) -> Result<AsfBone> {
        let missing = |what: &str| Error::parse(file, start, format!("bone without `{what}`"));
        let name = self.name.take().ok_or_else(|| missing("name"))?;
        let direction = self.direction.ok_or_else(|| missing("direction"))?;
        let length = self.length.ok_or_else(|| missing("length"))?;
        let (axis_angles, axis_order) = self.axis.take().ok_or_else(|| missing("axis"))?;
        if self.limits != 0 && self.limits != self.dof.len() {
            return Err(Error::parse(
                file,
                start,
                format!(
                    "bone `{}` has {} limits for {} dof",
                    quote(&name),
                    self.limits,
                    self.dof.len()
                ),
            ));
        }
        Ok(AsfBone {
            name,
            vector: direction * length * scale,
            axis: super::compose(&axis_order, axis_angles.to_array()),
            dof: std::mem::take(&mut self.dof),
            parent: None,
            children: Vec::new(),
            line: start,
        })
    }
}

/// `(lo hi)` as one or more words; infinite bounds are allowed here (`inf`).
fn limit_pair(words: &[&str], file: &str, line: usize) -> Result<usize> {
    let joined = words.join(" ");
    let inner = joined.trim().strip_prefix('(').and_then(|s| s.strip_suffix(')'));
    let parts: Vec<&str> = inner.map(|s| s.split_whitespace().collect()).unwrap_or_default();
    if parts.len() != 2 || parts.iter().any(|p| p.parse::<f64>().map_or(true, |v| v.is_nan())) {
        return Err(Error::parse(
            file,
            line,
            format!("expected a limit `(min max)`, got `{}`", quote(&joined)),
        ));
    }
    Ok(1)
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
