//! The rendering core every front end shares: compile a [`SceneConfig`] into a program
//! (keeping the last good one on failure), draw frames into a [`Target`], and render whole
//! images (optionally tile by tile) for the headless commands.

use std::sync::Arc;
use std::time::Instant;

use crate::engine::passes::sample_clock;
use marchlab_gpu::cache::ProgramCache;
use marchlab_gpu::{ColorFormat, Readback, Target};
use marchlab_gpu::{FrameInputs, GlInfo, Program, Renderer};
use marchlab_scene::scene::{resolve_values, Assembly, Project, SceneConfig};
use marchlab_shader::{UniformType, UniformValue};

mod error;
mod frame;
pub mod image_file;
pub mod isf_passes;
pub mod multipass;
pub mod passes;
mod raw;
pub mod reuse;
pub mod sound;
mod warning;

pub use error::BuildError;
pub use frame::{build_programs, camera_uniforms};
use frame::{cone_prepass, frame_inputs, paste};
pub use raw::RawUniform;
pub use warning::RenderWarning;

/// A compiled scene.
pub struct Loaded {
    /// The linked program.
    pub program: Program,
    /// What it was built from.
    pub assembly: Assembly,
    /// Sampler name → texture.
    pub textures: Vec<(String, glow::Texture)>,
    /// Assemble + compile + link time.
    pub compile_ms: f64,
    /// Key of its source in the program cache.
    pub key: u64,
    /// A Shadertoy project's buffers and channel inputs.
    pub multipass: Option<crate::engine::multipass::Multipass>,
    /// The cone pre-pass's target (1/8 resolution start distances), made at first draw.
    pub cone: Option<marchlab_gpu::pingpong::PingPong>,
    /// How many times the cone pre-pass was drawn (a later refinement sample reads the
    /// first sample's again when none was drawn since).
    pub cone_draws: u64,
    /// An ISF file's pass targets, when its passes have any.
    pub isf: Option<isf_passes::IsfTargets>,
    /// The uniforms holding its pictures' sizes (ISF's `_NAME_imgSize`, glslCanvas's
    /// `NAMEResolution`) and the sizes.
    pub image_sizes: Vec<(String, [u32; 2])>,
}

/// Programs an engine keeps for reuse (see [`ProgramCache`]).
pub const CACHE_PROGRAMS: usize = 16;

/// The one renderer's state on one GL context.
pub struct Engine {
    /// GL functions.
    pub gl: Arc<glow::Context>,
    /// Driver strings.
    pub info: GlInfo,
    renderer: Renderer,
    loaded: Option<Loaded>,
    cache: ProgramCache,
    warnings: Vec<RenderWarning>,
    reuse: reuse::DepthReuse,
    /// Moving frames' proofs for the next one's rays (`depth_reuse` while moving).
    moving: reuse::MovingReuse,
}

/// One whole image to render headless: see [`Engine::render`].
#[derive(Clone, Copy, Debug)]
pub struct RenderRequest {
    /// Image size in pixels.
    pub size: (u32, u32),
    /// Columns and rows of separate draws (1x1: one draw).
    pub tiles: (u32, u32),
    /// Jittered samples per pixel (1: pixel centres).
    pub samples: u32,
    /// Frame index, time step and mouse of this image.
    pub clock: FrameClock,
}

impl RenderRequest {
    /// `width`x`height`, one draw, one sample, frame 0.
    pub fn new(width: u32, height: u32) -> Self {
        Self {
            size: (width, height),
            tiles: (1, 1),
            samples: 1,
            clock: FrameClock::default(),
        }
    }

    /// Drawn in `tiles` (columns, rows).
    pub fn tiles(self, tiles: (u32, u32)) -> Self {
        Self { tiles, ..self }
    }

    /// With `samples` jittered samples per pixel.
    pub fn samples(self, samples: u32) -> Self {
        Self { samples, ..self }
    }

