//! The window's ray inspector: a click in inspect mode (I) or console `inspect X Y` replays
//! that pixel's rays with [`marchlab_render::inspect`] (the same recorder `marchlab inspect` uses), on
//! an engine of its own over the window's GL context, so the window's program, cache and
//! refinement are untouched. Its program is built on the render thread at the click (the
//! inspect variant of the scene, cached for the next click). The panel (`ui_inspect.rs`)
//! shows the step table, d and the step against t, and the slice, which re-renders when the
//! plane is toggled, zoomed or panned. The numerics check of the scene runs on the same
//! engine (console `numerics`, or after every reload when the diagnostics ask for it).

use std::sync::Arc;
use std::time::Instant;

use marchlab_render::engine::Engine;
use marchlab_render::inspect::numerics::{self, Figures};
use marchlab_render::inspect::slice::{slice, Plane, SliceImage, SlicePlane};
use marchlab_render::inspect::{self, InspectError, Inspection};
use marchlab_scene::scene::SceneConfig;

use super::session::Session;

/// Slice image size in the panel.
pub const SLICE: (u32, u32) = (480, 300);
/// Image size of the window's numerics check.
pub const NUMERICS_SIZE: (u32, u32) = (160, 120);

/// One inspected pixel and how its panel shows it.
pub struct Inspected {
    /// The rays.
    pub found: Inspection,
    /// The config it was recorded with (the slice re-renders with it).
    pub config: SceneConfig,
    /// The slice's plane and window.
    pub plane: SlicePlane,
    /// The slice drawn for `plane` (None: draw it before the next frame).
    pub image: Option<SliceImage>,
    /// The panel's texture of `image` (None: upload it).
    pub texture: Option<egui::TextureHandle>,
    /// Which ray the table and plot show.
    pub ray: usize,
    /// The step under the pointer (table row or slice circle).
    pub hovered: Option<usize>,
    /// Click to recorded rays and slice, milliseconds.
    pub ms: f64,
}

/// The inspector's state in a session.
#[derive(Default)]
pub struct Inspector {
    /// Inspect mode: a left click picks a pixel (I toggles).
    pub mode: bool,
    /// The window's inner size at the last frame (the inspected image's size).
    pub window_size: (u32, u32),
    engine: Option<Engine>,
    /// The last inspected pixel.
    pub open: Option<Inspected>,
    /// Check numerics after each reload (the diagnostics' checkbox).
    pub numerics_after_reload: bool,
    /// A reload landed and its numerics check has not run yet.
    pub numerics_due: bool,
    /// The last numerics figures, for the diagnostics.
    pub numerics: Option<Result<Figures, String>>,
    /// An `inspect` answer held until a frame shows its panel.
    pub shown_answer: Option<String>,
}

impl Session {
    /// Replay window pixel (`x`, `y`) (from the top-left) and open the panel.
    pub fn inspect_pixel(&mut self, (x, y): (u32, u32)) -> Result<&Inspected, InspectError> {
        let start = Instant::now();
        let size = self.inspector.window_size;
        let config = inspect::inspect_config(&self.config)?;
        let engine = self.inspector.engine_on(self.engine.gl.clone())?;
        engine.ensure_loaded(&self.project, &config)?;
        let found = inspect::record(engine, &config, (x, y), size)?;
        let up = config.render_camera().world_from_view().col(1);
        let plane = SlicePlane::through(&found, Plane::Up, up, SLICE);
        let image = match &plane {
            Some(p) => Some(slice(engine, &config, p, SLICE)?),
            None => None,
        };
        let ms = start.elapsed().as_secs_f64() * 1e3;
        self.inspector.mode = false;
        Ok(self.inspector.open.insert(Inspected {
            plane: plane.unwrap_or(SlicePlane {
                origin: found.camera,
                u_axis: [0.0, 0.0, -1.0],
                v_axis: [0.0, 1.0, 0.0],
                window: [-0.1, -0.5, 1.1, 0.5],
                plane: Plane::Up,
            }),
            found,
            config,
            image,
            texture: None,
            ray: 0,
            hovered: None,
            ms,
        }))
    }

