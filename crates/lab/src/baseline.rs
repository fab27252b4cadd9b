//! The frozen shader library behind `bench-compile --baseline`: shipped as
//! `bench/shaders-v0.tar.gz` (out of the way of grep, duplicate finders and newcomers) and
//! unpacked into a temporary folder for the run; a folder is used as it is.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

/// A baseline library on disk for as long as this value lives.
pub struct Baseline {
    root: PathBuf,
    _unpacked: Option<tempfile::TempDir>,
}

impl Baseline {
    /// Open `path`: a `.tar.gz` holding one folder (unpacked), or a folder.
    pub fn open(path: &Path) -> Result<Self> {
        let is_archive = path.to_string_lossy().ends_with(".tar.gz");
        if !is_archive {
            let root = path
                .canonicalize()
                .with_context(|| format!("--baseline {}: no such folder", path.display()))?;
            return Ok(Self {
                root,
                _unpacked: None,
            });
        }
        let file = std::fs::File::open(path)
            .with_context(|| format!("--baseline {}: cannot read the archive", path.display()))?;
        let tmp = tempfile::tempdir().context("--baseline: a temporary folder")?;
        tar::Archive::new(flate2::read::GzDecoder::new(file))
            .unpack(tmp.path())
            .with_context(|| {
                format!(
                    "--baseline {}: not a .tar.gz of a shader folder",
                    path.display()
                )
            })?;
        let mut tops = std::fs::read_dir(tmp.path())?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.is_dir());
        let root = match (tops.next(), tops.next()) {
            (Some(one), None) => one.canonicalize()?,
            _ => anyhow::bail!(
                "--baseline {}: the archive must hold exactly one folder (the library)",
                path.display()
            ),
        };
        Ok(Self {
            root,
            _unpacked: Some(tmp),
        })
    }

    /// The library's root folder (a shader root).
    pub fn root(&self) -> &Path {
        &self.root
    }
}
