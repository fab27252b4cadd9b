//! `export-isf --project`: a Shadertoy project with two buffers (one fed back on itself
//! through a repeating read and a `texelFetch`, one reading the other nearest and itself),
//! Common, a picture channel, names two passes both define and a macro, exported as one ISF
//! file with `PASSES`, run by marchlab as ISF, gives the project's own picture over
//! several frames; channels ISF has no image for are refused at their line, nothing written.

#[path = "common/cli.rs"]
mod cli;
mod common;

use std::path::Path;

use marchlab_render::engine::{FrameClock, RenderRequest};
use marchlab_scene::scene::SceneConfig;

use cli::{marchlab_in, marchlab_ok};

const BUFFER_A: &str = "// Its own last frame a texel and a half away (wrapping) and a moving spot.
const float K = 0.9;
float wave(float x) { return 0.5 + 0.5 * sin(x); }
#define SPOT 0.08
void mainImage(out vec4 c, in vec2 p) {
    vec2 uv = p / iResolution.xy;
    vec4 last = texture(iChannel0, uv + vec2(1.5, 0.5) / iResolution.xy);
    float d = length(uv - vec2(wave(iTime * 3.0 + float(iFrame)), 0.5));
    c = vec4(last.rgb * K + vec3(smoothstep(SPOT, 0.0, d)) * vec3(1.0, 0.5, 2.0), 1.0);
    c.g += texelFetch(iChannel0, ivec2(p) / 2, 0).r * 0.05 + hash(p) * 0.01;
}
";

const BUFFER_B: &str = "// Buffer A as this frame left it (nearest), its own last frame, a picture.
const float K = 0.5;
void mainImage(out vec4 c, in vec2 p) {
    vec2 uv = p / iResolution.xy;
    vec4 a = texture(iChannel0, uv * 0.73 + 0.1);
    vec4 self = texture(iChannel1, uv);
    vec4 pic = texture(iChannel2, uv * 1.7);
    c = vec4(a.r * K + self.g * 0.25, 0.5 + 0.5 * sin(a.b * 3.0 + self.r), a.g * 0.5 + pic.b * 0.5, 1.0);
}
";

const IMAGE: &str = "float wave(float x) { return x * x; }
void mainImage(out vec4 c, in vec2 p) {
    vec2 uv = p / iChannelResolution[0].xy;
    vec4 a = texture(iChannel0, uv);
    vec4 b = texture(iChannel1, uv);
    c = vec4(clamp(a.r * 0.5, 0.0, 1.0), b.g, wave(b.r) + b.b * 0.5, 1.0);
}
";

const SETTINGS: &str = "[buffer_a]
iChannel0 = { buffer = \"a\", wrap = \"repeat\" }
[buffer_b]
iChannel0 = { buffer = \"a\", filter = \"nearest\" }
iChannel1 = { buffer = \"b\" }
iChannel2 = { texture = \"stripes.png\", wrap = \"repeat\", filter = \"linear\", vflip = true }
[image]
iChannel0 = { buffer = \"a\" }
iChannel1 = { buffer = \"b\" }
";

fn project(dir: &Path) {
    for (name, text) in [
        ("common.glsl", "float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }\n"),
        ("buffer_a.glsl", BUFFER_A),
        ("buffer_b.glsl", BUFFER_B),
        ("image.glsl", IMAGE),
        ("shadertoy.toml", SETTINGS),
    ] {
        std::fs::write(dir.join(name), text).expect("write");
    }
    let stripes = image::RgbaImage::from_fn(7, 5, |x, y| {
        image::Rgba([
            (x * 36) as u8,
            (y * 60) as u8,
            ((x + y) % 2 * 255) as u8,
            255,
        ])
    });
    stripes.save(dir.join("stripes.png")).expect("png");
}

/// `frames` frames of `config` at one time; the last one's pixels.
fn frames(config: &SceneConfig, frames: u32) -> Vec<u8> {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    engine.load(&project, config).expect("load");
    let mut last = Vec::new();
    for f in 0..frames {
        let request =
            RenderRequest::new(common::W, common::H).clock(FrameClock::of_sequence(f, 60.0));
        last = engine.render(config, &request).expect("render").color;
    }
    last
}

#[test]
fn a_projects_buffers_become_isf_passes_with_the_projects_picture() {
    let dir = tempfile::tempdir().expect("dir");
    let src = dir.path().join("proj");
    std::fs::create_dir(&src).expect("dir");
    project(&src);
    let out = dir.path().join("out/proj.fs");
    let text = marchlab_ok(
        dir.path(),
        &["export-isf", "--project", "proj", "--out", "out/proj.fs"],
    );
    assert!(text.contains("exported"), "{text}");
    let fs = std::fs::read_to_string(&out).expect("the .fs");
    for want in [
        "{\"TARGET\":\"bufferA\",\"PERSISTENT\":true,\"FLOAT\":true}",
        "{\"TARGET\":\"bufferB\",\"PERSISTENT\":true,\"FLOAT\":true}",
        "\"IMPORTED\": {\"bufferBChannel2\":{\"PATH\":\"stripes.png\"}}",
        "const float K_bufferA = 0.9;",
        "const float K_bufferB = 0.5;",
        "#undef SPOT",
        "if (PASSINDEX == 0) ml_mainImage_bufferA(gl_FragColor, gl_FragCoord.xy);",
    ] {
        assert!(fs.contains(want), "no {want:?} in\n{fs}");
    }
    assert!(out.with_file_name("stripes.png").is_file());
    let mut report = Vec::new();
    for (n, time) in [(3, 0.4), (7, 1.3)] {
        let mut from = SceneConfig::from_project(&src);
        from.time = time;
        let mut isf = SceneConfig::from_shader(&out);
        isf.time = time;
        let e = marchlab_lab::image_diff::compare_rgba(&frames(&isf, n), &frames(&from, n));
        report.push(format!("{n} frames at {time} s: {:.1} dB", e.psnr_db));
        assert!(e.psnr_db >= 40.0, "{report:?}");
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
fn a_channel_isf_has_no_image_for_is_refused_at_its_line_and_nothing_is_written() {
    let dir = tempfile::tempdir().expect("dir");
    let src = dir.path().join("keys");
    std::fs::create_dir(&src).expect("dir");
    std::fs::write(
        src.join("image.glsl"),
        "void mainImage(out vec4 c, in vec2 p) {\n    c = vec4(0.0);\n    c.r = texture(iChannel3, vec2(0.5)).r;\n}\n",
    )
    .expect("image");
    std::fs::write(
        src.join("shadertoy.toml"),
        "[image]\niChannel3 = { keyboard = true }\n",
    )
    .expect("settings");
    let (code, text) = marchlab_in(
        dir.path(),
        &["export-isf", "--project", "keys", "--out", "k.fs"],
        &[],
    );
    assert_eq!(code, Some(1), "{text}");
    assert!(
        text.contains("image.glsl:3") && text.contains("`iChannel3` reads the keyboard"),
        "{text}"
    );
    assert!(!dir.path().join("k.fs").exists());
}
