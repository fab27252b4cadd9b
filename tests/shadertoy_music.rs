//! Music channels on the real driver: a WAV (or MP3, OGG, FLAC, decoded as ffmpeg decodes
//! them) bound with `music = "…"` fills Shadertoy's
//! 512x2 audio texture as it plays — a 1 kHz tone's spectrum row peaks in the 1 kHz bin, the
//! waveform row is the samples up to the playback time — `--noise` plays a generated signal
//! said as a stand-in, and a file that is not audio, or is missing, is refused by name.

mod common;

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

use marchlab_scene::channels::audio::{wave_byte, Audio, FFT_SIZE, WIDTH};
use marchlab_scene::scene::SceneConfig;

const SHOW: &str = "void mainImage(out vec4 o, in vec2 f) {\n    o = vec4(texelFetch(iChannel0, ivec2(f), 0).r, 0.0, 0.0, 1.0);\n}\n";

fn tone_wav(file: &Path, hz: f64, seconds: f64) {
    let spec = hound::WavSpec {
        channels: 1,
        sample_rate: 44100,
        bits_per_sample: 16,
        sample_format: hound::SampleFormat::Int,
    };
    let mut w = hound::WavWriter::create(file, spec).expect("wav");
    for i in 0..(seconds * 44100.0) as usize {
        // Quiet enough that no bin saturates at -30 dB: the peak is one bin.
        let v = 0.02 * (std::f64::consts::TAU * hz * i as f64 / 44100.0).sin();
        w.write_sample((v * 32767.0) as i16).expect("sample");
    }
    w.finalize().expect("wav");
}

fn project(dir: &Path, music: &str) {
    std::fs::create_dir_all(dir).expect("mkdir");
    std::fs::write(dir.join("image.glsl"), SHOW).expect("write");
    let toml = format!("[image]\niChannel0 = {{ music = \"{music}\" }}\n");
    std::fs::write(dir.join("shadertoy.toml"), toml).expect("write");
}

#[test]
fn a_tone_fills_the_spectrum_row_at_its_bin_and_the_waveform_row_with_its_samples() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("tone");
    project(&dir, "tone.wav");
    tone_wav(&dir.join("tone.wav"), 1000.0, 2.0);
    let audio = Audio::read(&dir.join("tone.wav")).expect("wav");
    let (_ctx, mut engine) = common::engine();
    for (frame, time) in [(0, 0.75), (1, 1.3)] {
        let (wave, spectrum) = audio_rows(&mut engine, &dir, frame, time);
        let peak = (0..WIDTH).max_by_key(|&k| spectrum[k]).expect("bins");
        let bin = (1000.0 * FFT_SIZE as f64 / 44100.0).round() as usize;
        assert!(
            peak.abs_diff(bin) <= 1,
            "t={time}: peak in bin {peak}, 1 kHz is bin {bin}"
        );
        // The playback time is iTime, a float32, as the host hands it to the pass.
        let now = (f64::from(time as f32) * 44100.0) as usize;
        let want: Vec<u8> = audio.samples[now + 1 - WIDTH..=now]
            .iter()
            .map(|v| wave_byte(*v))
            .collect();
        assert_eq!(wave, &want[..], "t={time}: the waveform row");
        assert_eq!(
            spectrum,
            &audio.texture(f64::from(time as f32))[..WIDTH],
            "t={time}: the spectrum row"
        );
    }
}

/// The audio texture the pass sees at `time`: the waveform row, then the spectrum row.
fn audio_rows(
    engine: &mut marchlab_render::engine::Engine,
    dir: &Path,
    frame: i32,
    time: f64,
) -> (Vec<u8>, Vec<u8>) {
    let mut config = SceneConfig::from_project(dir);
    config.time = time;
    engine.load(&common::project(), &config).expect("builds");
    let rb = engine
        .render(
            &config,
            &marchlab_render::engine::RenderRequest::new(WIDTH as u32, 2).clock(
                marchlab_render::engine::FrameClock {
                    frame,
                    ..Default::default()
                },
            ),
        )
        .expect("render");
    // Read back top row first: the waveform (GL row 1), then the spectrum (row 0).
    let mut red: Vec<u8> = rb.color.chunks_exact(4).map(|p| p[0]).collect();
    let spectrum = red.split_off(WIDTH);
    (red, spectrum)
}

