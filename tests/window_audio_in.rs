//! Sound in, through ALSA's userspace file plugin (its `infile` is what the "microphone"
//! hears; `ALSA_CONFIG_PATH` points ALSA at it): a 1 kHz tone peaks in its bin, low noise
//! raises `@audio(band, 40, 120)` and not a 2–4 kHz band, silence is silence, and a device
//! that is not there is one log line while the window runs on.

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use std::path::Path;

use app::App;
use marchlab::app::client::field;

const RATE: f64 = 44_100.0;

/// Red: the low band, green: 2–4 kHz, blue: the level (no smoothing).
const SCENE: &str = "uniform float uLow; // @audio(band, 40, 120, attack=0, release=0)
uniform float uHigh; // @audio(band, 2000, 4000, attack=0, release=0)
uniform float uLevel; // @audio(level, attack=0, release=0)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    fragColor = vec4(uLow, uHigh, uLevel, 1.0);
}
";

/// `seconds` of `f(t)` as the raw 16-bit stereo the device is opened with.
fn raw(path: &Path, seconds: f64, f: impl Fn(f64) -> f64) {
    let n = (seconds * RATE) as usize;
    let mut bytes = Vec::with_capacity(n * 4);
    for i in 0..n {
        let v = (f(i as f64 / RATE).clamp(-1.0, 1.0) * 32767.0) as i16;
        bytes.extend(v.to_le_bytes());
        bytes.extend(v.to_le_bytes());
    }
    std::fs::write(path, bytes).expect("raw");
}

fn alsa_conf(dir: &Path, infile: &Path) -> std::path::PathBuf {
    let conf = dir.join("asound.conf");
    std::fs::write(
        &conf,
        format!(
            "pcm.!default {{\n    type file\n    slave {{ pcm {{ type null }} }}\n    file \"/dev/null\"\n    infile \"{}\"\n    format \"raw\"\n}}\n",
            infile.display()
        ),
    )
    .expect("conf");
    conf
}

struct Heard {
    answer: String,
    pixel: [u8; 4],
    log: String,
}

/// Run the scene with `infile` as the microphone (or `device` named), after 1 s of it.
fn hear(display: &str, dir: &Path, infile: &Path, device: Option<&str>) -> Heard {
    let scene = dir.join("scene.glsl");
    std::fs::write(&scene, SCENE).expect("scene");
    let conf = alsa_conf(dir, infile);
    let log = dir.join("log.txt");
    let scene_arg = scene.to_string_lossy().into_owned();
    let mut args = vec!["run", "--shader", &scene_arg, "--size", "32x24"];
    if let Some(d) = device {
        args.extend(["--audio-in", d]);
    }
    let mut app = App::spawn_logged(
        display,
        &args,
        &[("ALSA_CONFIG_PATH", &conf.to_string_lossy())],
        Some(&log),
    );
    let answer = if device.is_some() {
        // No device: nothing is captured; the window still answers and draws.
        app.cmd("wait-frames 3");
        app.cmd("audio-in")
    } else {
        app.cmd("wait-audio 1 30")
    };
    let px = app.screenshot(&dir.join("shot.png"));
    assert_eq!(app.cmd("quit"), "ok");
    assert_eq!(app.client.child().wait().expect("wait").code(), Some(0));
    Heard {
        answer,
        pixel: [px[0], px[1], px[2], px[3]],
        log: std::fs::read_to_string(&log).unwrap_or_default(),
    }
}

fn num(answer: &str, key: &str) -> f64 {
    field(answer, key)
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no {key}= in {answer}"))
}

#[test]
fn the_sound_in_is_analysed_as_it_is_heard() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path();

    // A 1 kHz tone, amplitude 0.5: its bin (23 of 512 at 44.1 kHz) is the peak, its RMS
    // 0.354 the level; neither band holds it.
    let tone = dir.join("tone.raw");
    raw(&tone, 20.0, |t| {
        0.5 * (std::f64::consts::TAU * 1000.0 * t).sin()
    });
    let h = hear(&x.display, dir, &tone, None);
    let bin = num(&h.answer, "peak_hz") * 1024.0 / RATE;
    assert!((bin - 1000.0 * 1024.0 / RATE).abs() <= 1.0, "{}", h.answer);
    assert!(
        (num(&h.answer, "level") - 0.3536).abs() < 0.01,
        "{}",
        h.answer
    );
    assert!(
        num(&h.answer, "uLow") < 0.01 && num(&h.answer, "uHigh") < 0.01,
        "{}",
        h.answer
    );
    assert!(
        (f64::from(h.pixel[2]) - 0.3536 * 255.0).abs() <= 3.0,
        "{:?}",
        h.pixel
    );
    assert!(
        h.log.contains("audio-in: capturing from ALSA default"),
        "{}",
        h.log
    );

    // Low noise: many random sines between 45 and 115 Hz. The low band rises, 2–4 kHz not.
    let mut seed: u64 = 0x1234_5678_9ABC_DEF1;
    let mut rnd = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let parts: Vec<(f64, f64)> = (0..40)
        .map(|_| (45.0 + 70.0 * rnd(), std::f64::consts::TAU * rnd()))
        .collect();
    let noise = dir.join("noise.raw");
    raw(&noise, 20.0, |t| {
        parts
            .iter()
            .map(|(hz, ph)| (std::f64::consts::TAU * hz * t + ph).sin())
            .sum::<f64>()
            * 0.04
    });
    let h = hear(&x.display, dir, &noise, None);
    let (low, high) = (num(&h.answer, "uLow"), num(&h.answer, "uHigh"));
    assert!(low > 0.05 && high < low / 100.0, "{}", h.answer);
    assert!(h.pixel[0] > 12 && h.pixel[1] == 0, "{:?}", h.pixel);

    // Silence is silence.
    let quiet = dir.join("quiet.raw");
    raw(&quiet, 20.0, |_| 0.0);
    let h = hear(&x.display, dir, &quiet, None);
    assert_eq!(num(&h.answer, "level"), 0.0, "{}", h.answer);
    assert_eq!(&h.pixel[..3], &[0, 0, 0]);

    // A device that is not there: one log line, silence, the window runs on.
    let h = hear(&x.display, dir, &tone, Some("nosuch"));
    assert!(h.answer.contains("open=false"), "{}", h.answer);
    assert_eq!(&h.pixel[..3], &[0, 0, 0]);
    let said: Vec<&str> = h
        .log
        .lines()
        .filter(|l| l.starts_with("audio-in:"))
        .collect();
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(
        said[0].contains("nosuch") && said[0].contains("reads silence"),
        "{}",
        said[0]
    );
}

