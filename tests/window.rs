//! The playground window under Xvfb, driven through its console like a script would:
//! screenshots, every editor save pattern reloading exactly once, a broken include
//! reported at file:line with the last good image kept, recovery, quit.

mod common;

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use app::{copy_dir, App};
use image::GenericImageView;
use std::process::Command;

#[test]
fn console_drives_hot_reload_through_every_save_pattern() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let shaders = tmp.path().join("shaders");
    copy_dir(&common::root().join("shaders"), &shaders);
    let scene = shaders.join("scenes/smooth_blend.glsl");
    let sdf = shaders.join("lib/sdf.glsl");
    let original = std::fs::read_to_string(&scene).expect("scene");
    let mut app = App::start(&x.display, &shaders, "smooth_blend");
    assert!(
        app.cmd("fly away").starts_with("error:"),
        "unknown commands get an error line"
    );
    assert!(app.cmd("set uNoSuch 1").starts_with("error:"));
    assert!(app.cmd("pause").starts_with("ok"));
    let mut last = app.converged_screenshot(&tmp.path().join("start.png"));
    let colours = [
        "0.5, 0.5, 0.9",
        "0.9, 0.2, 0.2",
        "0.2, 0.9, 0.2",
        "0.9, 0.9, 0.2",
        "0.2, 0.9, 0.9",
        "0.9, 0.2, 0.9",
        "0.6, 0.3, 0.1",
        "0.1, 0.3, 0.6",
        "0.7, 0.7, 0.7",
        "0.3, 0.8, 0.5",
    ];
    let patterns = marchlab_lab::save_patterns::all();
    assert_eq!(patterns.len(), colours.len());
    for (i, ((name, save), colour)) in patterns.into_iter().zip(colours).enumerate() {
        // The scene file is watched the first time the sphere's colour (a dependency) changes.
        let text = original.replace("mat(vec3(0.95, 0.4, 0.3))", &format!("mat(vec3({colour}))"));
        assert_ne!(text, original);
        save(&scene, &text).expect("save");
        app.wait_build(10, |r| {
            r.starts_with("ok reload ok: ")
                && r.contains("smooth_blend.glsl")
                && r.contains("save-to-frame")
        });
        let img = app.converged_screenshot(&tmp.path().join(format!("save{i}.png")));
        assert!(img != last, "{name}: the image did not change");
        last = img;
        let again = app.cmd("wait-reload 0.4");
        assert_eq!(
            again, "error: timeout",
            "{name}: one save must reload exactly once"
        );
    }
    // Break a nested include: error at that file:line, the image stays the last good one.
    let good = std::fs::read_to_string(&sdf).expect("sdf");
    let line = good
        .lines()
        .position(|l| l.contains("return length(p) - r;"))
        .expect("sdSphere line")
        + 1;
    std::fs::write(
        &sdf,
        good.replace("return length(p) - r;", "return length(p) - rr;"),
    )
    .expect("break");
    app.wait_build(10, |r| {
        r.starts_with("ok reload failed: ")
            && r.contains(&format!("lib/sdf.glsl:{line}:"))
            && r.contains("rr")
    });
    let broken = app.converged_screenshot(&tmp.path().join("broken.png"));
    assert!(
        broken == last,
        "a failed build must keep the last good image"
    );
    std::fs::write(&sdf, &good).expect("fix");
    app.wait_build(10, |r| {
        r.starts_with("ok reload ok: ") && r.contains("sdf.glsl")
    });
    let fixed = app.converged_screenshot(&tmp.path().join("fixed.png"));
    assert!(
        fixed == last,
        "the fixed file renders the same as before the break"
    );
    // Effects and presets switch through the console too.
    assert!(app
        .cmd("effect soft_shadows off")
        .starts_with("ok reload ok"));
    let no_shadow = app.converged_screenshot(&tmp.path().join("noshadow.png"));
    assert!(no_shadow != fixed);
    // Slider values survive a reload while they still fit, and reset when the range shrinks.
    let fitted = std::fs::read_to_string(&scene).expect("scene");
    let default_look = app.converged_screenshot(&tmp.path().join("k_default.png"));
    assert_eq!(app.cmd("set uSmoothK 1.5"), "ok");
    let k15 = app.converged_screenshot(&tmp.path().join("k15.png"));
    assert!(k15 != default_look, "uSmoothK changes the image");
    std::fs::write(
        &scene,
        format!("{fitted}\n// a comment-only save still rebuilds\n"),
    )
    .expect("save");
    app.wait_build(10, |r| r.starts_with("ok reload ok"));
    assert!(
        app.converged_screenshot(&tmp.path().join("k15_again.png")) == k15,
        "the value survived the reload"
    );
    let narrowed = fitted.replace(
        "uniform float uSmoothK = 0.5;   // @slider(0.001, 2.0)",
        "uniform float uSmoothK = 0.5;   // @slider(0.001, 1.0)",
    );
    assert_ne!(narrowed, fitted, "annotation found");
    std::fs::write(&scene, narrowed).expect("save");
    app.wait_build(10, |r| r.starts_with("ok reload ok"));
    assert!(
        app.converged_screenshot(&tmp.path().join("k_reset.png")) == default_look,
        "1.5 no longer fits @slider(0.001, 1.0): reset to the default"
    );
    // Save the current state as a preset (atomically) and render it headless: same camera.
    assert_eq!(app.cmd("camera 0.5 1.5 4 10 -15"), "ok");
    let saved = tmp.path().join("saved.toml");
    assert!(app
        .cmd(&format!("save-preset {}", saved.display()))
        .starts_with("ok"));
    let p = marchlab_scene::preset::Preset::load(&saved).expect("saved preset loads");
    assert_eq!(
        (p.camera.position, p.camera.yaw, p.camera.pitch),
        ([0.5, 1.5, 4.0], 10.0, -15.0)
    );
    assert!(
        !p.effects
            .contains(&marchlab_scene::scene::Effect::SoftShadows),
        "effect state saved"
    );
    // Resizing re-creates the target at the new size: the image is never stretched.
    // `resize` answers once the window has the size, so the next frame is drawn at it.
    assert_eq!(app.cmd("resize 200 150"), "ok");
    let shot = tmp.path().join("resized.png");
    app.screenshot(&shot);
    assert_eq!(image::open(&shot).expect("png").dimensions(), (200, 150));
    assert_eq!(app.cmd("resize 1 1"), "ok");
    app.screenshot(&shot);
    assert_eq!(image::open(&shot).expect("png").dimensions(), (1, 1));
    assert_eq!(app.cmd("resize 240 180"), "ok");
    let fps = app.cmd("fps");
    assert!(
        fps.starts_with("ok fps=")
            && fps.contains("median_ms=")
            && fps.contains("evals_per_pixel=")
            && fps.contains(" sdf_counters=yes "),
        "{fps}"
    );
    assert_eq!(app.cmd("quit"), "ok");
    let status = app.client.child().wait().expect("wait");
    assert_eq!(status.code(), Some(0));
}

