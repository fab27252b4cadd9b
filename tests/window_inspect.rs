//! The window's ray inspector and numerics check: console `inspect X Y` records the same
//! rays `marchlab inspect` does for that pixel of an image the window's size, the window
//! keeps drawing afterwards, and bad pixels are named.

mod common;

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use app::App;

/// `key=value` of an answer.
fn field<'a>(answer: &'a str, key: &str) -> &'a str {
    answer
        .split_whitespace()
        .find_map(|w| w.strip_prefix(&format!("{key}=")))
        .unwrap_or_else(|| panic!("no {key}= in {answer}"))
}

#[test]
fn console_inspect_records_what_the_headless_inspector_records() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let mut app = App::start(&x.display, &common::root().join("shaders"), "demo1");
    assert_eq!(app.cmd("pause"), "ok");
    assert_eq!(app.cmd("time 0"), "ok");
    assert_eq!(app.cmd("resize 200 150"), "ok");
    let answer = app.cmd("inspect 100 90");
    assert!(
        answer.starts_with("ok inspect 100,90 of 200x150: "),
        "{answer}"
    );
    let preset = common::root()
        .join("presets/demo1.toml")
        .display()
        .to_string();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args([
            "inspect", "--preset", &preset, "--size", "200x150", "--pixel", "100,90", "--time",
            "0", "--out",
        ])
        .arg(tmp.path().join("o"))
        .output()
        .expect("inspect");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("o/steps.json")).expect("json"),
    )
    .expect("parse");
    let steps = json["steps"].as_array().expect("steps").len();
    assert_eq!(field(&answer, "steps"), steps.to_string(), "{answer}");
    assert_eq!(
        field(&answer, "stop"),
        json["stop"].as_str().expect("stop").replace(' ', "_")
    );
    let t: f64 = field(&answer, "t").parse().expect("t");
    let want = json["end_t"].as_f64().expect("end_t");
    assert!((t - want).abs() < 1e-5, "window t {t}, headless {want}");
    assert_eq!(field(&answer, "rays"), json["rays_traced"].to_string());
    // The window's own program is untouched: it keeps drawing frames. A paused scene may
    // have converged (and idled) meanwhile, so give it a change to draw first.
    assert_eq!(app.cmd("time 0.25"), "ok");
    let frames = app.cmd("wait-frames 2");
    assert!(frames.starts_with("ok frames="), "{frames}");
    let bad = app.cmd("inspect 200 10");
    assert_eq!(
        bad,
        "error: inspect 200 10: outside the 200x150 window; use X 0..199 and Y 0..149 (from the top-left)"
    );
    assert!(app
        .cmd("inspect 1")
        .starts_with("error: usage: inspect X Y"));
    let numerics = app.cmd("numerics");
    assert!(
        numerics.starts_with("ok numerics: max slope "),
        "{numerics}"
    );
    assert!(
        numerics.contains(" 0 overshoot pixels"),
        "demo1 is safe: {numerics}"
    );
    app.cmd("quit");
}

#[test]
fn a_program_without_marchlabs_marcher_is_refused_and_the_window_keeps_running() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let st = tmp.path().join("st.glsl");
    std::fs::write(
        &st,
        "void mainImage(out vec4 o, in vec2 p) { o = vec4(p.x / iResolution.x, 0.0, 0.0, 1.0); }\n",
    )
    .expect("st");
    let file = st.display().to_string();
    let mut app = App::spawn(
        &x.display,
        &["run", "--shader", &file, "--size", "64x48"],
        &[],
    );
    let inspect = app.cmd("inspect 5 5");
    assert!(
        inspect.starts_with("error: inspect: ")
            && inspect.contains("has no marchlab marcher (a Shadertoy mainImage)"),
        "{inspect}"
    );
    let numerics = app.cmd("numerics");
    assert!(numerics.contains("has no marchlab marcher"), "{numerics}");
    assert!(
        app.cmd("wait-frames 2").starts_with("ok frames="),
        "still drawing"
    );
    let fps = app.cmd("fps");
    assert!(
        !fps.contains("=-"),
        "no figure from a target the program did not write: {fps}"
    );
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn an_inspect_answer_comes_with_its_panel_on_screen_while_idle() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let mut app = App::start(&x.display, &common::root().join("shaders"), "basic");
    assert_eq!(app.cmd("pause"), "ok");
    assert!(app.cmd("wait-converged 60").starts_with("ok"));
    let before = tmp.path().join("before.png");
    assert!(app
        .cmd(&format!("screenshot-window {}", before.display()))
        .starts_with("ok"));
    assert!(app.cmd("inspect 120 90").starts_with("ok inspect 120,90"));
    let after = tmp.path().join("after.png");
    assert!(app
        .cmd(&format!("screenshot-window {}", after.display()))
        .starts_with("ok"));
    let (a, b) = (
        image::open(&before).expect("before").to_rgba8(),
        image::open(&after).expect("after").to_rgba8(),
    );
    let changed = a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
    assert!(
        changed > 1000,
        "the Inspector panel is on the first frame after the answer ({changed} pixels changed)"
    );
    assert_eq!(app.cmd("quit"), "ok");
}
