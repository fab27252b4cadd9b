//! `export-shadertoy`: every shipped preset exported, imported back and rendered as a
//! project gives the preset's own picture; every export passes the Khronos reference
//! compiler as GLSL ES 3.00 wrapped as Shadertoy wraps a pass; projects keep their passes
//! and bindings; bad scenes are refused by file and line; nothing is overwritten unasked.

#[path = "common/cli.rs"]
mod cli;
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use marchlab_scene::scene::SceneConfig;

use cli::marchlab_ok;

/// Export `preset` as JSON into `dir`, with its textures beside it as a publisher would
/// fill the channels, and import it back: the project folder.
fn round_trip(dir: &Path, preset: &str) -> PathBuf {
    let json = dir.join(format!("{preset}.json"));
    marchlab_ok(
        &common::root(),
        &[
            "export-shadertoy",
            "--preset",
            preset,
            "--out",
            json.to_str().expect("utf-8"),
        ],
    );
    for tex in std::fs::read_dir(common::root().join("presets/textures")).expect("textures") {
        let tex = tex.expect("entry").path();
        std::fs::copy(&tex, dir.join(tex.file_name().expect("name"))).expect("copy");
    }
    let project = dir.join(format!("{preset}_project"));
    marchlab_ok(
        dir,
        &[
            "import-shadertoy",
            json.to_str().expect("utf-8"),
            "--out",
            project.to_str().expect("utf-8"),
        ],
    );
    project
}

