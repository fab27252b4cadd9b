//! End to end on the real headless GL context: presets render, errors map to file:line,
//! Shadertoy shaders run, `check` fails on a broken preset.

mod common;

use common::*;
use marchlab_render::engine::BuildError;
use marchlab_scene::scene::SceneConfig;
use marchlab_shader::AssembleOptions;

#[test]
fn every_preset_renders_a_non_constant_image() {
    let (_ctx, mut engine) = engine();
    let names = preset_names();
    assert!(names.len() >= 2, "presets shipped: {names:?}");
    for name in names {
        let config = preset(&name);
        let img = render(&mut engine, &config, W, H);
        let spread = luminance_spread(&img);
        assert!(
            spread > 2.0,
            "{name}: luminance spread {spread:.2} looks constant"
        );
    }
}

/// Calibrates `#line` on this driver: an error at a known line three includes deep must be
/// reported at exactly that file:line (and the column Mesa gives).
#[test]
fn error_three_includes_deep_is_reported_at_its_file_and_line() {
    let dir = tempfile::tempdir().expect("tmp");
    let entry = write(
        dir.path(),
        "entry.glsl",
        "#version 330 core\n#include \"lib/a.glsl\"\nout vec4 c;\nvoid main() { c = vec4(f()); }\n",
    );
    write(dir.path(), "lib/a.glsl", "// a\n\n#include \"b.glsl\"\n");
    write(
        dir.path(),
        "lib/b.glsl",
        "// b\n#include \"deep/c.glsl\"\nfloat g() { return 1.0; }\n",
    );
    write(
        dir.path(),
        "lib/deep/c.glsl",
        "// c: line 1\n// line 2\n// line 3\nfloat f() {\n    return undefinedThing * 2.0;\n}\n",
    );
    let (_ctx, mut engine) = engine();
    let mut project = project();
    project
        .shader_roots
        .push(dir.path().canonicalize().expect("canon"));
    let err = match engine.load(&project, &SceneConfig::from_shader(&entry)) {
        Err(BuildError::Compile(e)) => e,
        Err(other) => panic!("expected a compile error, got {other}"),
        Ok(_) => panic!("a shader with an undeclared identifier compiled"),
    };
    let first = &err.diagnostics[0];
    assert!(first.file.ends_with("lib/deep/c.glsl"), "{first}");
    assert_eq!(first.line, 5, "{first}");
    assert!(first.message.contains("undefinedThing"), "{first}");
    let text = first.to_string();
    assert!(
        text.contains("c.glsl:5:") && text.contains(": error: "),
        "{text}"
    );
    // The same file:line through the generated-source path: the error is in the entry file.
    let entry2 = write(
        dir.path(),
        "entry2.glsl",
        "out vec4 c;\nvoid main() {\n    c = vec4(nope);\n}\n",
    );
    let err = match engine.load(&project, &SceneConfig::from_shader(&entry2)) {
        Err(BuildError::Compile(e)) => e,
        _ => panic!("expected a compile error"),
    };
    assert!(
        err.diagnostics[0].file.ends_with("entry2.glsl") && err.diagnostics[0].line == 3,
        "{}",
        err.diagnostics[0]
    );
}

#[test]
fn shadertoy_shader_renders_unchanged() {
    let dir = tempfile::tempdir().expect("tmp");
    let toy = write(
        dir.path(),
        "toy.glsl",
        "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n    vec2 uv = fragCoord / iResolution.xy;\n    fragColor = vec4(uv, 0.5 + 0.5 * sin(iTime), 1.0);\n}\n",
    );
    let (_ctx, mut engine) = engine();
    let mut config = SceneConfig::from_shader(&toy);
    config.time = 0.0;
    let img = render(&mut engine, &config, W, H);
    let px = |x: u32, y: u32| {
        let i = ((y * W + x) * 4) as usize;
        [img.color[i], img.color[i + 1], img.color[i + 2]]
    };
    // Bottom-left is uv (0,0); top-right is (1,1); blue is 0.5 + 0.5 sin(0) = 0.5.
    let bl = px(0, H - 1);
    let tr = px(W - 1, 0);
    assert!(bl[0] < 5 && bl[1] < 5, "bottom-left {bl:?}");
    assert!(tr[0] > 250 && tr[1] > 250, "top-right {tr:?}");
    assert!((i32::from(bl[2]) - 128).abs() <= 1, "blue {bl:?}");
}

#[test]
fn check_exits_nonzero_on_a_broken_preset() {
    let dir = tempfile::tempdir().expect("tmp");
    let scene = write(dir.path(), "scenes/broken.glsl", "#include \"lib/prelude.glsl\"\nHit sceneObjects(vec3 p) { return Hit(sdSphere(p, 1.0) + oops, mat(vec3(1.0))); }\nint sceneLightCount() { return 1; }\nLight sceneLight(int i) { return pointLight(vec3(2.0), vec3(1.0), 1.0); }\n#include \"lib/main.glsl\"\n");
    let _ = scene;
    let preset = write(
        dir.path(),
        "broken.toml",
        "title = \"Broken\"\ndescription = \"has an error\"\nscene = \"scenes/broken.glsl\"\n",
    );
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args(["--shaders"])
        .arg(dir.path())
        .arg("check")
        .arg(&preset)
        .arg("basic")
        .current_dir(root())
        .output()
        .expect("run marchlab");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(stdout.contains("broken.glsl:2:"), "{stdout}");
    assert!(stdout.contains("oops"), "{stdout}");
    assert!(stdout.contains("ok basic"), "{stdout}");
    assert!(stdout.contains("2 checked, 1 failed"), "{stdout}");
}

#[test]
fn assembled_effects_are_compiled_in_only_when_listed() {
    let project = project();
    let mut config = preset("basic");
    config.effects = vec![marchlab_scene::scene::Effect::Ao];
    let asm = config.assemble(&project).expect("assemble");
    assert!(asm.assembled.source.contains("#define FX_AO"));
    assert!(!asm.assembled.source.contains("#define FX_SOFT_SHADOWS"));
    let _ = AssembleOptions::default();
}
