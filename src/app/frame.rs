//! One window frame: advance time and camera, have [`marchlab_render::progressive`] plan and
//! draw it (changing: one sample at the scale that holds the budget; still: the next
//! jittered sample; converged: nothing), put the output with the overlay on the window,
//! present, then screenshots (from the output: no overlay) and reload bookkeeping.

use std::time::Instant;

use glow::HasContext;

use super::errors::ScreenshotError;
use super::gl_window::GlWindow;
use super::output_window::OutputWindow;
use super::session::Session;
use marchlab_capture::capture::{write_still, RenderParams};
use marchlab_gpu::timing;
use marchlab_render::engine::FrameClock;
use marchlab_render::progressive::FrameState;

/// Draw and present one frame: the image at the output window's size when there is one
/// (else the control window's), the control window with its overlay, then the output.
pub fn redraw(
    window: &mut GlWindow,
    overlay: &mut super::overlay::Overlay,
    output: Option<&OutputWindow>,
    s: &mut Session,
) {
    let start = Instant::now();
    s.stage_step(start);
    s.midi_step();
    let dt = advance_clock(s, start);
    s.audio_step(dt);
    s.sound_step();
    let size = window.window.inner_size();
    let gl = window.gl.clone();
    let (w, h) = (size.width, size.height);
    let [rw, rh] = output
        .map(OutputWindow::size)
        .filter(|[a, b]| *a > 0 && *b > 0)
        .unwrap_or([w, h]);
    let mut shot_params = None;
    let mut drew = false;
    let mut shown = false;
    if rw > 0 && rh > 0 {
        let Some(d) = draw_scene(s, &gl, [rw, rh], dt, start) else {
            return;
        };
        drew = d;
        if !s.console.screenshots.is_empty() {
            shot_params = capture_params(s, &gl, [rw, rh]);
        }
        // After the capture: a screenshot's sample count is the one its image holds.
        s.frames.finish_frame(Instant::now());
        s.inspector.window_size = (rw, rh);
        s.inspector_update();
        if w > 0 && h > 0 {
            overlay.run(&window.window, |ui| super::ui::overlay(ui, s));
            if let Some(image) = s.frames.output() {
                if let Err(e) = overlay.paint(&gl, image, [w, h]) {
                    super::log::line(format_args!("warning: the overlay: {e}"));
                }
            }
            s.answer_when_shown(overlay.wants_repaint());
            shown = true;
            window_screenshots(s, &gl, [w, h]);
            if let Err(e) = window.swap() {
                super::log::line(format_args!("warning: swap failed: {e}"));
            }
        }
        if let Some(o) = output {
            present_output(s, window, o);
        }
    }
    if !shown {
        // Minimised: no panel to wait for.
        s.answer_when_shown(false);
    }
    let presented = Instant::now();
    let ms = (presented - start).as_secs_f64() * 1e3;
    record_frame(s, drew, presented, ms);
    finish_screenshots(s, shot_params, [rw, rh]);
    s.after_present(presented, ms, drew);
    s.check_converged(presented);
    s.check_resize((w, h), presented);
    s.check_frames(presented);
    s.check_osc(presented);
    s.check_midi(presented);
    s.check_audio(presented);
    s.check_level(presented);
    s.check_sound(presented);
    s.record_step((rw, rh));
    s.numerics_after_reload();
}

/// The output window shows the frame; `screenshot-output` reads it as shown.
fn present_output(s: &mut Session, window: &GlWindow, o: &OutputWindow) {
    let Some(image) = s.frames.output() else {
        return;
    };
    let shots = std::mem::take(&mut s.console.output_shots);
    let [w, h] = o.size();
    if w == 0 || h == 0 {
        for path in shots {
            s.screenshot_done(&path, true, Err(ScreenshotError::Minimised));
        }
        return;
    }
    match o.present(window, image, !shots.is_empty()) {
        Ok(rows) => {
            for path in shots {
                let result = match &rows {
                    Some(rows) => {
                        write_still(&path, (w, h), rows, &[]).map_err(ScreenshotError::Write)
                    }
                    None => Err(ScreenshotError::Minimised),
                };
                s.screenshot_done(&path, true, result);
            }
        }
        Err(e) => {
            super::log::line(format_args!("warning: {e}"));
            for path in shots {
                let why = anyhow::anyhow!("{e}");
                s.screenshot_done(&path, true, Err(ScreenshotError::Write(why)));
            }
        }
    }
}

/// Advance the scene time (unless paused) and the fly camera; returns the frame's dt.
fn advance_clock(s: &mut Session, start: Instant) -> f64 {
    let dt = (start - s.clock.last_frame).as_secs_f64().min(0.25);
    s.clock.last_frame = start;
    if !s.clock.paused {
        s.clock.time += dt;
    }
    s.motion.input.controls.fly(&mut s.config.camera, dt);
    s.config.time = s.clock.time;
    dt
}

