//! Temporal reprojection with upsampling for the window while the image changes: the scene
//! renders one jittered low-resolution sample per frame (R2 offsets, a new one each frame),
//! and `resolve.glsl` folds it into a full-resolution history that is reprojected through
//! the previous and current camera with the frame's depth, rejected where the surface
//! differs, clipped to the current neighbourhood (scenes that read iTime have no motion
//! vectors for their moving objects: the clip keeps them from ghosting) and blended with a
//! weight that falls as its sample count grows. Pixels new to the history get samples of
//! their own at once (`fill.rs`), topped up later with the time the frame budget leaves
//! (`top_up.rs`). When the camera stops, refinement's first
//! samples are shown blended with the history ([`Temporal::blend_refinement`]) until the
//! refined mean alone is shown once complete.

use glam::DMat3;
use glow::HasContext;

use marchlab_gpu::{GlError, Target};
use marchlab_scene::camera::Camera;

mod fill;
pub use fill::{FillDraw, FillSpent};
use fill::{FILL_SAMPLES, FILL_TARGET};
mod programs;
mod textures;
mod tiles;
mod top_up;
mod uniforms;
pub use top_up::{TopUpBudget, TOP_UP_MAX};

use programs::{program, Mode};
use textures::{Attachments, TexTarget};
use uniforms::Inputs;

/// The history's weight stops growing here while moving (a new sample still counts 1/16).
pub const MAX_SAMPLES: f32 = 16.0;

/// The history holds up to this many times the frame's samples per axis (at most the
/// output's resolution: 1/2 of it at the 1/8 floor scale, all of it from 1/4). Measured by
/// `examples/resolvecost.rs` (Demo 1, 1024x700, 1/8): a full-resolution history adds 17 ms
/// to an 11 ms frame for 28.8 dB, half resolution 8 ms for 28.0 dB (plain: 24.4 dB; at the
/// same cost, plain at 3/16 scale: 26.0 dB), quarter 3 ms for 26.2 dB.
pub const HISTORY_FACTOR: f64 = 4.0;

/// The history's size for frames of `low` pixels shown at `out`.
pub fn history_size(low: [u32; 2], out: [u32; 2]) -> [u32; 2] {
    let f = (HISTORY_FACTOR * f64::from(low[0]) / f64::from(out[0].max(1))).min(1.0);
    out.map(|v| ((f64::from(v) * f).ceil() as u32).clamp(1, v.max(1)))
}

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

/// What the analysis and the resolve both read of this frame.
struct FrameInputs {
    out: [u32; 2],
    low: [u32; 2],
    jitter: [f32; 2],
    view: View,
    reset: i32,
}

impl FrameInputs {
    fn set(&self, t: &Inputs) {
        t.f("uOut", &[self.out[0] as f32, self.out[1] as f32]);
        t.f("uLow", &[self.low[0] as f32, self.low[1] as f32]);
        t.f("uJitter", &self.jitter);
        t.f("uCamPos", &self.view.pos);
        t.m3("uCamRot", &self.view.rot);
        t.f("uCamTan", &[self.view.tan]);
        t.f("uMaxSamples", &[MAX_SAMPLES]);
        t.i("uReset", self.reset);
    }
}

/// What the window asks of the resolve and the fill.
#[derive(Clone, Copy, Debug)]
struct Settings {
    /// Show the history's sample count instead of the colour (the weight debug view).
    show_weight: bool,
    /// Draw the scene for pixels new to the history (`fill.rs`; on unless measuring it).
    fill_new_pixels: bool,
    /// How much the fill tops up pixels it drew before, in the frame's low-resolution
    /// pixels (tiles times samples; 0: none), from the budget's spare time ([`TopUpBudget`]).
    top_up: f64,
}

/// The window's temporal state.
pub struct Temporal {
    programs: [glow::Program; 5],
    vao: glow::VertexArray,
    analysis: [Option<TexTarget>; 2],
    history: [Option<TexTarget>; 2],
    front: usize,
    previous: Option<(View, [f32; 2])>,
    frame: u32,
    valid: bool,
    settings: Settings,
    /// What the last frame's fill drew (taken to time it).
    last_fill: Option<FillSpent>,
    fill: Option<fill::Fill>,
    upscale: marchlab_gpu::Upscaler,
}

