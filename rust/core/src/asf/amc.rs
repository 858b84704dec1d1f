//! The AMC motion reader: `:FULLY-SPECIFIED`, `:DEGREES`/`:RADIANS`, then numbered frames with
//! one line per bone holding as many values as the ASF gives that bone degrees of freedom.

use super::Asf;
use crate::bounds;
use crate::error::{quote, Error, Result};
use crate::words;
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
///
/// # Errors
/// `Error::Parse` naming the file and line of the first problem: an unknown or late keyword,
/// a frame number out of sequence, an unknown or repeated bone, a wrong count of values, a
/// value that is not a finite number or is outside its plausible bound (`bounds`), a frame
/// missing root or a bone, or no frames at all.
pub fn parse_amc(text: &str, file: &str, asf: &Asf) -> Result<Amc> {
    let mut reader = Reader {
        asf,
        file,
        bone_index: asf.bones.iter().enumerate().map(|(i, b)| (b.name.as_str(), i)).collect(),
        degrees: asf.degrees,
        frames: Vec::new(),
        seen: Vec::new(),
        root_seen: false,
    };
    let mut last_line = 0;
    for (i, raw) in words::strip_bom(text).lines().enumerate() {
        let l = i + 1;
        last_line = l;
        let words: Vec<&str> = raw.split('#').next().unwrap_or("").split_whitespace().collect();
        let Some(&first) = words.first() else {
            continue;
        };
        if let Some(keyword) = first.strip_prefix(':') {
            reader.keyword(l, first, keyword)?;
        } else if words.len() == 1 && first.bytes().all(|b| b.is_ascii_digit()) {
            reader.start_frame(l, first)?;
        } else {
            reader.values(l, first, &words[1..])?;
        }
    }
    reader.finish(last_line)
}

/// The reader's state between lines: the frames so far and which lines the last one has had.
struct Reader<'a> {
    asf: &'a Asf,
    file: &'a str,
    /// Bone names to their index: one hash lookup a line, not a scan of the skeleton.
    bone_index: HashMap<&'a str, usize>,
    degrees: bool,
    frames: Vec<AmcFrame>,
    /// Per ASF bone, whether the current frame has given its line.
    seen: Vec<bool>,
    root_seen: bool,
}

impl Reader<'_> {
    /// A `:KEYWORD` line, allowed only before the first frame.
    fn keyword(&mut self, l: usize, first: &str, keyword: &str) -> Result<()> {
        if !self.frames.is_empty() {
            return Err(Error::parse(
                self.file,
                l,
                format!("`{}` after the first frame", quote(first)),
            ));
        }
        match keyword.to_ascii_uppercase().as_str() {
            "FULLY-SPECIFIED" => {}
            "DEGREES" => self.degrees = true,
            "RADIANS" => self.degrees = false,
            _ => {
                return Err(Error::parse(
                    self.file,
                    l,
                    format!("unknown AMC keyword `{}`", quote(first)),
                ))
            }
        }
        Ok(())
    }

    /// A frame number line: closes the previous frame (which must be complete) and opens the next.
    fn start_frame(&mut self, l: usize, first: &str) -> Result<()> {
        let (asf, file) = (self.asf, self.file);
        if let Some(prev) = self.frames.last() {
            check_complete(prev, &self.seen, self.root_seen, asf, file)?;
        }
        let number = words::count(file, l, first, "frame number")?;
        if let Some(prev) = self.frames.last() {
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
        self.frames.push(AmcFrame {
            number,
            line: l,
            root: Vec::new(),
            bones: vec![Vec::new(); asf.bones.len()],
        });
        self.seen = vec![false; asf.bones.len()];
        self.root_seen = false;
        Ok(())
    }

    /// A `root` or bone line of the current frame: its values in the ASF's channel order.
    fn values(&mut self, l: usize, first: &str, values: &[&str]) -> Result<()> {
        let (asf, file, degrees) = (self.asf, self.file, self.degrees);
        let Some(frame) = self.frames.last_mut() else {
            return Err(Error::parse(
                file,
                l,
                format!("expected a frame number, got `{}`", quote(first)),
            ));
        };
        let shown = quote(first);
        let (channels, slot) = if first == "root" {
            if std::mem::replace(&mut self.root_seen, true) {
                return Err(Error::parse(
                    file,
                    l,
                    format!("root given twice in frame {}", frame.number),
                ));
            }
            (&asf.root.order, &mut frame.root)
        } else {
            let b = *self.bone_index.get(first).ok_or_else(|| {
                Error::parse(file, l, format!("bone `{shown}` is not in the skeleton {}", asf.file))
            })?;
            if std::mem::replace(&mut self.seen[b], true) {
                return Err(Error::parse(
                    file,
                    l,
                    format!("bone `{shown}` given twice in frame {}", frame.number),
                ));
            }
            (&asf.bones[b].dof, &mut frame.bones[b])
        };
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
        Ok(())
    }

    /// The end of the file: the last frame must be complete, and there must be one.
    fn finish(self, last_line: usize) -> Result<Amc> {
        match self.frames.last() {
            None => Err(Error::parse(
                self.file,
                last_line.max(1),
                "no frames: expected a frame number line",
            )),
            Some(prev) => {
                check_complete(prev, &self.seen, self.root_seen, self.asf, self.file)?;
                Ok(Amc { file: self.file.to_string(), frames: self.frames })
            }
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
