//! A video bound to a glslCanvas sampler (named in its comment, as glslCanvas reads it) or to
//! an ISF image input (`--image NAME=FILE`), in a plain file and in an ISF pass: frame k of
//! the clip at k / fps, each texel the clip's own as ffmpeg decodes it, top row at v = 1 as
//! both hosts upload a picture, with its size in `u_tex0Resolution` / `IMG_SIZE`.

mod common;

use std::path::Path;

use marchlab_render::engine::{FrameClock, RenderRequest};
use marchlab_scene::scene::SceneConfig;

const W: u32 = 32;
const H: u32 = 24;

/// `highp`: with the Book's usual `mediump` this driver reads 30 of the 768 texels one step
/// off the clip's (a coordinate carried at lower precision lands a hair off the texel's
/// centre); the clip's own texels are what this test compares. (Whether glslCanvas in
/// Chromium reads a video the same is not tested here: its pictures, `mediump` included,
/// are compared bit for bit in tests/glslcanvas.rs.)
const CANVAS: &str = "#ifdef GL_ES
precision highp float;
#endif
uniform vec2 u_resolution;
uniform sampler2D u_tex0; // clip.mp4
uniform vec2 u_tex0Resolution;
void main() {
    gl_FragColor = vec4(texture2D(u_tex0, (floor(gl_FragCoord.xy) + 0.5) / u_tex0Resolution).rgb, 1.0);
}
";

const ISF: &str = "/*{ \"ISFVSN\": \"2\", \"INPUTS\": [ { \"NAME\": \"clip\", \"TYPE\": \"image\" } ] }*/
void main() {
    gl_FragColor = vec4(IMG_NORM_PIXEL(clip, (floor(gl_FragCoord.xy) + 0.5) / IMG_SIZE(clip)).rgb, 1.0);
}
";

/// The same through a pass: the first draws the clip into a target, the output shows it.
const ISF_PASSES: &str =
    "/*{ \"ISFVSN\": \"2\", \"INPUTS\": [ { \"NAME\": \"clip\", \"TYPE\": \"image\" } ],
  \"PASSES\": [ { \"TARGET\": \"copy\" }, {} ] }*/
void main() {
    vec2 uv = (floor(gl_FragCoord.xy) + 0.5) / RENDERSIZE;
    if (PASSINDEX == 0) gl_FragColor = vec4(IMG_NORM_PIXEL(clip, uv).rgb, 1.0);
    else gl_FragColor = IMG_NORM_PIXEL(copy, uv);
}
";

/// A one-second 10 fps clip at `path`, coded losslessly in RGB (no colour conversion for the
/// two decodes to round apart); its frames as ffmpeg decodes them, RGBA, top first.
fn clip(path: &Path, codec: &[&str]) -> Vec<Vec<u8>> {
    let p = path.to_string_lossy();
    let mut args = vec![
        "-v",
        "error",
        "-f",
        "lavfi",
        "-i",
        "testsrc=size=32x24:rate=10",
        "-t",
        "1",
        "-c:v",
    ];
    args.extend(codec);
    args.push(&p);
    common::ffmpeg(&args);
    let all = common::ffmpeg(&[
        "-v", "error", "-i", &p, "-f", "rawvideo", "-pix_fmt", "rgba", "-",
    ]);
    let frame = (W * H * 4) as usize;
    assert_eq!(all.len(), 10 * frame, "ten frames");
    all.chunks(frame).map(<[u8]>::to_vec).collect()
}

fn shown(config: &SceneConfig, time: f64, frame: i32) -> Vec<u8> {
    let (_ctx, mut engine) = common::engine();
    let mut config = config.clone();
    config.time = time;
    engine.load(&common::project(), &config).expect("builds");
    let clock = FrameClock {
        frame,
        ..FrameClock::default()
    };
    engine
        .render(&config, &RenderRequest::new(W, H).clock(clock))
        .expect("render")
        .color
}

#[test]
fn a_video_plays_in_glslcanvas_and_isf_files_texel_for_texel() {
    let dir = tempfile::tempdir().expect("dir");
    let mp4 = clip(&dir.path().join("clip.mp4"), &["libx264rgb", "-qp", "0"]);
    let mkv = clip(&dir.path().join("clip.mkv"), &["ffv1"]);
    std::fs::write(dir.path().join("canvas.frag"), CANVAS).expect("write");
    std::fs::write(dir.path().join("gen.fs"), ISF).expect("write");
    std::fs::write(dir.path().join("passes.fs"), ISF_PASSES).expect("write");
    let canvas = SceneConfig::from_shader(&dir.path().join("canvas.frag"));
    let isf = |file: &str| {
        let mut c = SceneConfig::from_shader(&dir.path().join(file));
        c.images.push(("clip".into(), dir.path().join("clip.mkv")));
        c
    };
    let mut canvas_mkv = canvas.clone();
    canvas_mkv
        .images
        .push(("u_tex0".into(), dir.path().join("clip.mkv")));
    for (name, config, frames) in [
        ("glslCanvas, its comment", canvas, &mp4),
        ("glslCanvas, --image", canvas_mkv, &mkv),
        ("ISF image input", isf("gen.fs"), &mkv),
        ("ISF pass", isf("passes.fs"), &mkv),
    ] {
        for (i, k) in [0usize, 3, 7].iter().enumerate() {
            let got = shown(&config, *k as f64 / 10.0 + 0.05, i as i32);
            let bad = got
                .chunks(4)
                .zip(frames[*k].chunks(4))
                .filter(|(a, b)| a != b)
                .count();
            assert_eq!(bad, 0, "{name}: frame {k}: {bad} texels are not the clip's");
        }
    }
    assert_ne!(mkv[0], mkv[3], "the clip moves");
}