#[test]
fn a_users_shadertoy_file_is_watched_and_reloaded() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let toy = tmp.path().join("toy.glsl");
    let body = |c: &str| {
        format!("void mainImage(out vec4 fragColor, in vec2 fragCoord) {{\n    vec2 uv = fragCoord / iResolution.xy;\n    fragColor = vec4(uv, {c}, 1.0);\n}}\n")
    };
    std::fs::write(&toy, body("0.2")).expect("write");
    let toy_path = toy.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--shader", &toy_path, "--size", "160x120"],
        &[],
    );
    let a = app.screenshot(&tmp.path().join("a.png"));
    std::fs::write(&toy, body("0.9")).expect("write");
    app.wait_build(10, |r| {
        r.starts_with("ok reload ok: ") && r.contains("toy.glsl")
    });
    let b = app.screenshot(&tmp.path().join("b.png"));
    assert!(a != b);
    // Blue went from 0.2 to 0.9 everywhere.
    assert!(b[2] > 220 && a[2] < 60, "blue {} -> {}", a[2], b[2]);
    assert_eq!(app.cmd("quit"), "ok");
}

/// Paused, a new `time` restarts refinement: the converged screenshot shows the new time
/// (issue 19, item 19); a screenshot path may hold spaces (item 22).
#[test]
fn a_new_time_while_paused_shows_that_time() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let toy = tmp.path().join("clock.glsl");
    std::fs::write(
        &toy,
        "void mainImage(out vec4 o, in vec2 p) { o = vec4(fract(iTime / 10.0), 0.0, 0.0, 1.0); }\n",
    )
    .expect("write");
    let toy_path = toy.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--shader", &toy_path, "--size", "64x48"],
        &[],
    );
    assert_eq!(app.cmd("pause"), "ok");
    assert_eq!(app.cmd("time 1"), "ok");
    let a = app.converged_screenshot(&tmp.path().join("a b.png"));
    assert_eq!(app.cmd("time 7"), "ok");
    let b = app.converged_screenshot(&tmp.path().join("c d.png"));
    assert!((i32::from(a[0]) - 26).abs() <= 2, "t = 1: red {}", a[0]);
    assert!((i32::from(b[0]) - 179).abs() <= 2, "t = 7: red {}", b[0]);
    assert!(app
        .cmd("wait-converged 1e300")
        .starts_with("error: wait-converged 1e300: use 0 to 3600 seconds"));
    assert_eq!(app.cmd("quit"), "ok");
}