    /// As frame `clock.frame` of a sequence.
    pub fn clock(self, clock: FrameClock) -> Self {
        Self { clock, ..self }
    }
}

/// Frame timing and sample inputs beyond the scene config.
#[derive(Clone, Copy, Debug, Default)]
pub struct FrameClock {
    /// Frame index.
    pub frame: i32,
    /// Seconds since the previous frame.
    pub delta: f32,
    /// Shadertoy `iMouse`.
    pub mouse: [f32; 4],
    /// Subpixel offset of the sample (see [`crate::refine::jitter`]).
    pub jitter: [f32; 2],
    /// Blend into the target's running mean with this weight (progressive refinement).
    pub accumulate: Option<f32>,
    /// Only target rows `[y0, y1)`: one band of a sample spread over several frames.
    pub band: Option<[u32; 2]>,
    /// Which jitter sequence samples follow (0: the window's; others: independent ones,
    /// for the aliasing floor).
    pub sequence: u32,
    /// The beat and the builds' state (`None`: the default tempo at the scene time).
    pub stage: Option<marchlab_gpu::stage::StageUniforms>,
    /// The moment the date uniform shows, in seconds since the Unix epoch (`None`: now).
    pub date: Option<f64>,
}

impl FrameClock {
    /// Frame `frame` of a sequence at `fps`: what `render --frames`, `record` and
    /// `bench-export` draw each frame with.
    pub fn of_sequence(frame: u32, fps: f64) -> Self {
        Self {
            frame: frame as i32,
            delta: (1.0 / fps) as f32,
            ..Default::default()
        }
    }
}

impl Engine {
    /// Wrap a current context.
    pub fn new(gl: Arc<glow::Context>) -> Result<Self, BuildError> {
        let renderer = Renderer::new(&gl)?;
        let info = GlInfo::query(&gl);
        Ok(Self {
            gl,
            info,
            renderer,
            warnings: Vec::new(),
            reuse: reuse::DepthReuse::default(),
            moving: reuse::MovingReuse::default(),
            loaded: None,
            cache: ProgramCache::new(CACHE_PROGRAMS),
        })
    }

    /// What frames skipped since the last call (each once), for the front end to show.
    pub fn take_warnings(&mut self) -> Vec<RenderWarning> {
        std::mem::take(&mut self.warnings)
    }

    /// The program in use, if any built.
    pub fn loaded(&self) -> Option<&Loaded> {
        self.loaded.as_ref()
    }

    /// Assemble and compile `config` (or take its program from the cache); on failure the
    /// previous program stays in use.
    pub fn load(&mut self, project: &Project, config: &SceneConfig) -> Result<&Loaded, BuildError> {
        let start = Instant::now();
        let assembly = config.assemble(project)?;
        let program = match self.take_cached(&assembly) {
            Some(p) => p,
            None => build_programs(&self.gl, &assembly)?,
        };
        self.install(program, assembly, start.elapsed().as_secs_f64() * 1e3)
    }

    /// Like [`Self::load`], but keeps the program in use when `config` assembles to the
    /// same source (its buffers and textures too): a second inspection of one scene.
    pub fn ensure_loaded(
        &mut self,
        project: &Project,
        config: &SceneConfig,
    ) -> Result<(), BuildError> {
        let start = Instant::now();
        let assembly = config.assemble(project)?;
        if self
            .loaded
            .as_ref()
            .is_some_and(|l| l.key == assembly.program_key())
        {
            return Ok(());
        }
        let program = match self.take_cached(&assembly) {
            Some(p) => p,
            None => build_programs(&self.gl, &assembly)?,
        };
        self.install(program, assembly, start.elapsed().as_secs_f64() * 1e3)?;
        Ok(())
    }

    /// The cached program built from exactly this assembled source, taken out of the cache.
    pub fn take_cached(&mut self, assembly: &Assembly) -> Option<Program> {
        self.cache.take(assembly.program_key())
    }