impl Temporal {
    /// Compile the resolve's programs on the current context.
    pub fn new(gl: &glow::Context) -> Result<Self, GlError> {
        let mut programs = Vec::new();
        for mode in Mode::ALL {
            match program(gl, mode) {
                Ok(p) => programs.push(p),
                Err(e) => {
                    // SAFETY: ours, unused.
                    programs
                        .into_iter()
                        .for_each(|p| unsafe { gl.delete_program(p) });
                    return Err(e);
                }
            }
        }
        let programs: [glow::Program; 5] = programs
            .try_into()
            .map_err(|_| GlError::new("the resolve programs", "not five"))?;
        // SAFETY: a vertex array on the current context.
        let vao =
            unsafe { gl.create_vertex_array() }.map_err(|e| GlError::new("a vertex array", e))?;
        Ok(Self {
            programs,
            vao,
            analysis: [None, None],
            history: [None, None],
            front: 0,
            previous: None,
            frame: 0,
            valid: false,
            settings: Settings {
                show_weight: false,
                fill_new_pixels: true,
                top_up: 0.0,
            },
            last_fill: None,
            fill: None,
            upscale: marchlab_gpu::Upscaler::new(gl)?,
        })
    }

    /// This frame's sample offset in low-resolution pixels, in [-0.5, 0.5)^2.
    pub fn jitter(&self) -> [f32; 2] {
        let [x, y] = crate::refine::jitter(self.frame + 1);
        [x, y]
    }

    /// What the output shows and what the fill draws: the history's weight instead of the
    /// colour (`taa weight`), and whether pixels new to the history get samples of their
    /// own at once (off only to measure what the fill buys).
    pub fn set_mode(&mut self, show_weight: bool, fill_new_pixels: bool) {
        self.settings.show_weight = show_weight;
        self.settings.fill_new_pixels = fill_new_pixels;
    }

    /// How much the next fills top up pixels they drew before, in low-resolution pixels
    /// (tiles times samples; 0: none).
    pub fn set_top_up(&mut self, units: f64) {
        self.settings.top_up = units;
    }

