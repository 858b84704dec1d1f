//! Finding the trials in a data folder, their labels, and which trial counts once across formats.
//!
//! Layout (the CMU copy in ../shared/data/cmu): `*.bvh` labelled by `INDEX.tsv`, and
//! `asfamc/NN_MM.amc` labelled by `asfamc/INDEX.tsv` with one `asfamc/NN.asf` per subject.
//! Both index files are tab-separated with a header naming at least `file`, `subject`,
//! `trial` and `label` (`walk` or `run`). A trial in both formats is taken from the BVH.

use crate::error::quote;
use crate::motion::SourceMotion;
use crate::{asf, bounds, bvh, Error, Result};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Label {
    Walk,
    Run,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Bvh,
    AsfAmc,
}

/// One motion-capture trial found in the data folder.
#[derive(Debug, Clone, PartialEq)]
pub struct Trial {
    /// File name, e.g. `07_01.bvh` or `35_01.amc`.
    pub source: String,
    /// CMU subject number as written, e.g. `07`.
    pub subject: String,
    /// Trial number within the subject, e.g. `01`.
    pub trial: String,
    pub label: Label,
    pub format: Format,
    /// The motion file.
    pub path: PathBuf,
    /// The subject's ASF skeleton (ASF/AMC trials only).
    pub skeleton: Option<PathBuf>,
}

impl Trial {
    /// Reads the trial's motion (a BVH's converter T-pose already dropped).
    ///
    /// # Errors
    /// `Error::Io` when a file cannot be read, `Error::Parse` when it is malformed, and
    /// `Error::Data` for an AMC trial without its ASF skeleton.
    pub fn load(&self) -> Result<SourceMotion> {
        let text = read_text(&self.path, &self.source)?;
        match (&self.format, &self.skeleton) {
            (Format::Bvh, _) => bvh::read_cmu(&text, &self.source),
            (Format::AsfAmc, Some(asf_path)) => {
                let asf_file = file_name(asf_path);
                let asf_text = read_text(asf_path, &asf_file)?;
                asf::read(&asf_text, &asf_file, &text, &self.source)
            }
            (Format::AsfAmc, None) => Err(Error::Data(format!("{}: no ASF skeleton", self.source))),
        }
    }
}

/// Every trial under `dir`, each once, sorted by subject then trial. A folder without either
/// index is an error; a missing `asfamc/` is not.
///
/// # Errors
/// `Error::Io` when `dir` or an index cannot be read, `Error::Parse` naming the index
/// file and line of a malformed row.
pub fn list(dir: &Path) -> Result<Vec<Trial>> {
    let main_index = dir.join("INDEX.tsv");
    let amc_dir = dir.join("asfamc");
    let amc_index = amc_dir.join("INDEX.tsv");
    if !main_index.is_file() && !amc_index.is_file() {
        return Err(Error::Io {
            path: dir.display().to_string(),
            message: "no INDEX.tsv here nor in asfamc/: not a motion data folder".into(),
        });
    }
    let mut trials = Vec::new();
    if main_index.is_file() {
        trials.extend(read_index(&main_index, dir, Format::Bvh)?);
    }
    if amc_index.is_file() {
        for t in read_index(&amc_index, &amc_dir, Format::AsfAmc)? {
            if !trials.iter().any(|b| b.subject == t.subject && b.trial == t.trial) {
                trials.push(t);
            }
        }
    }
    trials.sort_by(|a, b| (&a.subject, &a.trial).cmp(&(&b.subject, &b.trial)));
    Ok(trials)
}

fn read_index(index: &Path, dir: &Path, format: Format) -> Result<Vec<Trial>> {
    let name = index.display().to_string();
    let text = read_text(index, &name)?;
    let mut lines = text.lines().enumerate();
    let header: Vec<&str> = lines.next().map(|(_, l)| l.split('\t').collect()).unwrap_or_default();
    let column = |want: &str| {
        header.iter().position(|h| h.trim() == want).ok_or_else(|| {
            Error::parse(
                &name,
                1,
                format!("header lacks the column `{want}` (has: {})", quote(&header.join(", "))),
            )
        })
    };
    let (c_file, c_subject, c_trial, c_label) =
        (column("file")?, column("subject")?, column("trial")?, column("label")?);
    let mut trials = Vec::new();
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let cells: Vec<&str> = line.split('\t').map(str::trim).collect();
        let cell = |c: usize, what: &str| {
            let v = cells.get(c).copied().filter(|s| !s.is_empty()).ok_or_else(|| {
                Error::parse(&name, i + 1, format!("missing `{what}` (column {})", c + 1))
            })?;
            if !bounds::is_plausible_name(v) {
                return Err(Error::parse(
                    &name,
                    i + 1,
                    format!(
                        "`{what}` `{}` must be 1 to {} printable characters",
                        quote(v),
                        bounds::NAME_CHARS
                    ),
                ));
            }
            Ok(v)
        };
        let file = cell(c_file, "file")?;
        let subject = cell(c_subject, "subject")?.to_string();
        let label = match cell(c_label, "label")? {
            "walk" => Label::Walk,
            "run" => Label::Run,
            other => {
                return Err(Error::parse(
                    &name,
                    i + 1,
                    format!("label must be `walk` or `run` (got `{}`)", quote(other)),
                ))
            }
        };
        let path = dir.join(file);
        if !path.is_file() {
            return Err(Error::parse(
                &name,
                i + 1,
                format!("{} is listed but not in {}", quote(file), dir.display()),
            ));
        }
        let skeleton = match format {
            Format::Bvh => None,
            Format::AsfAmc => {
                let asf = dir.join(format!("{subject}.asf"));
                if !asf.is_file() {
                    return Err(Error::parse(
                        &name,
                        i + 1,
                        format!("{} needs {}.asf, which is missing", quote(file), quote(&subject)),
                    ));
                }
                Some(asf)
            }
        };
        trials.push(Trial {
            source: file.to_string(),
            subject,
            trial: cell(c_trial, "trial")?.to_string(),
            label,
            format,
            path,
            skeleton,
        });
    }
    Ok(trials)
}

/// A file's text; `name` is how parse errors (invalid UTF-8) name it.
fn read_text(path: &Path, name: &str) -> Result<String> {
    let bytes = std::fs::read(path)
        .map_err(|e| Error::Io { path: path.display().to_string(), message: e.to_string() })?;
    crate::words::decode(bytes, name)
}

fn file_name(path: &Path) -> String {
    path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}
