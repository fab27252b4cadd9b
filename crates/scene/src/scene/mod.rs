//! What to render, GL-free: a preset or a bare shader, with the effects, marcher features,
//! extra defines and uniform values in force, and where shaders and presets live.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::camera::Camera;
use crate::preset::Preset;
use marchlab_shader::Assembled;
use marchlab_shader::{UniformSpec, UniformType, UniformValue};

/// Pixels per side of a cone pre-pass tile: `#define CONE_TILE` for the shader, and the
/// pre-pass target's size divisor for the engine.
pub const CONE_TILE: u32 = 8;

pub use crate::error::{ProjectError, SceneError, SetError, SetNote};
pub use crate::project::{find_checkout, LibraryCopy, Project};

use crate::camera_path::CameraPath;
pub use crate::names::{join, Effect, Marcher, Named, View};

/// Where the program comes from.
#[derive(Clone, Debug)]
pub enum Source {
    /// A preset file.
    Preset {
        /// The TOML file.
        file: PathBuf,
        /// Its parsed contents.
        preset: Box<Preset>,
        /// Hash of the bytes those contents were parsed from.
        hash: u64,
    },
    /// A user's fragment program (complete `main` or Shadertoy `mainImage`).
    Shader {
        /// The GLSL file.
        file: PathBuf,
    },
    /// A Shadertoy project folder (image.glsl, buffers, common.glsl, shadertoy.toml).
    Project {
        /// The folder.
        dir: PathBuf,
    },
}

/// The scene as the user has it now: source plus everything that changes the program or
/// the frame.
#[derive(Clone, Debug)]
pub struct SceneConfig {
    /// Preset or shader.
    pub source: Source,
    /// Effects compiled in.
    pub effects: Vec<Effect>,
    /// Marcher features compiled in.
    pub marcher: Vec<Marcher>,
    /// Extra defines (debug view, probes).
    pub defines: Vec<(String, String)>,
    /// Uniform overrides by name (preset values, then `--set`/console/sliders).
    pub values: BTreeMap<String, UniformValue>,
    /// Camera.
    pub camera: Camera,
    /// Scene time.
    pub time: f64,
    /// Debug view.
    pub view: View,
    /// Repetition period for host-side camera re-centring (see [`Preset::period`]).
    pub period: Option<f64>,
    /// The preset's camera path (`[[camera.keys]]`), when it has one.
    pub path: Option<CameraPath>,
    /// Whether the camera follows `path` at `time` (headless renders do; the window while
    /// playing along it).
    pub follow_path: bool,
    /// Texts an editor holds unsaved (the language server), read in place of those files.
    pub unsaved: marchlab_shader::Unsaved,
    /// A `--shader` file's dialect as `--dialect` gives it (None: recognised from the source).
    pub dialect: Option<marchlab_shader::dialects::Dialect>,
    /// `--image NAME=FILE`: samplers bound by name (an ISF image input, a preset's texture).
    pub images: Vec<(String, PathBuf)>,
}

/// An assembled scene, ready to compile.
#[derive(Clone, Debug)]
pub struct Assembly {
    /// The source and its map.
    pub assembled: Assembled,
    /// Entry file.
    pub entry: PathBuf,
    /// Annotated uniforms.
    pub specs: Vec<UniformSpec>,
    /// Sampler → texture file.
    pub textures: Vec<(String, PathBuf)>,
    /// Annotated uniforms that the enabled effects and features compile out.
    pub compiled_out: Vec<String>,
    /// The textures are ISF's: uploaded top row up and clamped at the edges, as its
    /// reference renderer uploads them.
    pub isf_textures: bool,
    /// The textures are glslCanvas's: top row up, linear, repeating only at power-of-two
    /// sizes, each with its `NAMEResolution`.
    pub glslcanvas_textures: bool,
    /// How the date uniform is written (ISF's months from 1, whole seconds).
    pub date_style: crate::channels::date::DateStyle,
    /// ISF's sound inputs (name, a spectrum rather than the waveform, columns).
    pub isf_audio: Vec<(String, bool, usize)>,
    /// ISF's `PASSES` (empty unless the file is ISF; its last pass draws the output).
    pub isf_passes: Vec<marchlab_shader::dialects::isf::Pass>,
    /// What builds but is probably a mistake (a texture for a sampler the shader lacks).
    pub warnings: Vec<String>,
    /// A Shadertoy project's buffer passes, in run order (empty otherwise).
    pub passes: Vec<crate::channels::PassAssembly>,
    /// A Shadertoy project's image-pass channels (or a glslCanvas file's buffers).
    pub image_channels: [Option<crate::channels::Channel>; 4],
    /// The sampler each channel slot binds: empty for Shadertoy's `iChannelN`; a glslCanvas
    /// file's `u_bufferN` / `u_doubleBufferN`.
    pub channel_names: [String; 4],
    /// Buffer slots every program reads as the last frame left them (glslCanvas's
    /// `BUFFER_N`), rather than Shadertoy's "this frame's once drawn".
    pub late_buffers: [bool; 4],
    /// The cone pre-pass program's source (marcher feature `cone_prepass`).
    pub prepass: Option<Assembled>,
    /// The two triangles the home draws its image with, in its vertex order (clip-space x, y
    /// pairs); `None`: marchlab's full-screen triangle.
    pub corners: Option<[f32; 12]>,
}

