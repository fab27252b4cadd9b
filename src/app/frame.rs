//! One window frame: advance time and camera, draw the scene through the engine into the
//! offscreen target, blit it to the window, draw the overlay, present, then screenshots
//! (from the target: no overlay) and reload bookkeeping.

use std::time::Instant;

use glow::HasContext;

use super::gl_window::GlWindow;
use super::session::Session;
use crate::capture::{write_png, RenderParams};
use crate::engine::FrameClock;
use crate::gpu::{timing, Target};

thread_local! {
    static TARGET: std::cell::RefCell<Option<Target>> = const { std::cell::RefCell::new(None) };
}

/// Draw and present one frame.
pub fn redraw(window: &mut GlWindow, egui: &mut egui_glow::EguiGlow, s: &mut Session) {
    let start = Instant::now();
    let dt = (start - s.last_frame).as_secs_f64().min(0.25);
    s.last_frame = start;
    if !s.paused {
        s.time += dt;
    }
    s.controls.fly(&mut s.config.camera, dt);
    s.config.time = s.time;
    let size = window.window.inner_size();
    let gl = window.gl.clone();
    let (w, h) = (size.width, size.height);
    let mut shot_params = None;
    if w > 0 && h > 0 {
        TARGET.with(|cell| {
            let mut slot = cell.borrow_mut();
            if slot.as_ref().is_none_or(|t| t.width != w || t.height != h) {
                if let Some(old) = slot.take() {
                    old.delete(&gl);
                }
                match Target::new(&gl, w, h) {
                    Ok(t) => *slot = Some(t),
                    Err(e) => s.ui.message = e.to_string(),
                }
            }
            let Some(target) = slot.as_ref() else { return };
            let real_gpu = s.engine.info.timer_queries_real();
            let query = if real_gpu { timing::begin(&gl) } else { None };
            let clock = FrameClock {
                frame: s.frame,
                delta: dt as f32,
                mouse: [0.0; 4],
            };
            if !s.engine.draw(target, &s.config, clock, [w, h], [0, 0]) {
                // Nothing built yet (the first build runs on the worker): a dark screen.
                // SAFETY: our target's FBO on the current context.
                unsafe {
                    gl.bind_framebuffer(glow::FRAMEBUFFER, Some(target.framebuffer()));
                    gl.clear_color(0.06, 0.06, 0.08, 1.0);
                    gl.clear(glow::COLOR_BUFFER_BIT);
                    gl.bind_framebuffer(glow::FRAMEBUFFER, None);
                }
            }
            if let Some(q) = query {
                s.gpu_ms = Some(timing::end(&gl, q));
            }
            // SAFETY: our target's FBO and the default framebuffer of the current context.
            unsafe {
                gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(target.framebuffer()));
                gl.read_buffer(glow::COLOR_ATTACHMENT0);
                gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, None);
                gl.blit_framebuffer(
                    0,
                    0,
                    w as i32,
                    h as i32,
                    0,
                    0,
                    w as i32,
                    h as i32,
                    glow::COLOR_BUFFER_BIT,
                    glow::NEAREST,
                );
                gl.bind_framebuffer(glow::FRAMEBUFFER, None);
                gl.viewport(0, 0, w as i32, h as i32);
            }
            // The same per-pixel cost figures as bench/cost, sampled twice a second or so.
            if s.frame % 30 == 0 {
                let rb = target.read(&gl);
                s.evals_steps = Some((rb.stat_mean(0), rb.stat_mean(1)));
            }
            if !s.screenshots.is_empty() {
                let rb = target.read(&gl);
                let params = RenderParams::from_config(
                    &s.config,
                    &s.engine.values(&s.config),
                    (w, h),
                    s.engine.info.to_string(),
                );
                shot_params = Some((rb, params));
            }
        });
        egui.run(&window.window, |ui| super::ui::overlay(ui, s));
        egui.paint(&window.window);
        for path in std::mem::take(&mut s.window_shots) {
            let mut px = vec![0u8; (w * h * 4) as usize];
            // SAFETY: reading the current context's default back buffer into a sized buffer.
            unsafe {
                gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
                gl.read_buffer(glow::BACK);
                gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
                gl.read_pixels(
                    0,
                    0,
                    w as i32,
                    h as i32,
                    glow::RGBA,
                    glow::UNSIGNED_BYTE,
                    glow::PixelPackData::Slice(Some(&mut px)),
                );
            }
            let rows: Vec<u8> = px
                .chunks_exact((w * 4) as usize)
                .rev()
                .flatten()
                .copied()
                .collect();
            let result = write_png(&path, w, h, &rows, &[]).map_err(|e| format!("{e:#}"));
            s.screenshot_done(&path, true, result);
        }
        if let Err(e) = window.swap() {
            eprintln!("warning: swap failed: {e}");
        }
    }
    let presented = Instant::now();
    let ms = (presented - start).as_secs_f64() * 1e3;
    s.frame += 1;
    s.frame_ms.push_back((presented, ms));
    while s
        .frame_ms
        .front()
        .is_some_and(|(t, _)| (presented - *t).as_secs_f64() > 5.0)
    {
        s.frame_ms.pop_front();
    }
    if s.live.building() {
        s.max_compile_frame_ms = s.max_compile_frame_ms.max(ms);
    }
    if let Some((rb, params)) = shot_params {
        for (path, console) in std::mem::take(&mut s.screenshots) {
            let result = write_png(&path, rb.width, rb.height, &rb.color, &params.text_chunks())
                .map_err(|e| format!("{e:#}"));
            s.screenshot_done(&path, console, result);
        }
    } else if w == 0 || h == 0 {
        for (path, console) in std::mem::take(&mut s.screenshots) {
            s.screenshot_done(
                &path,
                console,
                Err("the window is minimised; restore it first".into()),
            );
        }
    }
    s.after_present(presented, ms);
}
