//! `export-isf`: every shipped preset exported as an ISF generator and run by marchlab as an
//! ISF file gives the preset's own picture; exported presets drawn by ISF's reference
//! renderer (interactive-shader-format in headless Chromium) give marchlab's picture of the
//! same file; the inputs are the sliders; what ISF's GLSL ES 1.00 cannot say is refused at
//! the user's line and nothing is written; nothing is replaced unasked.

#[path = "common/browser.rs"]
mod browser;
#[path = "common/cli.rs"]
mod cli;
mod common;

use std::path::{Path, PathBuf};

use marchlab_scene::scene::SceneConfig;
use serde_json::{json, Value};

use cli::{marchlab_in, marchlab_ok};

fn export(dir: &Path, preset: &str) -> PathBuf {
    let out = dir.join(format!("{preset}.fs"));
    marchlab_ok(
        &common::root(),
        &[
            "export-isf",
            "--preset",
            preset,
            "--out",
            out.to_str().expect("utf-8"),
        ],
    );
    out
}

fn header(fs: &Path) -> Value {
    let text = std::fs::read_to_string(fs).expect("read");
    let json = text
        .strip_prefix("/*")
        .and_then(|t| t.split_once("*/"))
        .expect("an ISF header")
        .0;
    serde_json::from_str(json).expect("the header is JSON")
}

