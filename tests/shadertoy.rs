//! Shadertoy projects on the real driver: a buffer reading its own previous frame (game of
//! life, a blinker) at frames 0, 1, 2 headless; an image texture on iChannel0; the keyboard
//! texture; the import of Shadertoy's JSON rendering the same as the hand-written project;
//! hot reload of a pass with its errors at the pass's file:line.

mod common;

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use std::path::Path;
use std::process::Command;

const LIFE: &str = "// Game of life; frame 0 seeds a horizontal blinker at y = 5, x = 4..6.
void mainImage(out vec4 o, in vec2 p) {
    ivec2 c = ivec2(p);
    if (iFrame == 0) {
        o = vec4(c.y == 5 && c.x >= 4 && c.x <= 6 ? 1.0 : 0.0, 0.0, 0.0, 1.0);
        return;
    }
    int n = 0;
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++)
            if (dx != 0 || dy != 0) n += int(texelFetch(iChannel0, c + ivec2(dx, dy), 0).r > 0.5);
    bool alive = texelFetch(iChannel0, c, 0).r > 0.5;
    o = vec4(n == 3 || (alive && n == 2) ? 1.0 : 0.0, 0.0, 0.0, 1.0);
}
";
const SHOW: &str =
    "void mainImage(out vec4 o, in vec2 p) { o = vec4(texelFetch(iChannel0, ivec2(p), 0).rgb, 1.0); }\n";
const BINDINGS: &str = "[buffer_a]\niChannel0 = { buffer = \"a\", filter = \"nearest\" }\n[image]\niChannel0 = { buffer = \"a\", filter = \"nearest\" }\n";

fn write(dir: &Path, files: &[(&str, &[u8])]) {
    std::fs::create_dir_all(dir).expect("mkdir");
    for (name, bytes) in files {
        std::fs::write(dir.join(name), bytes).expect("write");
    }
}

fn marchlab(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args(args)
        .output()
        .expect("spawn");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "marchlab {}: {text}", args.join(" "));
    text
}

/// Cells set in a PNG (red > 128), as (x, y) with y counted from the bottom.
fn live_cells(png: &Path) -> Vec<(u32, u32)> {
    let img = image::open(png).expect("png").to_rgba8();
    let h = img.height();
    let mut out: Vec<(u32, u32)> = img
        .enumerate_pixels()
        .filter(|(_, _, p)| p.0[0] > 128)
        .map(|(x, y, _)| (x, h - 1 - y))
        .collect();
    out.sort_unstable();
    out
}

fn render_frames(project: &Path, out: &Path) -> Vec<Vec<(u32, u32)>> {
    let pattern = out.join("f_%d.png");
    marchlab(&[
        "render",
        "--project",
        &project.to_string_lossy(),
        "--size",
        "12x10",
        "--frames",
        "3",
        "--fps",
        "60",
        "--out",
        &pattern.to_string_lossy(),
    ]);
    (0..3)
        .map(|i| live_cells(&out.join(format!("f_{i}.png"))))
        .collect()
}

#[test]
fn a_buffer_reading_its_previous_frame_runs_frame_by_frame() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("life");
    write(
        &p,
        &[
            ("buffer_a.glsl", LIFE.as_bytes()),
            ("image.glsl", SHOW.as_bytes()),
            ("shadertoy.toml", BINDINGS.as_bytes()),
        ],
    );
    let frames = render_frames(&p, tmp.path());
    let horizontal = vec![(4, 5), (5, 5), (6, 5)];
    let vertical = vec![(5, 4), (5, 5), (5, 6)];
    assert_eq!(frames, vec![horizontal.clone(), vertical, horizontal]);
    let text = marchlab(&["check", "--project", &p.to_string_lossy()]);
    assert!(text.contains("1 checked, 0 failed"), "{text}");
}

#[test]
fn an_image_on_ichannel0_is_sampled_with_its_vflip() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("tex");
    // 2x1 image: left red, right green; 1x2 for vflip: top blue, bottom white.
    let mut png = Vec::new();
    image::RgbaImage::from_raw(1, 2, vec![0, 0, 255, 255, 255, 255, 255, 255])
        .expect("img")
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .expect("png");
    let image = "void mainImage(out vec4 o, in vec2 p) { o = vec4(texelFetch(iChannel0, ivec2(0, 0), 0).rgb * vec3(1.0), 1.0); o.a = 1.0; o.rgb = mix(o.rgb, texelFetch(iChannel1, ivec2(0, 0), 0).rgb, step(2.0, p.x)); }\n";
    let toml = "[image]\niChannel0 = { texture = \"tb.png\", vflip = true }\niChannel1 = { texture = \"tb.png\", vflip = false, filter = \"nearest\" }\n";
    write(
        &p,
        &[
            ("image.glsl", image.as_bytes()),
            ("tb.png", &png),
            ("shadertoy.toml", toml.as_bytes()),
        ],
    );
    let out = tmp.path().join("t.png");
    marchlab(&[
        "render",
        "--project",
        &p.to_string_lossy(),
        "--size",
        "4x1",
        "--out",
        &out.to_string_lossy(),
    ]);
    let img = image::open(&out).expect("png").to_rgba8();
    // vflip: texel (0,0) (bottom-left) is the image's bottom row: white.
    assert_eq!(&img.get_pixel(0, 0).0[..3], &[255, 255, 255]);
    // No vflip: texel (0,0) is the image's first (top) row: blue.
    assert_eq!(&img.get_pixel(3, 0).0[..3], &[0, 0, 255]);
}

