//! The console's `export-shadertoy FILE` in the running window: the scene as shown (its
//! slider values, time, camera) comes back from Shadertoy's JSON as the same picture.

mod common;

#[path = "common/cli.rs"]
mod cli;

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use app::App;

#[test]
fn the_console_exports_the_scene_as_shown_and_it_round_trips() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let mut app = App::start(&x.display, &common::root().join("shaders"), "demo1");
    assert_eq!(app.cmd("pause"), "ok");
    assert_eq!(app.cmd("time 1.5"), "ok");
    assert!(app.cmd("set uBlend 0.8").starts_with("ok"));
    let json = tmp.path().join("shown.json");
    let answer = app.cmd(&format!("export-shadertoy {}", json.display()));
    assert!(
        answer.starts_with(&format!("ok {} (", json.display())),
        "{answer}"
    );
    let refused = app.cmd(&format!(
        "export-shadertoy {}",
        tmp.path().join("x.txt").display()
    ));
    assert!(
        refused.starts_with("error: ") && refused.contains("FILE.json"),
        "{refused}"
    );
    cli::marchlab_ok(
        tmp.path(),
        &[
            "import-shadertoy",
            json.to_str().expect("utf-8"),
            "--out",
            "back",
        ],
    );
    cli::marchlab_ok(
        tmp.path(),
        &[
            "render",
            "--project",
            "back",
            "--time",
            "1.5",
            "--size",
            "64x48",
            "--out",
            "got.png",
        ],
    );
    let preset = common::root().join("presets/demo1.toml");
    cli::marchlab_ok(
        tmp.path(),
        &[
            "render",
            "--preset",
            preset.to_str().expect("utf-8"),
            "--set",
            "uBlend=0.8",
            "--time",
            "1.5",
            "--size",
            "64x48",
            "--out",
            "want.png",
        ],
    );
    let load = |n: &str| {
        image::open(tmp.path().join(n))
            .expect("png")
            .to_rgba8()
            .into_raw()
    };
    let e = marchlab_lab::image_diff::compare_rgba(&load("got.png"), &load("want.png"));
    assert!(e.psnr_db >= 40.0, "{:.2} dB", e.psnr_db);
}