    /// Whether a program for this source is cached or in use.
    pub fn has_program_for(&self, assembly: &Assembly) -> bool {
        let key = assembly.program_key();
        self.cache.contains(key) || self.loaded.as_ref().is_some_and(|l| l.key == key)
    }

    /// Keep a program built elsewhere (a prefetch) for later.
    pub fn cache_program(&mut self, assembly: &Assembly, program: Program) {
        let key = assembly.program_key();
        if self.loaded.as_ref().is_some_and(|l| l.key == key) {
            program.delete(&self.gl);
        } else {
            self.cache.put(&self.gl, key, program);
        }
    }

    /// Programs in the cache (not counting the one in use).
    pub fn cached_programs(&self) -> usize {
        self.cache.len()
    }

    /// Assemble and compile without installing (a compile worker's job).
    pub fn build(
        &self,
        project: &Project,
        config: &SceneConfig,
    ) -> Result<(Program, Assembly, f64), BuildError> {
        self.build_traced(project, config).0
    }

    /// Like [`Self::build`], and also every file the build read or looked for (what a
    /// reload must watch, failed or not).
    pub fn build_traced(
        &self,
        project: &Project,
        config: &SceneConfig,
    ) -> (
        Result<(Program, Assembly, f64), BuildError>,
        marchlab_shader::Reads,
    ) {
        let start = Instant::now();
        let (assembly, reads) = config.assemble_traced(project);
        let result = assembly.map_err(BuildError::from).and_then(|assembly| {
            let program = build_programs(&self.gl, &assembly)?;
            Ok((program, assembly, start.elapsed().as_secs_f64() * 1e3))
        });
        (result, reads)
    }

    /// Draw `program` once into `target` and wait: llvmpipe JIT-compiles a shader at its
    /// first draw, so a worker does it before handing the program to the render thread.
    pub fn warm(
        &self,
        program: &mut Program,
        target: &Target,
        config: &SceneConfig,
        specs: &[marchlab_shader::UniformSpec],
    ) {
        let values = resolve_values(specs, &config.values);
        let camera = config.render_camera();
        let size = [target.width, target.height];
        let inputs = frame_inputs(
            config,
            FrameClock::default(),
            size,
            [0, 0],
            &camera,
            &values,
            Default::default(),
        );
        self.renderer.draw(&self.gl, program, target, &inputs);
        self.finish();
    }