#[test]
fn the_keyboard_texture_follows_key_events() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("keys");
    let image = "void mainImage(out vec4 o, in vec2 p) { o = vec4(texelFetch(iChannel0, ivec2(65, 0), 0).r, texelFetch(iChannel0, ivec2(65, 2), 0).r, 0.0, 1.0); }\n";
    write(
        &p,
        &[
            ("image.glsl", image.as_bytes()),
            (
                "shadertoy.toml",
                b"[image]\niChannel0 = { keyboard = true }\n",
            ),
        ],
    );
    let (_ctx, mut engine) = common::engine();
    let config = marchlab_scene::scene::SceneConfig::from_project(&p);
    engine
        .load(&common::project(), &config)
        .unwrap_or_else(|e| panic!("{e}"));
    let frame = |engine: &mut marchlab_render::engine::Engine, n: i32| {
        let clock = marchlab_render::engine::FrameClock {
            frame: n,
            ..Default::default()
        };
        let rb = engine
            .render(
                &config,
                &marchlab_render::engine::RenderRequest::new(4, 4).clock(clock),
            )
            .expect("render");
        [rb.color[0], rb.color[1]]
    };
    assert_eq!(frame(&mut engine, 0), [0, 0]);
    engine.key(65, true);
    assert_eq!(frame(&mut engine, 1), [255, 255], "A down and toggled");
    engine.key(65, false);
    assert_eq!(frame(&mut engine, 2), [0, 255], "A up, still toggled");
}

#[test]
fn an_imported_json_renders_like_the_hand_written_project() {
    let tmp = tempfile::tempdir().expect("tmp");
    let hand = tmp.path().join("hand");
    write(
        &hand,
        &[
            ("buffer_a.glsl", LIFE.as_bytes()),
            ("image.glsl", SHOW.as_bytes()),
            ("shadertoy.toml", BINDINGS.as_bytes()),
        ],
    );
    let input = |id: &str| serde_json::json!({"id": id, "src": "/media/previz/buffer00.png", "ctype": "buffer", "channel": 0, "sampler": {"filter": "nearest", "wrap": "clamp", "vflip": "true"}});
    let json = serde_json::json!({"Shader": {"info": {"name": "life"}, "renderpass": [
        {"type": "image", "name": "Image", "code": SHOW, "inputs": [input("4dXGR8")], "outputs": [{"id": "4dfGRr", "channel": 0}]},
        {"type": "buffer", "name": "Buffer A", "code": LIFE, "inputs": [input("4dXGR8")], "outputs": [{"id": "4dXGR8", "channel": 0}]},
    ]}});
    let file = tmp.path().join("life.json");
    std::fs::write(&file, serde_json::to_vec(&json).expect("json")).expect("write");
    let imported = tmp.path().join("imported");
    marchlab(&[
        "import-shadertoy",
        &file.to_string_lossy(),
        "--out",
        &imported.to_string_lossy(),
    ]);
    let a = tmp.path().join("a");
    let b = tmp.path().join("b");
    std::fs::create_dir_all(&a).expect("a");
    std::fs::create_dir_all(&b).expect("b");
    assert_eq!(render_frames(&hand, &a), render_frames(&imported, &b));
    for i in 0..3 {
        let x = std::fs::read(a.join(format!("f_{i}.png"))).expect("a");
        let y = std::fs::read(b.join(format!("f_{i}.png"))).expect("b");
        let (x, y) = (
            image::load_from_memory(&x).expect("a").to_rgba8(),
            image::load_from_memory(&y).expect("b").to_rgba8(),
        );
        assert_eq!(x.as_raw(), y.as_raw(), "frame {i}");
    }
}

