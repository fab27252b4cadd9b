//! The window's render passes over time: while the image changes, one sample at the scale
//! that holds the frame budget, upscaled (or reprojected through the history,
//! [`crate::temporal`]); when it stops, jittered full-resolution samples accumulated up to N,
//! each drawn in bands when it would not fit the budget; then nothing (the event loop idles
//! until something changes). The window says what it knows of a frame ([`FrameState`]),
//! asks for it to be drawn ([`Progressive::draw`]) and reports when it was presented; bands,
//! keys and the history are kept here.

mod draw;
mod plan;

use std::time::Instant;

pub use draw::{Drawn, FrameState};
pub use plan::{frame_key, pass_list, specs, time_key, while_building};

use crate::engine::passes::Targets;
use crate::refine::{FramePlan, Refinement, ScaleController};
use crate::temporal::{Temporal, TopUpBudget};
use marchlab_gpu::Target;

/// Default frame budget while the image changes.
pub const DEFAULT_BUDGET_MS: f64 = 33.0;
/// Default samples a still image refines to.
pub const DEFAULT_SAMPLES: u32 = 16;

/// Temporal reprojection while the image changes (`taa on|off|weight|nofill`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TaaMode {
    /// Reproject the history while moving.
    On,
    /// Plain upscaled frames while moving.
    Off,
    /// On, showing the history's weight.
    Weight,
    /// On, without the fill of pixels new to the history (they wait for their own samples).
    NoFill,
}

impl TaaMode {
    /// The console's word for it.
    pub fn word(self) -> &'static str {
        match self {
            Self::On => "on",
            Self::Off => "off",
            Self::Weight => "weight",
            Self::NoFill => "nofill",
        }
    }
}

/// What the window shows of the frame rules (the timing panel, `fps`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Status {
    /// The last frame's plan.
    pub plan: FramePlan,
    /// Scale of the last frame drawn (1 when refining).
    pub scale: f64,
    /// Samples in the image on screen.
    pub samples: u32,
    /// Refinement samples accumulated so far (0 before the first is in).
    pub refined: u32,
    /// Samples a still image refines to.
    pub max_samples: u32,
    /// Bands the refinement sample in progress is drawn in.
    pub bands: u32,
    /// How much the fill may top up the next moving frame.
    pub top_up: f64,
    /// Temporal reprojection.
    pub taa: TaaMode,
    /// Why a still image does not refine.
    pub blocked: Option<&'static str>,
    /// The frame budget while the image changes, ms.
    pub budget_ms: f64,
}

/// Render-pass state of one window.
pub struct Progressive {
    targets: Targets,
    refinement: Refinement,
    scaler: ScaleController,
    frame: draw::LastFrame,
    bands: draw::Bands,
    blocked: Option<&'static str>,
    wait_converged: Option<Instant>,
    taa: TaaMode,
    top_up: TopUpBudget,
    temporal: Option<Temporal>,
    keys: draw::Keys,
}

impl Progressive {
    /// With a frame budget (0: always full resolution) and samples to refine to.
    pub fn new(budget_ms: f64, samples: u32) -> Self {
        Self {
            targets: Targets::default(),
            refinement: Refinement::new(samples),
            scaler: ScaleController::new(budget_ms),
            frame: draw::LastFrame::default(),
            bands: draw::Bands::default(),
            blocked: None,
            wait_converged: None,
            taa: TaaMode::On,
            top_up: TopUpBudget::default(),
            temporal: None,
            keys: draw::Keys::default(),
        }
    }

    /// Nothing left to draw: the window may stop requesting frames.
    pub fn idle(&self) -> bool {
        self.frame.plan == FramePlan::Done
    }

    /// Samples in the image on screen.
    pub fn samples(&self) -> u32 {
        match self.frame.plan {
            FramePlan::Changing => 1,
            _ => self.refinement.samples().max(1),
        }
    }

    /// The image on screen (no overlay).
    pub fn output(&self) -> Option<&Target> {
        self.targets.get("output")
    }

    /// The target that holds the last frame's per-pixel statistics.
    pub fn stats_target(&self) -> Option<&Target> {
        self.frame.stats_from.and_then(|n| self.targets.get(n))
    }

    /// Something may have changed the image: the next frame looks at it before anything
    /// counts as converged.
    pub fn restart(&mut self) {
        self.frame.plan = FramePlan::Changing;
    }

    /// A new frame budget (0: always full resolution); the scale starts over.
    pub fn set_budget(&mut self, ms: f64) {
        self.scaler = ScaleController::new(ms);
    }

    /// Pin the scale while changing (None: the budget picks it).
    pub fn pin_scale(&mut self, scale: Option<f64>) {
        self.scaler.pin(scale);
    }

    /// `taa on|off|weight|nofill`; the history starts over.
    pub fn set_taa(&mut self, mode: TaaMode) {
        self.taa = mode;
        if let Some(t) = self.temporal.as_mut() {
            t.reset();
        }
    }

    /// Answer once refinement has converged, or at `deadline`.
    pub fn wait_converged(&mut self, deadline: Instant) {
        self.wait_converged = Some(deadline);
    }

    /// When a `wait-converged` times out (None: none waits).
    pub fn converged_deadline(&self) -> Option<Instant> {
        self.wait_converged
    }

    /// The answer to a waiting `wait-converged`, once there is one: `ok samples=N ms=T`
    /// when refinement is done and the window `settled` (no build, nothing presenting), or
    /// `error: timeout (why)` past the deadline.
    pub fn converged_answer(&mut self, now: Instant, settled: bool) -> Option<String> {
        let deadline = self.wait_converged?;
        let settled = settled && self.idle();
        let line = if let Some(took) = self.refinement.converged().filter(|_| settled) {
            format!(
                "ok samples={} ms={:.0}",
                self.refinement.samples(),
                took.as_secs_f64() * 1e3
            )
        } else if now >= deadline {
            let why = self.blocked.unwrap_or("still refining");
            format!("error: timeout ({why})")
        } else {
            return None;
        };
        self.wait_converged = None;
        Some(line)
    }

    /// What the timing panel and `fps` show.
    pub fn status(&self) -> Status {
        Status {
            plan: self.frame.plan,
            scale: self.frame.scale,
            samples: self.samples(),
            refined: self.refinement.samples(),
            max_samples: self.refinement.max_samples,
            bands: self.bands.count,
            top_up: self.top_up.units(),
            taa: self.taa,
            blocked: self.blocked,
            budget_ms: self.scaler.budget_ms,
        }
    }
}
