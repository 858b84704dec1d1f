//! The ASF `:bonedata` section: one `begin` ... `end` block per bone (name, direction, length,
//! axis, dof, limits), each bone checked complete and its name unique.

use super::read_asf::{acclaim_channels, axis_order, vec3, Section, Units};
use super::AsfBone;
use crate::bounds;
use crate::bvh::Channel;
use crate::error::{quote, Error, Result};
use glam::DVec3;
use std::collections::HashMap;

/// The bones of `:bonedata` (at most `bounds::MAX_JOINTS`), lengths scaled into CMU units and
/// angles in radians, every value within its plausible bound.
pub(super) fn bonedata(s: &Section, file: &str, units: Units) -> Result<Vec<AsfBone>> {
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