    /// Swap in a program built elsewhere (a worker context sharing this one).
    pub fn install(
        &mut self,
        program: Program,
        assembly: Assembly,
        compile_ms: f64,
    ) -> Result<&Loaded, BuildError> {
        let mut textures = Vec::new();
        let mut image_sizes = Vec::new();
        for (name, path) in &assembly.textures {
            let loaded = if assembly.isf_textures {
                image_file::load_isf(&self.gl, path).map(|(t, size)| {
                    image_sizes.push((format!("_{name}_imgSize"), size));
                    t
                })
            } else if assembly.glslcanvas_textures {
                image_file::load_glslcanvas(&self.gl, path).map(|(t, size)| {
                    image_sizes.push((format!("{name}Resolution"), size));
                    t
                })
            } else {
                image_file::load(&self.gl, path)
            };
            match loaded {
                Ok(t) => textures.push((name.clone(), t)),
                Err(e) => {
                    program.delete(&self.gl);
                    self.free_textures(textures);
                    return Err(e.into());
                }
            }
        }
        for (name, fft, width) in &assembly.isf_audio {
            match image_file::isf_audio(&self.gl, *width, *fft) {
                Ok(t) => {
                    textures.push((name.clone(), t));
                    image_sizes.push((format!("_{name}_imgSize"), [*width as u32, 1]));
                }
                Err(e) => {
                    program.delete(&self.gl);
                    self.free_textures(textures);
                    return Err(e.into());
                }
            }
        }
        let mut multipass = if assembly.is_multipass() {
            let mut needed = [false; 5];
            for p in &assembly.passes {
                needed[p.buffer.min(4)] = true;
            }
            let channels: Vec<&[Option<marchlab_scene::channels::Channel>; 4]> = assembly
                .passes
                .iter()
                .map(|p| &p.channels)
                .chain(std::iter::once(&assembly.image_channels))
                .collect();
            match crate::engine::multipass::Multipass::new(&self.gl, needed, &channels) {
                Ok(m) => Some(m.with_names(assembly.channel_names.clone(), assembly.late_buffers)),
                Err(e) => {
                    program.delete(&self.gl);
                    self.free_textures(textures);
                    return Err(e.into());
                }
            }
        } else {
            None
        };
        if let Some(m) = multipass.as_mut() {
            image_sizes.extend(video_sizes(&self.gl, m, &assembly));
        }
        self.reuse.clear(&self.gl);
        self.moving.clear(&self.gl);
        if let Some(old) = self.loaded.take() {
            // Kept for an undo or a toggle back; the cache deletes what it evicts.
            self.cache.put(&self.gl, old.key, old.program);
            self.free_textures(old.textures);
            if let Some(m) = old.multipass {
                m.delete(&self.gl);
            }
            if let Some(c) = old.cone {
                c.delete(&self.gl);
            }
            if let Some(i) = old.isf {
                i.delete(&self.gl);
            }
        }
        let key = assembly.program_key();
        let isf = isf_passes::IsfTargets::new(&assembly.isf_passes);
        Ok(self.loaded.insert(Loaded {
            program,
            assembly,
            textures,
            compile_ms,
            key,
            multipass,
            cone: None,
            cone_draws: 0,
            isf,
            image_sizes,
        }))
    }

    fn free_textures(&self, textures: Vec<(String, glow::Texture)>) {
        use glow::HasContext;
        for (_, t) in textures {
            // SAFETY: our textures, no longer bound.
            unsafe { self.gl.delete_texture(t) };
        }
    }

    /// Bind an extra texture to sampler `name` of the loaded program (probe inputs); it is
    /// freed with the program.
    pub fn add_texture(&mut self, name: &str, texture: glow::Texture) {
        use glow::HasContext;
        let Some(l) = self.loaded.as_mut() else {
            // SAFETY: no program to bind it to; free it.
            unsafe { self.gl.delete_texture(texture) };
            return;
        };
        if let Some(i) = l.textures.iter().position(|(n, _)| n == name) {
            let (_, old) = l.textures.remove(i);
            // SAFETY: the replaced texture is ours and no longer referenced.
            unsafe { self.gl.delete_texture(old) };
        }
        l.textures.push((name.to_string(), texture));
    }

    /// Whether marchlab's camera drives the loaded program, so temporal reprojection can
    /// follow it: a Shadertoy pass moves its own camera, and reprojecting by marchlab's would
    /// smear it (its moving frames are plainly upscaled instead).
    pub fn drives_camera(&mut self) -> bool {
        !self.is_multipass() && self.uniform_active("uCamRot")
    }

    /// Whether the loaded program uses uniform `name` (the driver drops unused ones).
    pub fn uniform_active(&mut self, name: &str) -> bool {
        let gl = self.gl.clone();
        self.loaded
            .as_mut()
            .is_some_and(|l| l.program.location(&gl, name).is_some())
    }

    /// Whether the loaded program is GLSL ES 1.00 (a glslCanvas, GLSL Sandbox or ISF file).
    pub fn is_es1(&self) -> bool {
        self.loaded.as_ref().is_some_and(|l| l.program.es1)
    }

    /// The uniform values in force for `config` with the loaded program.
    pub fn values(&self, config: &SceneConfig) -> Vec<(String, UniformType, UniformValue)> {
        self.loaded
            .as_ref()
            .map(|l| resolve_values(&l.assembly.specs, &config.values))
            .unwrap_or_default()
    }

