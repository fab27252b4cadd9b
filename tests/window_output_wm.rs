//! The output window under a real window manager (openbox on Xvfb), driven by X's own
//! input: F11 pressed in the control window takes the audience's window out of fullscreen
//! and back (the window manager's `_NET_WM_STATE` says so, and the image follows the
//! window's size), and with the control window minimised — and, before that, covered by the
//! fullscreen output — frames keep coming to the output window while time plays.

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

#[path = "common/wm.rs"]
mod wm;

use std::path::Path;

use app::App;
use marchlab::app::client::field;

const FULLSCREEN: &str = "_NET_WM_STATE_FULLSCREEN";

/// Time in the blue channel: two frames at different times differ there.
const TOY: &str = "void mainImage(out vec4 c, in vec2 p) {
    c = vec4(p / iResolution.xy, fract(iTime * 0.37), 1.0);
}
";

/// The output window's screenshot: its size and the blue (time) at its centre.
fn output(app: &mut App, dir: &Path, tag: &str) -> ((u32, u32), u8) {
    let path = dir.join(format!("out{tag}.png"));
    let a = app.cmd(&format!("screenshot-output {}", path.display()));
    assert_eq!(a, format!("ok {}", path.display()));
    let img = image::open(&path).expect("png").to_rgba8();
    let (w, h) = img.dimensions();
    (img.dimensions(), img.get_pixel(w / 2, h / 2).0[2])
}

fn frames(app: &mut App) -> (i64, String) {
    let a = app.cmd("fps");
    let n = field(&a, "frames")
        .and_then(|f| f.parse().ok())
        .expect("frames=");
    (n, field(&a, "fps").unwrap_or("?").to_string())
}

#[test]
fn f11_toggles_the_audience_window_and_it_keeps_drawing_while_the_controls_are_minimised() {
    let x = xvfb::Xvfb::start_with_screen("1920x1080x24");
    let wm = wm::WindowManager::start(&x.display);
    let tmp = tempfile::tempdir().expect("tmp");
    let shader = tmp.path().join("toy.glsl");
    std::fs::write(&shader, TOY).expect("toy");
    let shader = shader.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &[
            "run",
            "--shader",
            &shader,
            "--size",
            "320x240",
            "--output-window",
            "1",
        ],
        &[],
    );
    assert_eq!(app.cmd("overlay off"), "ok");
    let out = wm.window("marchlab output");
    let control = wm.window("marchlab");
    wm.until("the output window fullscreen", || {
        wm.has_state(&out, FULLSCREEN)
    });
    assert_eq!(output(&mut app, tmp.path(), "full").0, (1920, 1080));

    // F11 where the performer types, in the control window: the output leaves fullscreen.
    wm.xdotool(&["windowactivate", "--sync", &control]);
    wm.xdotool(&["key", "F11"]);
    wm.until("F11 ends fullscreen", || !wm.has_state(&out, FULLSCREEN));
    // Windowed, it takes the size it is given, and the image is drawn at that size.
    wm.xdotool(&["windowsize", "--sync", &out, "640", "360"]);
    let mut size = (0, 0);
    wm.until("the image at the window's new size", || {
        size = output(&mut app, tmp.path(), "windowed").0;
        size == (640, 360)
    });
    // F11 again: fullscreen on the monitor, the image at its size.
    wm.xdotool(&["windowactivate", "--sync", &control]);
    wm.xdotool(&["key", "F11"]);
    wm.until("F11 restores fullscreen", || wm.has_state(&out, FULLSCREEN));
    wm.until("the image at the monitor's size again", || {
        output(&mut app, tmp.path(), "full2").0 == (1920, 1080)
    });

    // The control window minimised (the window manager iconifies it): the output window
    // keeps drawing frames, each at a later time.
    // A Shadertoy pass has no marchlab marcher: the fps line says its counters are none.
    assert!(app.cmd("fps").contains(" sdf_counters=no "));
    let (before, fps_before) = frames(&mut app);
    wm.xdotool(&["windowminimize", "--sync", &control]);
    wm.until("the control window iconic", || wm.iconic(&control));
    let (_, blue_a) = output(&mut app, tmp.path(), "min_a");
    let waited = app.cmd("wait-frames 10 30");
    assert!(waited.starts_with("ok frames="), "{waited}");
    let (_, blue_b) = output(&mut app, tmp.path(), "min_b");
    let (after, fps_after) = frames(&mut app);
    eprintln!("fps with the controls shown {fps_before}, minimised {fps_after}");
    assert!(after >= before + 10, "frames {before} -> {after}");
    assert_ne!(blue_a, blue_b, "time did not move in the output window");
    assert_eq!(app.cmd("quit"), "ok");
}
