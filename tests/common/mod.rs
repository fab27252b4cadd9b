//! Shared helpers for the GL integration tests: a real headless context, the shipped
//! project, small renders.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use marchlab_gpu::{HeadlessContext, Readback};
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};

#[allow(unused_imports)] // not every test binary draws at the test size
pub use marchlab_testgl::{H, W};

/// The moment the date uniforms show in tests that compare with a home's page, which holds
/// its `new Date()` there too: 2026-12-24 13:14:15.750 UTC (both read it in the local zone).
pub const HELD_DATE_S: f64 = 1_798_118_055.75;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub fn project() -> Project {
    marchlab_testgl::project()
}

pub fn engine() -> (HeadlessContext, Engine) {
    let ctx = marchlab_testgl::context();
    let engine = Engine::new(ctx.gl.clone()).expect("engine");
    (ctx, engine)
}

pub fn render(engine: &mut Engine, config: &SceneConfig, w: u32, h: u32) -> Readback {
    engine
        .load(&project(), config)
        .unwrap_or_else(|e| panic!("build failed:\n{e}"));
    engine
        .render(config, &marchlab_render::engine::RenderRequest::new(w, h))
        .unwrap_or_else(|e| panic!("render failed: {e}"))
}

pub fn preset(name: &str) -> SceneConfig {
    SceneConfig::from_preset(&root().join("presets").join(format!("{name}.toml")))
        .expect("preset loads")
}

pub fn preset_names() -> Vec<String> {
    project()
        .preset_files()
        .into_iter()
        .map(|(n, _)| n)
        .collect()
}

/// Standard deviation of the luminance: 0 for a constant image.
pub fn luminance_spread(rb: &Readback) -> f64 {
    let lum: Vec<f64> = rb
        .color
        .chunks_exact(4)
        .map(|p| 0.299 * f64::from(p[0]) + 0.587 * f64::from(p[1]) + 0.114 * f64::from(p[2]))
        .collect();
    let mean = lum.iter().sum::<f64>() / lum.len() as f64;
    (lum.iter().map(|l| (l - mean).powi(2)).sum::<f64>() / lum.len() as f64).sqrt()
}

pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::create_dir_all(p.parent().expect("parent")).expect("mkdir");
    std::fs::write(&p, text).expect("write");
    p
}

/// A marchlab scene file whose `sceneObjects` body is `body` (one light, the library's main).
pub fn scene_shader(body: &str) -> String {
    format!("#include \"lib/prelude.glsl\"\nHit sceneObjects(vec3 p) {{ {body} }}\nint sceneLightCount() {{ return 1; }}\nLight sceneLight(int i) {{ return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0); }}\n#include \"lib/main.glsl\"\n")
}

/// Names in `dir`, hidden ones too, sorted.
pub fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("ls")
        .map(|e| e.expect("entry").file_name().to_string_lossy().to_string())
        .collect();
    v.sort();
    v
}

/// The window's pass targets at `scale` for a W x H output.
pub fn window_targets(gl: &glow::Context, scale: f64) -> marchlab_render::engine::passes::Targets {
    let mut targets = marchlab_render::engine::passes::Targets::default();
    targets
        .ensure(gl, &marchlab_render::progressive::specs(scale), [W, H])
        .expect("targets");
    targets
}

/// The plain moving frame: one sample at pixel centres, upscaled bilinearly.
pub fn upscaled(
    engine: &mut marchlab_render::engine::Engine,
    targets: &marchlab_render::engine::passes::Targets,
    config: &SceneConfig,
    scale: f64,
) -> Vec<u8> {
    let passes = marchlab_render::progressive::pass_list(
        marchlab_render::refine::FramePlan::Changing,
        scale,
        None,
    )
    .0;
    assert!(marchlab_render::engine::passes::run(
        engine,
        targets,
        &passes,
        config,
        marchlab_render::engine::FrameClock::default()
    ));
    targets
        .get("output")
        .expect("output")
        .read(&engine.gl)
        .color
}

/// A marchlab scene whose `sceneObjects` body is `body` (its first line is line 3), one
/// light-less scene for the exporters' refusals.
pub fn scene_with(body: &str) -> String {
    format!("#include \"lib/prelude.glsl\"\nHit sceneObjects(vec3 p) {{\n{body}\n}}\nint sceneLightCount() {{ return 0; }}\nLight sceneLight(int i) {{ return pointLight(vec3(1.0), vec3(1.0), 1.0); }}\n#include \"lib/main.glsl\"\n")
}

/// Run `ffmpeg ARGS`, which must succeed (Debian's ffmpeg; .ci/run installs it); its stdout.
pub fn ffmpeg(args: &[&str]) -> Vec<u8> {
    let out = std::process::Command::new("ffmpeg")
        .args(args)
        .output()
        .expect("ffmpeg (.ci/run installs it)");
    assert!(
        out.status.success(),
        "ffmpeg {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}
