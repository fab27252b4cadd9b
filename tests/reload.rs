//! Hot reload recovers from every failure, under Xvfb with the real watcher: a shader or a
//! preset's scene broken at start-up, a missing include created later, a broken preset
//! TOML, a long expression that `check` accepts, and bytes on stdin that are not UTF-8.

mod common;

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use app::{copy_dir, App};
use std::path::Path;
use std::process::Command;

/// A Shadertoy file painting one flat colour (blue channel `b`), plus extra text.
fn toy(b: &str, extra: &str) -> String {
    format!("{extra}\nvoid mainImage(out vec4 c, in vec2 f) {{\n    c = vec4(0.1, 0.2, {b}, 1.0);\n}}\n")
}

fn blue(app: &mut App, shot: &Path) -> u8 {
    app.screenshot(shot)[2]
}

fn run_shader(display: &str, file: &Path) -> App {
    let file = file.to_string_lossy().into_owned();
    App::spawn(display, &["run", "--shader", &file, "--size", "64x48"], &[])
}

#[test]
fn a_shader_broken_at_start_up_reloads_when_fixed() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let file = tmp.path().join("toy.glsl");
    std::fs::write(&file, toy("0.9", "float broken(")).expect("write");
    let mut app = run_shader(&x.display, &file);
    let d = app.cmd("diagnostics");
    assert!(d.starts_with("ok count=") && d.contains("toy.glsl:"), "{d}");
    std::fs::write(&file, toy("0.9", "")).expect("fix");
    app.wait_build(20, |r| {
        r.starts_with("ok reload ok: ") && r.contains("toy.glsl")
    });
    assert!(blue(&mut app, &tmp.path().join("a.png")) > 220);
    assert_eq!(app.cmd("diagnostics"), "ok count=0 stale=false");
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn a_preset_whose_scene_is_broken_at_start_up_reloads_when_fixed() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let shaders = tmp.path().join("shaders");
    copy_dir(&common::root().join("shaders"), &shaders);
    let scene = shaders.join("scenes/basic.glsl");
    let good = std::fs::read_to_string(&scene).expect("scene");
    std::fs::write(
        &scene,
        good.replace("int sceneLightCount()", "int sceneLightCount("),
    )
    .expect("break");
    let mut app = App::start(&x.display, &shaders, "basic");
    let d = app.cmd("diagnostics");
    assert!(d.contains("basic.glsl:"), "{d}");
    std::fs::write(&scene, &good).expect("fix");
    app.wait_build(30, |r| {
        r.starts_with("ok reload ok: ") && r.contains("basic.glsl")
    });
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn a_missing_or_broken_include_is_watched_after_the_failure() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let file = tmp.path().join("toy.glsl");
    std::fs::write(&file, toy("B", "#include \"inc/colour.glsl\"")).expect("write");
    let mut app = run_shader(&x.display, &file);
    let d = app.cmd("diagnostics");
    assert!(
        d.contains("inc/colour.glsl") && d.contains("not found"),
        "{d}"
    );
    // The include's folder does not exist yet either.
    let inc = tmp.path().join("inc/colour.glsl");
    std::fs::create_dir_all(inc.parent().expect("dir")).expect("mkdir");
    std::fs::write(&inc, "#define B 0.9 +\n").expect("broken include");
    app.wait_build(20, |r| r.starts_with("ok reload failed: "));
    std::fs::write(&inc, "#define B 0.9\n").expect("fixed include");
    app.wait_build(20, |r| {
        r.starts_with("ok reload ok: ") && r.contains("colour.glsl")
    });
    assert!(blue(&mut app, &tmp.path().join("a.png")) > 220);
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn a_broken_preset_is_a_failure_and_the_last_image_stays() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let preset = tmp.path().join("p.toml");
    let good = "title = \"P\"\ndescription = \"d\"\nscene = \"scenes/basic.glsl\"\n";
    std::fs::write(&preset, good).expect("write");
    let log = tmp.path().join("log.txt");
    let p = preset.to_string_lossy().into_owned();
    let mut app = App::spawn_logged(
        &x.display,
        &["run", "--preset", &p, "--size", "64x48"],
        &[],
        Some(&log),
    );
    let before = app.converged_screenshot(&tmp.path().join("before.png"));
    std::fs::write(&preset, "title = \"P\"\ndescription = \"d\"\nscene = [\n").expect("break");
    app.wait_build(20, |r| {
        r.starts_with("ok reload failed: ") && r.contains("p.toml:")
    });
    let d = app.cmd("diagnostics");
    assert!(d.contains("stale=true") && d.contains("p.toml:"), "{d}");
    assert!(
        app.converged_screenshot(&tmp.path().join("after.png")) == before,
        "last good image kept"
    );
    std::fs::write(&preset, format!("{good}effects = [\"ao\"]\n")).expect("fix");
    app.wait_build(30, |r| r.starts_with("ok reload ok: "));
    assert_eq!(app.cmd("quit"), "ok");
    let _ = app.client.child().wait();
    let log = std::fs::read_to_string(&log).expect("log");
    let lines: Vec<&str> = log.lines().collect();
    let failed = lines
        .iter()
        .position(|l| l.starts_with("reload failed:") && l.contains("p.toml:"))
        .unwrap_or_else(|| panic!("no `reload failed: …p.toml:LINE` line:\n{log}"));
    let oks: Vec<usize> = (0..lines.len())
        .filter(|i| lines[*i].starts_with("reload ok"))
        .collect();
    assert!(
        oks.len() == 1 && oks[0] > failed,
        "one `reload ok`, for the fix, none for the broken preset:\n{log}"
    );
}

