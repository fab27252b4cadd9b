//! The homes' own pictures. The Book of Shaders: our own glslCanvas shaders
//! (tests/browser/glslcanvas/) that lean on what differs from marchlab's own — GLSL ES 1.00
//! and its `GL_ES` branch, `gl_FragColor`, `u_resolution` and `u_time`, the `v_texcoord`
//! varying, a hash, loops and `mod`, two textures named in their samplers' comments with
//! their `u_texNResolution`, clamped and repeating by their sizes, `#ifdef BUFFER_N` buffers
//! (float, nearest, clamped, every program reading them a frame late), an `#extension` line
//! inside an `#ifdef` with `dFdx` — rendered by marchlab from the file as it is and by
//! glslCanvas 0.2.6 (npm) in headless Chromium on the same driver, at two times. GLSL
//! Sandbox has no package: its shaders (tests/browser/glslsandbox/: `mouse` in 0..1 and in
//! the middle until it moves, `surfacePosition`, `surfaceSize`, `backbuffer` over three
//! frames) are compared with a page written from its documented conventions.

#[path = "common/browser.rs"]
mod browser;
mod common;

use marchlab_scene::scene::SceneConfig;
use serde_json::json;

#[test]
fn glslcanvas_shaders_give_glslcanvass_picture_at_two_times() {
    let dir = tempfile::tempdir().expect("dir");
    let files = shader_files("tests/browser/glslcanvas");
    assert!(files.len() >= 5, "{files:?}");
    let (mut shaders, mut wants) = rendered(&files, "note: read as glslCanvas", true);
    // `MARCHLAB_CORPUS=DIR`: every `.frag` there too (The Book of Shaders' examples, as a user
    // has them; not in any package CI can fetch), one-colour pictures allowed, and a count.
    if let Ok(folder) = std::env::var("MARCHLAB_CORPUS") {
        let corpus = shader_files(&folder);
        assert!(!corpus.is_empty(), "no .frag files in {folder}");
        let (more, more_wants) = rendered_with(&corpus, "note: read as glslCanvas", true, true);
        shaders.extend(more);
        wants.extend(more_wants);
    }
    let result = browser::run_glslcanvas(dir.path(), &shaders);
    let psnrs = browser::psnrs(&result, &wants);
    let good = psnrs.iter().filter(|(_, db)| *db >= 40.0).count();
    eprintln!("{good} of {} pictures at >= 40 dB", psnrs.len());
    browser::assert_same_pictures(&result, &wants);
}

/// A public file, not ours: the ping-pong ripples over the moon that glslCanvas's own package
/// ships as its buffers demo (`buffers.html`, by its author), taken from the page as it is,
/// with its `data/moon.jpg` beside it.
#[test]
fn glslcanvass_own_buffers_demo_gives_its_picture() {
    let package = common::root().join("node_modules/glslCanvas");
    let html = std::fs::read_to_string(package.join("buffers.html")).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; install glslCanvas@0.2.6 as .ci/run does",
            package.display()
        )
    });
    let start =
        html.find("data-fragment=\"").expect("the demo's shader") + "data-fragment=\"".len();
    let code = &html[start..start + html[start..].find('"').expect("its end")];
    assert!(
        code.contains("BUFFER_1") && code.contains("// data/moon.jpg"),
        "{code}"
    );
    let dir = tempfile::tempdir().expect("dir");
    std::fs::create_dir(dir.path().join("data")).expect("data/");
    std::fs::copy(
        package.join("data/moon.jpg"),
        dir.path().join("data/moon.jpg"),
    )
    .expect("moon");
    let file = dir.path().join("buffers_demo.frag");
    std::fs::write(&file, code).expect("write");
    let (shaders, wants) = rendered(&[file], "note: read as glslCanvas", true);
    let result = browser::run_glslcanvas(dir.path(), &shaders);
    browser::assert_same_pictures(&result, &wants);
}