#[test]
fn import_errors_name_pass_channel_and_file() {
    let tmp = tempfile::tempdir().expect("tmp");
    let json = serde_json::json!({"Shader": {"renderpass": [
        {"type": "image", "name": "Image", "code": SHOW, "inputs": [
            {"id": 1, "src": "/media/a/0a40562379b63dfb89227e6d172f39fdce9022cba76623f1054a2c83d6c0ba5d.png", "ctype": "texture", "channel": 1}
        ], "outputs": []}
    ]}});
    let file = tmp.path().join("t.json");
    std::fs::write(&file, serde_json::to_vec(&json).expect("json")).expect("write");
    let out = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args([
            "import-shadertoy",
            &file.to_string_lossy(),
            "--out",
            &tmp.path().join("x").to_string_lossy(),
        ])
        .output()
        .expect("spawn");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("pass `Image`, iChannel1: texture /media/a/0a4056") && err.contains("--noise"),
        "{err}"
    );
    assert!(!tmp.path().join("x").exists(), "nothing written on error");
    let done = marchlab(&[
        "import-shadertoy",
        &file.to_string_lossy(),
        "--out",
        &tmp.path().join("x").to_string_lossy(),
        "--noise",
    ]);
    assert!(done.contains("substituted"), "{done}");
    marchlab(&[
        "check",
        "--project",
        &tmp.path().join("x").to_string_lossy(),
    ]);
    let cube = serde_json::json!({"Shader": {"renderpass": [
        {"type": "image", "name": "Image", "code": SHOW, "inputs": [{"id": 2, "src": "/media/a/cube.png", "ctype": "cubemap", "channel": 2}], "outputs": []}
    ]}});
    std::fs::write(&file, serde_json::to_vec(&cube).expect("json")).expect("write");
    let out = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args([
            "import-shadertoy",
            &file.to_string_lossy(),
            "--out",
            &tmp.path().join("y").to_string_lossy(),
        ])
        .output()
        .expect("spawn");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("pass `Image`, iChannel2: cubemap /media/a/cube.png is Shadertoy media, not available offline")
            && err.contains("import with --noise (the generated sky stands in)"),
        "{err}"
    );
}

#[test]
fn a_broken_pass_reports_its_file_and_line_and_reloads_when_fixed() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("life");
    write(
        &p,
        &[
            ("buffer_a.glsl", LIFE.as_bytes()),
            ("image.glsl", SHOW.as_bytes()),
            ("shadertoy.toml", BINDINGS.as_bytes()),
            ("common.glsl", b"float helper() { return 1.0; }\n"),
        ],
    );
    let dir = p.to_string_lossy().into_owned();
    let mut app = app::App::spawn(
        &x.display,
        &["run", "--project", &dir, "--size", "12x10"],
        &[],
    );
    assert_eq!(app.cmd("diagnostics"), "ok count=0 stale=false");
    let broken = LIFE.replace("int n = 0;", "int n = 0\n;;; nope");
    std::fs::write(p.join("buffer_a.glsl"), broken).expect("break");
    // Each wait is for the build of the bytes just written (wait_build says why).
    app.wait_build(30, |r| {
        r.contains("reload failed") && r.contains("buffer_a.glsl:10")
    });
    std::fs::write(p.join("common.glsl"), b"float helper() { return 2.0 }\n")
        .expect("break common");
    std::fs::write(p.join("buffer_a.glsl"), LIFE).expect("fix");
    app.wait_build(30, |r| {
        r.contains("reload failed") && r.contains("common.glsl:1")
    });
    std::fs::write(p.join("common.glsl"), b"float helper() { return 2.0; }\n").expect("fix common");
    app.wait_build(30, |r| r.starts_with("ok reload ok"));
    assert_eq!(app.cmd("key 65 down"), "ok");
    assert_eq!(app.cmd("quit"), "ok");
}

#[test]
fn check_project_lists_the_generated_stand_ins() {
    let tmp = tempfile::tempdir().expect("tmp");
    let input = serde_json::json!({"id": "", "src": "/media/a/cd4c518bc6ef165c39d4405b347b51ba40f8d7a065ab0e8d2e4f422cbc1e8a43.jpg", "ctype": "texture", "channel": 1, "sampler": {"filter": "mipmap", "wrap": "repeat", "vflip": "true"}});
    let json = serde_json::json!({"Shader": {"info": {"name": "lichen"}, "renderpass": [
        {"name": "Image", "type": "image", "inputs": [input], "outputs": [], "code": "void mainImage(out vec4 o, in vec2 f) { o = texture(iChannel1, f / iResolution.xy); }"}
    ]}});
    let file = tmp.path().join("lichen.json");
    std::fs::write(&file, serde_json::to_vec(&json).expect("json")).expect("write");
    let out = tmp.path().join("lichen");
    marchlab(&[
        "import-shadertoy",
        file.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
        "--noise",
    ]);
    let said = marchlab(&["check", "--project", out.to_str().expect("utf-8")]);
    assert!(
        said.contains("[image] iChannel1 reads noise_cd4c518bc6ef165c39d4405b347b51ba40f8d7a065ab0e8d2e4f422cbc1e8a43.png, a generated stand-in for Shadertoy's /media/a/cd4c518bc6ef165c39d4405b347b51ba40f8d7a065ab0e8d2e4f422cbc1e8a43.jpg"),
        "{said}"
    );
    assert!(said.contains("ok "), "it still builds: {said}");
}
