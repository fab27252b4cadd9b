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

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::preset::text::line_col;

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

/// A section (`[image]`, `[buffer_a]`): keys with where their values are written (toml
/// cannot give a dotted key's own span).
type Section = BTreeMap<String, toml::Spanned<ChannelToml>>;
/// The whole file (toml gives no span for a table made by dotted keys; see
/// [`section_line`]).
type Settings = BTreeMap<String, Section>;

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ChannelToml {
    buffer: Option<String>,
    texture: Option<PathBuf>,
    keyboard: Option<bool>,
    filter: Option<String>,
    wrap: Option<String>,
    vflip: Option<bool>,
    cubemap: Option<toml::Value>,
    video: Option<toml::Value>,
    music: Option<toml::Value>,
    webcam: Option<toml::Value>,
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
        let folder = |what: String| ProjectError::Folder {
            dir: dir.to_path_buf(),
            what,
        };
        let dir = dir.canonicalize().map_err(|e| {
            folder(format!(
                "not a project folder ({e}); give a folder holding image.glsl"
            ))
        })?;
        let image = dir.join("image.glsl");
        if !image.is_file() {
            return Err(ProjectError::Folder {
                dir,
                what: "no image.glsl; a project needs image.glsl (mainImage), optionally common.glsl and buffer_a.glsl … buffer_d.glsl".into(),
            });
        }
        let settings_file = dir.join(SETTINGS);
        let text = settings.unwrap_or("");
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let syntax = |e: toml::de::Error| ProjectError::Syntax {
            file: settings_file.clone(),
            line: e.span().map_or(1, |s| line_of_offset(text, s.start)),
            message: e.message().trim().to_string(),
        };
        // Section names first, so a key at the top level is told where it belongs.
        let names: BTreeMap<String, serde::de::IgnoredAny> =
            toml::from_str(text).map_err(syntax)?;
        for section in names.keys() {
            if section != "image" && !BUFFERS.contains(&section.as_str()) {
                return Err(ProjectError::Channel {
                    file: settings_file.clone(),
                    line: section_line(text, section),
                    pass: section.clone(),
                    channel: String::new(),
                    message: "unknown pass; use [image] or [buffer_a] … [buffer_d] (a channel key belongs under one of them)".into(),
                });
            }
        }
        let table: Settings = toml::from_str(text).map_err(syntax)?;
        let table: BTreeMap<String, (usize, &Section)> = table
            .iter()
            .map(|(k, v)| (k.clone(), (section_line(text, k), v)))
            .collect();
        let present: Vec<bool> = BUFFERS
            .iter()
            .map(|b| dir.join(format!("{b}.glsl")).is_file())
            .collect();
        for (section, (section_line, _)) in &table {
            if let Some(i) = BUFFERS.iter().position(|b| b == section) {
                if !present[i] {
                    return Err(ProjectError::Channel {
                        file: settings_file.clone(),
                        line: *section_line,
                        pass: section.clone(),
                        channel: String::new(),
                        message: format!(
                            "{section}.glsl does not exist; create it or remove the section"
                        ),
                    });
                }
            }
        }
        let mut passes = Vec::new();
        for (i, name) in BUFFERS.iter().enumerate().filter(|(i, _)| present[*i]) {
            passes.push(PassSpec {
                buffer: Some(i),
                file: dir.join(format!("{name}.glsl")),
                channels: channels(
                    &dir,
                    &settings_file,
                    text,
                    name,
                    table.get(*name).map(|t| t.1),
                    &present,
                )?,
            });
        }
        passes.push(PassSpec {
            buffer: None,
            file: image,
            channels: channels(
                &dir,
                &settings_file,
                text,
                "image",
                table.get("image").map(|t| t.1),
                &present,
            )?,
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

fn channels(
    dir: &Path,
    settings: &Path,
    text: &str,
    pass: &str,
    table: Option<&Section>,
    present: &[bool],
) -> Result<[Option<Channel>; 4], ProjectError> {
    let mut out: [Option<Channel>; 4] = Default::default();
    let Some(table) = table else {
        return Ok(out);
    };
    for (key, c) in table {
        let line = line_of_offset(text, c.span().start);
        let err = |message: String| ProjectError::Channel {
            file: settings.to_path_buf(),
            line,
            pass: pass.to_string(),
            channel: key.clone(),
            message,
        };
        let slot = key
            .strip_prefix("iChannel")
            .and_then(|n| n.parse::<usize>().ok())
            .filter(|n| *n < 4)
            .ok_or_else(|| err("unknown key; use iChannel0 … iChannel3".into()))?;
        out[slot] = Some(channel(dir, c.get_ref(), present).map_err(|Problem(m)| err(m))?);
    }
    Ok(out)
}

/// What is wrong with one channel's value, and what to do (the message of a
/// [`ProjectError::Channel`] at its key's line).
struct Problem(String);

impl From<String> for Problem {
    fn from(s: String) -> Self {
        Self(s)
    }
}

impl From<&str> for Problem {
    fn from(s: &str) -> Self {
        Self(s.to_string())
    }
}

/// One `iChannelN = { … }` value as a channel.
fn channel(dir: &Path, c: &ChannelToml, present: &[bool]) -> Result<Channel, Problem> {
    let unsupported = [
        ("cubemap", c.cubemap.is_some()),
        ("video", c.video.is_some()),
        ("music", c.music.is_some()),
        ("webcam", c.webcam.is_some()),
    ];
    if let Some((kind, _)) = unsupported.iter().find(|(_, on)| *on) {
        return Err(format!(
            "{kind} inputs are not supported; use a buffer, a texture (PNG/JPEG) or the keyboard"
        )
        .into());
    }
    let (filter, wrap) = sampling(c)?;
    let kinds = [
        c.buffer.is_some(),
        c.texture.is_some(),
        c.keyboard == Some(true),
    ];
    if kinds.iter().filter(|k| **k).count() != 1 {
        return Err(
            "give exactly one of buffer = \"a\", texture = \"file.png\" or keyboard = true".into(),
        );
    }
    if let Some(b) = &c.buffer {
        let index = buffer_index(b)
            .ok_or_else(|| {
                format!("buffer `{b}`: use a, b, c or d (the image pass cannot be read)")
            })
            .map_err(Problem)?;
        if !present[index] {
            return Err(format!(
                "buffer `{b}` has no {}.glsl; create it or bind another input",
                BUFFERS[index]
            )
            .into());
        }
        return Ok(Channel::Buffer {
            index,
            filter,
            wrap,
        });
    }
    if let Some(t) = &c.texture {
        let real = dir.join(t).canonicalize().map_err(|e| {
            Problem(format!(
                "texture {}: {e}; fix the path (relative to the project)",
                t.display()
            ))
        })?;
        if !real.starts_with(dir) {
            return Err(format!(
                "texture {} lies outside the project folder; copy it in",
                t.display()
            )
            .into());
        }
        return Ok(Channel::Texture {
            file: real,
            filter,
            wrap,
            vflip: c.vflip.unwrap_or(true),
        });
    }
    Ok(Channel::Keyboard)
}

/// A channel's filter and wrap (linear and clamp when not given).
fn sampling(c: &ChannelToml) -> Result<(Filter, Wrap), Problem> {
    let filter = match c.filter.as_deref() {
        None | Some("linear") => Filter::Linear,
        Some("nearest") => Filter::Nearest,
        Some("mipmap") => Filter::Mipmap,
        Some(other) => {
            return Err(format!("filter `{other}`: use nearest, linear or mipmap").into())
        }
    };
    let wrap = match c.wrap.as_deref() {
        None | Some("clamp") => Wrap::Clamp,
        Some("repeat") => Wrap::Repeat,
        Some(other) => return Err(format!("wrap `{other}`: use clamp or repeat").into()),
    };
    Ok((filter, wrap))
}

/// 1-based line of byte `offset` in `text`.
fn line_of_offset(text: &str, offset: usize) -> usize {
    line_col(text, offset).0
}

/// 1-based line where `section` is first written: `[ image ]`, `image = {…}`,
/// `image.iChannel0 = …`, quoted or not; 1 when not found.
fn section_line(text: &str, section: &str) -> usize {
    let bare = |l: &str| l.trim().trim_matches(['"', '\'']).trim().to_string();
    text.lines()
        .position(|l| {
            let l = l.trim_start();
            if let Some(h) = l.strip_prefix('[').and_then(|h| h.split(']').next()) {
                return bare(h) == section;
            }
            let key = l.split(['=', '.']).next().unwrap_or("");
            bare(key) == section && l.len() > key.len()
        })
        .map_or(1, |i| i + 1)
}

#[cfg(test)]
#[path = "project_tests.rs"]
mod tests;
