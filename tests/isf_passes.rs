//! ISF's passes and IMPORTED images through the real binary on real files and the real
//! driver, where the reference renderer cannot be the judge (tests/isf.rs compares the
//! pictures): a `FLOAT` target keeps values above 1 (the reference renderer makes every
//! target 8-bit), `render --frames` steps a `PERSISTENT` target frame by frame, a missing
//! IMPORTED picture is an error at the header's line that `--image` answers, and the
//! pictures a file reads are watched.

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

use cli::marchlab_in;

fn write(dir: &Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).expect("write");
}

fn run(dir: &Path, args: &[&str]) -> (Option<i32>, String) {
    marchlab_in(dir, args, &[])
}

fn pixel(png: &Path, x: u32, y: u32) -> [u8; 4] {
    image::open(png).expect("png").to_rgba8().get_pixel(x, y).0
}

/// A first pass writes 2.5 into its target; the output shows a quarter of what it reads.
fn scaled(float: bool) -> String {
    format!(
        "/*{{ \"INPUTS\": [], \"PASSES\": [ {{ \"TARGET\": \"big\", \"FLOAT\": {float}, \"WIDTH\": 4, \"HEIGHT\": 4 }}, {{}} ] }}*/\nvoid main() {{\n    if (PASSINDEX == 0) gl_FragColor = vec4(2.5);\n    else gl_FragColor = vec4(IMG_THIS_PIXEL(big).rgb / 4.0, 1.0);\n}}\n"
    )
}

#[test]
fn a_float_target_keeps_values_above_one_and_an_8_bit_one_clamps_them() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    for (float, want) in [(true, 159), (false, 64)] {
        write(d, "scaled.fs", &scaled(float));
        let (code, out) = run(
            d,
            &[
                "render",
                "--shader",
                "scaled.fs",
                "--size",
                "16x12",
                "--out",
                "s.png",
            ],
        );
        assert_eq!(code, Some(0), "{out}");
        let p = pixel(&d.join("s.png"), 8, 6);
        assert!(
            (i32::from(p[0]) - want).abs() <= 1,
            "FLOAT {float}: {p:?}, want {want}"
        );
    }
}

#[test]
fn render_frames_steps_a_persistent_target_and_its_first_frame_is_the_first_step() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    // Each frame adds 1/16 to the trail: frame N (from 0) shows (N + 1) / 16.
    write(d, "count.fs", "/*{ \"INPUTS\": [], \"PASSES\": [ { \"TARGET\": \"trail\", \"PERSISTENT\": true }, {} ] }*/\nvoid main() {\n    vec4 last = IMG_THIS_PIXEL(trail);\n    if (PASSINDEX == 0) gl_FragColor = vec4(last.rgb + 16.0 / 255.0, 1.0);\n    else gl_FragColor = last;\n}\n");
    let (code, out) = run(
        d,
        &[
            "render",
            "--shader",
            "count.fs",
            "--size",
            "16x12",
            "--frames",
            "4",
            "--out",
            "f_%03d.png",
        ],
    );
    assert_eq!(code, Some(0), "{out}");
    for frame in 0..4 {
        let p = pixel(&d.join(format!("f_{frame:03}.png")), 3, 3);
        assert_eq!(i32::from(p[0]), 16 * (frame + 1), "frame {frame}: {p:?}");
    }
}

#[test]
fn a_missing_imported_picture_is_an_error_at_the_header_and_image_gives_one() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    write(d, "logo.fs", "/*{\n  \"INPUTS\": [],\n  \"IMPORTED\": { \"logo\": { \"PATH\": \"logo.png\" } }\n}*/\nvoid main() { gl_FragColor = vec4(IMG_SIZE(logo) / 8.0, 0.0, 1.0) + IMG_NORM_PIXEL(logo, vec2(0.5)) * 0.0; }\n");
    for args in [
        vec!["check", "logo.fs"],
        vec![
            "render", "--shader", "logo.fs", "--size", "8x6", "--out", "o.png",
        ],
    ] {
        let (code, out) = run(d, &args);
        assert_eq!(code, Some(1), "{out}");
        assert!(
            out.contains("logo.fs:1: error: IMPORTED `logo`:")
                && out.contains("logo.png is not there"),
            "{out}"
        );
        assert!(out.contains("--image logo=FILE"), "{out}");
        assert!(!d.join("o.png").exists());
    }
    image::RgbaImage::from_pixel(4, 2, image::Rgba([9, 9, 9, 255]))
        .save(d.join("other.png"))
        .expect("png");
    let (code, out) = run(
        d,
        &[
            "render",
            "--shader",
            "logo.fs",
            "--size",
            "8x6",
            "--image",
            "logo=other.png",
            "--out",
            "o.png",
        ],
    );
    assert_eq!(code, Some(0), "{out}");
    // IMG_SIZE is the given picture's: 4x2 → (0.5, 0.25).
    let p = pixel(&d.join("o.png"), 4, 3);
    assert!(
        (i32::from(p[0]) - 128).abs() <= 1 && (i32::from(p[1]) - 64).abs() <= 1,
        "{p:?}"
    );
    // Put beside the file, it is found.
    std::fs::copy(d.join("other.png"), d.join("logo.png")).expect("copy");
    let (code, out) = run(d, &["check", "logo.fs"]);
    assert_eq!(code, Some(0), "{out}");
}

