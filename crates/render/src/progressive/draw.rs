//! One frame of the window's passes: plan it from what changed, draw it (a scaled sample, a
//! moving frame through the history, or a band of a refinement sample) and account for it
//! once presented, so the next frame's scale and top-ups follow the budget.

use std::time::Instant;

use super::{frame_key, pass_list, specs, time_key, while_building, Progressive, TaaMode};
use crate::engine::passes::{self, band_rows, PassKind};
use crate::engine::{Engine, FrameClock};
use crate::refine::FramePlan;
use crate::temporal::{moving_frame, Temporal};
use marchlab_gpu::TargetError;
use marchlab_scene::scene::{SceneConfig, View};

/// What the window knows of a frame before it is drawn.
pub struct FrameState<'a> {
    /// The scene as the user has it now.
    pub config: &'a SceneConfig,
    /// Output size in pixels.
    pub size: [u32; 2],
    /// Scene time is paused.
    pub paused: bool,
    /// Scene time, s.
    pub time: f64,
    /// Frames drawn so far (the refinement key's part while playing).
    pub frame: i32,
    /// A build is compiling (it gets the CPU: [`while_building`]).
    pub building: bool,
    /// Frame counter, delta and mouse for the draw.
    pub clock: FrameClock,
}

/// What a frame drew.
#[derive(Debug, Default)]
pub struct Drawn {
    /// The scene was drawn (a frame with nothing to draw shows the last image).
    pub drew: bool,
    /// Warnings for the log (temporal reprojection turned itself off, …).
    pub warnings: Vec<String>,
}

/// The last frame, as planned and drawn.
#[derive(Debug)]
pub(super) struct LastFrame {
    pub(super) plan: FramePlan,
    pub(super) scale: f64,
    drawn_scale: f64,
    drew: bool,
    pub(super) stats_from: Option<&'static str>,
    /// Its scene passes, ms (waited for).
    scene_ms: f64,
    /// Its top-ups: ms (a share of the fill's time) and units drawn.
    top_up_spent: Option<(f64, f64)>,
}

/// Uniforms that move on with the clock: a program reading one is animated (the stage's
/// beat and build state among them, as they change without the scene config changing).
const ANIMATED_BY: [&str; 9] = [
    "iTime",
    "iTimeDelta",
    "iFrame",
    "uBeat",
    "uBeatPhase",
    "uBar",
    "uBpm",
    "uCompileFailures",
    "uSinceGoodBuild",
];

/// The same for a GLSL ES 1.00 program, whose homes name their clocks so (set only there:
/// `time` may be a marchlab slider's name).
const ES1_ANIMATED_BY: [&str; 8] = [
    "u_time",
    "u_delta",
    "u_date",
    "time",
    "TIME",
    "TIMEDELTA",
    "FRAMEINDEX",
    "DATE",
];

impl Default for LastFrame {
    fn default() -> Self {
        Self {
            plan: FramePlan::Changing,
            scale: 1.0,
            drawn_scale: 1.0,
            drew: false,
            stats_from: None,
            scene_ms: 0.0,
            top_up_spent: None,
        }
    }
}

/// Bands of the refinement sample in progress.
#[derive(Debug)]
pub(super) struct Bands {
    /// The band being drawn.
    index: u32,
    /// Bands per sample (fixed for a sample once it started).
    pub(super) count: u32,
    /// Cost of a whole full-resolution sample (averaged from band frames).
    sample_ms: Option<f64>,
}

impl Default for Bands {
    fn default() -> Self {
        Self {
            index: 0,
            count: 1,
            sample_ms: None,
        }
    }
}

/// What the image and the history were last made for.
#[derive(Debug, Default)]
pub(super) struct Keys {
    /// Program and output size of the history: another restarts it.
    temporal: Option<(u64, [u32; 2])>,
    /// The last frame's [`frame_key`] without time: equal again, only time moved on.
    still: Option<u64>,
}