/// A project buffer that writes NaN/Inf shows in the diagnostics with its file (issue 19,
/// item 15), not only as black pixels.
#[test]
fn a_nan_buffer_shows_in_the_diagnostics() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("p");
    std::fs::create_dir_all(&p).expect("mkdir");
    std::fs::write(
        p.join("buffer_a.glsl"),
        "void mainImage(out vec4 o, in vec2 u) { float z = 0.0; o = vec4(z / z); }\n",
    )
    .expect("w");
    std::fs::write(
        p.join("image.glsl"),
        "void mainImage(out vec4 o, in vec2 u) { o = texelFetch(iChannel0, ivec2(u), 0); }\n",
    )
    .expect("w");
    std::fs::write(
        p.join("shadertoy.toml"),
        "[image]\niChannel0 = { buffer = \"a\" }\n",
    )
    .expect("w");
    let dir = p.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--project", &dir, "--size", "64x48"],
        &[],
    );
    assert!(app.cmd("wait-frames 3 60").starts_with("ok frames="));
    let d = app.cmd("diagnostics");
    assert!(
        d.contains("buffer_a.glsl: wrote NaN/Inf in 3072 pixels"),
        "{d}"
    );
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn high_dpi_renders_at_physical_pixels() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let mut app = App::spawn(
        &x.display,
        &["run", "--preset", "basic", "--size", "160x120"],
        &[("WINIT_X11_SCALE_FACTOR", "2")],
    );
    let shot = tmp.path().join("hidpi.png");
    app.screenshot(&shot);
    // 160x120 logical points at scale 2: the scene is rendered at 320x240 pixels, not upscaled.
    assert_eq!(image::open(&shot).expect("png").dimensions(), (320, 240));
    let win = tmp.path().join("window.png");
    assert!(app
        .cmd(&format!("screenshot-window {}", win.display()))
        .starts_with("ok"));
    assert_eq!(image::open(&win).expect("png").dimensions(), (320, 240));
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn the_app_keeps_running_when_stdin_closes() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let log = tmp.path().join("log.txt");
    let shaders = common::root().join("shaders");
    let shaders = shaders.to_string_lossy();
    let mut app = App::spawn_logged(
        &x.display,
        &[
            "--shaders",
            &shaders,
            "run",
            "--preset",
            "basic",
            "--size",
            "240x180",
        ],
        &[],
        Some(&log),
    );
    assert!(app.cmd("fps").starts_with("ok"));
    app.client.close_stdin();
    // The window logs that it handled the end of its console; it must still run then.
    let ack = "console closed (stdin ended); the window keeps running";
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while !std::fs::read_to_string(&log)
        .unwrap_or_default()
        .contains(ack)
    {
        assert!(
            app.client.child().try_wait().expect("try_wait").is_none(),
            "the app exited when stdin closed"
        );
        assert!(
            std::time::Instant::now() < deadline,
            "no acknowledgement in the log"
        );
        std::thread::yield_now();
    }
    assert!(
        app.client.child().try_wait().expect("try_wait").is_none(),
        "the app exited when stdin closed"
    );
}