    /// Answer the console's `inspect X Y`.
    pub(super) fn answer_inspect(&mut self, x: u32, y: u32) {
        let (w, h) = self.inspector.window_size;
        let answer = match self.inspect_pixel((x, y)) {
            Ok(i) => {
                let p = i.found.primary();
                format!(
                    "ok inspect {x},{y} of {w}x{h}: steps={} stop={} t={} rays={} ms={:.0}",
                    p.map_or(0, |r| r.steps.len()),
                    p.map_or("none", |r| r.stop.words()).replace(' ', "_"),
                    p.and_then(|r| r.end())
                        .map_or("none".to_string(), |t| format!("{t:.6}")),
                    i.found.rays_traced,
                    i.ms
                )
            }
            Err(InspectError::PixelOutside { .. }) => format!(
                "error: inspect {x} {y}: outside the {w}x{h} window; use X 0..{} and Y 0..{} (from the top-left)",
                w.saturating_sub(1),
                h.saturating_sub(1)
            ),
            Err(e) => format!("error: inspect: {e}"),
        };
        if answer.starts_with("ok") {
            // Answered once a frame shows the panel (`answer_when_shown`).
            self.inspector.shown_answer = Some(answer);
        } else {
            self.reply(&answer);
        }
    }

    /// After a frame's UI pass: answer a held `inspect` once the panel is on screen (egui
    /// lays out a new window in one pass, shown in the next, which it asks for with
    /// `laying_out`).
    pub fn answer_when_shown(&mut self, laying_out: bool) {
        if laying_out {
            return;
        }
        if let Some(answer) = self.inspector.shown_answer.take() {
            self.reply(&answer);
            self.pump();
        }
    }

    /// Answer the console's `numerics`.
    pub(super) fn answer_numerics(&mut self) {
        match self.check_numerics() {
            Ok(f) => {
                let line = f.summary();
                self.inspector.numerics = Some(Ok(f));
                self.reply(&format!("ok {line}"));
            }
            Err(e) => self.reply(&format!("error: numerics: {e}")),
        }
    }

    /// The plane was toggled, zoomed or panned: draw the slice again before the next frame.
    pub fn inspector_update(&mut self) {
        let Some(open) = self.inspector.open.as_mut() else {
            return;
        };
        if open.image.is_some() {
            return;
        }
        let Some(engine) = self.inspector.engine.as_mut() else {
            return;
        };
        match slice(engine, &open.config, &open.plane, SLICE) {
            Ok(img) => {
                open.image = Some(img);
                open.texture = None;
            }
            Err(e) => super::log::line(format_args!("warning: inspector slice: {e}")),
        }
    }

    /// Re-span the open slice with `plane` (the window's toggle).
    pub fn inspector_plane(&mut self, plane: Plane) {
        let Some(open) = self.inspector.open.as_mut() else {
            return;
        };
        let up = open.config.render_camera().world_from_view().col(1);
        if let Some(p) = SlicePlane::through(&open.found, plane, up, SLICE) {
            open.plane = p;
            open.image = None;
        }
    }

    /// The numerics check of the scene as it is now (console `numerics`, the diagnostics).
    pub fn check_numerics(&mut self) -> Result<Figures, InspectError> {
        let config = numerics::numerics_config(&self.config)?;
        let engine = self.inspector.engine_on(self.engine.gl.clone())?;
        engine.ensure_loaded(&self.project, &config)?;
        numerics::measure(engine, &config, NUMERICS_SIZE)
    }

    /// After a frame: run a numerics check a reload asked for, once the camera is still.
    pub fn numerics_after_reload(&mut self) {
        if !self.inspector.numerics_due || !self.frames.idle() {
            return;
        }
        self.inspector.numerics_due = false;
        let result = self.check_numerics().map_err(|e| e.to_string());
        if let Ok(f) = &result {
            super::log::line(format_args!("{}", f.summary()));
        }
        self.inspector.numerics = Some(result);
    }
}

impl Inspector {
    /// Its engine, made on the window's context `gl` at first use.
    fn engine_on(&mut self, gl: Arc<glow::Context>) -> Result<&mut Engine, InspectError> {
        let engine = match self.engine.take() {
            Some(e) => e,
            None => Engine::new(gl)?,
        };
        Ok(self.engine.insert(engine))
    }
}