impl Progressive {
    /// Plan and draw one frame into the output; an error when its targets cannot be made.
    /// Call [`Self::finish_frame`] once the image was read (screenshots) and
    /// [`Self::presented`] once it was on the screen.
    pub fn draw(
        &mut self,
        gl: &glow::Context,
        engine: &mut Engine,
        frame: &FrameState,
        now: Instant,
    ) -> Result<Drawn, TargetError> {
        let plan = self.plan_frame(engine, frame, now);
        self.frame.plan = plan;
        // A project's buffers live at the output size: scaling would clear them.
        let scale = match plan {
            FramePlan::Changing if !engine.is_multipass() => self.scaler.scale(),
            _ => 1.0,
        };
        self.targets.ensure(gl, &specs(scale), frame.size)?;
        let band = self.begin_bands(gl, plan, frame.size[1]);
        let temporal = self.taa != TaaMode::Off
            && plan == FramePlan::Changing
            && engine.drives_camera()
            && frame.config.view == View::Color;
        let (mut list, stats_from) = if temporal {
            (Vec::new(), Some("scene"))
        } else {
            pass_list(plan, scale, band)
        };
        let blend = self.blends_refinement(plan);
        if blend == Some(false) {
            // A band of a refinement sample the history is shown over: the screen keeps the
            // last blend until the whole sample is in.
            list.retain(|p| !matches!(p.kind, PassKind::Copy { .. }));
        }
        let mut drawn = Drawn::default();
        let scene_start = Instant::now();
        drawn.drew = if temporal {
            self.moving(gl, engine, frame, &mut drawn.warnings)
        } else {
            let drew = !list.is_empty()
                && passes::run(engine, &self.targets, &list, frame.config, frame.clock);
            if drew && blend == Some(true) {
                self.refining(gl, plan, &mut drawn.warnings);
            }
            drew
        };
        if drawn.drew {
            // Wait for the scene pass so its own cost is known (the scale controller needs
            // it apart from the overlay and present).
            engine.finish();
        }
        self.frame = LastFrame {
            plan,
            scale: self.frame.scale,
            drawn_scale: scale,
            drew: drawn.drew,
            stats_from,
            scene_ms: scene_start.elapsed().as_secs_f64() * 1e3,
            top_up_spent: if drawn.drew && temporal {
                self.temporal
                    .as_mut()
                    .and_then(Temporal::take_fill_spent)
                    .and_then(|f| f.top_up())
            } else {
                None
            },
        };
        Ok(drawn)
    }

    /// After the frame's image was read: the next band, or the next sample once all bands
    /// of this one are drawn.
    pub fn finish_frame(&mut self, now: Instant) {
        let f = &mut self.frame;
        f.scale = f.drawn_scale;
        let b = &mut self.bands;
        if !matches!(f.plan, FramePlan::Refine { .. }) {
            b.index = 0;
            return;
        }
        if f.drew {
            let whole = f.scene_ms * f64::from(b.count);
            b.sample_ms = Some(b.sample_ms.map_or(whole, |a| a + 0.3 * (whole - a)));
            b.index += 1;
            if b.index >= b.count {
                b.index = 0;
                self.refinement.drew_sample(now);
            }
        }
    }

    /// The frame drawn took `frame_ms` until presented: the scale and the top-ups of the
    /// next moving frame follow the budget.
    pub fn presented(&mut self, frame_ms: f64) {
        let f = &self.frame;
        if !f.drew || f.plan != FramePlan::Changing {
            return;
        }
        // The scale is picked on the frame without its top-ups, which only take what the
        // budget leaves at that scale.
        let topping = f.top_up_spent.map_or(0.0, |(t, _)| t);
        let scene_ms = f.scene_ms - topping;
        self.scaler.frame(f.scale, scene_ms, frame_ms - topping);
        let spare = self.scaler.spare_ms();
        self.top_up.frame(spare, f.top_up_spent, scene_ms);
    }

    /// What this frame draws: changing (scaled), the next refinement sample, or nothing.
    fn plan_frame(&mut self, engine: &mut Engine, frame: &FrameState, now: Instant) -> FramePlan {
        let Some(program) = engine.loaded().map(|l| l.key) else {
            return FramePlan::Changing;
        };
        // ISF's sound inputs change every frame without the config changing.
        let animated = engine.is_multipass()
            || !engine.isf_audio().is_empty()
            || ANIMATED_BY.iter().any(|u| engine.uniform_active(u))
            || (engine.is_es1() && ES1_ANIMATED_BY.iter().any(|u| engine.uniform_active(u)));
        let time = time_key(animated, frame.paused, frame.time, frame.frame);
        self.blocked = (animated && !frame.paused)
            .then_some("time is playing and the scene reads it: pause (P) to refine");
        let key = frame_key(frame.config, Some(program), frame.size, time);
        let mut plan = self.refinement.plan(key, now);
        // Everything but time: equal to the last frame's, only time moved on.
        let still_key = frame_key(frame.config, Some(program), frame.size, None);
        let only_time = self.keys.still == Some(still_key);
        self.keys.still = Some(still_key);
        // Debug views stay one sample at pixel centres: they show counts, not colours to
        // blend.
        if frame.config.view != View::Color
            && matches!(plan, FramePlan::Refine { index } if index > 0)
        {
            plan = FramePlan::Done;
        }
        if frame.building {
            plan = while_building(plan, only_time);
        }
        plan
    }

