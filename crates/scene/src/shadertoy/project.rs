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
//! ```
//!
//! Passes run A, B, C, D, Image; a buffer read by itself or by an earlier pass gives its
//! previous frame, as on Shadertoy.

use std::path::{Path, PathBuf};

use super::settings::SettingsFile;

/// The project's settings file.
pub const SETTINGS: &str = "shadertoy.toml";
/// Buffer pass names in run order.
pub const BUFFERS: [&str; 4] = ["buffer_a", "buffer_b", "buffer_c", "buffer_d"];

/// Texture filtering of a channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Filter {
    /// Nearest texel.
    Nearest,
    /// Bilinear.
    #[default]
    Linear,
    /// Trilinear with mipmaps (images; buffers sample linearly).
    Mipmap,
}

/// Texture wrapping of a channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Wrap {
    /// Clamp to the edge.
    #[default]
    Clamp,
    /// Repeat.
    Repeat,
}

/// What one `iChannelN` reads.
#[derive(Clone, Debug, PartialEq)]
pub enum Channel {
    /// Buffer 0..3 (A..D).
    Buffer {
        /// Which buffer.
        index: usize,
        /// Filtering.
        filter: Filter,
        /// Wrapping.
        wrap: Wrap,
    },
    /// An image file in the project folder.
    Texture {
        /// The file (inside the project).
        file: PathBuf,
        /// Filtering.
        filter: Filter,
        /// Wrapping.
        wrap: Wrap,
        /// Flip rows so the image's top is at v = 1.
        vflip: bool,
    },
    /// Shadertoy's keyboard texture (256x3: down, pressed this frame, toggled).
    Keyboard,
}

/// One pass: buffer `Some(i)` or the image (`None`), its file and channels.
#[derive(Clone, Debug, PartialEq)]
pub struct PassSpec {
    /// Buffer index, or `None` for the image pass.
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
}

/// Why a project folder is unusable; each names the file (and line where there is one).
#[derive(Debug, thiserror::Error)]
pub enum ProjectError {
    /// Not a folder, or no `image.glsl`.
    #[error("{}: error: {what}", dir.display())]
    Folder {
        /// The folder.
        dir: PathBuf,
        /// What is missing and what to do.
        what: String,
    },
    /// `shadertoy.toml` does not parse.
    #[error("{}:{line}: error: {message}", file.display())]
    Syntax {
        /// The settings file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// toml's message.
        message: String,
    },
    /// A pass or channel that cannot be set up.
    #[error("{}:{line}: error: [{pass}] {channel}: {message}", file.display())]
    Channel {
        /// The settings file.
        file: PathBuf,
        /// Line of the key (0 when unknown).
        line: usize,
        /// The section.
        pass: String,
        /// The key.
        channel: String,
        /// What is wrong and what to do.
        message: String,
    },
}

/// Buffer index of a name as Shadertoy and its users write it: `a`, `B`, `buffer_c`,
/// `Buffer D`, `Buf A`, `BufferA`, `Buf-A`.
pub fn buffer_index(name: &str) -> Option<usize> {
    let n: String = name
        .chars()
        .filter(|c| !matches!(c, ' ' | '_' | '-' | '.'))
        .collect::<String>()
        .to_ascii_lowercase();
    let letter = n
        .strip_prefix("buffer")
        .or_else(|| n.strip_prefix("buf"))
        .unwrap_or(&n);
    ["a", "b", "c", "d"].iter().position(|l| *l == letter)
}

impl ProjectSpec {
    /// Parse the folder; `settings` is the text of `shadertoy.toml` when it exists.
    pub fn parse(dir: &Path, settings: Option<&str>) -> Result<Self, ProjectError> {
        let dir = project_folder(dir)?;
        let present: Vec<bool> = BUFFERS
            .iter()
            .map(|b| dir.join(format!("{b}.glsl")).is_file())
            .collect();
        let settings = SettingsFile::parse(dir.join(SETTINGS), settings.unwrap_or(""), &present)?;
        let mut passes = Vec::new();
        for (i, name) in BUFFERS.iter().enumerate().filter(|(i, _)| present[*i]) {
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
