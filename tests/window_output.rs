//! The output window for the audience (`--output-window`) under Xvfb: two windows, the
//! output borderless at the monitor's 1920x1080 while the control window is 320x240; the
//! image rendered at the output's size; both windows show the same frame (their
//! screenshots taken in one frame agree pixel for pixel where the control window shows the
//! image scaled to fit, black bars around it) while time plays.

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use std::path::Path;

use app::App;

/// Position and time in the colour: each pixel says where it is and which frame drew it.
const TOY: &str = "void mainImage(out vec4 c, in vec2 p) {
    c = vec4(p / iResolution.xy, fract(iTime * 0.37), 1.0);
}
";

fn rgb(img: &image::RgbaImage, x: u32, y_top: u32) -> [u8; 3] {
    let p = img.get_pixel(x, y_top).0;
    [p[0], p[1], p[2]]
}

/// Screenshots of both windows from one frame.
fn both(app: &mut App, dir: &Path, tag: &str) -> (image::RgbaImage, image::RgbaImage) {
    let (out, control) = (
        dir.join(format!("out{tag}.png")),
        dir.join(format!("control{tag}.png")),
    );
    // One answer a file, the control window's first.
    let a = app.cmd(&format!(
        "screenshot-output {} {}",
        out.display(),
        control.display()
    ));
    assert_eq!(a, format!("ok {}", control.display()));
    let b = app.read_answer();
    assert_eq!(b, format!("ok {}", out.display()));
    let open = |p: &Path| image::open(p).expect("png").to_rgba8();
    (open(&out), open(&control))
}

#[test]
fn the_output_window_fills_its_monitor_and_shows_the_control_windows_frame() {
    let x = xvfb::Xvfb::start_with_screen("1920x1080x24");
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
    let mut blues = Vec::new();
    for tag in ["a", "b"] {
        let (out, control) = both(&mut app, tmp.path(), tag);
        assert_eq!(out.dimensions(), (1920, 1080));
        assert_eq!(control.dimensions(), (320, 240));
        // The image spans the output: its corners say 0 and 1 (within the texel of the
        // scale the frame budget picks while time plays).
        assert!(
            rgb(&out, 0, 1079)[..2].iter().all(|c| *c <= 3),
            "{:?}",
            rgb(&out, 0, 1079)
        );
        assert!(
            rgb(&out, 1919, 0)[..2].iter().all(|c| *c >= 252),
            "{:?}",
            rgb(&out, 1919, 0)
        );
        // The control window: 1920x1080 fitted into 320x240 is 320x180, 30 px bars.
        assert_eq!(rgb(&control, 160, 10), [0, 0, 0]);
        assert_eq!(rgb(&control, 160, 230), [0, 0, 0]);
        for (cx, cy) in [(0, 30), (17, 100), (160, 120), (319, 209), (250, 45)] {
            let gl_y = 239 - cy;
            let ix = ((cx as f64 + 0.5) * 6.0) as u32;
            let iy = ((gl_y as f64 + 0.5 - 30.0) * 6.0) as u32;
            assert_eq!(
                rgb(&control, cx, cy),
                rgb(&out, ix, 1079 - iy),
                "control ({cx},{cy}) vs output ({ix},{iy} from the bottom), frame {tag}"
            );
        }
        blues.push(rgb(&out, 960, 540)[2]);
    }
    // Time played between the two pairs: they are two frames, each shown in both windows.
    assert_ne!(blues[0], blues[1], "{blues:?}");
    let none = app.cmd("screenshot-output");
    assert!(
        none.starts_with("error: usage: screenshot-output"),
        "{none}"
    );
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn without_an_output_window_screenshot_output_says_how_to_open_one() {
    let x = xvfb::Xvfb::start_with_screen("1280x800x24");
    let tmp = tempfile::tempdir().expect("tmp");
    let shader = tmp.path().join("toy.glsl");
    std::fs::write(&shader, TOY).expect("toy");
    let shader = shader.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--shader", &shader, "--size", "64x48"],
        &[],
    );
    let a = app.cmd(&format!(
        "screenshot-output {}",
        tmp.path().join("o.png").display()
    ));
    assert_eq!(
        a,
        "error: no output window; start with run --output-window [MONITOR]"
    );
    assert!(!tmp.path().join("o.png").exists());
    assert_eq!(app.cmd("quit"), "ok");
}
