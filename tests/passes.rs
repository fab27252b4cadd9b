//! Render passes in the window and headless: adaptive resolution while the image changes,
//! progressive refinement when it stops (restarting on every change that matters), idling
//! when done, and headless `render --samples N` accumulating exactly as the window does.

mod common;

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use app::App;
use image::GenericImageView;
use marchlab_render::engine::RenderRequest;
use std::process::Command;

fn field(answer: &str, key: &str) -> String {
    answer
        .split(&format!("{key}="))
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .unwrap_or_else(|| panic!("no {key}= in `{answer}`"))
        .to_string()
}

fn basic(display: &str, extra: &[&str]) -> App {
    let mut args = vec!["run", "--preset", "basic", "--size", "160x120"];
    args.extend_from_slice(extra);
    App::spawn(display, &args, &[])
}

fn samples_in_png(path: &std::path::Path) -> u32 {
    marchlab_capture::capture::RenderParams::from_png(path)
        .expect("params")
        .samples
}

#[test]
fn one_sample_is_todays_image_bit_for_bit() {
    // The golden references were rendered before render passes existed; presets whose
    // library code did not change since must match them exactly.
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    for name in ["basic", "demo1", "fractal", "shadows", "smooth_blend"] {
        let file = project.preset_path(name);
        let config = marchlab_scene::scene::SceneConfig::from_preset(&file).expect("preset");
        engine.load(&project, &config).expect("load");
        let img = engine
            .render(&config, &RenderRequest::new(common::W, common::H))
            .expect("render");
        let e = marchlab_lab::golden::compare_with_reference(&common::root(), name, &img.color)
            .expect("golden");
        assert!(e.psnr_db.is_infinite(), "{name}: {} dB", e.psnr_db);
        let many = engine
            .render(
                &config,
                &RenderRequest::new(common::W, common::H).samples(4),
            )
            .expect("render");
        assert!(
            many.color != img.color,
            "{name}: 4 jittered samples differ from 1"
        );
    }
}

#[test]
fn headless_samples_equal_the_windows_converged_image() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("headless.png");
    let status = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args([
            "render",
            "--preset",
            "basic",
            "--size",
            "160x120",
            "--samples",
            "16",
            "--out",
        ])
        .arg(&out)
        .status()
        .expect("render");
    assert!(status.success());
    assert_eq!(samples_in_png(&out), 16);
    let b = image::open(&out).expect("png").to_rgba8().into_raw();
    // A 1 ms budget splits every sample into bands drawn over several frames: the
    // converged image must be the same.
    for budget in ["33", "1"] {
        let mut app = basic(&x.display, &["--samples", "16", "--budget-ms", budget]);
        assert_eq!(field(&app.cmd("wait-converged 60"), "ok samples"), "16");
        let bands: u32 = field(&app.cmd("fps"), "bands").parse().expect("bands");
        assert_eq!(
            bands > 1,
            budget == "1",
            "budget {budget}: {bands} bands per sample"
        );
        let shot = tmp.path().join(format!("window{budget}.png"));
        app.screenshot(&shot);
        assert_eq!(samples_in_png(&shot), 16);
        assert_eq!(app.cmd("quit"), "ok");
        let a = image::open(&shot).expect("png").to_rgba8().into_raw();
        let e = marchlab_lab::image_diff::compare_rgba(&a, &b);
        assert!(e.psnr_db >= 50.0, "budget {budget}: {} dB", e.psnr_db);
    }
}

