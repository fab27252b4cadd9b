//! The shader library and the thesis presets: golden images, the Khronos reference
//! compiler, no NaN/Inf, and effects compiled in only when a preset lists them.

mod common;

use std::process::Command;

use common::*;
use marchlab_lab::golden;

#[test]
fn every_preset_matches_its_golden_image() {
    let (_ctx, mut engine) = engine();
    let project = project();
    let mut report = Vec::new();
    for (name, file) in project.preset_files() {
        let rgba =
            golden::render(&mut engine, &project, &file).unwrap_or_else(|e| panic!("{name}: {e}"));
        let e =
            golden::compare_with_reference(&root(), &name, &rgba).unwrap_or_else(|e| panic!("{e}"));
        report.push(format!("{name}: {:.1} dB", e.psnr_db));
        assert!(
            e.psnr_db >= golden::MIN_PSNR_DB,
            "{name}: PSNR {:.2} dB below {} dB (intended change? `marchlab golden --update`)",
            e.psnr_db,
            golden::MIN_PSNR_DB
        );
    }
    eprintln!("{}", report.join("\n"));
}

fn glslang() -> &'static str {
    let ok = Command::new("glslangValidator")
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    assert!(
        ok,
        "glslangValidator not found: install the Debian package glslang-tools (.ci/run does)"
    );
    "glslangValidator"
}

#[test]
fn every_preset_compiles_under_the_khronos_reference_compiler() {
    let tool = glslang();
    let project = project();
    let dir = tempfile::tempdir().expect("tmp");
    for (name, file) in project.preset_files() {
        let config = marchlab_scene::scene::SceneConfig::from_preset(&file).expect("preset");
        let asm = config.assemble(&project).expect("assemble");
        let path = dir.path().join(format!("{name}.frag"));
        std::fs::write(&path, &asm.assembled.source).expect("write");
        let out = Command::new(tool)
            .args(["-S", "frag"])
            .arg(&path)
            .output()
            .expect("run glslangValidator");
        assert!(
            out.status.success(),
            "{name}: glslangValidator rejected it:\n{}",
            String::from_utf8_lossy(&out.stdout)
        );
    }
}

#[test]
fn no_preset_renders_nan_or_inf() {
    let (_ctx, mut engine) = engine();
    for name in preset_names() {
        let img = render(&mut engine, &preset(&name), W, H);
        assert_eq!(img.nan_pixels(), 0, "{name}: NaN/Inf pixels");
        assert!(
            img.stats.iter().all(|v| v.is_finite()),
            "{name}: non-finite stats"
        );
    }
}