    /// What the last frame's fill drew, once (None when it drew nothing).
    pub fn take_fill_spent(&mut self) -> Option<FillSpent> {
        self.last_fill.take()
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
    /// the history ([`history_size`]) seen by `camera`, and show it in `output`. `fill`
    /// draws the scene for pixels new to the history (`fill.rs`; None: they wait for their
    /// own samples).
    pub fn resolve(
        &mut self,
        gl: &glow::Context,
        scene: &Target,
        output: &Target,
        camera: &Camera,
        fill: Option<FillDraw>,
    ) -> Result<(), GlError> {
        let low = [scene.width, scene.height];
        let out = history_size(low, [output.width, output.height]);
        let (low_color, Some(low_stats)) = (scene.color_texture(), scene.stats_texture()) else {
            return Err(GlError::new(
                "the temporal resolve",
                "the scene has no stats",
            ));
        };
        let mut fresh = false;
        for h in &mut self.history {
            fresh |= ensure(gl, h, out, Attachments::History)?.fresh;
        }
        self.valid &= !fresh;
        let fill = fill.filter(|_| self.settings.fill_new_pixels);
        if fill.is_some() {
            self.ensure_fill(gl, out)?;
        }
        let view = View::of(camera);
        let jitter = self.jitter();
        let (prev, prev_jitter) = self.previous.unwrap_or((view, jitter));
        let reset = i32::from(!self.valid);
        let (cur, old) = (self.front, 1 - self.front);
        ensure(gl, &mut self.analysis[cur], low, Attachments::Analysis)?;
        let (Some(analysis), Some(last), Some(front), Some(back)) = (
            self.analysis[cur].as_ref(),
            self.analysis[old].as_ref().or(self.analysis[cur].as_ref()),
            self.history[self.front].as_ref(),
            self.history[1 - self.front].as_ref(),
        ) else {
            return Ok(());
        };
        let frame = FrameInputs {
            out,
            low,
            jitter,
            view,
            reset,
        };
        let fill_on = i32::from(fill.is_some());
        let camera_inputs = |t: &Inputs| frame.set(t);
        self.pass(gl, analysis.fbo, 3, low, Mode::Analysis, |t| {
            t.bind("uCurColor", 0, low_color);
            t.bind("uCurDepth", 1, low_stats);
            t.bind("uPrevDepth", 2, last.texture(2));
            t.f("uPrevLow", &[last.size[0] as f32, last.size[1] as f32]);
            t.f("uPrevJitter", &prev_jitter);
            t.f("uPrevPos", &prev.pos);
            t.m3("uPrevRot", &prev.rot);
            t.f("uPrevTan", &[prev.tan]);
            camera_inputs(t);
        });
        let full = out == [output.width, output.height];
        if full {
            back.attach_shown(gl, output.color_texture());
        }
        self.pass(
            gl,
            back.fbo,
            2 + usize::from(full),
            out,
            Mode::Resolve,
            |t| {
                t.bind("uCurColor", 0, low_color);
                t.bind("uHistColor", 2, front.texture(0));
                t.bind("uNbLo", 5, analysis.texture(0));
                t.bind("uNbHi", 6, analysis.texture(1));
                t.i("uFill", fill_on);
                t.bind("uPrevMarks", 7, front.texture(1));
                t.f("uFillTarget", &[FILL_TARGET]);
                camera_inputs(t);
            },
        );
        let spent = match fill {
            Some(draw) => self.fill_marked(gl, (back, full), low, draw)?,
            None => None,
        };
        self.show(gl, back.texture(0), output, full);
        self.last_fill = spent;
        self.front = 1 - self.front;
        self.previous = Some((view, jitter));
        self.frame = self.frame.wrapping_add(1);
        self.valid = true;
        Ok(())
    }

    /// Put the new history `history` in `output`: upscaled unless the resolve wrote it there
    /// already (`full`), or as its weight (the debug view).
    fn show(&self, gl: &glow::Context, history: glow::Texture, output: &Target, full: bool) {
        let shown = [output.width, output.height];
        if !full {
            self.upscale
                .draw_onto(gl, history, Some(output.framebuffer()), shown);
        }
        if self.settings.show_weight {
            self.pass(gl, output.framebuffer(), 1, shown, Mode::Weight, |t| {
                t.bind("uHistColor", 2, history);
                t.f("uOut", &[shown[0] as f32, shown[1] as f32]);
                t.f("uMaxSamples", &[MAX_SAMPLES]);
            });
        }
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
        let out = [output.width, output.height];
        let front = match self.history[self.front].as_ref() {
            Some(f) if self.valid && samples < total => f,
            _ => return Ok(false),
        };
        let (front_color, acc_color) = (front.texture(0), accum.color_texture());
        self.pass(gl, output.framebuffer(), 1, out, Mode::Blend, |t| {
            t.bind("uHistColor", 2, front_color);
            t.bind("uAccum", 4, acc_color);
            t.f("uOut", &[out[0] as f32, out[1] as f32]);
            t.f("uRefined", &[samples as f32]);
        });
        Ok(true)
    }

    /// Free every GL object.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: ours, unbound.
        unsafe {
            for p in self.programs {
                gl.delete_program(p);
            }
            gl.delete_vertex_array(self.vao);
        }
        for t in self.analysis.into_iter().chain(self.history).flatten() {
            t.delete(gl);
        }
        if let Some(f) = self.fill {
            f.delete(gl);
        }
        self.upscale.delete(gl);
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
/// resolved into "output", pixels new to the history drawn at its resolution (`fill.rs`;
/// not for Shadertoy projects or cone prepasses). False when no program is loaded or a
/// target is missing.
pub fn moving_frame(
    engine: &mut crate::engine::Engine,
    targets: &crate::engine::passes::Targets,
    temporal: &mut Temporal,
    config: &marchlab_scene::scene::SceneConfig,
    clock: crate::engine::FrameClock,
) -> Result<bool, GlError> {
    let clock = crate::engine::FrameClock {
        jitter: temporal.jitter(),
        accumulate: None,
        band: None,
        ..clock
    };
    engine.begin_moving_frame(config, clock.jitter);
    let drawn = moving_draws(engine, targets, temporal, config, clock);
    engine.end_moving_frame(matches!(drawn, Ok(true)));
    drawn
}

/// [`moving_frame`]'s draws, with the engine's moving start in force.
fn moving_draws(
    engine: &mut crate::engine::Engine,
    targets: &crate::engine::passes::Targets,
    temporal: &mut Temporal,
    config: &marchlab_scene::scene::SceneConfig,
    clock: crate::engine::FrameClock,
) -> Result<bool, GlError> {
    let (Some(scene), Some(output)) = (targets.get("scene"), targets.get("output")) else {
        return Ok(false);
    };
    if !engine.draw(scene, config, clock, [scene.width, scene.height], [0, 0]) {
        return Ok(false);
    }
    let gl = engine.gl.clone();
    // A second draw would step a Shadertoy project's buffers twice, and redraw a cone
    // prepass (at another resolution) with each region.
    let fill_allowed = !engine.is_multipass() && !engine.has_cone_prepass();
    let mut draw_fill = |target: &Target, rects: &[[u32; 4]], jitter: [f32; 2]| {
        let clock = crate::engine::FrameClock { jitter, ..clock };
        engine.draw_rects(target, config, clock, rects)
    };
    let fill: Option<FillDraw> = fill_allowed.then_some(&mut draw_fill);
    temporal.resolve(&gl, scene, output, &config.render_camera(), fill)?;
    Ok(true)
}