#[test]
fn glsl_sandbox_shaders_give_the_sandboxs_picture_at_two_times() {
    let dir = tempfile::tempdir().expect("dir");
    let files = shader_files("tests/browser/glslsandbox");
    assert!(files.len() >= 3, "{files:?}");
    let (shaders, wants) = rendered(&files, "note: read as GLSL Sandbox", false);
    let result = browser::run_glslsandbox(dir.path(), &shaders);
    browser::assert_same_pictures(&result, &wants);
}

fn shader_files(folder: &str) -> Vec<std::path::PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir(common::root().join(folder))
        .expect("shaders")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "frag"))
        .collect();
    files.sort();
    files
}

/// Each file rendered by marchlab at two times (and the page's list of the same), each
/// assembled with the dialect's note. `load_frame`: the host draws a frame at time 0 when it
/// loads the file (glslCanvas's `load` does), before the page's frames at the file's time.
fn rendered(
    files: &[std::path::PathBuf],
    note: &str,
    load_frame: bool,
) -> (Vec<serde_json::Value>, Vec<(String, Vec<u8>)>) {
    rendered_with(files, note, load_frame, false)
}

/// [`rendered`], where `flat_ok` lets a picture be one colour (a public file may be).
fn rendered_with(
    files: &[std::path::PathBuf],
    note: &str,
    load_frame: bool,
    flat_ok: bool,
) -> (Vec<serde_json::Value>, Vec<(String, Vec<u8>)>) {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let (mut shaders, mut wants) = (Vec::new(), Vec::new());
    for file in files {
        let stem = file
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .into_owned();
        let code = std::fs::read_to_string(file).expect("read");
        for time in [0.6, 2.3] {
            let name = format!("{stem} at {time} s");
            let mut config = SceneConfig::from_shader(file);
            config.time = time;
            let assembly = config.assemble(&project).expect("assemble");
            assert!(
                assembly.warnings.iter().any(|w| w.contains(note)),
                "{name}: {:?}",
                assembly.warnings
            );
            engine.load(&project, &config).expect("load");
            // The sandbox's backbuffer feedback over a few frames (both hosts count alike);
            // glslCanvas's buffers, read a frame late, over four.
            let frames = match stem.as_str() {
                "feedback" => 3,
                "buffers" | "buffers_demo" => 4,
                _ => 1,
            };
            let mut image = None;
            let first = u32::from(load_frame);
            for f in 0..frames + first {
                let mut at = config.clone();
                if f < first {
                    at.time = 0.0;
                }
                let request = marchlab_render::engine::RenderRequest::new(common::W, common::H)
                    .clock(marchlab_render::engine::FrameClock::of_sequence(f, 60.0));
                image = Some(engine.render(&at, &request).expect("render"));
            }
            let image = image.expect("a frame");
            // A picture, not a blank both hosts could agree on (the demo's ripples, with no
            // mouse to start them, settle to one colour by 2.3 s: its 0.6 s frame is the picture).
            assert!(
                flat_ok
                    || common::luminance_spread(&image) > 5.0
                    || (stem == "buffers_demo" && time > 2.0),
                "{name}: a flat image"
            );
            wants.push((name.clone(), image.color));
            // Pictures named in a sampler's comment (`// textures_odd.png`), for the page.
            let mut textures = serde_json::Map::new();
            for line in code.lines() {
                let Some((sampler, picture)) = line
                    .strip_prefix("uniform sampler2D ")
                    .and_then(|l| l.split_once("; // "))
                else {
                    continue;
                };
                let img = image::open(file.with_file_name(picture))
                    .expect("picture")
                    .to_rgba8();
                textures.insert(sampler.to_string(), json!({"width": img.width(), "height": img.height(), "pixels": browser::hex(img.as_raw())}));
            }
            shaders.push(json!({"name": name, "code": code, "width": common::W, "height": common::H, "time": time, "frames": frames, "textures": textures}));
        }
    }
    (shaders, wants)
}