impl Assembly {
    /// Identity of the programs this assembly compiles to (cache key).
    pub fn program_key(&self) -> u64 {
        let mut key = marchlab_shader::content_hash(self.assembled.source.as_bytes());
        if let Some((vertex, _)) = &self.assembled.vertex {
            key = key.rotate_left(3) ^ marchlab_shader::content_hash(vertex.as_bytes());
        }
        for p in &self.passes {
            key = key.rotate_left(7) ^ marchlab_shader::content_hash(p.assembled.source.as_bytes());
        }
        if let Some(p) = &self.prepass {
            key = key.rotate_left(11) ^ marchlab_shader::content_hash(p.source.as_bytes());
        }
        key
    }

    /// Whether this is a Shadertoy project with buffers or channel inputs.
    pub fn is_multipass(&self) -> bool {
        !self.passes.is_empty()
            || self.image_channels.iter().any(Option::is_some)
            // A VS Code Shader Toy file's `#iKeyboard` reads the project's keyboard.
            || (self.assembled.shadertoy
                && marchlab_shader::glsl_scan::mentions_ident(&self.assembled.source, "iKeyboard"))
    }
}

impl SceneConfig {
    /// From a preset file.
    pub fn from_preset(file: &Path) -> Result<Self, SceneError> {
        Self::from_preset_unsaved(file, &Default::default())
    }

    /// From a preset file, reading the preset and its shaders from the editor's unsaved
    /// texts where it holds them (the language server).
    pub fn from_preset_unsaved(
        file: &Path,
        unsaved: &marchlab_shader::Unsaved,
    ) -> Result<Self, SceneError> {
        let (preset, hash) = Preset::load_unsaved(file, unsaved)?;
        Ok(Self {
            effects: preset.effects.clone(),
            marcher: preset.marcher.clone(),
            defines: Vec::new(),
            values: preset.uniforms.clone(),
            camera: Camera::from(&preset.camera),
            time: preset.time,
            view: preset.view.unwrap_or_default(),
            period: preset.period,
            path: preset.camera_path(),
            follow_path: true,
            dialect: None,
            images: Vec::new(),
            unsaved: unsaved.clone(),
            source: Source::Preset {
                file: file.to_path_buf(),
                preset: Box::new(preset),
                hash,
            },
        })
    }

    /// From a Shadertoy project folder.
    pub fn from_project(dir: &Path) -> Self {
        Self {
            source: Source::Project {
                dir: dir.to_path_buf(),
            },
            ..Self::from_shader(dir)
        }
    }

    /// From a bare shader file.
    pub fn from_shader(file: &Path) -> Self {
        Self {
            source: Source::Shader {
                file: file.to_path_buf(),
            },
            effects: Vec::new(),
            marcher: Vec::new(),
            defines: Vec::new(),
            values: BTreeMap::new(),
            camera: Camera::from(&crate::preset::CameraSpec::default()),
            time: 0.0,
            view: View::Color,
            period: None,
            path: None,
            follow_path: true,
            dialect: None,
            images: Vec::new(),
            unsaved: Default::default(),
        }
    }

    /// The camera at `time`: on the path when following one, else [`Self::camera`].
    pub fn camera_now(&self) -> Camera {
        match (&self.path, self.follow_path) {
            (Some(path), true) => {
                let pose = path.at(self.time);
                Camera {
                    position: pose.position,
                    yaw: pose.yaw,
                    pitch: pose.pitch,
                    fov: pose.fov.unwrap_or(self.camera.fov),
                }
            }
            _ => self.camera,
        }
    }

    /// The camera as sent to the GPU: re-centred by whole periods in f64 when the scene
    /// repeats, so float32 sees a camera near the origin however far it flew.
    pub fn render_camera(&self) -> Camera {
        let mut cam = self.camera_now();
        if let Some(p) = self.period {
            cam.position -= (cam.position / p).round() * p;
        }
        cam
    }