    /// Draw one frame (or one tile of a `resolution`-sized image) into `target`.
    pub fn draw(
        &mut self,
        target: &Target,
        config: &SceneConfig,
        clock: FrameClock,
        resolution: [u32; 2],
        tile_offset: [u32; 2],
    ) -> bool {
        self.draw_covering(target, config, clock, [resolution, tile_offset], &[])
    }

    /// [`Self::draw`] covering only `quads` (clip space; empty: all of `target`).
    pub(crate) fn draw_covering(
        &mut self,
        target: &Target,
        config: &SceneConfig,
        clock: FrameClock,
        [resolution, tile_offset]: [[u32; 2]; 2],
        quads: &[[f32; 4]],
    ) -> bool {
        let mut values = self.values(config);
        let camera = config.render_camera();
        let role = reuse::SampleRole::of(clock.accumulate);
        let reuses = self.uniform_active("uReuseOn") && target.has_stats();
        let key = reuse::ReuseKey {
            framebuffer: target.framebuffer(),
            size: [target.width, target.height],
            resolution,
            tile_offset,
            camera: camera_uniforms(&camera),
            time: config.time as f32,
        };
        let kept = (reuses && role == reuse::SampleRole::Later)
            .then(|| self.reuse.texture_for(&key))
            .flatten();
        let writes = if reuses && role == reuse::SampleRole::First {
            match self.reuse.first_sample(&self.gl, key) {
                Ok(t) => Some(t),
                Err(e) => {
                    let w = RenderWarning::DepthReuse {
                        cause: e.to_string(),
                    };
                    if !self.warnings.contains(&w) {
                        self.warnings.push(w);
                    }
                    None
                }
            }
        } else {
            None
        };
        // A moving frame's scene draw (the whole target) reads last frame's proofs and
        // writes its own; its fill draws (regions) only read them.
        let moving_on = reuses && role == reuse::SampleRole::Alone && self.moving.in_frame();
        let moving = moving_on.then(|| self.moving.read()).flatten();
        let moving_writes = if moving_on && quads.is_empty() && writes.is_none() {
            self.moving
                .write(&self.gl, [target.width, target.height])
                .map_err(|e| {
                    let w = RenderWarning::DepthReuse {
                        cause: e.to_string(),
                    };
                    if !self.warnings.contains(&w) {
                        self.warnings.push(w);
                    }
                })
                .ok()
        } else {
            None
        };
        let writes = writes.or(moving_writes);
        if reuses {
            let on = if kept.is_some() {
                1
            } else if moving.is_some() {
                2
            } else {
                0
            };
            values.push(("uReuseOn".into(), UniformType::Int, UniformValue::Int(on)));
            if let Some((_, drawn)) = kept {
                values.extend(drawn.uniforms());
            }
            if let Some((_, view, size)) = &moving {
                values.extend(view.uniforms(*size));
            }
        }
        let Some(loaded) = self.loaded.as_mut() else {
            return false;
        };
        // A later sample of the image whose first sample drew the pre-pass last: the same
        // camera, time and field, so the same starts; read them again, not drawn or counted.
        let same_view = kept.is_some_and(|(_, k)| (k.camera, k.time) == (key.camera, key.time));
        let cone_kept = same_view && self.reuse.cone_draws() == Some(loaded.cone_draws);
        if loaded.assembly.prepass.is_some() {
            values.push((
                "uConeDrawn".into(),
                UniformType::Int,
                UniformValue::Int(i64::from(!cone_kept)),
            ));
        }
        values.extend(loaded.image_sizes.iter().map(|(n, [w, h])| {
            (
                n.clone(),
                UniformType::Vec2,
                UniformValue::Vec(vec![f64::from(*w), f64::from(*h)]),
            )
        }));
        let style = loaded.assembly.date_style;
        let base = frame_inputs(config, clock, resolution, [0, 0], &camera, &values, style);
        let mut warnings = Vec::new();
        if let Err(w) =
            crate::engine::multipass::run_buffer_passes(&self.gl, &self.renderer, loaded, &base)
        {
            warnings.push(w);
        }
        if let Err(w) = isf_passes::run(&self.gl, &self.renderer, loaded, &base) {
            warnings.push(w);
        }
        let mut textures: Vec<(String, glow::Texture, u32)> = loaded
            .textures
            .iter()
            .map(|(n, t)| (n.clone(), *t, glow::TEXTURE_2D))
            .collect();
        match cone_prepass(&self.gl, &self.renderer, loaded, &base, cone_kept) {
            Ok(Some(cone)) => textures.push(("uConeStart".into(), cone, glow::TEXTURE_2D)),
            Ok(None) => {}
            Err(w) => warnings.push(w),
        }
        // The pre-pass now in its target is this image's (drawn or kept) for what follows.
        if reuses && (role == reuse::SampleRole::First || same_view) {
            self.reuse.set_cone_draws(loaded.cone_draws);
        }
        for w in warnings {
            if !self.warnings.contains(&w) {
                self.warnings.push(w);
            }
        }
        if let Some((t, _)) = kept {
            textures.push(("uReuseDepth".into(), t, glow::TEXTURE_2D));
        }
        if let Some((t, _, _)) = &moving {
            textures.push(("uReuseDepth".into(), *t, glow::TEXTURE_2D));
        }
        if let Some(isf) = &loaded.isf {
            textures.extend(isf.textures());
        }
        let mut samplers = Vec::new();
        let mut channel_resolution = [[0.0; 3]; 4];
        if let Some(mp) = loaded.multipass.as_mut() {
            let inputs = mp.inputs(&self.gl, &loaded.assembly.image_channels);
            textures.extend(inputs.textures);
            samplers = inputs.samplers;
            channel_resolution = inputs.resolution;
        }
        if let Some(isf) = &loaded.isf {
            values.extend(isf.sizes().map(|(n, s)| isf_passes::size_uniform(&n, s)));
            values.push(isf_passes::pass_index(
                loaded.assembly.isf_passes.len().saturating_sub(1),
            ));
        }
        let inputs = FrameInputs {
            tile_offset,
            textures: &textures,
            samplers: &samplers,
            channel_resolution,
            quads,
            ..frame_inputs(
                config,
                clock,
                resolution,
                tile_offset,
                &camera,
                &values,
                loaded.assembly.date_style,
            )
        };
        if let Some(t) = writes {
            target.set_extra(&self.gl, Some(t));
        }
        self.renderer
            .draw(&self.gl, &mut loaded.program, target, &inputs);
        if writes.is_some() {
            target.set_extra(&self.gl, None);
        }
        true
    }

