//! The window's temporal frames ([`marchlab_render::temporal`]): a moving frame resolves its jittered
//! low-resolution sample into the history; while refinement's first samples come in, the
//! output shows them blended with that history. The history restarts with a new program or
//! output size.

use super::session::Session;
use marchlab_render::engine::FrameClock;
use marchlab_render::refine::FramePlan;
use marchlab_render::temporal::{moving_frame, Temporal};

/// Draw one moving frame through the history; false when nothing could be drawn.
pub fn moving(s: &mut Session, gl: &glow::Context, clock: FrameClock, size: [u32; 2]) -> bool {
    let Some(program) = s.engine.loaded().map(|l| l.key) else {
        return false;
    };
    if s.view.temporal.is_none() {
        match Temporal::new(gl) {
            Ok(t) => s.view.temporal = Some(t),
            Err(e) => {
                super::log::line(format_args!("warning: {e}; temporal reprojection is off"));
                s.view.taa = false;
                return false;
            }
        }
    }
    let Some(temporal) = s.view.temporal.as_mut() else {
        return false;
    };
    temporal.show_weight = s.view.taa_weight;
    temporal.fill_new_pixels = s.view.taa_fill;
    temporal.top_up = s.view.top_up.units();
    if s.view.temporal_key != Some((program, size)) {
        temporal.reset();
        s.view.temporal_key = Some((program, size));
    }
    match moving_frame(&mut s.engine, &s.view.targets, temporal, &s.config, clock) {
        Ok(drew) => drew,
        Err(e) => {
            super::log::line(format_args!("warning: {e}; temporal reprojection is off"));
            s.view.taa = false;
            false
        }
    }
}

/// After a moving frame: what its fill spent topping up, ms (the top-ups' share of the
/// fill's time) and units; None when it drew none.
pub fn top_up_spent(s: &mut Session) -> Option<(f64, f64)> {
    s.view.temporal.as_mut()?.last_fill.take()?.top_up()
}

/// For a refinement frame shown over the history: `Some(true)` when this frame completes
/// its sample (blend it in now), `Some(false)` for an earlier band (keep the screen);
/// `None` when refinement is shown plainly (no history, temporal off, or not refining).
pub fn blends_refinement(s: &Session, plan: FramePlan) -> Option<bool> {
    let FramePlan::Refine { index } = plan else {
        return None;
    };
    let history = s.view.temporal.as_ref().is_some_and(Temporal::has_history);
    if !s.view.taa || !history || index + 1 >= s.view.refinement.max_samples {
        return None;
    }
    Some(s.view.band + 1 >= s.view.bands)
}

/// After a refinement sample was drawn into `accum` and copied to `output`: show it blended
/// with the history until refinement is complete (then the refined mean alone).
pub fn refining(s: &mut Session, gl: &glow::Context, plan: FramePlan) {
    let FramePlan::Refine { index } = plan else {
        return;
    };
    if !s.view.taa {
        return;
    }
    let total = s.view.refinement.max_samples;
    let (Some(t), Some(accum), Some(output)) = (
        s.view.temporal.as_mut(),
        s.view.targets.get("accum"),
        s.view.targets.get("output"),
    ) else {
        return;
    };
    if let Err(e) = t.blend_refinement(gl, accum, output, index + 1, total) {
        super::log::line(format_args!("warning: {e}"));
    }
}

impl Session {
    /// `taa on|off|weight|nofill`.
    pub(super) fn answer_taa(&mut self, mode: super::console::TaaMode) {
        use super::console::TaaMode;
        self.view.taa = mode != TaaMode::Off;
        self.view.taa_weight = mode == TaaMode::Weight;
        self.view.taa_fill = mode != TaaMode::NoFill;
        if let Some(t) = self.view.temporal.as_mut() {
            t.reset();
        }
        self.reply("ok");
    }
}
