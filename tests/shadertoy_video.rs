//! Video channels on the real driver: a clip made with ffmpeg, bound with `video = "…"`,
//! shows frame k at k / fps (each texel the clip's own, as ffmpeg decodes it); the generated
//! pattern stands in for Shadertoy's videos and webcam with `--noise` and moves; an
//! unreadable or missing video is refused with its file.

mod common;

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

use marchlab_render::engine::{FrameClock, RenderRequest};
use marchlab_scene::scene::SceneConfig;

const SHOW: &str =
    "void mainImage(out vec4 o, in vec2 f) { o = vec4(texelFetch(iChannel0, ivec2(f), 0).rgb, 1.0); }\n";

fn project(dir: &Path, video: &str) {
    std::fs::create_dir_all(dir).expect("mkdir");
    std::fs::write(dir.join("image.glsl"), SHOW).expect("write");
    let toml = format!("[image]\niChannel0 = {{ video = \"{video}\", filter = \"nearest\" }}\n");
    std::fs::write(dir.join("shadertoy.toml"), toml).expect("write");
}

/// Frame `frame` at `time`, RGBA, top row first.
fn shown(
    engine: &mut marchlab_render::engine::Engine,
    dir: &Path,
    time: f64,
    frame: i32,
    size: [u32; 2],
) -> Vec<u8> {
    let mut config = SceneConfig::from_project(dir);
    config.time = time;
    engine.load(&common::project(), &config).expect("builds");
    let clock = FrameClock {
        frame,
        ..FrameClock::default()
    };
    engine
        .render(&config, &RenderRequest::new(size[0], size[1]).clock(clock))
        .expect("render")
        .color
}

#[test]
fn frame_k_of_a_clip_shows_the_clips_own_texels_at_k_over_its_rate() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("clip");
    project(&dir, "clip.mkv");
    let clip = dir.join("clip.mkv");
    let c = clip.to_string_lossy();
    common::ffmpeg(&[
        "-v",
        "error",
        "-f",
        "lavfi",
        "-i",
        "testsrc=size=32x24:rate=10",
        "-t",
        "1",
        "-c:v",
        "ffv1",
        &c,
    ]);
    let frames = common::ffmpeg(&[
        "-v", "error", "-i", &c, "-f", "rawvideo", "-pix_fmt", "rgba", "-",
    ]);
    let frame = 32 * 24 * 4;
    assert_eq!(frames.len(), 10 * frame, "ten frames");
    let (_ctx, mut engine) = common::engine();
    for (i, k) in [0usize, 3, 7].iter().enumerate() {
        let got = shown(
            &mut engine,
            &dir,
            *k as f64 / 10.0 + 0.05,
            i as i32,
            [32, 24],
        );
        assert_eq!(got, frames[k * frame..(k + 1) * frame], "frame {k}");
    }
    assert_ne!(
        frames[..frame],
        frames[3 * frame..4 * frame],
        "the clip moves"
    );
}

#[test]
fn the_pattern_stands_in_with_noise_and_moves_and_bad_videos_are_refused_by_name() {
    let tmp = tempfile::tempdir().expect("tmp");
    let json = tmp.path().join("v.json");
    let pass = serde_json::json!({"Shader": {"renderpass": [
        {"type": "image", "name": "Image", "code": SHOW, "inputs": [{"id": 5, "src": "/media/a/video.webm", "ctype": "webcam", "channel": 0}], "outputs": []}
    ]}});
    std::fs::write(&json, pass.to_string()).expect("json");
    let (j, out) = (json.to_string_lossy(), tmp.path().join("imported"));
    let o = out.to_string_lossy();
    let (code, text) = cli::marchlab_in(tmp.path(), &["import-shadertoy", &j, "--out", &o], &[]);
    assert_ne!(code, Some(0));
    assert!(
        text.contains("webcam input /media/a/video.webm is not available offline")
            && text.contains("--noise"),
        "{text}"
    );
    cli::marchlab_ok(
        tmp.path(),
        &["import-shadertoy", &j, "--out", &o, "--noise"],
    );
    let check = cli::marchlab_ok(tmp.path(), &["check", "--project", &o]);
    assert!(
        check.contains("shows the generated pattern in place of Shadertoy's /media/a/video.webm"),
        "{check}"
    );
    let (_ctx, mut engine) = common::engine();
    let canonical = out.canonicalize().expect("dir");
    let a = shown(&mut engine, &canonical, 0.0, 0, [160, 90]);
    let b = shown(&mut engine, &canonical, 1.0, 1, [160, 90]);
    assert_ne!(a, b, "the pattern moves");
    assert_eq!(
        shown(&mut engine, &canonical, 1.0, 2, [160, 90]),
        b,
        "the same at the same time"
    );

    let bad = tmp.path().join("bad");
    project(&bad, "notes.mp4");
    std::fs::write(bad.join("notes.mp4"), "not a video").expect("write");
    cli::project_refused(
        tmp.path(),
        &bad,
        "notes.mp4: error: cannot read the video: ffprobe cannot read it (",
    );
    // A file ffprobe reads that holds no picture: sound only.
    let sound_only = tmp.path().join("sound_only");
    project(&sound_only, "tone.mp4");
    let wav = hound::WavSpec {
        channels: 1,
        sample_rate: 8000,
        bits_per_sample: 16,
        sample_format: hound::SampleFormat::Int,
    };
    let mut w = hound::WavWriter::create(sound_only.join("tone.mp4"), wav).expect("wav");
    for i in 0..800 {
        w.write_sample((i % 100) as i16 * 100).expect("sample");
    }
    w.finalize().expect("wav");
    cli::project_refused(
        tmp.path(),
        &sound_only,
        "tone.mp4: error: cannot read the video: no video stream",
    );
    let gone = tmp.path().join("gone");
    project(&gone, "gone.mp4");
    cli::project_refused(tmp.path(), &gone, "video gone.mp4: No such file");
}
