//! The AMC motion reader: `:FULLY-SPECIFIED`, `:DEGREES`/`:RADIANS`, then numbered frames with
//! one line per bone holding as many values as the ASF gives that bone degrees of freedom.

use super::Asf;
use crate::bounds;
use crate::bvh::text;
use crate::error::{quote, Error, Result};
use std::collections::HashMap;

#[derive(Debug, Clone, PartialEq)]
pub struct AmcFrame {
    /// The frame number written in the file (trimmed files do not start at 1).
    pub number: usize,
    /// Line of the frame number.
    pub line: usize,
    /// Root values in `AsfRoot::order`: translations in ASF units (scaled like the ASF
    /// lengths), rotations in radians.
    pub root: Vec<f64>,
    /// Per ASF bone (`:bonedata` order), its `dof` values in radians.
    pub bones: Vec<Vec<f64>>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Amc {
    pub file: String,
    pub frames: Vec<AmcFrame>,
}

/// Parses an AMC file against its skeleton; every frame must give root and every bone that has
/// degrees of freedom, once each, and frame numbers must count up by one.
pub fn parse_amc(text: &str, file: &str, asf: &Asf) -> Result<Amc> {
    let mut degrees = asf.degrees;
    let mut frames: Vec<AmcFrame> = Vec::new();
    let mut seen: Vec<bool> = Vec::new();
    let mut root_seen = false;
    let mut last_line = 0;
    let bone_index: HashMap<&str, usize> =
        asf.bones.iter().enumerate().map(|(i, b)| (b.name.as_str(), i)).collect();
    for (i, raw) in text::strip_bom(text).lines().enumerate() {
        let l = i + 1;
        last_line = l;
        let words: Vec<&str> = raw.split('#').next().unwrap_or("").split_whitespace().collect();
        let Some(&first) = words.first() else {
            continue;
        };
        if let Some(keyword) = first.strip_prefix(':') {
            if !frames.is_empty() {
                return Err(Error::parse(
                    file,
                    l,
                    format!("`{}` after the first frame", quote(first)),
                ));
            }
            match keyword.to_ascii_uppercase().as_str() {
                "FULLY-SPECIFIED" => {}
                "DEGREES" => degrees = true,
                "RADIANS" => degrees = false,
                _ => {
                    return Err(Error::parse(
                        file,
                        l,
                        format!("unknown AMC keyword `{}`", quote(first)),
                    ))
                }
            }
            continue;
        }
        if words.len() == 1 && first.bytes().all(|b| b.is_ascii_digit()) {
            if let Some(prev) = frames.last() {
                check_complete(prev, &seen, root_seen, asf, file)?;
            }
            let number = text::count(file, l, first, "frame number")?;
            if let Some(prev) = frames.last() {
                if number != prev.number + 1 {
                    return Err(Error::parse(
                        file,
                        l,
                        format!(
                            "frame {number} follows frame {}: expected {}",
                            prev.number,
                            prev.number + 1
                        ),
                    ));
                }
            }
            frames.push(AmcFrame {
                number,
                line: l,
                root: Vec::new(),
                bones: vec![Vec::new(); asf.bones.len()],
            });
            seen = vec![false; asf.bones.len()];
            root_seen = false;
            continue;
        }
        let Some(frame) = frames.last_mut() else {
            return Err(Error::parse(
                file,
                l,
                format!("expected a frame number, got `{}`", quote(first)),
            ));
        };
        let shown = quote(first);
        let (channels, slot) = if first == "root" {
            if std::mem::replace(&mut root_seen, true) {
                return Err(Error::parse(
                    file,
                    l,
                    format!("root given twice in frame {}", frame.number),
                ));
            }
            (&asf.root.order, &mut frame.root)
        } else {
            let b = *bone_index.get(first).ok_or_else(|| {
                Error::parse(file, l, format!("bone `{shown}` is not in the skeleton {}", asf.file))
            })?;
            if std::mem::replace(&mut seen[b], true) {
                return Err(Error::parse(
                    file,
                    l,
                    format!("bone `{shown}` given twice in frame {}", frame.number),
                ));
            }
            (&asf.bones[b].dof, &mut frame.bones[b])
        };
        let values = &words[1..];
        if values.len() != channels.len() {
            return Err(Error::parse(
                file,
                l,
                format!(
                    "`{shown}` has {} values, expected {} (its dof in {})",
                    values.len(),
                    channels.len(),
                    asf.file
                ),
            ));
        }
        for (c, w) in channels.iter().zip(values) {
            let bound = if c.is_rotation() { bounds::angle(degrees) } else { bounds::POSITION };
            let v = bound.read(file, l, w, &format!("`{shown}` {}", c.name()))?;
            slot.push(match (c.is_rotation(), degrees) {
                (true, true) => v.to_radians(),
                (true, false) => v,
                (false, _) => v * asf.length_scale,
            });
        }
    }
    match frames.last() {
        None => {
            Err(Error::parse(file, last_line.max(1), "no frames: expected a frame number line"))
        }
        Some(prev) => {
            check_complete(prev, &seen, root_seen, asf, file)?;
            Ok(Amc { file: file.to_string(), frames })
        }
    }
}

fn check_complete(
    frame: &AmcFrame,
    seen: &[bool],
    root_seen: bool,
    asf: &Asf,
    file: &str,
) -> Result<()> {
    if !root_seen {
        return Err(Error::parse(
            file,
            frame.line,
            format!("frame {} has no `root` line", frame.number),
        ));
    }
    let missing = asf.bones.iter().zip(seen).find(|(b, s)| !**s && !b.dof.is_empty());
    match missing {
        Some((b, _)) => Err(Error::parse(
            file,
            frame.line,
            format!("frame {} has no line for bone `{}`", frame.number, quote(&b.name)),
        )),
        None => Ok(()),
    }
}
