//! Temporal reprojection with upsampling for the window while the image changes: the scene
//! renders one jittered low-resolution sample per frame (R2 offsets, a new one each frame),
//! and `resolve.glsl` folds it into a full-resolution history that is reprojected through
//! the previous and current camera with the frame's depth, rejected where the surface
//! differs, clipped to the current neighbourhood (scenes that read iTime have no motion
//! vectors for their moving objects: the clip keeps them from ghosting) and blended with a
//! weight that falls as its sample count grows. When the camera stops, refinement's first
//! samples are shown blended with the history ([`Temporal::blend_refinement`]) until the
//! refined mean alone is shown once complete.

use glam::DMat3;
use glow::HasContext;

use crate::camera::Camera;
use crate::gpu::{GlError, Target};

mod textures;
mod uniforms;

use textures::{Attachments, TexTarget};

/// The history's weight stops growing here while moving (a new sample still counts 1/16).
pub const MAX_SAMPLES: f32 = 16.0;

/// The history holds this many times the frame's samples per axis (at most the output's
/// resolution): a full-screen pass costs ~50 ns a pixel on llvmpipe here, so a history at
/// 1024x700 alone would take ~35 ms; at 4x a 1/8 frame it is 1/2 per axis, ~9 ms.
pub const HISTORY_FACTOR: f64 = 4.0;

/// The history's size for frames of `low` pixels shown at `out`.
pub fn history_size(low: [u32; 2], out: [u32; 2]) -> [u32; 2] {
    let f = (HISTORY_FACTOR * f64::from(low[0]) / f64::from(out[0].max(1))).min(1.0);
    out.map(|v| ((f64::from(v) * f).ceil() as u32).clamp(1, v.max(1)))
}

const VERTEX: &str = "#version 330 core\nvoid main() { vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";

/// A camera as the resolve sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct View {
    pos: [f32; 3],
    rot: [f32; 9],
    tan: f32,
}

impl View {
    fn of(c: &Camera) -> Self {
        let m: DMat3 = c.world_from_view();
        Self {
            pos: c.position.as_vec3().to_array(),
            rot: m.as_mat3().to_cols_array(),
            tan: (c.fov.to_radians() * 0.5).tan() as f32,
        }
    }
}

/// The window's temporal state.
pub struct Temporal {
    program: glow::Program,
    vao: glow::VertexArray,
    low: Option<TexTarget>,
    neighbourhood: Option<TexTarget>,
    history: [Option<TexTarget>; 2],
    accum: Option<TexTarget>,
    blend: Option<TexTarget>,
    front: usize,
    previous: Option<View>,
    frame: u32,
    valid: bool,
    /// Show the history's sample count instead of the colour (the weight debug view).
    pub show_weight: bool,
}

impl Temporal {
    /// Compile the resolve program on the current context.
    pub fn new(gl: &glow::Context) -> Result<Self, GlError> {
        // SAFETY: objects created and used on the current context.
        unsafe {
            let compile = |kind, src: &str| -> Result<glow::Shader, GlError> {
                let s = gl
                    .create_shader(kind)
                    .map_err(|e| GlError::new("the resolve shader", e))?;
                gl.shader_source(s, src);
                gl.compile_shader(s);
                if !gl.get_shader_compile_status(s) {
                    let log = gl.get_shader_info_log(s);
                    gl.delete_shader(s);
                    return Err(GlError::new("the temporal resolve shader", log));
                }
                Ok(s)
            };
            let vs = compile(glow::VERTEX_SHADER, VERTEX)?;
            let fs = compile(glow::FRAGMENT_SHADER, include_str!("resolve.glsl"))?;
            let program = gl
                .create_program()
                .map_err(|e| GlError::new("the resolve program", e))?;
            gl.attach_shader(program, vs);
            gl.attach_shader(program, fs);
            gl.link_program(program);
            gl.delete_shader(vs);
            gl.delete_shader(fs);
            if !gl.get_program_link_status(program) {
                let log = gl.get_program_info_log(program);
                gl.delete_program(program);
                return Err(GlError::new("the temporal resolve program", log));
            }
            let vao = gl
                .create_vertex_array()
                .map_err(|e| GlError::new("a vertex array", e))?;
            Ok(Self {
                program,
                vao,
                low: None,
                neighbourhood: None,
                history: [None, None],
                accum: None,
                blend: None,
                front: 0,
                previous: None,
                frame: 0,
                valid: false,
                show_weight: false,
            })
        }
    }