/// Plan and draw the frame (with its GPU time where timer queries are real) and sample the
/// per-pixel figures; `None` when the targets could not be made. Returns whether the scene
/// was drawn.
fn draw_scene(
    s: &mut Session,
    gl: &glow::Context,
    size: [u32; 2],
    dt: f64,
    start: Instant,
) -> Option<bool> {
    let query = if s.engine.info.timer_queries_real() {
        timing::begin(gl)
    } else {
        None
    };
    let frame = FrameState {
        config: &s.config,
        size,
        paused: s.clock.paused,
        time: s.clock.time,
        frame: s.clock.frame,
        building: s.live.building(),
        clock: FrameClock {
            frame: s.clock.frame - s.clock.frame_origin,
            delta: dt as f32,
            mouse: s.motion.input.mouse,
            stage: Some(s.stage.uniforms(s.clock.time, start)),
            ..FrameClock::default()
        },
    };
    let drawn = match s.frames.draw(gl, &mut s.engine, &frame, start) {
        Ok(d) => d,
        Err(e) => {
            s.ui.message = e.to_string();
            return None;
        }
    };
    for w in &drawn.warnings {
        super::log::line(format_args!("{w}"));
    }
    if let Some(q) = query {
        s.stats.gpu_ms = Some(timing::end(gl, q));
    }
    finish_output(s, gl, drawn.drew)?;
    Some(drawn.drew)
}

/// A dark output before the first build (the overlay's pass puts the output on the
/// window), and sample the per-pixel cost figures (as bench/cost count them) twice a second
/// or so.
fn finish_output(s: &mut Session, gl: &glow::Context, drew: bool) -> Option<()> {
    let output = s.frames.output()?;
    if !drew && s.engine.loaded().is_none() {
        // Nothing built yet (the first build runs on the worker).
        // SAFETY: our target's FBO on the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(output.framebuffer()));
            gl.clear_color(0.06, 0.06, 0.08, 1.0);
            gl.clear(glow::COLOR_BUFFER_BIT);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
    }
    if drew && s.clock.frame % 30 == 0 {
        if let Some(t) = s.frames.stats_target() {
            let rb = t.read(gl);
            s.stats.evals_steps = Some((rb.stat_mean(0), rb.stat_mean(1)));
        }
    }
    Some(())
}

/// The output image and its parameters, for the screenshots this frame answers.
fn capture_params(
    s: &Session,
    gl: &glow::Context,
    [w, h]: [u32; 2],
) -> Option<(marchlab_gpu::Readback, RenderParams)> {
    let output = s.frames.output()?;
    let rb = output.read(gl);
    let mut params = RenderParams::from_config(
        &s.config,
        &s.engine.values(&s.config),
        (w, h),
        s.engine.info.to_string(),
    );
    params.samples = s.frames.samples();
    Some((rb, params))
}

/// `screenshot-window`: the back buffer, overlay included.
fn window_screenshots(s: &mut Session, gl: &glow::Context, [w, h]: [u32; 2]) {
    for path in std::mem::take(&mut s.console.window_shots) {
        let rows = super::output_window::read_back(gl, w, h);
        let result = write_still(&path, (w, h), &rows, &[]).map_err(ScreenshotError::Write);
        s.screenshot_done(&path, true, result);
    }
}

/// Count a drawn frame (frame log, scale controller, compile-frame maximum) and forget
/// frames older than 5 s.
fn record_frame(s: &mut Session, drew: bool, presented: Instant, ms: f64) {
    if drew {
        s.clock.frame += 1;
        s.stats
            .frame_ms
            .push_back((presented, ms, s.live.building()));
        s.frames.presented(ms);
        if s.live.building() {
            s.stats.max_compile_frame_ms = s.stats.max_compile_frame_ms.max(ms);
        }
    }
    while s
        .stats
        .frame_ms
        .front()
        .is_some_and(|(t, _, _)| (presented - *t).as_secs_f64() > 5.0)
    {
        s.stats.frame_ms.pop_front();
    }
}

/// Write the screenshots this frame captured (or refuse them while minimised).
fn finish_screenshots(
    s: &mut Session,
    shot: Option<(marchlab_gpu::Readback, RenderParams)>,
    [w, h]: [u32; 2],
) {
    if let Some((rb, params)) = shot {
        for (path, console) in std::mem::take(&mut s.console.screenshots) {
            let result = write_still(
                &path,
                (rb.width, rb.height),
                &rb.color,
                &params.text_chunks(),
            )
            .map_err(ScreenshotError::Write);
            s.screenshot_done(&path, console, result);
        }
    } else if w == 0 || h == 0 {
        for (path, console) in std::mem::take(&mut s.console.screenshots) {
            s.screenshot_done(&path, console, Err(ScreenshotError::Minimised));
        }
    }
}
