//! Every shipped preset's export runs in a real browser as on Shadertoy: headless Chromium
//! (Debian's `chromium`, WebGL2 through ANGLE on this machine's Mesa) loads
//! tests/browser/page.html, which wraps each pass as Shadertoy does and reads its pixels
//! back; they match `render --preset` at the same size and time (one sample, pixel centres).
//! `.ci/run` installs Chromium.

#[path = "common/browser.rs"]
mod browser;
#[path = "common/cli.rs"]
mod cli;
mod common;

use std::path::Path;

use browser::{pass, run_page, unhex};

#[test]
fn every_exported_preset_renders_in_the_browser_as_in_marchlab() {
    let dir = tempfile::tempdir().expect("dir");
    let mut passes = Vec::new();
    let mut wants = Vec::new();
    let (_ctx, mut engine) = common::engine();
    for name in common::preset_names() {
        let out = dir.path().join(format!("{name}.glsl"));
        let (code, text) = cli::marchlab_in(
            &common::root(),
            &[
                "export-shadertoy",
                "--preset",
                &name,
                "--out",
                out.to_str().expect("utf-8"),
            ],
            &[],
        );
        assert_eq!(code, Some(0), "{text}");
        let config = common::preset(&name);
        let textures: Vec<(usize, std::path::PathBuf)> = config
            .preset()
            .map(|(file, p)| {
                p.textures
                    .values()
                    .enumerate()
                    .map(|(i, t)| (i, p.texture_path(file, t)))
                    .collect()
            })
            .unwrap_or_default();
        let textures: Vec<(usize, &Path)> =
            textures.iter().map(|(i, p)| (*i, p.as_path())).collect();
        passes.push(pass(
            &name,
            &std::fs::read_to_string(&out).expect("read"),
            config.time,
            &textures,
        ));
        wants.push((
            name.clone(),
            common::render(&mut engine, &config, common::W, common::H).color,
        ));
    }
    let result = run_page(dir.path(), &passes);
    eprintln!("browser WebGL2 renderer: {}", result["renderer"]);
    let psnrs = browser::psnrs(&result, &wants);
    let report = browser::report(&psnrs);
    eprintln!("{report}");
    for (name, db) in &psnrs {
        assert!(*db >= 40.0, "{name}: {db:.2} dB\n{report}");
    }
}

#[test]
fn an_exported_multipass_project_runs_in_the_browser_as_in_marchlab() {
    let dir = tempfile::tempdir().expect("dir");
    let project = dir.path().join("feedback");
    common::write(&project, "common.glsl", "float cell(vec2 p) { return step(0.5, fract(sin(dot(floor(p / 4.0), vec2(12.9898, 78.233))) * 43758.5453)); }\n");
    common::write(&project, "buffer_a.glsl", "void mainImage(out vec4 o, in vec2 f) {\n    vec4 prev = texture(iChannel0, f / iResolution.xy);\n    o = iFrame == 0 ? vec4(cell(f), 0.0, 0.0, 1.0) : vec4(1.0 - prev.x, prev.x * 0.5 + 0.25, float(iFrame) * 0.125, 1.0);\n}\n");
    common::write(&project, "buffer_b.glsl", "void mainImage(out vec4 o, in vec2 f) {\n    vec4 a = texture(iChannel0, f / iResolution.xy);\n    o = vec4(a.yx, texelFetch(iChannel1, ivec2(65, 0), 0).x, 1.0);\n}\n");
    common::write(&project, "image.glsl", "void mainImage(out vec4 o, in vec2 f) {\n    vec2 uv = f / iResolution.xy;\n    o = vec4(texture(iChannel0, uv).x, texture(iChannel1, uv).yz, 1.0);\n}\n");
    common::write(&project, "shadertoy.toml", "[buffer_a]\niChannel0 = { buffer = \"a\", filter = \"nearest\" }\n[buffer_b]\niChannel0 = { buffer = \"a\", filter = \"nearest\" }\niChannel1 = { keyboard = true }\n[image]\niChannel0 = { buffer = \"a\", filter = \"nearest\" }\niChannel1 = { buffer = \"b\", filter = \"nearest\" }\n");
    let json = dir.path().join("feedback.json");
    let size = format!("{}x{}", common::W, common::H);
    for args in [
        vec![
            "export-shadertoy",
            "--project",
            "feedback",
            "--out",
            "feedback.json",
        ],
        vec![
            "render",
            "--project",
            "feedback",
            "--frames",
            "3",
            "--fps",
            "60",
            "--size",
            &size,
            "--out",
            "f_%d.png",
        ],
    ] {
        let (code, text) = cli::marchlab_in(dir.path(), &args, &[]);
        assert_eq!(code, Some(0), "{args:?}: {text}");
    }
    let last = common::names(dir.path())
        .into_iter()
        .filter(|n| n.starts_with("f_"))
        .max()
        .expect("frames");
    let want = image::open(dir.path().join(&last))
        .expect("png")
        .to_rgba8()
        .into_raw();
    let exported: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("read")).expect("json");
    let item = serde_json::json!({"name": "feedback", "json": exported, "width": common::W, "height": common::H, "time": 0.0, "frames": 3, "fps": 60.0});
    let result = run_page(dir.path(), &[item]);
    let got = &result["results"][0];
    let pixels = got["pixels"]
        .as_str()
        .unwrap_or_else(|| panic!("{}", got["error"]));
    let e = marchlab_lab::image_diff::compare_rgba(&unhex(pixels), &want);
    eprintln!("feedback project, frame 3 of {last}: {:.1} dB", e.psnr_db);
    assert!(e.psnr_db >= 40.0, "{:.2} dB", e.psnr_db);
}