/// What the compiler sees after preprocessing (glslang -E), for a preset's source.
fn preprocessed(effects: &[&str]) -> String {
    let tool = glslang();
    let project = project();
    let mut config = preset("basic");
    config.effects = effects
        .iter()
        .map(|s| s.parse().expect("known effect"))
        .collect();
    let asm = config.assemble(&project).expect("assemble");
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("x.frag");
    std::fs::write(&path, &asm.assembled.source).expect("write");
    let out = Command::new(tool)
        .args(["-E", "-S", "frag"])
        .arg(&path)
        .output()
        .expect("glslang -E");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn an_effect_not_listed_is_not_in_the_compiled_source() {
    let none = preprocessed(&[]);
    let all = preprocessed(&["soft_shadows", "ao", "reflection", "refraction", "fog"]);
    for (needle, what) in [
        ("float softShadow(", "soft shadows"),
        ("float hardShadow(", "hard shadows"),
        ("float ambientOcclusion(", "ambient occlusion"),
        ("uniform int uBounces", "reflection/refraction bounces"),
        ("uniform float uAbsorption", "refraction"),
        ("uniform float uFogDensity", "fog"),
    ] {
        assert!(
            !none.contains(needle),
            "{what} compiled in without being listed"
        );
        assert!(all.contains(needle), "{what} missing although listed");
    }
}

#[test]
fn turning_an_effect_off_changes_the_image_only_where_it_shows() {
    let (_ctx, mut engine) = engine();
    for fx in ["ao", "soft_shadows", "shadows"] {
        let mut with = preset("basic");
        with.effects = vec![fx.parse().expect("known effect")];
        let mut without = with.clone();
        without.effects.clear();
        let a = render(&mut engine, &with, W, H);
        let b = render(&mut engine, &without, W, H);
        let mut darker = 0;
        for (i, (pa, pb)) in a
            .color
            .chunks_exact(4)
            .zip(b.color.chunks_exact(4))
            .enumerate()
        {
            let sky = b.stats[i * 4 + 2] < 0.0;
            for c in 0..3 {
                if sky {
                    assert_eq!(pa[c], pb[c], "{fx}: sky pixel {i} changed");
                }
                // Shadows and occlusion only ever take light away.
                assert!(
                    pa[c] <= pb[c].saturating_add(1),
                    "{fx}: pixel {i} got brighter ({} > {})",
                    pa[c],
                    pb[c]
                );
            }
            darker += usize::from(pa[..3].iter().zip(&pb[..3]).any(|(x, y)| *x + 2 < *y));
        }
        let share = darker as f64 / (W * H) as f64;
        assert!(
            share > 0.01,
            "{fx}: only {share:.4} of pixels changed: the effect does nothing"
        );
        assert!(
            share < 0.6,
            "{fx}: {share:.2} of pixels changed: more than the effect's reach"
        );
    }
}

/// The NaN check above can fail: a scene whose colour is NaN on part of the image is caught.
#[test]
fn the_nan_flag_catches_a_nan_scene() {
    let dir = tempfile::tempdir().expect("tmp");
    let scene = write(
        dir.path(),
        "nan.glsl",
        "#include \"lib/prelude.glsl\"\nuniform float uMinusOne = -1.0;\nHit sceneObjects(vec3 p) {\n    Material m = mat(vec3(p.x > 0.0 ? sqrt(uMinusOne) : 0.5));\n    return Hit(sdSphere(p, 1.0), m);\n}\nint sceneLightCount() { return 1; }\nLight sceneLight(int i) { return pointLight(vec3(2.0, 3.0, 4.0), vec3(1.0), 1.0); }\n#include \"lib/main.glsl\"\n",
    );
    let toml = format!("title = \"nan\"\ndescription = \"nan\"\nscene = \"{}\"\n[camera]\nposition = [0.0, 0.0, 4.0]\n", scene.display());
    let preset_file = write(dir.path(), "nan.toml", &toml);
    let (_ctx, mut engine) = engine();
    let config = marchlab_scene::scene::SceneConfig::from_preset(&preset_file).expect("preset");
    let mut project = project();
    project
        .shader_roots
        .push(dir.path().canonicalize().expect("canon"));
    engine
        .load(&project, &config)
        .unwrap_or_else(|e| panic!("{e}"));
    let img = engine
        .render(&config, &marchlab_render::engine::RenderRequest::new(W, H))
        .expect("render");
    let n = img.nan_pixels();
    assert!(n > 100, "only {n} NaN pixels flagged");
    assert!(n < (W * H / 2) as usize, "{n}: flagged beyond the NaN half");
}

/// No effect is a checkbox that does nothing: each one's define is read by the library or
/// a shipped scene.
#[test]
fn every_effect_gates_some_shader_code() {
    use marchlab_scene::scene::{Effect, Named};
    let mut text = String::new();
    for dir in ["shaders/lib", "shaders/scenes"] {
        for e in std::fs::read_dir(common::root().join(dir))
            .expect("ls")
            .flatten()
        {
            text.push_str(&std::fs::read_to_string(e.path()).unwrap_or_default());
        }
    }
    for fx in Effect::ALL {
        assert!(
            text.contains(&fx.define()),
            "{} ({}) is read by no shader",
            fx.name(),
            fx.define()
        );
    }
}

/// Demo 2 without `textures`: the phone's sampler and the triplanar code are compiled
/// out, no texture is bound, and the image changes only in its materials.
#[test]
fn demo2_without_textures_compiles_its_samplers_out() {
    use marchlab_scene::scene::Effect;
    let project = project();
    let with = preset("demo2");
    let mut without = with.clone();
    without.effects.retain(|e| *e != Effect::Textures);
    let a = with.assemble(&project).expect("with");
    let b = without.assemble(&project).expect("without");
    let active = |s: &str| marchlab_shader::preprocess::active_lines(s);
    assert!(active(&a.assembled.source).contains("uniform sampler2D uPhoneTexture"));
    assert!(!active(&b.assembled.source).contains("uPhoneTexture"));
    assert!(!active(&b.assembled.source).contains("triplanar(uPhoneTexture"));
    assert_eq!(a.textures.len(), 1);
    assert!(b.textures.is_empty(), "nothing bound: {:?}", b.textures);
    assert!(b.warnings.is_empty(), "no warning: {:?}", b.warnings);
    let (_ctx, mut engine) = engine();
    let x = render(&mut engine, &with, 64, 48);
    let y = render(&mut engine, &without, 64, 48);
    assert_ne!(x.color, y.color, "the textures show");
}
