//! Shadertoy's Cube A pass on the real driver: `mainCubemap` drawn into the six faces of a
//! float cubemap, read by the image pass as `samplerCube` along every face's directions
//! (its ray direction back within 1e-3), and persisted between frames so a cube pass that
//! reads itself accumulates.

mod common;

use std::path::Path;

use marchlab_render::engine::{Engine, FrameClock, RenderRequest};
use marchlab_scene::scene::SceneConfig;

/// N texels a face of the probe: pixel (x, y) of a (6N)xN image looks up face x / N at
/// (x mod N, y), along the direction GL maps to it.
const N: u32 = 8;

const LOOK_UP: &str = "vec3 probeDirection(vec2 f) {
    float n = iResolution.y;
    return faceDirection(int(f.x / n), vec2(mod(f.x, n), f.y) / n);
}
";

fn project(dir: &Path, cube: &str, image: &str, bindings: &str) {
    std::fs::create_dir_all(dir).expect("mkdir");
    std::fs::write(dir.join("cube_a.glsl"), cube).expect("write");
    let face_direction = include_str!("common/face_direction.glsl");
    std::fs::write(
        dir.join("image.glsl"),
        format!("{face_direction}{LOOK_UP}{image}"),
    )
    .expect("write");
    std::fs::write(dir.join("shadertoy.toml"), bindings).expect("write");
}

/// Frame `frame` of the project, RGBA bytes (row order as read back).
fn frame(engine: &mut Engine, config: &SceneConfig, frame: i32) -> Vec<u8> {
    let clock = FrameClock {
        frame,
        ..FrameClock::default()
    };
    engine
        .render(config, &RenderRequest::new(6 * N, N).clock(clock))
        .expect("render")
        .color
}

#[test]
fn the_image_pass_reads_back_the_direction_each_cube_texel_was_drawn_for() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("dirs");
    project(
        &dir,
        "void mainCubemap(out vec4 o, in vec2 f, in vec3 ro, in vec3 rd) { o = vec4(rd, 1.0); }\n",
        // The error, times 100: a byte of 25 is 1e-3.
        "void mainImage(out vec4 o, in vec2 f) {\n    vec3 d = normalize(probeDirection(f));\n    o = vec4(abs(texture(iChannel0, d).xyz - d) * 100.0, 1.0);\n}\n",
        "[image]\niChannel0 = { cubemap = \"cube_a\", filter = \"linear\" }\n",
    );
    let (_ctx, mut engine) = common::engine();
    let config = SceneConfig::from_project(&dir);
    engine.load(&common::project(), &config).expect("builds");
    let img = frame(&mut engine, &config, 0);
    let worst = img
        .chunks_exact(4)
        .map(|p| p[0].max(p[1]).max(p[2]))
        .max()
        .expect("pixels");
    assert!(worst <= 25, "the largest error is {} (1e-3 is 25)", worst);
    assert_eq!(img.len(), (6 * N * N * 4) as usize, "every face probed");
}

#[test]
fn a_cube_pass_that_reads_itself_accumulates_over_frames() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("acc");
    project(
        &dir,
        "void mainCubemap(out vec4 o, in vec2 f, in vec3 ro, in vec3 rd) { o = texture(iChannel0, rd) + vec4(0.25, 0.0, 0.0, 0.0); }\n",
        "void mainImage(out vec4 o, in vec2 f) { o = vec4(texture(iChannel0, probeDirection(f)).rgb, 1.0); }\n",
        "[cube_a]\niChannel0 = { cubemap = \"cube_a\" }\n[image]\niChannel0 = { cubemap = \"cube_a\" }\n",
    );
    let (_ctx, mut engine) = common::engine();
    let config = SceneConfig::from_project(&dir);
    engine.load(&common::project(), &config).expect("builds");
    let red: Vec<u8> = (0..3)
        .map(|k| {
            let img = frame(&mut engine, &config, k);
            let reds: Vec<u8> = img.chunks_exact(4).map(|p| p[0]).collect();
            assert!(
                reds.iter().all(|r| *r == reds[0]),
                "frame {k}: one value on every face"
            );
            reds[0]
        })
        .collect();
    assert_eq!(red, [64, 128, 191], "0.25, 0.5, 0.75 over frames 0, 1, 2");
}