#[test]
fn refinement_restarts_on_changes_and_the_window_idles_when_done() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let mut app = basic(&x.display, &[]);
    assert_eq!(field(&app.cmd("wait-converged 60"), "ok samples"), "16");
    // Converged and idle: no frames are drawn without input.
    let fps = app.cmd("fps");
    assert_eq!(field(&fps, "idle"), "true", "{fps}");
    let frames = field(&fps, "frames");
    // The one wait that proving a negative needs: the window says it drew nothing for 2 s.
    let w = app.cmd("wait-frames 1 2");
    assert!(w.starts_with("error: timeout") && w.contains("idle"), "{w}");
    assert_eq!(
        field(&app.cmd("fps"), "frames"),
        frames,
        "no frames while idle"
    );
    // Basic does not read iTime: a time change keeps the converged image. (The answer
    // right after the command may precede the frame that looks at it, so wait for it.)
    let before: u64 = field(&app.cmd("fps"), "frames").parse().expect("frames");
    assert_eq!(app.cmd("time 5"), "ok");
    assert_eq!(field(&app.cmd("wait-converged 30"), "ok samples"), "16");
    let fps = app.cmd("fps");
    let after: u64 = field(&fps, "frames").parse().expect("frames");
    assert_eq!(field(&fps, "idle"), "true", "{fps}");
    assert!(
        after - before <= 2,
        "a time change redrew {} frames of a scene that ignores time",
        after - before
    );
    // A camera move restarts: right after it the image has one sample, then it converges.
    for change in ["camera 0.2 1 5 3 -10", "set uAmbient 0.3"] {
        assert_eq!(app.cmd(change), "ok");
        let shot = tmp.path().join("after.png");
        app.screenshot(&shot);
        assert_eq!(
            samples_in_png(&shot),
            1,
            "{change}: the screenshot right after"
        );
        assert_eq!(
            field(&app.cmd("wait-converged 60"), "ok samples"),
            "16",
            "{change}"
        );
    }
    let before = field(&app.cmd("fps"), "frames");
    assert_eq!(app.cmd("set uAmbient 0.2"), "ok");
    app.cmd("wait-converged 60");
    assert_ne!(
        field(&app.cmd("fps"), "frames"),
        before,
        "frames again after `set`"
    );
    // A reload restarts too.
    assert!(app.cmd("effect ao off").starts_with("ok reload ok"));
    assert_eq!(field(&app.cmd("fps"), "samples"), "1");
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn a_tiny_budget_lowers_the_scale_and_budget_zero_keeps_full_resolution() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    // Demo 1 reads iTime: while time plays the image keeps changing.
    for (budget, want_low) in [("0.5", true), ("0", false)] {
        let mut app = App::spawn(
            &x.display,
            &[
                "run",
                "--preset",
                "demo1",
                "--size",
                "160x120",
                "--budget-ms",
                budget,
            ],
            &[],
        );
        // Twenty frames while the image changes: the scale controller has acted on them.
        assert!(app.cmd("wait-frames 20 120").starts_with("ok frames="));
        let scale = field(&app.cmd("fps"), "scale")
            .parse::<f64>()
            .expect("scale");
        if want_low {
            // Below the controller's start (0.25): the budget lowered it.
            assert!(scale < 0.25, "budget {budget}: scale {scale}");
        } else {
            assert_eq!(scale, 1.0, "budget 0: full resolution");
        }
        let w = app.cmd("wait-converged 0.2");
        assert!(
            w.starts_with("error: timeout") && w.contains("pause"),
            "{w}"
        );
        let shot = tmp.path().join(format!("b{budget}.png"));
        app.screenshot(&shot);
        assert_eq!(image::open(&shot).expect("png").dimensions(), (160, 120));
        assert_eq!(app.cmd("quit"), "ok");
    }
}

#[test]
fn a_history_target_keeps_the_previous_frame() {
    use glow::HasContext;
    use marchlab_gpu::ColorFormat;
    use marchlab_render::engine::passes::{TargetSpec, Targets};
    let (_ctx, engine) = common::engine();
    let gl = engine.gl.clone();
    let spec = TargetSpec {
        name: "buffer_a",
        scale: 0.5,
        format: ColorFormat::Rgba16F,
        stats: false,
        history: true,
    };
    let mut targets = Targets::default();
    targets
        .ensure(&gl, std::slice::from_ref(&spec), [8, 8])
        .expect("targets");
    let fill = |t: &marchlab_gpu::Target, v: f32| {
        // SAFETY: our target's framebuffer on the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(t.framebuffer()));
            gl.clear_buffer_f32_slice(glow::COLOR, 0, &[v, v, v, 1.0]);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
    };
    let current = targets.get("buffer_a").expect("current");
    assert_eq!((current.width, current.height), (4, 4), "half the output");
    fill(current, 1.0);
    targets.swap_history();
    fill(targets.get("buffer_a").expect("current"), 0.0);
    let prev = targets.previous("buffer_a").expect("history").read(&gl);
    let now = targets.get("buffer_a").expect("current").read(&gl);
    assert_eq!(prev.color[0], 255, "the previous frame is kept");
    assert_eq!(now.color[0], 0);
    // Same size again: nothing re-created, the history survives.
    targets.ensure(&gl, &[spec], [8, 8]).expect("targets");
    assert_eq!(
        targets
            .previous("buffer_a")
            .expect("history")
            .read(&gl)
            .color[0],
        255
    );
    targets.delete(&gl);
}