#[test]
fn the_pictures_an_isf_file_reads_are_watched() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    write(d, "both.fs", "/*{\n  \"INPUTS\": [ { \"NAME\": \"inputImage\", \"TYPE\": \"image\" } ],\n  \"IMPORTED\": { \"logo\": { \"PATH\": \"logo.png\" } }\n}*/\nvoid main() { gl_FragColor = IMG_THIS_PIXEL(inputImage) + IMG_THIS_PIXEL(logo); }\n");
    let mut config = marchlab_scene::scene::SceneConfig::from_shader(&d.join("both.fs"));
    config
        .images
        .push(("inputImage".into(), d.join("given.png")));
    let project = marchlab_testgl::project();
    // Missing, logo.png is watched for: creating it rebuilds.
    let (result, reads) = config.assemble_traced(&project);
    assert!(result.is_err());
    assert!(
        reads.files.keys().any(|p| p.ends_with("logo.png")),
        "{:?}",
        reads.files.keys()
    );
    for name in ["given.png", "logo.png"] {
        image::RgbaImage::new(2, 2).save(d.join(name)).expect("png");
    }
    let (result, reads) = config.assemble_traced(&project);
    result.expect("assembles");
    for name in ["given.png", "logo.png", "both.fs"] {
        assert!(
            reads.files.keys().any(|p| p.ends_with(name)),
            "{name} in {:?}",
            reads.files.keys()
        );
    }
}

#[test]
fn a_preset_keeps_an_isf_filters_picture_and_settings_with_it() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    write(d, "tint.fs", "/*{ \"INPUTS\": [ { \"NAME\": \"inputImage\", \"TYPE\": \"image\" }, { \"NAME\": \"gain\", \"TYPE\": \"float\", \"DEFAULT\": 1.0, \"MIN\": 0.0, \"MAX\": 1.0 } ] }*/\nvoid main() { gl_FragColor = vec4(IMG_THIS_PIXEL(inputImage).rgb * gain, 1.0); }\n");
    image::RgbaImage::from_pixel(4, 4, image::Rgba([200, 100, 50, 255]))
        .save(d.join("photo.png"))
        .expect("png");
    write(d, "tinted.toml", "title = \"Tinted photo\"\nscene = \"tint.fs\"\n\n[uniforms]\ngain = 0.5\n\n[textures]\ninputImage = \"photo.png\"\n");
    let (code, out) = run(
        d,
        &[
            "render",
            "--preset",
            "tinted.toml",
            "--size",
            "8x6",
            "--out",
            "t.png",
        ],
    );
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("note: read as ISF"), "{out}");
    let p = pixel(&d.join("t.png"), 4, 3);
    assert!(
        (i32::from(p[0]) - 100).abs() <= 1 && (i32::from(p[1]) - 50).abs() <= 1,
        "{p:?}"
    );
    // A setting the file does not have is the preset's error at its line.
    write(d, "tinted.toml", "title = \"Tinted photo\"\nscene = \"tint.fs\"\n\n[uniforms]\ngian = 0.5\n\n[textures]\ninputImage = \"photo.png\"\n");
    let (code, out) = run(d, &["check", "tinted.toml"]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("tinted.toml:5"), "{out}");
}

#[test]
fn a_vs_beside_the_file_is_its_vertex_stage_with_errors_at_its_own_lines() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    write(d, "wave.fs", "/*{ \"INPUTS\": [ { \"NAME\": \"amount\", \"TYPE\": \"float\", \"DEFAULT\": 1.0, \"MIN\": 0.0, \"MAX\": 1.0 } ] }*/\nvarying vec2 shifted;\nvoid main() { gl_FragColor = vec4(shifted, 0.0, 1.0); }\n");
    write(d, "wave.vs", "varying vec2 shifted;\nvoid main() {\n    isf_vertShaderInit();\n    shifted = vec2(amount * 0.5, 1.0 - isf_FragNormCoord.y * 0.0);\n}\n");
    let (code, out) = run(
        d,
        &[
            "render", "--shader", "wave.fs", "--size", "8x6", "--out", "w.png",
        ],
    );
    assert_eq!(code, Some(0), "{out}");
    let p = pixel(&d.join("w.png"), 4, 3);
    assert!((i32::from(p[0]) - 128).abs() <= 1 && p[1] == 255, "{p:?}");
    write(d, "wave.vs", "varying vec2 shifted;\nvoid main() {\n    isf_vertShaderInit();\n    shifted = nowhere;\n}\n");
    let (code, out) = run(d, &["check", "wave.fs"]);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("wave.vs:4:") && out.contains("`nowhere' undeclared"),
        "{out}"
    );
    // A `.vs` cut off inside its `main` is its own error at its last line, not at the lines
    // marchlab adds after it.
    write(d, "wave.vs", "varying vec2 shifted;\nvoid main() {\n    isf_vertShaderInit();\n    shifted = vec2(amount,\n");
    let (code, out) = run(d, &["check", "wave.fs"]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("wave.vs:4:"), "{out}");
    assert!(!out.contains("generated"), "{out}");
    // An empty `.vs` has no `main`: the linker names no line, the error names the `.vs`.
    write(d, "wave.vs", "");
    let (code, out) = run(d, &["check", "wave.fs"]);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("wave.vs:1: error:") && out.contains("lacks `main'"),
        "{out}"
    );
    assert!(out.contains("isf_vertShaderInit()"), "{out}");
}
