//! The console's `export-shadertoy FILE` in the running window: the scene as shown (its
//! slider values, time, camera) comes back from Shadertoy's JSON as the same picture; an
//! existing file is replaced only with `--force`; a project with a Cube A pass exports it,
//! and no console command ends the window.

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
    let first = std::fs::read(&json).expect("export");
    let again = app.cmd(&format!("export-shadertoy {}", json.display()));
    assert!(
        again.starts_with(&format!(
            "error: {} exists; export-shadertoy {} --force",
            json.display(),
            json.display()
        )),
        "{again}"
    );
    assert_eq!(std::fs::read(&json).expect("read"), first, "untouched");
    assert!(app.cmd("set uBlend 0.3").starts_with("ok"));
    let forced = app.cmd(&format!("export-shadertoy {} --force", json.display()));
    assert!(forced.starts_with("ok "), "{forced}");
    assert_ne!(std::fs::read(&json).expect("read"), first, "replaced");
    assert!(app.cmd("set uBlend 0.8").starts_with("ok"));
    let forced = app.cmd(&format!("export-shadertoy {} --force", json.display()));
    assert!(forced.starts_with("ok "), "{forced}");
    let folder = app.cmd(&format!("export-shadertoy {}", tmp.path().display()));
    assert!(
        folder.contains("is a folder; give FILE.glsl or FILE.json"),
        "{folder}"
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

#[test]
fn a_cube_a_project_exports_from_the_console_and_the_window_goes_on() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("cube");
    std::fs::create_dir_all(&dir).expect("mkdir");
    std::fs::write(
        dir.join("image.glsl"),
        "void mainImage(out vec4 o, in vec2 u) {\n    o = texture(iChannel0, vec3(u / iResolution.xy - 0.5, 1.0));\n}\n",
    )
    .expect("write");
    std::fs::write(
        dir.join("cube_a.glsl"),
        "void mainCubemap(out vec4 o, in vec2 u, in vec3 ro, in vec3 rd) {\n    o = vec4(rd * 0.5 + 0.5, 1.0);\n}\n",
    )
    .expect("write");
    std::fs::write(
        dir.join("shadertoy.toml"),
        "[image]\niChannel0 = { cubemap = \"cube_a\" }\n",
    )
    .expect("write");
    let d = dir.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--project", &d, "--size", "64x48"],
        &[],
    );
    let json = tmp.path().join("cube.json");
    let answer = app.cmd(&format!("export-shadertoy {}", json.display()));
    assert!(answer.starts_with("ok "), "{answer}");
    let text = std::fs::read_to_string(&json).expect("json");
    assert!(
        text.contains("\"Cube A\"") && text.contains("\"cubemap\""),
        "{text}"
    );
    let glsl = app.cmd(&format!(
        "export-shadertoy {}",
        tmp.path().join("cube.glsl").display()
    ));
    assert!(
        glsl.starts_with("error: ") && glsl.contains(".json"),
        "{glsl}"
    );
    assert!(app.cmd("fps").starts_with("ok"), "the window still answers");
    cli::marchlab_ok(
        tmp.path(),
        &["import-shadertoy", "cube.json", "--out", "back"],
    );
    cli::marchlab_ok(tmp.path(), &["check", "--project", "back"]);
}