    /// Band scheduling before a frame drawn with `plan` at output height `h`: a
    /// full-resolution sample that would not fit the budget is drawn in bands over several
    /// frames (the same pixels, weights and jitter: the converged image is the same), so no
    /// frame in flight blocks a reload or the overlay for long. Returns this frame's rows.
    fn begin_bands(&mut self, gl: &glow::Context, plan: FramePlan, h: u32) -> Option<[u32; 2]> {
        let mut band = None;
        let b = &mut self.bands;
        if let FramePlan::Refine { .. } = plan {
            if b.index == 0 {
                let estimate = b.sample_ms.or(self.scaler.full_ms()).unwrap_or(0.0);
                b.count = self.scaler.bands(estimate);
            }
            if b.count > 1 {
                band = Some(band_rows(b.index, b.count, h));
            }
        }
        if plan == (FramePlan::Refine { index: 0 }) && b.index == 0 && b.count > 1 {
            // Rows of the first sample not drawn yet show the image on screen, not an old
            // mean.
            if let (Some(out), Some(acc)) = (self.targets.get("output"), self.targets.get("accum"))
            {
                out.blit_to(gl, acc, false);
            }
        }
        band
    }

    /// One moving frame through the history; false when nothing could be drawn.
    fn moving(
        &mut self,
        gl: &glow::Context,
        engine: &mut Engine,
        frame: &FrameState,
        warnings: &mut Vec<String>,
    ) -> bool {
        let Some(program) = engine.loaded().map(|l| l.key) else {
            return false;
        };
        if self.temporal.is_none() {
            match Temporal::new(gl) {
                Ok(t) => self.temporal = Some(t),
                Err(e) => {
                    warnings.push(format!("warning: {e}; temporal reprojection is off"));
                    self.taa = TaaMode::Off;
                    return false;
                }
            }
        }
        let Some(temporal) = self.temporal.as_mut() else {
            return false;
        };
        temporal.set_mode(self.taa == TaaMode::Weight, self.taa != TaaMode::NoFill);
        temporal.set_top_up(self.top_up.units());
        if self.keys.temporal != Some((program, frame.size)) {
            temporal.reset();
            self.keys.temporal = Some((program, frame.size));
        }
        match moving_frame(engine, &self.targets, temporal, frame.config, frame.clock) {
            Ok(drew) => drew,
            Err(e) => {
                warnings.push(format!("warning: {e}; temporal reprojection is off"));
                self.taa = TaaMode::Off;
                false
            }
        }
    }

    /// For a refinement frame shown over the history: `Some(true)` when this frame completes
    /// its sample (blend it in now), `Some(false)` for an earlier band (keep the screen);
    /// `None` when refinement is shown plainly (no history, temporal off, or not refining).
    fn blends_refinement(&self, plan: FramePlan) -> Option<bool> {
        let FramePlan::Refine { index } = plan else {
            return None;
        };
        let history = self.temporal.as_ref().is_some_and(Temporal::has_history);
        if self.taa == TaaMode::Off || !history || index + 1 >= self.refinement.max_samples {
            return None;
        }
        Some(self.bands.index + 1 >= self.bands.count)
    }

    /// After a refinement sample was drawn into `accum` and copied to `output`: show it
    /// blended with the history until refinement is complete (then the refined mean alone).
    fn refining(&mut self, gl: &glow::Context, plan: FramePlan, warnings: &mut Vec<String>) {
        let FramePlan::Refine { index } = plan else {
            return;
        };
        let total = self.refinement.max_samples;
        let (Some(t), Some(accum), Some(output)) = (
            self.temporal.as_mut(),
            self.targets.get("accum"),
            self.targets.get("output"),
        ) else {
            return;
        };
        if let Err(e) = t.blend_refinement(gl, accum, output, index + 1, total) {
            warnings.push(format!("warning: {e}"));
        }
    }
}