    /// This frame's sample offset in low-resolution pixels, in [-0.5, 0.5)^2.
    pub fn jitter(&self) -> [f32; 2] {
        let [x, y] = crate::refine::jitter(self.frame + 1);
        [x, y]
    }

    /// Forget the history (a new program, size or view).
    pub fn reset(&mut self) {
        self.valid = false;
    }

    /// Whether a history is there to show.
    pub fn has_history(&self) -> bool {
        self.valid
    }

    /// Fold the low-resolution `scene` (colour and stats, drawn with [`Self::jitter`]) into
    /// the history seen by `camera`, and put the result in `output` (full resolution).
    pub fn resolve(
        &mut self,
        gl: &glow::Context,
        scene: &Target,
        output: &Target,
        camera: &Camera,
    ) -> Result<(), GlError> {
        let low = [scene.width, scene.height];
        let out = history_size(low, [output.width, output.height]);
        let low_t = ensure(gl, &mut self.low, low, Attachments::ColorAndStats)?;
        low_t.copy_from(gl, scene);
        let (low_color, low_depth) = (low_t.color, low_t.second);
        let nb = ensure(gl, &mut self.neighbourhood, low, Attachments::TwoFloat)?;
        let (nb_fbo, nb_lo, nb_hi) = (nb.fbo, nb.color, nb.second);
        self.pass(gl, nb_fbo, 2, low, 3, |t| {
            t.bind(gl, "uCurColor", 0, low_color);
            t.bind(gl, "uCurDepth", 1, low_depth);
        });
        for h in &mut self.history {
            if ensure(gl, h, out, Attachments::TwoFloat)?.fresh {
                self.valid = false;
            }
        }
        let view = View::of(camera);
        let prev = self.previous.unwrap_or(view);
        let (Some(front), Some(back), Some(low_t)) = (
            self.history[self.front].as_ref(),
            self.history[1 - self.front].as_ref(),
            self.low.as_ref(),
        ) else {
            return Ok(());
        };
        let jitter = self.jitter();
        let reset = i32::from(!self.valid);
        self.pass(gl, back.fbo, 2, out, 0, |t| {
            t.bind(gl, "uCurColor", 0, low_t.color);
            t.bind(gl, "uCurDepth", 1, low_t.second);
            t.bind(gl, "uHistColor", 2, front.color);
            t.bind(gl, "uHistDepth", 3, front.second);
            t.bind(gl, "uNbLo", 5, nb_lo);
            t.bind(gl, "uNbHi", 6, nb_hi);
            t.f(gl, "uOut", &[out[0] as f32, out[1] as f32]);
            t.f(gl, "uLow", &[low[0] as f32, low[1] as f32]);
            t.f(gl, "uJitter", &jitter);
            t.f(gl, "uCamPos", &view.pos);
            t.m3(gl, "uCamRot", &view.rot);
            t.f(gl, "uCamTan", &[view.tan]);
            t.f(gl, "uPrevPos", &prev.pos);
            t.m3(gl, "uPrevRot", &prev.rot);
            t.f(gl, "uPrevTan", &[prev.tan]);
            t.f(gl, "uMaxSamples", &[MAX_SAMPLES]);
            t.i(gl, "uReset", reset);
        });
        if self.show_weight {
            self.draw_weight(gl, out, back.second)?;
            if let Some(w) = self.accum.as_ref() {
                w.blit_color_to(gl, output);
            }
        } else {
            back.blit_color_to(gl, output);
        }
        self.front = 1 - self.front;
        self.previous = Some(view);
        self.frame = self.frame.wrapping_add(1);
        self.valid = true;
        Ok(())
    }