#[test]
fn run_without_a_display_names_the_headless_commands() {
    let out = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args(["run", "--preset", "basic"])
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("run");
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("needs a display")
            && err.contains("marchlab render")
            && err.contains("selftest"),
        "{err}"
    );
}

/// A Book of Shaders file (glslCanvas: GLSL ES 1.00, `u_resolution`, `gl_FragColor`) in the
/// real window: drawn, watched and reloaded like any `--shader` file; the console's
/// `marcher NAME on|off` is answered as `effect` is, and refuses a name it does not know.
#[test]
fn a_book_of_shaders_file_runs_in_the_window_and_reloads() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let book = tmp.path().join("book.frag");
    let body = |c: &str| {
        format!("#ifdef GL_ES\nprecision mediump float;\n#endif\nuniform vec2 u_resolution;\nvoid main() {{\n    vec2 st = gl_FragCoord.xy / u_resolution;\n    gl_FragColor = vec4(st, {c}, 1.0);\n}}\n")
    };
    std::fs::write(&book, body("0.2")).expect("write");
    let path = book.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--shader", &path, "--size", "160x120"],
        &[],
    );
    let a = app.screenshot(&tmp.path().join("a.png"));
    std::fs::write(&book, body("0.9")).expect("write");
    app.wait_build(10, |r| {
        r.starts_with("ok reload ok: ") && r.contains("book.frag")
    });
    let b = app.screenshot(&tmp.path().join("b.png"));
    // Blue went from 0.2 to 0.9 everywhere; the top-left pixel is red 0, green 1 (st).
    assert!(b[2] > 220 && a[2] < 60, "blue {} -> {}", a[2], b[2]);
    assert!(a[0] < 8 && a[1] > 245, "{:?}", &a[..4]);
    let on = app.cmd("marcher depth_reuse on");
    assert!(on.starts_with("ok reload ok: "), "{on}");
    let bad = app.cmd("marcher warp on");
    assert!(
        bad.starts_with("error: unknown marcher feature `warp`"),
        "{bad}"
    );
    assert_eq!(app.cmd("quit"), "ok");
}

/// An ISF `event` is a button that is true for one frame: `set flash true` fires it, a
/// persistent target latches that it fired (red), and the output's green shows it is false
/// again a few frames later.
#[test]
fn an_event_fires_for_one_frame_in_the_window() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let file = tmp.path().join("flash.fs");
    std::fs::write(&file, "/*{ \"INPUTS\": [ { \"NAME\": \"flash\", \"TYPE\": \"event\" } ], \"PASSES\": [ { \"TARGET\": \"seen\", \"PERSISTENT\": true }, {} ] }*/\nvoid main() {\n    vec4 last = IMG_THIS_PIXEL(seen);\n    float now = flash ? 1.0 : 0.0;\n    if (PASSINDEX == 0) gl_FragColor = vec4(max(last.r, now), 0.0, 0.0, 1.0);\n    else gl_FragColor = vec4(last.r, now, 0.0, 1.0);\n}\n").expect("write");
    let path = file.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--shader", &path, "--size", "64x48"],
        &[],
    );
    let before = app.screenshot(&tmp.path().join("before.png"));
    assert!(before[0] < 8 && before[1] < 8, "{:?}", &before[..4]);
    let set = app.cmd("set flash true");
    assert!(set.starts_with("ok"), "{set}");
    assert!(app.cmd("wait-frames 4 10").starts_with("ok frames="));
    let after = app.screenshot(&tmp.path().join("after.png"));
    assert!(after[0] > 245, "it fired: {:?}", &after[..4]);
    assert!(after[1] < 8, "and is false again: {:?}", &after[..4]);
    assert_eq!(app.cmd("quit"), "ok");
}
