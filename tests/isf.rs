//! ISF's own picture: our own ISF files (tests/browser/isf/: every input type marchlab runs
//! at its DEFAULT and set to other values, `isf_FragNormCoord`, `RENDERSIZE`, `TIME`, a v1
//! file's `vv_FragNormCoord`, a hash and a loop, a filter reading an image input with each
//! image function past its edges; passes into a target sized by expressions, a PERSISTENT
//! feedback target, an IMPORTED image with IMG_SIZE, a `.vs` vertex stage, a version 2 file whose
//! `.vs` uses version 1's names, `DATE` with its months from 1 and whole seconds, both hosts
//! holding the same moment) rendered by marchlab from the file as it
//! is and by ISF's reference renderer (interactive-shader-format 2.9.0 from npm) in headless
//! Chromium on the same driver, at two times.

#[path = "common/browser.rs"]
mod browser;
mod common;

use marchlab_render::engine::{FrameClock, RenderRequest};
use marchlab_scene::scene::SceneConfig;
use marchlab_shader::UniformValue;
use serde_json::json;

/// Inputs set away from their defaults, in both hosts' terms.
fn set_values() -> Vec<(&'static str, UniformValue, serde_json::Value)> {
    vec![
        ("level", UniformValue::Float(1.0), json!(1.0)),
        (
            "tint",
            UniformValue::Vec(vec![0.9, 0.3, 1.0, 1.0]),
            json!([0.9, 0.3, 1.0, 1.0]),
        ),
        ("rings", UniformValue::Bool(false), json!(false)),
        ("cells", UniformValue::Int(8), json!(8)),
        (
            "center",
            UniformValue::Vec(vec![0.8, 0.1]),
            json!([0.8, 0.1]),
        ),
    ]
}

/// A picture the size of the output with detail at every texel and at its edges: written as
/// a PNG for marchlab, and its bytes (top row first) for the page.
fn test_picture(dir: &std::path::Path) -> (std::path::PathBuf, String) {
    let (w, h) = (common::W, common::H);
    let img = image::RgbaImage::from_fn(w, h, |x, y| {
        let checker = if (x / 3 + y / 2) % 2 == 0 { 200 } else { 40 };
        image::Rgba([
            (x * 255 / (w - 1)) as u8,
            checker,
            (y * 255 / (h - 1)) as u8,
            255,
        ])
    });
    let path = dir.join("picture.png");
    img.save(&path).expect("png");
    (path, browser::hex(img.as_raw()))
}

#[test]
fn isf_files_give_the_reference_renderers_picture_with_their_inputs() {
    let dir = tempfile::tempdir().expect("dir");
    let mut files: Vec<_> = std::fs::read_dir(common::root().join("tests/browser/isf"))
        .expect("isf files")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "fs"))
        .collect();
    files.sort();
    assert!(files.len() >= 6, "{files:?}");
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let (mut shaders, mut wants) = (Vec::new(), Vec::new());
    for file in &files {
        let stem = file
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .into_owned();
        let code = std::fs::read_to_string(file).expect("read");
        // A vertex stage of its own, beside it.
        let vertex = std::fs::read_to_string(file.with_extension("vs")).ok();
        let generator = stem == "generator";
        for (time, set) in [(0.6, false), (2.3, false), (1.1, false), (1.1, true)] {
            if (set || time == 1.1) && !generator {
                continue;
            }
            let name = format!(
                "{stem} at {time} s{}",
                if set { ", inputs set" } else { "" }
            );
            let mut config = SceneConfig::from_shader(file);
            config.time = time;
            let mut images = serde_json::Map::new();
            if stem == "filter" {
                let (png, hex) = test_picture(dir.path());
                config.images.push(("inputImage".into(), png));
                images.insert(
                    "inputImage".into(),
                    json!({"width": common::W, "height": common::H, "pixels": hex}),
                );
            }
            if stem == "imported" {
                // marchlab finds it beside the file; the page is handed its bytes.
                let png = file.with_file_name("imported_picture.png");
                let img = image::open(&png).expect("imported picture").to_rgba8();
                images.insert(
                    "picture".into(),
                    json!({"width": img.width(), "height": img.height(), "pixels": browser::hex(img.as_raw())}),
                );
            }
            // Frames marchlab draws (the reference renderer one more: see isf.html).
            let frames = match stem.as_str() {
                "passes_feedback" => 3,
                _ => 1,
            };
            let draws = if stem.starts_with("passes_") {
                frames + 1
            } else {
                1
            };
            let mut values = serde_json::Map::new();
            if set {
                for (n, ours, theirs) in set_values() {
                    config.values.insert(n.to_string(), ours);
                    values.insert(n.to_string(), theirs);
                }
            }
            let assembly = config.assemble(&project).expect("assemble");
            assert!(
                assembly
                    .warnings
                    .iter()
                    .any(|w| w.contains("note: read as ISF")),
                "{name}: {:?}",
                assembly.warnings
            );
            engine.load(&project, &config).expect("load");
            let mut image = None;
            for frame in 0..frames {
                let request = RenderRequest::new(common::W, common::H).clock(FrameClock {
                    date: Some(common::HELD_DATE_S),
                    ..FrameClock::of_sequence(frame, 60.0)
                });
                image = Some(engine.render(&config, &request).expect("render"));
            }
            let image = image.expect("a frame");
            assert!(
                common::luminance_spread(&image) > 5.0,
                "{name}: a flat image"
            );
            wants.push((name.clone(), image.color));
            shaders.push(json!({"name": name, "code": code, "width": common::W, "height": common::H, "time": time, "values": values, "images": images, "draws": draws, "vertex": vertex}));
        }
    }
    let result = browser::run_isf(dir.path(), &shaders);
    browser::assert_same_pictures(&result, &wants);
    // The inputs change the picture: a test whose values did nothing could not fail.
    let at = |n: &str| &wants.iter().find(|(w, _)| w.starts_with(n)).expect(n).1;
    assert_ne!(
        at("generator at 1.1 s"),
        at("generator at 1.1 s, inputs set")
    );
}
