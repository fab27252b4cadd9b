//! A project's sound pass on the real driver: `render --project DIR --sound out.wav` writes
//! the asked length at 44 100 Hz stereo, a 440 Hz sine's spectrum peaks at 440 Hz, the older
//! `mainSound(float time)` runs too, the image still renders beside it, and a missing or
//! broken sound pass is refused with its file.

mod common;

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

fn project(dir: &Path, sound: Option<&str>) {
    std::fs::create_dir_all(dir).expect("mkdir");
    std::fs::write(
        dir.join("image.glsl"),
        "void mainImage(out vec4 o, in vec2 f) { o = vec4(f / iResolution.xy, 0.5, 1.0); }\n",
    )
    .expect("write");
    if let Some(s) = sound {
        std::fs::write(dir.join("sound.glsl"), s).expect("write");
    }
}

/// The frequency in `lo..hi` (steps of `step` Hz) where `x` (at 44 100 Hz) has the most
/// energy: a Goertzel scan.
fn peak_hz(x: &[f64], lo: f64, hi: f64, step: f64) -> f64 {
    let power = |f: f64| {
        let w = 2.0 * std::f64::consts::PI * f / 44100.0;
        let (mut s1, mut s2) = (0.0, 0.0);
        for v in x {
            let s = v + 2.0 * w.cos() * s1 - s2;
            s2 = s1;
            s1 = s;
        }
        s1 * s1 + s2 * s2 - 2.0 * w.cos() * s1 * s2
    };
    let n = ((hi - lo) / step) as usize;
    (0..=n)
        .map(|i| lo + step * i as f64)
        .max_by(|a, b| power(*a).total_cmp(&power(*b)))
        .expect("a frequency")
}

/// The left channel of `wav` as floats, and its spec and frame count.
fn read(wav: &Path) -> (hound::WavSpec, u32, Vec<f64>) {
    let mut r = hound::WavReader::open(wav).expect("a WAV");
    let spec = r.spec();
    let frames = r.duration();
    let left: Vec<f64> = r
        .samples::<i16>()
        .step_by(2)
        .map(|s| f64::from(s.expect("sample")) / 32767.0)
        .collect();
    (spec, frames, left)
}

#[test]
fn a_sine_sound_pass_is_written_at_its_length_rate_and_pitch_and_the_image_renders_too() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("sine");
    project(
        &dir,
        Some("vec2 mainSound(int samp, float time) {\n    return vec2(0.5 * sin(6.2831853 * 440.0 * time));\n}\n"),
    );
    let (wav, png) = (tmp.path().join("sine.wav"), tmp.path().join("sine.png"));
    let (d, w, p) = (
        dir.to_string_lossy(),
        wav.to_string_lossy(),
        png.to_string_lossy(),
    );
    let text = cli::marchlab_ok(
        tmp.path(),
        &[
            "render",
            "--project",
            &d,
            "--sound",
            &w,
            "--seconds",
            "1.5",
            "--out",
            &p,
            "--size",
            "32x24",
        ],
    );
    assert!(text.contains("44100 Hz stereo"), "{text}");
    let (spec, frames, left) = read(&wav);
    assert_eq!(
        (spec.channels, spec.sample_rate, spec.bits_per_sample),
        (2, 44100, 16)
    );
    assert_eq!(frames, 66150, "1.5 s at 44 100 Hz");
    let hz = peak_hz(&left[..44100], 400.0, 480.0, 0.25);
    assert!((hz - 440.0).abs() <= 2.0, "peak at {hz} Hz");
    let amplitude = left.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!((amplitude - 0.5).abs() < 0.01, "amplitude {amplitude}");
    assert_eq!(image::open(&png).expect("the image").width(), 32);
}

#[test]
fn the_older_time_only_signature_runs_and_bad_sound_passes_are_refused_by_name() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("old");
    project(
        &dir,
        Some("vec2 mainSound(float time) { return vec2(sin(6.2831853 * 1000.0 * time)); }\n"),
    );
    let wav = tmp.path().join("old.wav");
    let (d, w) = (dir.to_string_lossy(), wav.to_string_lossy());
    cli::marchlab_ok(
        tmp.path(),
        &["render", "--project", &d, "--sound", &w, "--seconds", "1"],
    );
    let (_, frames, left) = read(&wav);
    assert_eq!(frames, 44100);
    let hz = peak_hz(&left, 960.0, 1040.0, 0.5);
    assert!((hz - 1000.0).abs() <= 2.0, "peak at {hz} Hz");

    let none = tmp.path().join("none");
    project(&none, None);
    let broken = tmp.path().join("broken");
    project(
        &broken,
        Some("vec2 mainSound(int samp, float time) {\n    return vec2(undefinedThing);\n}\n"),
    );
    let out = tmp.path().join("x.wav");
    let o = out.to_string_lossy();
    for (dir, want) in [
        (
            &none,
            "no sound.glsl; write vec2 mainSound(int samp, float time) there",
        ),
        (&broken, "sound.glsl:2"),
    ] {
        let d = dir.to_string_lossy();
        let (code, text) =
            cli::marchlab_in(tmp.path(), &["render", "--project", &d, "--sound", &o], &[]);
        assert_ne!(code, Some(0), "{text}");
        assert!(text.contains(want), "want `{want}` in:\n{text}");
        assert!(!out.exists(), "a WAV was written");
    }
    // `check --project` compiles the sound pass too, and names its line.
    let d = broken.to_string_lossy();
    let (code, text) = cli::marchlab_in(tmp.path(), &["check", "--project", &d], &[]);
    assert_ne!(code, Some(0), "{text}");
    assert!(
        text.contains("sound.glsl:2") && text.contains("FAILED"),
        "{text}"
    );
    let (code, text) = cli::marchlab_in(
        tmp.path(),
        &["render", "--preset", "basic", "--sound", &o],
        &[],
    );
    assert_ne!(code, Some(0));
    assert!(text.contains("--project"), "{text}");
}