/// A Shadertoy project's `mic` channel reads the sound in in Shadertoy's 512x2 layout: a
/// window 512 pixels wide drawing the spectrum row shows the 1 kHz tone's bin brightest.
#[test]
fn a_mic_channel_shows_the_tone_in_its_bin() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path();
    let project = dir.join("toy");
    std::fs::create_dir_all(&project).expect("mkdir");
    std::fs::write(
        project.join("image.glsl"),
        "void mainImage(out vec4 o, in vec2 f) {\n    o = vec4(texture(iChannel0, vec2(f.x / iResolution.x, 0.25)).r, 0.0, 0.0, 1.0);\n}\n",
    )
    .expect("image");
    std::fs::write(
        project.join("shadertoy.toml"),
        "[image]\niChannel0 = { mic = true }\n",
    )
    .expect("toml");
    let tone = dir.join("tone.raw");
    raw(&tone, 20.0, |t| {
        0.5 * (std::f64::consts::TAU * 1000.0 * t).sin()
    });
    let conf = alsa_conf(dir, &tone);
    let p = project.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--project", &p, "--size", "512x4"],
        &[("ALSA_CONFIG_PATH", &conf.to_string_lossy())],
    );
    let a = app.cmd("wait-audio 1 30");
    assert!(a.contains("open=true"), "{a}");
    let px = app.screenshot(&dir.join("mic.png"));
    let red: Vec<u8> = px.chunks_exact(4).take(512).map(|p| p[0]).collect();
    let peak = (0..512).max_by_key(|i| red[*i]).expect("a row");
    // 1 kHz at 44.1 kHz with 1024 samples is bin 23.2; sampling at pixel centres, linear.
    assert!(
        (22..=24).contains(&peak),
        "peak at column {peak}: {:?}",
        &red[..40]
    );
    assert!(
        red[peak] > 200 && red[200] < red[peak] / 2,
        "{:?}",
        &red[..40]
    );
    assert_eq!(app.cmd("quit"), "ok");
}

/// ISF's sound inputs read the sound in: an `audioFFT` input's brightest column is the
/// tone's, an `audio` input holds its waveform around the middle grey.
#[test]
fn isf_sound_inputs_show_the_tone() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path();
    let shader = dir.join("sound.fs");
    std::fs::write(
        &shader,
        "/*{ \"ISFVSN\": \"2\", \"INPUTS\": [ { \"NAME\": \"fft\", \"TYPE\": \"audioFFT\", \"MAX\": 64 }, { \"NAME\": \"wave\", \"TYPE\": \"audio\", \"MAX\": 64 } ] }*/\nvoid main() {\n    vec2 at = vec2(isf_FragNormCoord.x, 0.5);\n    gl_FragColor = vec4(IMG_NORM_PIXEL(fft, at).r, IMG_NORM_PIXEL(wave, at).g, 0.0, 1.0);\n}\n",
    )
    .expect("shader");
    let tone = dir.join("tone.raw");
    raw(&tone, 20.0, |t| {
        0.5 * (std::f64::consts::TAU * 1000.0 * t).sin()
    });
    let conf = alsa_conf(dir, &tone);
    let s = shader.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        // Full resolution: each pixel reads its own texel (a moving scene is drawn smaller).
        &["run", "--shader", &s, "--size", "64x4", "--budget-ms", "0"],
        &[("ALSA_CONFIG_PATH", &conf.to_string_lossy())],
    );
    let a = app.cmd("wait-audio 1 30");
    assert!(a.contains("open=true"), "{a}");
    let px = app.screenshot(&dir.join("isf.png"));
    let row: Vec<&[u8]> = px.chunks_exact(4).take(64).collect();
    let red: Vec<u8> = row.iter().map(|p| p[0]).collect();
    // 64 columns across 0..22 050 Hz average the 512 bins 8 to a column: column 2 (bins
    // 16–23, 689–1 033 Hz) holds the tone's bin 23.
    let peak = (0..64).max_by_key(|i| red[*i]).expect("a row");
    assert_eq!(peak, 2, "{red:?}");
    assert!(red[2] > red[40].saturating_add(100), "{red:?}");
    // The waveform: 64 samples (1.45 periods) of a 1 kHz tone at 0.5 reach both peaks, 0.25
    // and 0.75 (64 and 191). A frame refined from earlier frames' samples (the sound moves
    // every frame; it must not count as a still image) would average them flatter.
    let (lo, hi) = row
        .iter()
        .fold((255, 0), |(lo, hi), p| (lo.min(p[1]), hi.max(p[1])));
    assert!(lo <= 72 && hi >= 183, "green {lo}..{hi}");
    assert_eq!(app.cmd("quit"), "ok");
}