    /// The preset, when the source is one.
    pub fn preset(&self) -> Option<(&Path, &Preset)> {
        match &self.source {
            Source::Preset { file, preset, .. } => Some((file, preset)),
            Source::Shader { .. } | Source::Project { .. } => None,
        }
    }

    /// The shader roots this scene assembles with.
    pub fn roots(&self, project: &Project) -> Vec<PathBuf> {
        match &self.source {
            Source::Preset { file, .. } => project.roots_for_preset(file),
            Source::Shader { .. } | Source::Project { .. } => project.shader_roots.clone(),
        }
    }

    /// The defines the marcher features and the debug view set, then the scene's own.
    pub(crate) fn program_defines(&self) -> Vec<(String, String)> {
        let cone = self.marcher.contains(&Marcher::ConePrepass);
        let mut defines: Vec<(String, String)> = self
            .marcher
            .iter()
            .map(|m| (m.define(), "1".into()))
            .chain(cone.then(|| ("CONE_TILE".to_string(), CONE_TILE.to_string())))
            .collect();
        if let Some(mode) = self.view.mode() {
            defines.push(("VIEW_MODE".into(), mode.to_string()));
        }
        defines.extend(self.defines.iter().cloned());
        defines
    }

    /// A warning for each preset texture whose sampler `source` never declares.
    pub(crate) fn unused_textures(
        &self,
        unbound: &[(String, PathBuf)],
        source: &str,
    ) -> Vec<String> {
        let preset = self
            .preset()
            .map(|(f, _)| f.display().to_string())
            .unwrap_or_default();
        unbound
            .iter()
            .filter(|(name, _)| !declares_sampler(source, name))
            .map(|(name, path)| {
                format!(
                    "{preset}: warning: [textures] {name} = {}: the shader declares no `uniform sampler2D {name}`; the texture is unused",
                    path.display()
                )
            })
            .collect()
    }

    /// What a Shadertoy project cannot take: a debug view, effects or marcher features (its
    /// passes are the whole program). `None` for every other scene and a plain project. The
    /// one rule behind `--view`, `--effects`, the console's `effect` and the view menu.
    pub fn project_option_error(&self) -> Option<SceneError> {
        let Source::Project { dir } = &self.source else {
            return None;
        };
        let what = if self.view != View::Color {
            format!("view `{}`: a Shadertoy project shows its image pass; debug views apply to marchlab scenes (use the color view)", self.view)
        } else if !self.effects.is_empty() || !self.marcher.is_empty() {
            format!(
                "effects [{}] / marcher [{}]: a Shadertoy project compiles no marchlab effects or marcher features; edit its passes instead",
                crate::names::join(&self.effects, ", "),
                crate::names::join(&self.marcher, ", ")
            )
        } else {
            return None;
        };
        Some(SceneError::ProjectOption {
            dir: dir.clone(),
            what,
        })
    }

    /// Set a uniform from text (`--set`, console); checked against the specs.
    pub fn set_value(
        &mut self,
        specs: &[UniformSpec],
        name: &str,
        text: &str,
    ) -> Result<SetNote, SetError> {
        let spec = specs
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| SetError::Unknown {
                name: name.to_string(),
                known: specs
                    .iter()
                    .map(|s| s.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            })?;
        let v = UniformValue::parse_as(spec.ty, text).map_err(|cause| SetError::Value {
            name: name.to_string(),
            cause,
        })?;
        let note = match spec.widget {
            marchlab_shader::Widget::Slider { min, max, .. }
                if v.as_f32s()
                    .iter()
                    .any(|x| f64::from(*x) < min || f64::from(*x) > max) =>
            {
                SetNote::OutsideRange { min, max }
            }
            _ => SetNote::Applied,
        };
        self.values.insert(name.to_string(), v);
        Ok(note)
    }
}

/// Whether `source` declares `uniform sampler2D NAME`.
pub(crate) fn declares_sampler(source: &str, name: &str) -> bool {
    source.lines().any(|l| {
        let mut w = l.split_whitespace();
        w.next() == Some("uniform")
            && w.next() == Some("sampler2D")
            && w.next().map(|n| n.trim_end_matches(';')) == Some(name)
    })
}

/// Values in force: each spec's default, overridden where `values` holds a fitting value.
pub fn resolve_values(
    specs: &[UniformSpec],
    values: &BTreeMap<String, UniformValue>,
) -> Vec<(String, UniformType, UniformValue)> {
    specs
        .iter()
        .map(|s| {
            let v = values
                .get(&s.name)
                .filter(|v| v.fits(s.ty))
                .cloned()
                .unwrap_or_else(|| s.default.clone());
            (s.name.clone(), s.ty, v)
        })
        .collect()
}