/// ffmpeg's own decoding of `file`, mono f32 at 44 100 Hz: the reference the host's is
/// held against.
fn ffmpeg_samples(file: &Path) -> Vec<f32> {
    let out = std::process::Command::new("ffmpeg")
        .args(["-v", "error", "-i"])
        .arg(file)
        .args(["-ac", "1", "-ar", "44100", "-f", "f32le", "-"])
        .output()
        .expect("ffmpeg (.ci/run installs it)");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

#[test]
fn mp3_ogg_and_flac_files_decode_as_ffmpeg_decodes_them_and_peak_at_their_tone() {
    let tmp = tempfile::tempdir().expect("tmp");
    let (_ctx, mut engine) = common::engine();
    // (codec args, how close each sample is to ffmpeg's decode: decoders differ in their
    // last bits of float rounding, no more)
    let cases: [(&str, &[&str], f32); 3] = [
        ("ogg", &["-c:a", "libvorbis", "-q:a", "6"], 1e-6),
        ("flac", &["-c:a", "flac"], 1e-6),
        ("mp3", &["-c:a", "libmp3lame", "-b:a", "192k"], 1e-6),
    ];
    for (ext, codec, close) in cases {
        let dir = tmp.path().join(ext);
        let name = format!("tone.{ext}");
        project(&dir, &name);
        let wav = dir.join("tone.wav");
        tone_wav(&wav, 1000.0, 2.0);
        let file = dir.join(&name);
        let status = std::process::Command::new("ffmpeg")
            .args(["-v", "error", "-y", "-i"])
            .arg(&wav)
            .args(codec)
            .arg(&file)
            .status()
            .expect("ffmpeg");
        assert!(status.success(), "ffmpeg made no {ext}");
        let ours = Audio::read(&file).unwrap_or_else(|e| panic!("{e}"));
        let theirs = ffmpeg_samples(&file);
        assert_eq!(ours.rate, 44100, "{ext}");
        // Sample for sample: an MP3's encoder delay and padding are trimmed, as ffmpeg and
        // browsers trim them.
        assert_eq!(ours.samples.len(), theirs.len(), "{ext}: the length");
        let worst = ours
            .samples
            .iter()
            .zip(&theirs)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        eprintln!("{ext}: at most {worst} from ffmpeg's samples");
        assert!(worst <= close, "{ext}: {worst} from ffmpeg's samples");
        let (_, spectrum) = audio_rows(&mut engine, &dir, 0, 1.0);
        let peak = (0..WIDTH).max_by_key(|&k| spectrum[k]).expect("bins");
        let bin = (1000.0 * FFT_SIZE as f64 / 44100.0).round() as usize;
        assert!(
            peak.abs_diff(bin) <= 1,
            "{ext}: peak in bin {peak}, 1 kHz is {bin}"
        );
    }
}

#[test]
fn noise_plays_a_generated_signal_and_a_bad_music_file_is_refused_by_name() {
    let tmp = tempfile::tempdir().expect("tmp");
    let json = tmp.path().join("m.json");
    let pass = serde_json::json!({"Shader": {"renderpass": [
        {"type": "image", "name": "Image", "code": SHOW, "inputs": [{"id": 7, "src": "/media/a/song.mp3", "ctype": "music", "channel": 0}], "outputs": []}
    ]}});
    std::fs::write(&json, pass.to_string()).expect("json");
    let (j, out) = (json.to_string_lossy(), tmp.path().join("imported"));
    let (code, text) = cli::marchlab_in(
        tmp.path(),
        &["import-shadertoy", &j, "--out", &out.to_string_lossy()],
        &[],
    );
    assert_ne!(code, Some(0));
    assert!(
        text.contains("music input /media/a/song.mp3 is not available offline")
            && text.contains("--noise"),
        "{text}"
    );
    cli::marchlab_ok(
        tmp.path(),
        &[
            "import-shadertoy",
            &j,
            "--out",
            &out.to_string_lossy(),
            "--noise",
        ],
    );
    let check = cli::marchlab_ok(tmp.path(), &["check", "--project", &out.to_string_lossy()]);
    assert!(
        check.contains("plays a generated signal in place of Shadertoy's /media/a/song.mp3"),
        "{check}"
    );

    let bad = tmp.path().join("bad");
    project(&bad, "picture.png");
    std::fs::write(bad.join("picture.png"), b"\x89PNG\r\n\x1a\n").expect("write");
    cli::project_refused(
        tmp.path(),
        &bad,
        "picture.png: error: cannot read the music",
    );
    let gone = tmp.path().join("gone");
    project(&gone, "gone.wav");
    cli::project_refused(tmp.path(), &gone, "music gone.wav: No such file");
}

/// A 16-bit mono WAV header with `channels`, `rate` and `bits` as given, and 0.1 s of data.
fn wav_with_header(file: &Path, channels: u16, rate: u32, bits: u16) {
    let data = vec![0u8; 8820];
    let mut b = Vec::new();
    b.extend_from_slice(b"RIFF");
    b.extend_from_slice(&(36 + data.len() as u32).to_le_bytes());
    b.extend_from_slice(b"WAVEfmt ");
    b.extend_from_slice(&16u32.to_le_bytes());
    b.extend_from_slice(&1u16.to_le_bytes());
    b.extend_from_slice(&channels.to_le_bytes());
    b.extend_from_slice(&rate.to_le_bytes());
    b.extend_from_slice(&(rate * 2).to_le_bytes());
    b.extend_from_slice(&2u16.to_le_bytes());
    b.extend_from_slice(&bits.to_le_bytes());
    b.extend_from_slice(b"data");
    b.extend_from_slice(&(data.len() as u32).to_le_bytes());
    b.extend_from_slice(&data);
    std::fs::write(file, b).expect("write");
}

#[test]
fn a_wav_whose_header_has_a_zero_field_is_refused_by_name_in_render_and_check() {
    let tmp = tempfile::tempdir().expect("tmp");
    for (name, channels, rate, bits, want) in [
        ("rate0", 1, 0, 16, "its sample rate is 0"),
        ("channels0", 0, 44100, 16, "its channel count is 0"),
        ("bits0", 1, 44100, 0, "its bits per sample is 0"),
    ] {
        let dir = tmp.path().join(name);
        project(&dir, &format!("{name}.wav"));
        wav_with_header(&dir.join(format!("{name}.wav")), channels, rate, bits);
        let text = cli::project_refused(tmp.path(), &dir, want);
        assert!(text.contains(&format!("{name}.wav")), "{text}");
        let (code, check) = cli::marchlab_in(
            tmp.path(),
            &["check", "--project", &dir.to_string_lossy()],
            &[],
        );
        assert_ne!(code, Some(0), "{check}");
        assert!(check.contains(want), "{check}");
    }
}