    /// A moving frame begins (`depth_reuse` while moving): its scene draw reads the last
    /// moving frame's proofs and writes its own; `jitter` is its samples' offset.
    pub fn begin_moving_frame(&mut self, config: &SceneConfig, jitter: [f32; 2]) {
        // Without depth_reuse there is nothing to keep: no per-frame copy of the values.
        if !self.uniform_active("uReuseOn") {
            return;
        }
        let view = reuse::MovingView {
            camera: camera_uniforms(&config.render_camera()),
            jitter,
            time: config.time as f32,
        };
        let values = self
            .values(config)
            .into_iter()
            .map(|(n, _, v)| (n, v))
            .collect();
        self.moving.begin(view, values);
    }

    /// The moving frame is drawn (`drew`: its scene draw wrote its proofs).
    pub fn end_moving_frame(&mut self, drew: bool) {
        let reuses = self.uniform_active("uReuseOn");
        self.moving.end(drew && reuses);
    }

    /// Whether the program in use starts its rays from a cone-marching prepass (drawn again
    /// with every draw, at that draw's resolution).
    pub fn has_cone_prepass(&self) -> bool {
        self.loaded
            .as_ref()
            .is_some_and(|l| l.assembly.prepass.is_some())
    }

    /// Whether the program in use keeps buffers from frame to frame: a Shadertoy project
    /// with buffers or channels, or an ISF file with pass targets.
    pub fn is_multipass(&self) -> bool {
        self.loaded
            .as_ref()
            .is_some_and(|l| l.multipass.is_some() || l.isf.is_some())
    }

