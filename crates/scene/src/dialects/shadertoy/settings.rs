//! `shadertoy.toml`, read: its sections (one per pass) and each `iChannelN = { … }` as a
//! [`Channel`], every error at the line of its key.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::channels::cubemap::CubeSource;
use crate::channels::video::VideoSource;
use crate::channels::volume::VolumeSource;
use crate::channels::{buffer_index, Channel, Filter, Wrap, BUFFERS, CUBE_A, PASSES};
use crate::error::ProjectError;
use crate::preset::text::line_col;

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
    stand_in_for: Option<String>,
    keyboard: Option<bool>,
    /// `mic = true`: the sound in.
    #[serde(default)]
    mic: Option<bool>,
    volume: Option<String>,
    missing: Option<String>,
    filter: Option<String>,
    wrap: Option<String>,
    vflip: Option<bool>,
    cubemap: Option<toml::Value>,
    video: Option<toml::Value>,
    music: Option<toml::Value>,
    webcam: Option<toml::Value>,
}

/// The settings file, parsed and checked against the passes that exist.
pub(super) struct SettingsFile<'a> {
    file: PathBuf,
    text: &'a str,
    table: Settings,
}

impl<'a> SettingsFile<'a> {
    /// Parse `text` (the file at `file`; empty when there is none). `present[i]`: buffer i's
    /// file exists.
    pub(super) fn parse(
        file: PathBuf,
        text: &'a str,
        present: &[bool],
    ) -> Result<Self, ProjectError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let syntax = |e: toml::de::Error| ProjectError::Syntax {
            file: file.clone(),
            line: e.span().map_or(1, |s| line_of_offset(text, s.start)),
            message: e.message().trim().to_string(),
        };
        let section_error = |section: &str, message: String| ProjectError::Channel {
            file: file.clone(),
            line: section_line(text, section),
            pass: section.to_string(),
            channel: String::new(),
            message,
        };
        // Section names first, so a key at the top level is told where it belongs.
        let names: BTreeMap<String, serde::de::IgnoredAny> =
            toml::from_str(text).map_err(syntax)?;
        for section in names.keys() {
            if section != "image" && !PASSES.contains(&section.as_str()) {
                return Err(section_error(section, "unknown pass; use [image], [buffer_a] … [buffer_d] or [cube_a] (a channel key belongs under one of them)".into()));
            }
        }
        let table: Settings = toml::from_str(text).map_err(syntax)?;
        for section in table.keys() {
            if let Some(i) = PASSES.iter().position(|b| b == section) {
                if !present[i] {
                    return Err(section_error(
                        section,
                        format!("{section}.glsl does not exist; create it or remove the section"),
                    ));
                }
            }
        }
        Ok(Self { file, text, table })
    }

    /// The channels of `pass` (`image`, `buffer_a`, …); none bound when it has no section.
    pub(super) fn channels(
        &self,
        dir: &Path,
        pass: &str,
        present: &[bool],
    ) -> Result<[Option<Channel>; 4], ProjectError> {
        channels(
            dir,
            &self.file,
            self.text,
            pass,
            self.table.get(pass),
            present,
        )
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
    let unsupported = [("webcam", c.webcam.is_some())];
    if let Some((kind, _)) = unsupported.iter().find(|(_, on)| *on) {
        return Err(format!(
            "{kind} inputs are not supported offline; bind a video file instead (video = \"clip.mp4\") or video = \"pattern\""
        )
        .into());
    }
    let (filter, wrap) = sampling(c)?;
    let kinds = [
        c.buffer.is_some(),
        c.texture.is_some(),
        c.keyboard == Some(true),
        c.mic == Some(true),
        c.volume.is_some(),
        c.cubemap.is_some(),
        c.music.is_some(),
        c.video.is_some(),
        c.missing.is_some(),
    ];
    if kinds.iter().filter(|k| **k).count() != 1 {
        return Err(
            "give exactly one of buffer = \"a\", texture = \"file.png\", keyboard = true, mic = true, volume = \"noise_rgba\" (or \"noise_gray\", or \"file.bin\"), cubemap = \"sky\" (or one image, or six face images), music = \"song.wav\", video = \"clip.mp4\" (or \"pattern\") or missing = \"what it was\"".into(),
        );
    }
    if let Some(v) = &c.video {
        let Some(name) = v.as_str() else {
            return Err(format!(
                "video {v}: give a file, video = \"clip.mp4\", or video = \"pattern\""
            )
            .into());
        };
        let source = if name == "pattern" {
            VideoSource::Pattern
        } else {
            VideoSource::File(project_file(
                dir,
                name,
                "video",
                "fix the path (relative to the project) or use video = \"pattern\"",
            )?)
        };
        return Ok(Channel::Video {
            source,
            filter,
            wrap,
            vflip: c.vflip.unwrap_or(true),
            stand_in_for: c.stand_in_for.clone().filter(|s| !s.trim().is_empty()),
        });
    }
    if c.mic == Some(true) {
        return Ok(Channel::Mic);
    }
    if let Some(m) = &c.music {
        let Some(name) = m.as_str() else {
            return Err(format!(
                "music {m}: give a music file (WAV, MP3, OGG, FLAC), music = \"song.wav\""
            )
            .into());
        };
        return Ok(Channel::Music {
            file: project_file(dir, name, "music", FIX_PATH)?,
            stand_in_for: c.stand_in_for.clone().filter(|s| !s.trim().is_empty()),
        });
    }
    if let Some(v) = &c.cubemap {
        let source = cube_source(dir, v)?;
        if source == CubeSource::Pass && !present.get(CUBE_A).copied().unwrap_or(false) {
            return Err(
                "cubemap \"cube_a\" has no cube_a.glsl; create it or bind another input".into(),
            );
        }
        return Ok(Channel::Cubemap {
            source,
            filter,
            stand_in_for: c.stand_in_for.clone().filter(|s| !s.trim().is_empty()),
        });
    }
    if let Some(v) = &c.volume {
        return Ok(Channel::Volume {
            source: volume_source(dir, v)?,
            filter,
            wrap,
        });
    }
    if let Some(was) = &c.missing {
        return Ok(Channel::Empty { was: was.clone() });
    }
    if let Some(b) = &c.buffer {
        let index = buffer_index(b)
            .ok_or_else(|| {
                if b.eq_ignore_ascii_case("cube_a") || b.eq_ignore_ascii_case("cube a") {
                    "Cube A is read as a cubemap: write cubemap = \"cube_a\" (a samplerCube), not buffer = \"cube_a\"".to_string()
                } else {
                    format!("buffer `{b}`: use a, b, c or d (the image pass cannot be read)")
                }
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
        return Ok(Channel::Texture {
            file: project_file(dir, &t.to_string_lossy(), "texture", FIX_PATH)?,
            filter,
            wrap,
            vflip: c.vflip.unwrap_or(true),
            stand_in_for: c.stand_in_for.clone().filter(|s| !s.trim().is_empty()),
        });
    }
    Ok(Channel::Keyboard)
}

/// `volume = "…"`: Shadertoy's noise volumes by name, else a `.bin` file in the project.
fn volume_source(dir: &Path, v: &str) -> Result<VolumeSource, Problem> {
    match v {
        "noise_gray" => return Ok(VolumeSource::GrayNoise),
        "noise_rgba" => return Ok(VolumeSource::RgbaNoise),
        _ => {}
    }
    let fix = "use noise_gray, noise_rgba or a .bin file (relative to the project)";
    project_file(dir, v, "volume", fix).map(VolumeSource::File)
}

/// `cubemap = "sky"`, `"cube_a"`, one image (a panorama or a cross) or six face images in
/// GL's order (+x, -x, +y, -y, +z, -z).
fn cube_source(dir: &Path, v: &toml::Value) -> Result<CubeSource, Problem> {
    const USE: &str = "use cubemap = \"sky\", \"cube_a\" (the Cube A pass), one image \"env.png\" (a 2:1 panorama or a 4:3 / 3:4 cross) or six face images [\"px.png\", \"nx.png\", \"py.png\", \"ny.png\", \"pz.png\", \"nz.png\"] (+x, -x, +y, -y, +z, -z)";
    match v.as_str() {
        Some("sky") => return Ok(CubeSource::Sky),
        Some("cube_a") => return Ok(CubeSource::Pass),
        Some(name) if Path::new(name).extension().is_some() => {
            return project_file(dir, name, "cubemap image", FIX_PATH).map(CubeSource::Image)
        }
        _ => {}
    }
    let Some(list) = v.as_array() else {
        return Err(format!("cubemap {v}: {USE}").into());
    };
    let names: Vec<&str> = list.iter().filter_map(toml::Value::as_str).collect();
    if names.len() != 6 || list.len() != 6 {
        return Err(format!("cubemap: {} faces given; {USE}", list.len()).into());
    }
    let mut faces: [PathBuf; 6] = Default::default();
    for (face, name) in faces.iter_mut().zip(names) {
        *face = project_file(dir, name, "cubemap face", FIX_PATH)?;
    }
    Ok(CubeSource::Faces(Box::new(faces)))
}

/// The fix for a path that does not resolve.
const FIX_PATH: &str = "fix the path (relative to the project)";

/// `name` inside the project folder `dir`, resolved; `what` names it in the errors and
/// `fix` says what to do when it does not resolve.
fn project_file(dir: &Path, name: &str, what: &str, fix: &str) -> Result<PathBuf, Problem> {
    let real = dir
        .join(name)
        .canonicalize()
        .map_err(|e| Problem(format!("{what} {name}: {e}; {fix}")))?;
    if !real.starts_with(dir) {
        return Err(format!("{what} {name} lies outside the project folder; copy it in").into());
    }
    Ok(real)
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