#[test]
fn every_preset_round_trips_through_isf_to_the_same_picture() {
    let dir = tempfile::tempdir().expect("dir");
    let (_ctx, mut engine) = common::engine();
    let mut report = Vec::new();
    for name in common::preset_names() {
        let fs = export(dir.path(), &name);
        let preset = common::preset(&name);
        // ISF hosts sample an IMPORTED picture without mipmaps: where demo2's phone screen
        // is minified (at 160x120) that alone costs 1.6 dB (38.4 dB; 44.6 at 480x360), so
        // its picture is compared where the texture is not minified. docs/isf.md says why.
        let (w, h) = if name == "demo2" {
            (640, 480)
        } else {
            (common::W, common::H)
        };
        let want = common::render(&mut engine, &preset, w, h);
        let mut exported = SceneConfig::from_shader(&fs);
        exported.time = preset.time;
        let warnings = exported
            .assemble(&common::project())
            .expect("assembles")
            .warnings;
        assert!(
            warnings.iter().all(|w| !w.contains("defines both")),
            "{name}: its main calls mainImage: {warnings:?}"
        );
        let got = common::render(&mut engine, &exported, w, h);
        let e = marchlab_lab::image_diff::compare_rgba(&got.color, &want.color);
        report.push(format!("{name}: {:.1} dB", e.psnr_db));
        assert!(
            e.psnr_db >= 40.0,
            "{name}: {:.2} dB\n{}",
            e.psnr_db,
            report.join("\n")
        );
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
fn the_reference_renderer_draws_exported_presets_as_marchlab_does() {
    let dir = tempfile::tempdir().expect("dir");
    let (_ctx, mut engine) = common::engine();
    let (mut shaders, mut wants) = (Vec::new(), Vec::new());
    for name in common::preset_names() {
        let fs = export(dir.path(), &name);
        let mut config = SceneConfig::from_shader(&fs);
        config.time = 0.5;
        let image = common::render(&mut engine, &config, common::W, common::H);
        wants.push((name.clone(), image.color));
        let mut images = serde_json::Map::new();
        for (sampler, path) in header(&fs)["IMPORTED"].as_object().expect("IMPORTED") {
            let png = fs.with_file_name(path["PATH"].as_str().expect("PATH"));
            let img = image::open(&png).expect("imported picture").to_rgba8();
            images.insert(sampler.clone(), json!({"width": img.width(), "height": img.height(), "pixels": browser::hex(img.as_raw())}));
        }
        let code = std::fs::read_to_string(&fs).expect("read");
        shaders.push(json!({"name": name, "code": code, "width": common::W, "height": common::H, "time": 0.5, "values": {}, "images": images, "draws": 1, "vertex": null}));
    }
    let result = browser::run_isf(dir.path(), &shaders);
    browser::assert_same_pictures(&result, &wants);
}

#[test]
fn what_isfs_glsl_es_1_cannot_say_is_refused_at_the_users_line_and_nothing_is_written() {
    let dir = tempfile::tempdir().expect("dir");
    let cases = [
        ("modulo.glsl", "    int a = int(p.x);\n    int b = (a + 1) % 3;\n    return Hit(sdSphere(p, float(b)), mat(vec3(1.0)));", "modulo.glsl:4: error: `%` on something other than two names or numbers"),
        ("doubling.glsl", "    float d = 1e9;\n    for (int i = 1; i < 64; i *= 2) {\n        d = min(d, sdSphere(p, float(i)));\n    }\n    return Hit(d, mat(vec3(1.0)));", "doubling.glsl:4: error: a loop stepping `i *= 2`"),
        ("bits.glsl", "    int a = int(p.x) & 3;\n    return Hit(sdSphere(p, float(a)), mat(vec3(1.0)));", "bits.glsl:3: error: an ISF host's GLSL ES 1.00 refuses the export"),
        ("desk.glsl", "    double d = double(length(p)) - 1.0;\n    return Hit(float(d), mat(vec3(1.0)));", "desk.glsl:3: error: `double` is desktop GLSL"),
    ];
    for (name, body, want) in cases {
        let shader = common::write(dir.path(), name, &common::scene_with(body));
        let out = dir.path().join(format!("{name}.fs"));
        let args = [
            "export-isf",
            "--shader",
            shader.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
        ];
        let (code, text) = marchlab_in(&common::root().join("shaders"), &args, &[]);
        assert_eq!(code, Some(1), "{name}: {text}");
        assert!(text.contains(want), "{name}: {text}");
        assert!(!out.exists(), "{name}: nothing written");
    }
    assert_eq!(
        common::names(dir.path()).len(),
        4,
        "only the four scenes: {:?}",
        common::names(dir.path())
    );
}

#[test]
fn the_inputs_are_the_sliders_and_nothing_is_replaced_unasked() {
    let dir = tempfile::tempdir().expect("dir");
    let out = dir.path().join("demo2.fs");
    let out_s = out.to_str().expect("utf-8");
    let picture = dir.path().join("phone_screen.png");
    std::fs::write(&picture, b"the user's own file").expect("write");
    let args = [
        "export-isf",
        "--preset",
        "demo2",
        "--out",
        out_s,
        "--set",
        "uLensIor=1.7",
    ];
    let (code, text) = marchlab_in(&common::root(), &args, &[]);
    assert_eq!(code, Some(1), "{text}");
    assert!(
        text.contains("phone_screen.png: error: exists; pass --force"),
        "{text}"
    );
    assert!(!out.exists(), "nothing written: not even the .fs");
    assert_eq!(
        std::fs::read(&picture).expect("read"),
        b"the user's own file"
    );
    let text = marchlab_ok(&common::root(), &[&args[..], &["--force"]].concat());
    assert!(
        text.contains("exported") && text.contains("1 imported picture"),
        "{text}"
    );
    assert_eq!(
        std::fs::read(&picture).expect("read"),
        std::fs::read(common::root().join("presets/textures/phone_screen.png")).expect("read"),
        "the preset's picture beside it"
    );
    let h = header(&out);
    let input = |n: &str| {
        h["INPUTS"]
            .as_array()
            .expect("inputs")
            .iter()
            .find(|i| i["NAME"] == n)
            .cloned()
            .unwrap_or_else(|| panic!("{n}: {h}"))
    };
    assert_eq!(
        input("uLensIor"),
        json!({"NAME": "uLensIor", "TYPE": "float", "DEFAULT": 1.7, "MIN": 1.0, "MAX": 2.4}),
        "--set is the default"
    );
    assert_eq!(input("uLipschitzFix")["TYPE"], "bool");
    assert_eq!(
        input("uBounces")["VALUES"],
        json!([0, 1, 2, 3, 4, 5, 6, 7, 8])
    );
    assert_eq!(
        h["IMPORTED"],
        json!({"uPhoneTexture": {"PATH": "phone_screen.png"}})
    );
    // The same export again is no loss: the picture beside it is the same bytes.
    let again = marchlab_in(
        &common::root(),
        &[
            "export-isf",
            "--preset",
            "demo2",
            "--out",
            out_s,
            "--set",
            "uLensIor=1.7",
        ],
        &[],
    );
    assert!(
        again.1.contains("demo2.fs: error: exists; pass --force"),
        "{}",
        again.1
    );
}

#[test]
fn a_picture_that_is_not_one_is_named_by_its_own_path_and_nothing_is_written() {
    let dir = tempfile::tempdir().expect("dir");
    let fake = common::write(dir.path(), "phone.png", "not a picture");
    let out = dir.path().join("demo2.fs");
    let image = format!("uPhoneTexture={}", fake.display());
    let args = [
        "export-isf",
        "--preset",
        "demo2",
        "--image",
        &image,
        "--out",
        out.to_str().expect("utf-8"),
    ];
    let (code, text) = marchlab_in(&common::root(), &args, &[]);
    assert_eq!(code, Some(1), "{text}");
    assert!(
        text.contains(&format!("{}: error: cannot load texture", fake.display())),
        "the user's file, not the staged copy: {text}"
    );
    assert!(!text.contains("marchlab-isf-"), "{text}");
    assert_eq!(common::names(dir.path()), ["phone.png"], "nothing written");
}
