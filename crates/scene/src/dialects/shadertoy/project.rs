//! A Shadertoy project folder, GL-free: `image.glsl`, optional `common.glsl` (prepended to
//! every pass), optional `buffer_a.glsl` … `buffer_d.glsl`, and an optional
//! `shadertoy.toml` binding each pass's `iChannel0..3`:
//!
//! ```toml
//! [buffer_a]
//! iChannel0 = { buffer = "a" }                  # its own previous frame
//! iChannel1 = { texture = "noise.png", filter = "nearest", wrap = "repeat", vflip = true }
//! [image]
//! iChannel0 = { buffer = "a" }                  # this frame's result (A runs first)
//! iChannel1 = { keyboard = true }               # Shadertoy's 256x3 keyboard texture
//! iChannel2 = { missing = "Buffer C" }           # the JSON's input had no pass: black
//! ```
//!
//! Passes run A, B, C, D, Image; a buffer read by itself or by an earlier pass gives its
//! previous frame, as on Shadertoy.

use std::path::{Path, PathBuf};

use super::settings::SettingsFile;
use crate::channels::{Channel, PASSES};
use crate::error::ProjectError;

/// The project's settings file.
pub const SETTINGS: &str = "shadertoy.toml";
/// One pass: buffer `Some(i)` or the image (`None`), its file and channels.
#[derive(Clone, Debug, PartialEq)]
pub struct PassSpec {
    /// Index in [`PASSES`] (0..3 the buffers, [`CUBE_A`] the cube pass), or `None` for the
    /// image pass.
    pub buffer: Option<usize>,
    /// Its GLSL file.
    pub file: PathBuf,
    /// `iChannel0..3`.
    pub channels: [Option<Channel>; 4],
}

/// A parsed project.
#[derive(Clone, Debug, PartialEq)]
pub struct ProjectSpec {
    /// The folder (canonical).
    pub dir: PathBuf,
    /// `common.glsl`, when present.
    pub common: Option<PathBuf>,
    /// Buffer passes in run order, then the image pass last.
    pub passes: Vec<PassSpec>,
    /// Read from a VS Code Shader Toy file: its directives are compiled in place.
    pub vscode: bool,
    /// Passes marchlab writes itself (path, text), never on disk.
    pub virtual_files: Vec<(PathBuf, String)>,
}

impl ProjectSpec {
    /// Parse the folder; `settings` is the text of `shadertoy.toml` when it exists.
    pub fn parse(dir: &Path, settings: Option<&str>) -> Result<Self, ProjectError> {
        let dir = project_folder(dir)?;
        let present: Vec<bool> = PASSES
            .iter()
            .map(|b| dir.join(format!("{b}.glsl")).is_file())
            .collect();
        let settings = SettingsFile::parse(dir.join(SETTINGS), settings.unwrap_or(""), &present)?;
        let mut passes = Vec::new();
        for (i, name) in PASSES.iter().enumerate().filter(|(i, _)| present[*i]) {
            passes.push(PassSpec {
                buffer: Some(i),
                file: dir.join(format!("{name}.glsl")),
                channels: settings.channels(&dir, name, &present)?,
            });
        }
        passes.push(PassSpec {
            buffer: None,
            file: dir.join("image.glsl"),
            channels: settings.channels(&dir, "image", &present)?,
        });
        let common = Some(dir.join("common.glsl")).filter(|c| c.is_file());
        Ok(Self {
            dir,
            common,
            passes,
            vscode: false,
            virtual_files: Vec::new(),
        })
    }

    /// Every image file the channels read.
    pub fn texture_files(&self) -> Vec<PathBuf> {
        let mut out: Vec<PathBuf> = self
            .passes
            .iter()
            .flat_map(|p| p.channels.iter().flatten())
            .filter_map(|c| match c {
                Channel::Texture { file, .. } => Some(file.clone()),
                _ => None,
            })
            .collect();
        out.sort();
        out.dedup();
        out
    }
}

/// The project's folder, canonical, when it holds `image.glsl`.
fn project_folder(dir: &Path) -> Result<PathBuf, ProjectError> {
    let dir = dir.canonicalize().map_err(|e| ProjectError::Folder {
        dir: dir.to_path_buf(),
        what: format!("not a project folder ({e}); give a folder holding image.glsl"),
    })?;
    if !dir.join("image.glsl").is_file() {
        return Err(ProjectError::Folder {
            dir,
            what: "no image.glsl; a project needs image.glsl (mainImage), optionally common.glsl and buffer_a.glsl … buffer_d.glsl".into(),
        });
    }
    Ok(dir)
}

#[cfg(test)]
#[path = "project_tests.rs"]
mod tests;