    /// The program's ISF sound inputs (name, spectrum rather than waveform, columns).
    pub fn isf_audio(&self) -> &[(String, bool, usize)] {
        self.loaded
            .as_ref()
            .map_or(&[], |l| l.assembly.isf_audio.as_slice())
    }

    /// One row of RGBA8 texels for the ISF sound input `name` (as many as its columns).
    pub fn set_isf_audio(&mut self, name: &str, rgba: &[u8]) {
        use glow::HasContext;
        let Some(l) = self.loaded.as_ref() else {
            return;
        };
        let Some((_, width)) = l
            .assembly
            .isf_audio
            .iter()
            .find(|(n, _, _)| n == name)
            .map(|(_, f, w)| (f, *w))
        else {
            return;
        };
        let Some((_, t)) = l.textures.iter().find(|(n, _)| n == name) else {
            return;
        };
        if rgba.len() != width * 4 {
            return;
        }
        // SAFETY: our texture, `width` x 1 RGBA8.
        unsafe {
            self.gl.bind_texture(glow::TEXTURE_2D, Some(*t));
            self.gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
            self.gl.tex_sub_image_2d(
                glow::TEXTURE_2D,
                0,
                0,
                0,
                width as i32,
                1,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(rgba)),
            );
            self.gl.bind_texture(glow::TEXTURE_2D, None);
        }
    }

    /// Whether a channel of the program in use reads the sound in (`mic = true`).
    pub fn wants_mic(&self) -> bool {
        self.loaded
            .as_ref()
            .and_then(|l| l.multipass.as_ref())
            .is_some_and(|m| m.wants_mic())
    }

    /// The sound in's 512x2 audio texture for the next frames (spectrum, then waveform).
    pub fn set_mic(&mut self, texels: &[u8]) {
        let gl = self.gl.clone();
        if let Some(mp) = self.loaded.as_mut().and_then(|l| l.multipass.as_mut()) {
            mp.set_mic(&gl, texels);
        }
    }

    /// Key `code` (JavaScript keyCode) went down or up: Shadertoy's keyboard texture.
    pub fn key(&mut self, code: u8, down: bool) {
        if let Some(mp) = self.loaded.as_mut().and_then(|l| l.multipass.as_mut()) {
            mp.keyboard.key(code, down);
        }
    }

    /// A project's buffers that hold NaN or Inf now: a pass reading them gets undefined
    /// values and the screen shows black. (RenderWarning::NonFinite each, naming the file.)
    pub fn nonfinite_buffers(&self, frame: i32) -> Vec<RenderWarning> {
        let Some(loaded) = self.loaded.as_ref() else {
            return Vec::new();
        };
        loaded
            .assembly
            .passes
            .iter()
            .filter_map(|p| {
                let texels = self.read_buffer(p.buffer)?;
                let pixels = texels
                    .chunks_exact(4)
                    .filter(|t| t.iter().any(|v| !v.is_finite()))
                    .count();
                (pixels > 0).then(|| RenderWarning::NonFinite {
                    file: p.file.clone(),
                    pixels,
                    frame,
                })
            })
            .collect()
    }

    /// Buffer `i`'s (0..3 = A..D) latest frame as RGBA floats, top row first.
    pub fn read_buffer(&self, i: usize) -> Option<Vec<f32>> {
        let mp = self.loaded.as_ref()?.multipass.as_ref()?;
        mp.read_buffer(&self.gl, i)
    }

    /// Render one whole image as `request` says: its size, drawn in tiles (each a separate
    /// draw), `samples` jittered samples per pixel accumulated exactly as the window's
    /// refinement does ([`crate::engine::passes::sample_pass`]; one sample is the plain
    /// image, bit for bit), for frame `request.clock.frame` of a sequence (a Shadertoy
    /// project's buffers step once per frame index).
    pub fn render(
        &mut self,
        config: &SceneConfig,
        request: &RenderRequest,
    ) -> Result<Readback, BuildError> {
        let RenderRequest {
            size: (width, height),
            tiles,
            samples,
            clock: base,
        } = *request;
        let samples = samples.max(1);
        let (cols, rows) = (tiles.0.max(1), tiles.1.max(1));
        let (tw, th) = (width.div_ceil(cols), height.div_ceil(rows));
        let format = if samples == 1 {
            ColorFormat::Rgba8
        } else {
            ColorFormat::Rgba32F
        };
        let target = Target::with(&self.gl, tw, th, format, true)?;
        let pixels = width as usize * height as usize;
        let mut out = Readback {
            width,
            height,
            color: vec![0; pixels * 4],
            stats: vec![0.0; pixels * 4],
        };
        for row in 0..rows {
            for col in 0..cols {
                // Tile (col, row) counted from the image's bottom-left, as gl_FragCoord is.
                let offset = [col * tw, row * th];
                if offset[0] >= width || offset[1] >= height {
                    continue;
                }
                // Each draw overwrites the stats: evaluations and steps are summed here so
                // the image reports their mean over the samples (later samples cost less
                // with depth_reuse).
                let mut sums: Vec<[f64; 2]> = Vec::new();
                for n in 0..samples {
                    let clock = sample_clock(base, n, samples);
                    self.draw(&target, config, clock, [width, height], offset);
                    if samples > 1 {
                        add_work(&mut sums, &target.read_stats(&self.gl));
                    }
                }
                let mut tile = target.read(&self.gl);
                if samples > 1 {
                    for (px, sum) in tile.stats.chunks_exact_mut(4).zip(&sums) {
                        px[0] = (sum[0] / f64::from(samples)) as f32;
                        px[1] = (sum[1] / f64::from(samples)) as f32;
                    }
                }
                paste(&mut out, &tile, offset);
            }
        }
        target.delete(&self.gl);
        Ok(out)
    }

    /// Block until the GPU has finished (for wall-clock timing).
    pub fn finish(&self) {
        use glow::HasContext;
        // SAFETY: glFinish on the current context.
        unsafe { self.gl.finish() };
    }
}

