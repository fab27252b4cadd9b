//! What to render, GL-free: a preset or a bare shader, with the effects, marcher features,
//! extra defines and uniform values in force, and where shaders and presets live.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::camera::Camera;
use crate::preset::Preset;
use marchlab_shader::{assemble_traced, AssembleError, AssembleOptions, Assembled, Reads};
use marchlab_shader::{parse_uniforms, UniformSpec, UniformType, UniformValue};

mod canvas_passes;
mod foreign;
mod project;

/// Pixels per side of a cone pre-pass tile: `#define CONE_TILE` for the shader, and the
/// pre-pass target's size divisor for the engine.
pub const CONE_TILE: u32 = 8;

pub use crate::error::{SceneError, SetError, SetNote};
pub use project::{find_checkout, LibraryCopy, Project};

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
    pub dialect: Option<marchlab_shader::dialect::Dialect>,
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
    /// ISF's sound inputs (name, a spectrum rather than the waveform, columns).
    pub isf_audio: Vec<(String, bool, usize)>,
    /// ISF's `PASSES` (empty unless the file is ISF; its last pass draws the output).
    pub isf_passes: Vec<marchlab_shader::isf::Pass>,
    /// What builds but is probably a mistake (a texture for a sampler the shader lacks).
    pub warnings: Vec<String>,
    /// A Shadertoy project's buffer passes, in run order (empty otherwise).
    pub passes: Vec<crate::shadertoy::PassAssembly>,
    /// A Shadertoy project's image-pass channels (or a glslCanvas file's buffers).
    pub image_channels: [Option<crate::shadertoy::Channel>; 4],
    /// The sampler each channel slot binds: empty for Shadertoy's `iChannelN`; a glslCanvas
    /// file's `u_bufferN` / `u_doubleBufferN`.
    pub channel_names: [String; 4],
    /// Buffer slots every program reads as the last frame left them (glslCanvas's
    /// `BUFFER_N`), rather than Shadertoy's "this frame's once drawn".
    pub late_buffers: [bool; 4],
    /// The cone pre-pass program's source (marcher feature `cone_prepass`).
    pub prepass: Option<Assembled>,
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

    /// Assemble and check annotations and preset values (GL-free).
    pub fn assemble(&self, project: &Project) -> Result<Assembly, SceneError> {
        self.assemble_traced(project).0
    }

    /// Like [`Self::assemble`], and also every file it read (the preset's bytes as parsed,
    /// textures, shader files) or looked for in vain, success or not: what a reload watches.
    pub fn assemble_traced(&self, project: &Project) -> (Result<Assembly, SceneError>, Reads) {
        let mut reads = Reads::default();
        if let Source::Preset { file, preset, hash } = &self.source {
            let file = file.canonicalize().unwrap_or_else(|_| file.clone());
            reads
                .files
                .insert(file.clone(), marchlab_shader::Seen::Content(*hash));
            for r in &self.roots(project) {
                let scene = r.join(&preset.scene);
                match scene.canonicalize() {
                    Ok(_) => break,
                    Err(_) => reads.missing(&scene),
                }
            }
            for tex in preset.textures.values() {
                let p = preset.texture_path(&file, tex);
                let p = p.canonicalize().unwrap_or(p);
                reads
                    .files
                    .insert(p.clone(), marchlab_shader::Seen::now(&p));
            }
        }
        let result = self.assemble_into(project, &mut reads);
        (result, reads)
    }

    /// The shader roots this scene assembles with.
    pub fn roots(&self, project: &Project) -> Vec<PathBuf> {
        match &self.source {
            Source::Preset { file, .. } => project.roots_for_preset(file),
            Source::Shader { .. } | Source::Project { .. } => project.shader_roots.clone(),
        }
    }

    fn assemble_into(&self, project: &Project, reads: &mut Reads) -> Result<Assembly, SceneError> {
        if let Source::Project { dir } = &self.source {
            return self.assemble_project(dir, project, reads);
        }
        let (entry, textures) = match &self.source {
            Source::Preset { file, preset, .. } => {
                let entry = preset.resolve_files(file, &self.roots(project))?;
                let tex = preset
                    .textures
                    .iter()
                    .map(|(k, v)| (k.clone(), preset.texture_path(file, v)))
                    .collect();
                (entry, tex)
            }
            Source::Shader { file } | Source::Project { dir: file } => (file.clone(), Vec::new()),
        };
        // `--image NAME=FILE` binds (or rebinds) a sampler by name.
        let mut textures: Vec<(String, PathBuf)> = textures
            .into_iter()
            .filter(|(n, _)| !self.images.iter().any(|(m, _)| m == n))
            .collect();
        textures.extend(self.images.iter().cloned());
        let cone = self.marcher.contains(&Marcher::ConePrepass);
        let defines = self.program_defines();
        // The entry's text, read once for what its home asks (the assembler reads it again,
        // recording what it read for the watcher).
        let text = match self.source {
            Source::Project { .. } => String::new(),
            _ => self
                .unsaved
                .read(&entry)
                .map(|b| String::from_utf8_lossy(&b).into_owned())
                .unwrap_or_default(),
        };
        // A `--shader` file is read for its home; one marchlab does not run is refused here.
        let dialect = match self.source {
            Source::Shader { .. } => Some(foreign::shader_dialect(&entry, &text, self.dialect)?),
            // A preset keeps a foreign file's pictures and settings with it.
            Source::Preset { .. } => foreign::preset_dialect(&text),
            Source::Project { .. } => None,
        };
        if let Some(d) = dialect
            .as_ref()
            .filter(|d| d.dialect == marchlab_shader::dialect::Dialect::VsCodeShaderToy)
        {
            let note = foreign::dialect_note(&entry, d);
            return self.assemble_vscode(&entry, project, reads, note);
        }
        let is_isf = dialect
            .as_ref()
            .is_some_and(|d| d.dialect == marchlab_shader::dialect::Dialect::Isf);
        let is_glslcanvas = dialect
            .as_ref()
            .is_some_and(|d| d.dialect == marchlab_shader::dialect::Dialect::GlslCanvas);
        if is_glslcanvas {
            foreign::glslcanvas_textures(&entry, &text, &mut textures, reads)?;
        }
        let sandbox_backbuffer = dialect
            .as_ref()
            .is_some_and(|d| d.dialect == marchlab_shader::dialect::Dialect::GlslSandbox)
            && foreign::declares_backbuffer(&text);
        let isf = if is_isf {
            let isf = foreign::isf_header(&entry, &text)?;
            foreign::isf_imported(&entry, &isf, &mut textures, reads)?;
            foreign::isf_images_bound(&entry, &isf, &textures)?;
            Some(isf)
        } else {
            None
        };
        // A picture given with `--image` or beside an ISF file is watched as the shader is.
        for (_, p) in &textures {
            let p = p.canonicalize().unwrap_or_else(|_| p.clone());
            reads
                .files
                .insert(p.clone(), marchlab_shader::Seen::now(&p));
        }
        let opts = AssembleOptions {
            roots: self.roots(project),
            effects: self.effects.iter().map(|e| e.name().to_string()).collect(),
            defines,
            shared_defines: crate::codes::shared_defines(),
            channel_samplers: Default::default(),
            prelude: None,
            preamble: isf.as_ref().map(|i| i.preamble.clone()),
            unsaved: self.unsaved.clone(),
            vscode_directives: false,
            version: dialect
                .as_ref()
                .and_then(|d| d.dialect.version())
                .map(str::to_string),
        };
        let (assembled, shader_reads) = assemble_traced(&entry, &opts);
        reads.merge(shader_reads);
        let mut assembled = assembled?;
        if let Some(isf) = &isf {
            assembled.vertex = foreign::isf_vertex(&entry, isf, &self.unsaved, reads);
        }
        let mut canvas = if is_glslcanvas {
            canvas_passes::canvas_passes(&entry, &text, &opts, reads)?.unwrap_or_default()
        } else {
            canvas_passes::CanvasPasses::default()
        };
        let prepass = if cone {
            let mut pre = opts.clone();
            pre.defines.push(("CONE_PREPASS_PASS".into(), "1".into()));
            Some(marchlab_shader::assemble(&entry, &pre)?)
        } else {
            None
        };
        if !marchlab_shader::glsl_scan::defines_fn(&assembled.source, "main") {
            // `mainImag`: ask about the name, rather than suggest a `main()`.
            let text = opts
                .unsaved
                .read(&entry)
                .map(|b| String::from_utf8_lossy(&b).into_owned())
                .unwrap_or_default();
            use crate::shadertoy::entry::{near_miss, EntryKind};
            if let Some(e) = near_miss(&entry, &text, EntryKind::Image) {
                return Err(e.into());
            }
            return Err(AssembleError::NoEntry { file: entry }.into());
        }
        let (specs, diags) = parse_uniforms(&assembled.source, &assembled.source_map);
        let compiled_out = marchlab_shader::compiled_out(&assembled.source, &assembled.source_map);
        if !diags.is_empty() {
            return Err(SceneError::Annotations(diags));
        }
        if let Some((file, preset)) = self.preset() {
            preset.check_uniforms(file, &specs, &compiled_out)?;
        }
        let active = marchlab_shader::preprocess::active_lines(&assembled.source);
        let mut warnings: Vec<String> = dialect
            .iter()
            .filter_map(|d| foreign::dialect_note(&entry, d))
            .collect();
        // A wrapped Shadertoy program's `main` is marchlab's own; a `main` that calls
        // `mainImage` (an exported ISF file's) does not ignore it.
        if !assembled.shadertoy
            && marchlab_shader::glsl_scan::defines_fn(&assembled.source, "mainImage")
            && !calls_main_image(&assembled.source)
        {
            warnings.push(format!(
                "{}: warning: defines both `main` and `mainImage`; marchlab runs `main` and ignores `mainImage` (delete one)",
                marchlab_shader::display_path(&entry)
            ));
        }
        // A sampler the enabled effects compile out (`textures` off) is neither bound nor a
        // mistake; one the shader never declares is.
        let (textures, unbound): (Vec<_>, Vec<_>) = textures
            .into_iter()
            .partition(|(name, _)| declares_sampler(&active, name));
        warnings.extend(self.unused_textures(&unbound, &assembled.source));
        // A video for a glslCanvas or ISF sampler plays through the video channel.
        let textures = if is_glslcanvas || is_isf {
            canvas.bind_videos(&entry, textures)?
        } else {
            textures
        };
        Ok(Assembly {
            assembled,
            entry,
            specs,
            textures,
            compiled_out,
            isf_textures: is_isf,
            glslcanvas_textures: is_glslcanvas,
            isf_audio: isf.as_ref().map(|i| i.audio_inputs()).unwrap_or_default(),
            isf_passes: match isf {
                Some(i) => i.passes,
                None if sandbox_backbuffer => {
                    vec![marchlab_shader::isf_passes::sandbox_backbuffer()]
                }
                None => Vec::new(),
            },
            warnings,
            passes: canvas.passes,
            image_channels: canvas.channels,
            channel_names: canvas.names,
            late_buffers: canvas.late,
            prepass,
        })
    }

    /// The defines the marcher features and the debug view set, then the scene's own.
    fn program_defines(&self) -> Vec<(String, String)> {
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
    fn unused_textures(&self, unbound: &[(String, PathBuf)], source: &str) -> Vec<String> {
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

    fn assemble_project(
        &self,
        dir: &Path,
        project: &Project,
        reads: &mut Reads,
    ) -> Result<Assembly, SceneError> {
        if let Some(e) = self.project_option_error() {
            return Err(e);
        }
        let (spec, assembled, passes) = crate::shadertoy::assemble::assemble_project(
            dir,
            &self.roots(project),
            &self.defines,
            &self.unsaved,
            reads,
        )?;
        // The sound pass is drawn apart, but a save of it is a save of the project: the
        // window builds again, and reads the sound pass afresh as it installs.
        let sound = dir.join(crate::shadertoy::sound::SOUND);
        match sound.canonicalize() {
            Ok(p) => {
                let seen = marchlab_shader::Seen::now(&p);
                reads.files.insert(p, seen);
            }
            Err(_) => reads.missing(&sound),
        }
        Self::project_assembly(&spec, assembled, passes)
    }

    /// A VS Code Shader Toy file `entry` as the project its directives describe.
    fn assemble_vscode(
        &self,
        entry: &Path,
        project: &Project,
        reads: &mut Reads,
        note: Option<String>,
    ) -> Result<Assembly, SceneError> {
        let spec = crate::shadertoy::vscode::project(entry, &self.unsaved)?;
        let (spec, assembled, passes) = crate::shadertoy::assemble::assemble_spec(
            spec,
            &self.roots(project),
            &self.defines,
            &self.unsaved,
            reads,
        )?;
        let mut assembly = Self::project_assembly(&spec, assembled, passes)?;
        assembly.entry = entry.canonicalize().unwrap_or_else(|_| entry.to_path_buf());
        // An #iUniform of a buffer pass is a control too.
        for p in &assembly.passes {
            let (specs, _) = parse_uniforms(&p.assembled.source, &p.assembled.source_map);
            for u in specs {
                if !assembly.specs.iter().any(|s| s.name == u.name) {
                    assembly.specs.push(u);
                }
            }
        }
        assembly.warnings.extend(note);
        Ok(assembly)
    }
    /// What a project's passes assemble to (a folder's or a VS Code Shader Toy file's).
    fn project_assembly(
        spec: &crate::shadertoy::ProjectSpec,
        assembled: Assembled,
        passes: Vec<crate::shadertoy::PassAssembly>,
    ) -> Result<Assembly, SceneError> {
        let (specs, diags) = parse_uniforms(&assembled.source, &assembled.source_map);
        if !diags.is_empty() {
            return Err(SceneError::Annotations(diags));
        }
        let compiled_out = marchlab_shader::compiled_out(&assembled.source, &assembled.source_map);
        let image = spec
            .passes
            .last()
            .map(|p| p.file.clone())
            .unwrap_or_default();
        let image_channels = spec
            .passes
            .last()
            .map(|p| p.channels.clone())
            .unwrap_or_default();
        let warnings = stand_in_warnings(spec);
        Ok(Assembly {
            assembled,
            entry: image,
            specs,
            textures: Vec::new(),
            compiled_out,
            isf_textures: false,
            glslcanvas_textures: false,
            isf_audio: Vec::new(),
            isf_passes: Vec::new(),
            warnings,
            passes,
            image_channels,
            channel_names: Default::default(),
            late_buffers: [false; 4],
            prepass: None,
        })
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
fn declares_sampler(source: &str, name: &str) -> bool {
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

/// A warning per channel that does not read what Shadertoy would: an empty one (`{ missing
/// = … }`, black), a generated stand-in texture, a generated noise volume.
fn stand_in_warnings(spec: &crate::shadertoy::ProjectSpec) -> Vec<String> {
    let settings = spec.dir.join(crate::shadertoy::project::SETTINGS);
    let mut out = Vec::new();
    for pass in &spec.passes {
        let section = pass
            .buffer
            .map_or("image", |i| crate::shadertoy::project::PASSES[i]);
        for (n, c) in pass.channels.iter().enumerate() {
            match c {
                Some(crate::shadertoy::Channel::Empty { was }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} is empty ({was} was not in the imported JSON): it reads black, as on Shadertoy; bind an input to fill it",
                    settings.display()
                )),
                Some(crate::shadertoy::Channel::Texture { file, stand_in_for: Some(media), .. }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} reads {}, a generated stand-in for Shadertoy's {media}: the picture differs from Shadertoy's there; bind the real image to match it",
                    settings.display(),
                    file.file_name().map_or_else(String::new, |f| f.to_string_lossy().into_owned())
                )),
                Some(crate::shadertoy::Channel::Video { stand_in_for: Some(media), .. }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} shows the generated pattern in place of Shadertoy's {media}: the picture differs from Shadertoy's there; bind a video file (video = \"clip.mp4\") to match it",
                    settings.display()
                )),
                Some(crate::shadertoy::Channel::Music { stand_in_for: Some(media), .. }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} plays a generated signal in place of Shadertoy's {media}: the audio texture differs from Shadertoy's; bind a WAV (music = \"song.wav\") to match it",
                    settings.display()
                )),
                Some(crate::shadertoy::Channel::Cubemap { stand_in_for: Some(media), .. }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} reads the generated sky, a stand-in for Shadertoy's cubemap {media}: reflections and lighting differ from Shadertoy's; bind its six faces to match it",
                    settings.display()
                )),
                Some(crate::shadertoy::Channel::Volume { source, .. })
                    if !matches!(source, crate::shadertoy::volume::VolumeSource::File(_)) =>
                {
                    out.push(format!(
                        "{}: warning: [{section}] iChannel{n} reads {source}, generated in place of Shadertoy's file: noise-driven detail differs from Shadertoy's; bind the real .bin (volume = \"file.bin\") to match it",
                        settings.display()
                    ))
                }
                _ => {}
            }
        }
    }
    out
}

/// Whether `source` calls `mainImage` (it names it more often than it defines it).
fn calls_main_image(source: &str) -> bool {
    let named = source
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .filter(|l| marchlab_shader::glsl_scan::replace_ident(l, "mainImage", "") != *l)
        .count();
    named > 1
}