#[test]
fn a_long_expression_that_check_accepts_renders_in_the_window() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let file = tmp.path().join("long.glsl");
    // 12 000 terms of 1/24000: the sum is 0.5 (72 KB on one line).
    let sum = vec!["0.0000416667"; 12_000].join(" + ");
    std::fs::write(&file, toy(&format!("({sum})"), "")).expect("write");
    // Mesa's disk cache would skip the compile of a source it has seen: off for both runs.
    let uncached = [("MESA_SHADER_CACHE_DISABLE", "true")];
    let check = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .arg("check")
        .arg(&file)
        .envs(uncached)
        .output()
        .expect("check");
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    let f = file.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--shader", &f, "--size", "64x48"],
        &uncached,
    );
    assert_eq!(app.cmd("diagnostics"), "ok count=0 stale=false");
    let b = blue(&mut app, &tmp.path().join("long.png"));
    assert!((120..=136).contains(&b), "blue {b}: the sum is 0.5");
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn bytes_that_are_not_utf8_get_an_error_and_the_console_goes_on() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let file = tmp.path().join("toy.glsl");
    std::fs::write(&file, toy("0.5", "")).expect("write");
    let mut app = run_shader(&x.display, &file);
    assert_eq!(app.send_raw(b"fps \xff\xfe\n"), "error: not UTF-8");
    assert!(app.send_raw(b"\n").starts_with("error: empty command"));
    assert!(app.cmd("fps").starts_with("ok fps="));
    assert_eq!(app.cmd("quit"), "ok");
    let status = app.client.child().wait().expect("wait");
    assert_eq!(status.code(), Some(0), "{status:?}");
}

#[test]
fn effect_toggles_and_undone_edits_come_from_the_program_cache() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let shaders = tmp.path().join("shaders");
    copy_dir(&common::root().join("shaders"), &shaders);
    let mut app = App::start(&x.display, &shaders, "basic");
    // The prefetch worker compiles every effect toggle of the preset in the background.
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    loop {
        let fps = app.cmd("fps");
        if fps.contains("prefetch_pending=0") && !fps.contains("cached_programs=0") {
            break;
        }
        assert!(
            std::time::Instant::now() < deadline,
            "prefetch never finished: {fps}"
        );
        std::thread::sleep(std::time::Duration::from_millis(300));
    }
    let r = app.cmd("effect ao off");
    assert!(
        r.starts_with("ok reload ok") && r.contains("(cached)"),
        "{r}"
    );
    let r = app.cmd("effect ao on");
    assert!(
        r.starts_with("ok reload ok") && r.contains("(cached)"),
        "{r}"
    );
    let scene = shaders.join("scenes/basic.glsl");
    let original = std::fs::read_to_string(&scene).expect("scene");
    std::fs::write(&scene, format!("{original}\n// an edit\n")).expect("edit");
    app.wait_build(30, |r| {
        r.starts_with("ok reload ok") && !r.contains("(cached)")
    });
    std::fs::write(&scene, &original).expect("undo");
    app.wait_build(30, |r| {
        r.starts_with("ok reload ok") && r.contains("(cached)")
    });
    assert_eq!(app.cmd("quit"), "ok");
}