/// Add one sample's evaluations and steps per pixel (stats x and y) to `sums`.
fn add_work(sums: &mut Vec<[f64; 2]>, stats: &[f32]) {
    let pixels = stats.len() / 4;
    if sums.len() != pixels {
        *sums = vec![[0.0; 2]; pixels];
    }
    for (sum, px) in sums.iter_mut().zip(stats.chunks_exact(4)) {
        sum[0] += f64::from(px[0]);
        sum[1] += f64::from(px[1]);
    }
}

/// The size uniform of each video a glslCanvas or ISF sampler reads (`u_tex0Resolution`,
/// `_NAME_imgSize`), as its pictures have one.
fn video_sizes(
    gl: &glow::Context,
    m: &mut crate::engine::multipass::Multipass,
    assembly: &Assembly,
) -> Vec<(String, [u32; 2])> {
    let inputs = m.inputs(gl, &assembly.image_channels);
    let mut out = Vec::new();
    for (k, c) in assembly.image_channels.iter().enumerate() {
        let name = &assembly.channel_names[k];
        if !matches!(c, Some(marchlab_scene::channels::Channel::Video { .. })) || name.is_empty() {
            continue;
        }
        let [w, h, _] = inputs.resolution[k];
        let uniform = if assembly.isf_textures {
            format!("_{name}_imgSize")
        } else {
            format!("{name}Resolution")
        };
        out.push((uniform, [w as u32, h as u32]));
    }
    out
}