    /// While refinement has drawn `samples` of `total`: `output` shows the refined mean
    /// `accum` blended with the history, each pixel weighted by its history's samples, so
    /// refinement continues from what moving left instead of restarting from one sample.
    /// Does nothing (the mean alone is shown) once refinement is complete or without history.
    pub fn blend_refinement(
        &mut self,
        gl: &glow::Context,
        accum: &Target,
        output: &Target,
        samples: u32,
        total: u32,
    ) -> Result<bool, GlError> {
        if !self.valid || samples >= total {
            return Ok(false);
        }
        let out = [output.width, output.height];
        let acc = ensure(gl, &mut self.accum, out, Attachments::Color)?;
        acc.copy_from(gl, accum);
        let hist = self.history[self.front].as_ref().map_or(out, |h| h.size);
        let (Some(front), Some(acc)) = (self.history[self.front].as_ref(), self.accum.as_ref())
        else {
            return Ok(false);
        };
        let (front_color, front_depth, acc_color) = (front.color, front.second, acc.color);
        let blend = ensure(gl, &mut self.blend, out, Attachments::Color)?;
        let blend_fbo = blend.fbo;
        self.pass(gl, blend_fbo, 1, out, 1, |t| {
            t.bind(gl, "uHistColor", 2, front_color);
            t.bind(gl, "uHistDepth", 3, front_depth);
            t.bind(gl, "uAccum", 4, acc_color);
            t.f(gl, "uOut", &[out[0] as f32, out[1] as f32]);
            t.f(gl, "uHist", &[hist[0] as f32, hist[1] as f32]);
            t.f(gl, "uRefined", &[samples as f32]);
        });
        if let Some(b) = self.blend.as_ref() {
            b.blit_color_to(gl, output);
        }
        Ok(true)
    }

    /// The weight view of the history depth texture `depth` into the scratch target.
    fn draw_weight(
        &mut self,
        gl: &glow::Context,
        out: [u32; 2],
        depth: glow::Texture,
    ) -> Result<(), GlError> {
        let fbo = ensure(gl, &mut self.accum, out, Attachments::Color)?.fbo;
        self.pass(gl, fbo, 1, out, 2, |t| {
            t.bind(gl, "uHistDepth", 3, depth);
            t.f(gl, "uMaxSamples", &[MAX_SAMPLES]);
        });
        Ok(())
    }

    /// Free every GL object.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: ours, unbound.
        unsafe {
            gl.delete_program(self.program);
            gl.delete_vertex_array(self.vao);
        }
        for t in [self.low, self.neighbourhood, self.accum, self.blend]
            .into_iter()
            .chain(self.history)
            .flatten()
        {
            t.delete(gl);
        }
    }
}

/// `slot` holding a target of `size` (made anew when the size changed).
fn ensure<'a>(
    gl: &glow::Context,
    slot: &'a mut Option<TexTarget>,
    size: [u32; 2],
    kind: Attachments,
) -> Result<&'a mut TexTarget, GlError> {
    if slot.as_ref().is_some_and(|t| t.size != size) {
        if let Some(t) = slot.take() {
            t.delete(gl);
        }
    }
    let t = match slot.take() {
        Some(mut t) => {
            t.fresh = false;
            t
        }
        None => TexTarget::new(gl, size, kind)?,
    };
    Ok(slot.insert(t))
}

/// One moving frame with the temporal resolve, as the window draws it (and the tests): the
/// scene's jittered sample into `targets`' "scene" (already sized for the frame's scale),
/// resolved into "output". False when no program is loaded or a target is missing.
pub fn moving_frame(
    engine: &mut crate::engine::Engine,
    targets: &crate::engine::passes::Targets,
    temporal: &mut Temporal,
    config: &crate::scene::SceneConfig,
    clock: crate::engine::FrameClock,
) -> Result<bool, GlError> {
    let (Some(scene), Some(output)) = (targets.get("scene"), targets.get("output")) else {
        return Ok(false);
    };
    let clock = crate::engine::FrameClock {
        jitter: temporal.jitter(),
        accumulate: None,
        band: None,
        ..clock
    };
    if !engine.draw(scene, config, clock, [scene.width, scene.height], [0, 0]) {
        return Ok(false);
    }
    temporal.resolve(&engine.gl, scene, output, &config.render_camera())?;
    Ok(true)
}