#[test]
fn every_preset_round_trips_through_shadertoy_json_to_the_same_picture() {
    let dir = tempfile::tempdir().expect("dir");
    let (_ctx, mut engine) = common::engine();
    let mut report = Vec::new();
    for name in common::preset_names() {
        let project = round_trip(dir.path(), &name);
        let preset = common::preset(&name);
        let want = common::render(&mut engine, &preset, common::W, common::H);
        let mut imported = SceneConfig::from_project(&project);
        imported.time = preset.time;
        let got = common::render(&mut engine, &imported, common::W, common::H);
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

/// The export's Image pass wrapped as Shadertoy wraps a pass (tests/browser/pass_*.glsl).
fn wrapped(code: &str) -> String {
    let root = common::root().join("tests/browser");
    let header = std::fs::read_to_string(root.join("pass_header.glsl")).expect("header");
    let footer = std::fs::read_to_string(root.join("pass_footer.glsl")).expect("footer");
    format!("{header}{code}\n{footer}")
}

#[test]
fn every_export_passes_the_khronos_reference_compiler_as_glsl_es_300() {
    let dir = tempfile::tempdir().expect("dir");
    for name in common::preset_names() {
        let glsl = dir.path().join(format!("{name}.glsl"));
        marchlab_ok(
            &common::root(),
            &[
                "export-shadertoy",
                "--preset",
                &name,
                "--out",
                glsl.to_str().expect("utf-8"),
            ],
        );
        for (variant, extra) in [
            ("plain", None),
            ("orbit", Some("--mouse-orbit")),
            ("defines", Some("--keep-uniforms")),
        ] {
            let out = dir.path().join(format!("{name}-{variant}.glsl"));
            let mut args = vec![
                "export-shadertoy",
                "--preset",
                &name,
                "--out",
                out.to_str().expect("utf-8"),
            ];
            args.extend(extra);
            marchlab_ok(&common::root(), &args);
            let frag = dir.path().join(format!("{name}-{variant}.frag"));
            std::fs::write(
                &frag,
                wrapped(&std::fs::read_to_string(&out).expect("read")),
            )
            .expect("write");
            let run = Command::new("glslangValidator")
                .arg("-S")
                .arg("frag")
                .arg(&frag)
                .output()
                .expect("glslangValidator (Debian's glslang-tools; .ci/run installs it)");
            assert!(
                run.status.success(),
                "{name} {variant}: {}",
                String::from_utf8_lossy(&run.stdout)
            );
        }
    }
}

#[test]
fn a_projects_passes_and_bindings_survive_the_round_trip() {
    let dir = tempfile::tempdir().expect("dir");
    let project = dir.path().join("life");
    common::write(&project, "common.glsl", "float cell(vec2 p) { return step(0.5, fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453)); }\n");
    common::write(&project, "buffer_a.glsl", "void mainImage(out vec4 o, in vec2 f) {\n    vec4 prev = texture(iChannel0, f / iResolution.xy);\n    o = iFrame == 0 ? vec4(cell(f)) : prev;\n}\n");
    common::write(&project, "buffer_b.glsl", "void mainImage(out vec4 o, in vec2 f) {\n    o = texture(iChannel0, f / iResolution.xy).xxxx * 0.5 + 0.25 * texelFetch(iChannel1, ivec2(32, 0), 0).x;\n}\n");
    common::write(&project, "image.glsl", "void mainImage(out vec4 o, in vec2 f) {\n    o = vec4(texture(iChannel1, f / iResolution.xy).x, texture(iChannel0, f / iResolution.xy).x, 0.2, 1.0);\n}\n");
    let settings = "[buffer_a]\niChannel0 = { buffer = \"a\", filter = \"nearest\" }\n[buffer_b]\niChannel0 = { buffer = \"a\", filter = \"nearest\" }\niChannel1 = { keyboard = true }\n[image]\niChannel0 = { buffer = \"a\" }\niChannel1 = { buffer = \"b\", wrap = \"repeat\" }\n";
    common::write(&project, "shadertoy.toml", settings);
    let json = dir.path().join("life.json");
    marchlab_ok(
        dir.path(),
        &[
            "export-shadertoy",
            "--project",
            "life",
            "--out",
            json.to_str().expect("utf-8"),
        ],
    );
    marchlab_ok(
        dir.path(),
        &[
            "import-shadertoy",
            json.to_str().expect("utf-8"),
            "--out",
            "back",
        ],
    );
    let back = dir.path().join("back");
    for f in [
        "common.glsl",
        "buffer_a.glsl",
        "buffer_b.glsl",
        "image.glsl",
    ] {
        let (got, want) = (
            std::fs::read_to_string(back.join(f)).expect(f),
            std::fs::read_to_string(project.join(f)).expect(f),
        );
        // The Image pass starts with the export's header comment.
        let header = got
            .strip_suffix(&want)
            .unwrap_or_else(|| panic!("{f}: {got}"));
        assert!(
            header.lines().all(|l| l.starts_with("// ")),
            "{f}: {header}"
        );
    }
    let spec = |d: &Path| {
        let s = std::fs::read_to_string(d.join("shadertoy.toml")).ok();
        marchlab_scene::dialects::shadertoy::ProjectSpec::parse(d, s.as_deref()).expect("parses")
    };
    let (a, b) = (spec(&project), spec(&back));
    for (pa, pb) in a.passes.iter().zip(&b.passes) {
        assert_eq!(
            (pa.buffer, &pa.channels),
            (pb.buffer, &pb.channels),
            "bindings of pass {:?}",
            pa.buffer
        );
    }
    let (_ctx, mut engine) = common::engine();
    let want = common::render(&mut engine, &SceneConfig::from_project(&project), 64, 48);
    let got = common::render(&mut engine, &SceneConfig::from_project(&back), 64, 48);
    assert_eq!(got.color, want.color);
}

#[test]
fn a_shadertoy_shader_exports_with_its_includes_flattened_and_renders_the_same() {
    let dir = tempfile::tempdir().expect("dir");
    common::write(dir.path(), "palette.glsl", "vec3 palette(float t) { return 0.5 + 0.5 * cos(6.28318 * (t + vec3(0.0, 0.33, 0.67))); }\n");
    let shader = common::write(dir.path(), "toy.glsl", "#include \"palette.glsl\"\nvoid mainImage(out vec4 o, in vec2 f) {\n    vec2 uv = f / iResolution.xy;\n    o = vec4(palette(uv.x + iTime * 0.1), 1.0);\n}\n");
    let out = dir.path().join("toy_export.glsl");
    marchlab_ok(
        dir.path(),
        &[
            "export-shadertoy",
            "--shader",
            "toy.glsl",
            "--out",
            out.to_str().expect("utf-8"),
        ],
    );
    let code = std::fs::read_to_string(&out).expect("read");
    assert!(
        code.contains("vec3 palette(float t)")
            && !code.contains("#include")
            && !code.contains("#line"),
        "{code}"
    );
    assert!(
        !code.contains("uniform vec3 iResolution"),
        "Shadertoy declares its own uniforms"
    );
    let (_ctx, mut engine) = common::engine();
    let mut want = SceneConfig::from_shader(&shader);
    want.time = 2.0;
    let mut got = SceneConfig::from_shader(&out);
    got.time = 2.0;
    let (a, b) = (
        common::render(&mut engine, &want, 64, 48),
        common::render(&mut engine, &got, 64, 48),
    );
    assert_eq!(a.color, b.color);
}

#[test]
fn an_orbit_camera_and_kept_uniforms_render_the_preset_until_the_mouse_moves() {
    let dir = tempfile::tempdir().expect("dir");
    let (_ctx, mut engine) = common::engine();
    let preset = common::preset("demo1");
    let want = common::render(&mut engine, &preset, 64, 48);
    for flag in ["--mouse-orbit", "--keep-uniforms"] {
        let out = dir.path().join(format!("demo1{flag}.glsl"));
        marchlab_ok(
            &common::root(),
            &[
                "export-shadertoy",
                "--preset",
                "demo1",
                flag,
                "--out",
                out.to_str().expect("utf-8"),
            ],
        );
        let code = std::fs::read_to_string(&out).expect("read");
        if flag == "--keep-uniforms" {
            assert!(
                code.contains(
                    "#define uBlend 0.35 // float slider 0.01 .. 1, marchlab default 0.35"
                ),
                "a tweakable define with its range"
            );
        } else {
            assert!(code.contains("mlOrbit();"), "the orbit runs");
        }
        let mut config = SceneConfig::from_shader(&out);
        config.time = preset.time;
        let got = common::render(&mut engine, &config, 64, 48);
        let e = marchlab_lab::image_diff::compare_rgba(&got.color, &want.color);
        assert!(e.psnr_db >= 40.0, "{flag}: {:.2} dB", e.psnr_db);
    }
}

#[test]
fn cube_sound_volume_and_sky_channels_export_as_shadertoy_inputs_and_import_back() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("all");
    std::fs::create_dir_all(&dir).expect("mkdir");
    for (name, text) in [
        ("image.glsl", "void mainImage(out vec4 o, in vec2 u) {\n    vec2 p = u / iResolution.xy;\n    o = texture(iChannel0, vec3(p - 0.5, 1.0)) + texture(iChannel1, vec3(p, 0.5)) + texture(iChannel2, vec3(p, -1.0));\n}\n"),
        ("cube_a.glsl", "void mainCubemap(out vec4 o, in vec2 u, in vec3 ro, in vec3 rd) {\n    o = 0.5 * texture(iChannel0, rd) + vec4(rd * 0.25, 0.5);\n}\n"),
        ("sound.glsl", "vec2 mainSound(int samp, float time) {\n    return vec2(sin(6.2831 * 440.0 * time));\n}\n"),
        ("shadertoy.toml", "[image]\niChannel0 = { cubemap = \"cube_a\" }\niChannel1 = { volume = \"noise_gray\" }\niChannel2 = { cubemap = \"sky\" }\n[cube_a]\niChannel0 = { cubemap = \"cube_a\" }\n"),
    ] {
        std::fs::write(dir.join(name), text).expect("write");
    }
    let json = tmp.path().join("all.json");
    let said = marchlab_ok(
        tmp.path(),
        &["export-shadertoy", "--project", "all", "--out", "all.json"],
    );
    assert!(said.contains("3 passes"), "{said}");
    assert!(
        said.contains("Forest cubemap is bound in place of the generated sky"),
        "{said}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("read")).expect("json");
    let passes = v["Shader"]["renderpass"].as_array().expect("passes");
    let kinds: Vec<&str> = passes
        .iter()
        .map(|p| p["type"].as_str().expect("type"))
        .collect();
    assert_eq!(kinds, ["cubemap", "sound", "image"]);
    assert_eq!(passes[0]["outputs"][0]["id"], "4dX3Rr");
    assert_eq!(
        passes[0]["inputs"][0]["id"], "4dX3Rr",
        "Cube A reads itself"
    );
    let image = &passes[2]["inputs"];
    assert_eq!(image[0]["type"], "cubemap");
    assert_eq!(image[0]["id"], "4dX3Rr");
    assert_eq!(image[1]["type"], "volume");
    assert!(
        image[1]["src"].as_str().expect("src").contains("27012b4e"),
        "{image}"
    );
    assert_eq!(image[2]["id"], "XsX3zn");
    marchlab_ok(
        tmp.path(),
        &["import-shadertoy", "all.json", "--out", "back", "--noise"],
    );
    for f in ["image.glsl", "cube_a.glsl", "sound.glsl", "shadertoy.toml"] {
        assert!(tmp.path().join("back").join(f).is_file(), "{f}");
    }
    assert_eq!(
        std::fs::read_to_string(tmp.path().join("back/sound.glsl")).expect("sound"),
        std::fs::read_to_string(dir.join("sound.glsl")).expect("sound")
    );
    marchlab_ok(tmp.path(), &["check", "--project", "back"]);
}
