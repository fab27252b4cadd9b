//! Presets: one TOML file per scene setup (scene entry, effects, marcher features, camera,
//! uniform values, textures, the thesis figure it reproduces).
//!
//! Parsing is strict (unknown keys are errors) and every error names the preset file, the
//! line and the key. Saving is atomic: a temp file in the same folder, then a rename.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use marchlab_shader::{UniformSpec, UniformValue};

mod files;
pub(crate) mod text;
mod validate;

pub use files::remove_stale_temps;
use files::{preset_folder, relative_path};
use text::key_line;

use crate::camera_path::{CameraKey, CameraPath, Easing};
pub use crate::names::{parse_list, UnknownName};
use crate::names::{Effect, Marcher, View};

/// The camera a preset opens with (`position` may be left out when `[[camera.keys]]` give
/// a path: the camera then opens at the first key).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "CameraText")]
pub struct CameraSpec {
    /// World position.
    pub position: [f64; 3],
    /// Degrees; 0 looks down -Z, positive turns right.
    #[serde(default)]
    pub yaw: f64,
    /// Degrees; positive looks up.
    #[serde(default)]
    pub pitch: f64,
    /// Vertical field of view in degrees.
    #[serde(default = "default_fov")]
    pub fov: f64,
    /// A path through the scene (`[[camera.keys]]`): headless renders follow it.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub keys: Vec<CameraKey>,
    /// How time runs along the path.
    #[serde(default, skip_serializing_if = "is_default_easing")]
    pub easing: Easing,
}

/// `[camera]` as written: the position optional when keys are given.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CameraText {
    position: Option<[f64; 3]>,
    yaw: Option<f64>,
    pitch: Option<f64>,
    #[serde(default = "default_fov")]
    fov: f64,
    #[serde(default)]
    keys: Vec<CameraKey>,
    #[serde(default)]
    easing: Easing,
}

impl TryFrom<CameraText> for CameraSpec {
    type Error = String;

    fn try_from(c: CameraText) -> Result<Self, String> {
        let first = c.keys.first();
        let position = c.position.or(first.map(|k| k.position)).ok_or(
            "missing field `position`: give [camera] position = [x, y, z], or [[camera.keys]] (the camera opens at the first key)",
        )?;
        Ok(Self {
            position,
            yaw: c.yaw.or(first.map(|k| k.yaw)).unwrap_or(0.0),
            pitch: c.pitch.or(first.map(|k| k.pitch)).unwrap_or(0.0),
            fov: c.fov,
            keys: c.keys,
            easing: c.easing,
        })
    }
}

fn is_default_easing(e: &Easing) -> bool {
    *e == Easing::None
}

fn default_fov() -> f64 {
    60.0
}

impl Default for CameraSpec {
    fn default() -> Self {
        Self {
            position: [0.0, 1.0, 5.0],
            yaw: 0.0,
            pitch: 0.0,
            fov: default_fov(),
            keys: Vec::new(),
            easing: Easing::None,
        }
    }
}

/// A preset as written in its TOML file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preset {
    /// Short title.
    pub title: String,
    /// What the scene shows.
    #[serde(default)]
    pub description: String,
    /// The thesis figure or scene it reproduces, e.g. "Obr. 15".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub figure: Option<String>,
    /// Scene entry file, relative to the shader root.
    pub scene: PathBuf,
    /// Effects compiled in.
    #[serde(default)]
    pub effects: Vec<Effect>,
    /// Marcher features compiled in.
    #[serde(default)]
    pub marcher: Vec<Marcher>,
    /// Debug view the preset opens in (`color` when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub view: Option<View>,
    /// Period of a scene repeated infinitely in all directions: the host re-centres the
    /// camera by whole periods (in f64) so far-away cameras keep float32 precision.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period: Option<f64>,
    /// Opening camera.
    #[serde(default)]
    pub camera: CameraSpec,
    /// Scene time in seconds for headless renders.
    #[serde(default)]
    pub time: f64,
    /// Uniform values overriding the shader defaults.
    #[serde(default)]
    pub uniforms: BTreeMap<String, UniformValue>,
    /// Sampler uniform → image file, relative to the preset's folder.
    #[serde(default)]
    pub textures: BTreeMap<String, PathBuf>,
    /// Jittered samples the window refines a still image to (default 16).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<u32>,
    /// OSC address → the uniform it sets (`"/fader/1" = "uBlend"`); every control also
    /// answers to `/NAME`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub osc: BTreeMap<String, String>,
    /// Control → the MIDI source that moves it (`uBlend = "cc 1"`), learnt or written.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub midi: BTreeMap<String, crate::midi_source::Source>,
}

/// Why a preset is unusable.
#[derive(Debug, thiserror::Error)]
pub enum PresetError {
    /// Unreadable file.
    #[error("{}: error: cannot read preset: {source}; check the name (`marchlab presets` lists them)", file.display())]
    Io {
        /// The preset file.
        file: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// TOML syntax, unknown key or wrong type.
    #[error("{}:{line}:{column}: error: {message}", file.display())]
    Syntax {
        /// The preset file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// toml's message (names the key).
        message: String,
    },
    /// A key has a value that parses but makes no sense.
    #[error("{}:{line}: error: `{key}`: {message}", file.display())]
    Invalid {
        /// The preset file.
        file: PathBuf,
        /// Line of the key (0 when unknown).
        line: usize,
        /// Dotted key.
        key: String,
        /// What is wrong and what to do.
        message: String,
    },
    /// Could not write (the old file, if any, is untouched).
    #[error("cannot save the preset: {source}")]
    Save {
        /// The target file.
        file: PathBuf,
        /// The cause (it names the file and what to do).
        source: marchlab_output::OutputError,
    },
}

impl Preset {
    /// The camera path of `[[camera.keys]]` (checked when the preset was parsed).
    pub fn camera_path(&self) -> Option<CameraPath> {
        if self.camera.keys.is_empty() {
            return None;
        }
        CameraPath::new(self.camera.keys.clone(), self.camera.easing).ok()
    }

    /// Parse preset text; `file` is used in errors.
    pub fn parse(text: &str, file: &Path) -> Result<Self, PresetError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let preset: Preset =
            toml::from_str(text).map_err(|e| validate::syntax_error(text, file, &e))?;
        validate::check_values(&preset, text, file)?;
        Ok(preset)
    }

    /// Read and parse a preset file.
    pub fn load(file: &Path) -> Result<Self, PresetError> {
        Self::load_hashed(file).map(|(p, _)| p)
    }

    /// Read and parse a preset file; also the hash of the bytes parsed.
    pub fn load_hashed(file: &Path) -> Result<(Self, u64), PresetError> {
        Self::load_unsaved(file, &Default::default())
    }

    /// Like [`Self::load_hashed`], from the editor's unsaved text when it holds one.
    pub fn load_unsaved(
        file: &Path,
        unsaved: &marchlab_shader::Unsaved,
    ) -> Result<(Self, u64), PresetError> {
        let io = |source| PresetError::Io {
            file: file.to_path_buf(),
            source,
        };
        // Unsaved texts are held by canonical path; errors name the path as given.
        let held = file.canonicalize().unwrap_or_else(|_| file.to_path_buf());
        let bytes = unsaved.read(&held).map_err(io)?;
        let hash = marchlab_shader::content_hash(&bytes);
        let text = String::from_utf8(bytes).map_err(|_| {
            io(std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                "stream did not contain valid UTF-8",
            ))
        })?;
        Ok((Self::parse(&text, file)?, hash))
    }

    /// Check the files it names exist: the scene under one of `roots`, textures next to
    /// the preset. Returns the scene path.
    pub fn resolve_files(&self, file: &Path, roots: &[PathBuf]) -> Result<PathBuf, PresetError> {
        let folder = preset_folder(file);
        let allowed: Vec<PathBuf> = roots
            .iter()
            .chain(std::iter::once(&folder))
            .filter_map(|r| r.canonicalize().ok())
            .collect();
        let inside = |p: &Path| -> Option<PathBuf> {
            let real = p.canonicalize().ok()?;
            allowed.iter().any(|r| real.starts_with(r)).then_some(real)
        };
        let candidates: Vec<PathBuf> = roots
            .iter()
            .chain(std::iter::once(&folder))
            .map(|r| r.join(&self.scene))
            .filter(|p| p.is_file())
            .collect();
        let Some(scene) = candidates.first() else {
            return Err(invalid_in_file(
                file,
                "scene",
                format!(
                    "scene file {} not found in the shader roots ({}) or next to the preset; fix the path",
                    self.scene.display(),
                    roots
                        .iter()
                        .map(|r| r.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        };
        let scene = inside(scene).ok_or_else(|| {
            invalid_in_file(
                file,
                "scene",
                format!(
                    "{} lies outside the shader roots and the preset's folder; a preset may only name files inside them",
                    self.scene.display()
                ),
            )
        })?;
        for (name, tex) in &self.textures {
            let key = format!("textures.{name}");
            let p = self.texture_path(file, tex);
            if !p.is_file() {
                return Err(invalid_in_file(
                    file,
                    &key,
                    format!(
                        "texture {} not found; fix the path (relative to the preset's folder)",
                        p.display()
                    ),
                ));
            }
            if inside(&p).is_none() {
                return Err(invalid_in_file(
                    file,
                    &key,
                    format!(
                        "{} lies outside the shader roots and the preset's folder; a preset may only name files inside them",
                        tex.display()
                    ),
                ));
            }
        }
        Ok(scene)
    }

    /// A texture's path on disk.
    pub fn texture_path(&self, preset_file: &Path, tex: &Path) -> PathBuf {
        preset_folder(preset_file).join(tex)
    }

    /// The same preset for a file saved at `to` instead of `from`: texture paths are
    /// rewritten so they still name the same files.
    pub fn rebased(&self, from: &Path, to: &Path) -> Self {
        let mut out = self.clone();
        let to_dir = std::path::absolute(preset_folder(to)).unwrap_or_else(|_| preset_folder(to));
        for tex in out.textures.values_mut() {
            let abs = self.texture_path(from, tex);
            let abs = abs.canonicalize().unwrap_or(abs);
            let to_dir = to_dir.canonicalize().unwrap_or_else(|_| to_dir.clone());
            *tex = relative_path(&abs, &to_dir).unwrap_or(abs);
        }
        out
    }

    /// Check uniform values against the shader's declarations.
    /// Values for uniforms in `compiled_out` (kept for when their effect is enabled) pass.
    pub fn check_uniforms(
        &self,
        file: &Path,
        specs: &[UniformSpec],
        compiled_out: &[String],
    ) -> Result<(), PresetError> {
        for (name, value) in &self.uniforms {
            if compiled_out.contains(name) {
                continue;
            }
            let invalid =
                |message: String| invalid_in_file(file, &format!("uniforms.{name}"), message);
            let Some(spec) = specs.iter().find(|s| &s.name == name) else {
                let known: Vec<&str> = specs.iter().map(|s| s.name.as_str()).collect();
                return Err(invalid(format!(
                    "the shader declares no annotated uniform `{name}`; known: {}",
                    known.join(", ")
                )));
            };
            if !value.fits(spec.ty) {
                return Err(invalid(format!(
                    "value {value} does not fit `{} {name}`",
                    spec.ty.glsl()
                )));
            }
        }
        Ok(())
    }

    /// Write whole or not at all ([`marchlab_output::write`]: a part file beside it, then a
    /// rename over `file`).
    pub fn save(&self, file: &Path) -> Result<(), PresetError> {
        let err = |source| PresetError::Save {
            file: file.to_path_buf(),
            source,
        };
        let text = toml::to_string_pretty(self).map_err(|e| {
            err(marchlab_output::OutputError::Write {
                path: file.to_path_buf(),
                cause: std::io::Error::other(e),
            })
        })?;
        marchlab_output::write(file, text.as_bytes()).map_err(err)?;
        Ok(())
    }
}

/// An error at dotted `key` of `file`; the file is read only now, to find the key's line
/// (assembling a valid preset reads nothing twice).
fn invalid_in_file(file: &Path, key: &str, message: String) -> PresetError {
    let text = std::fs::read_to_string(file).unwrap_or_default();
    PresetError::Invalid {
        file: file.to_path_buf(),
        line: key_line(&text, key.rsplit('.').next().unwrap_or(key)),
        key: key.to_string(),
        message,
    }
}

#[cfg(test)]
mod tests;
