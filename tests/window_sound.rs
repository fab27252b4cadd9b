//! The window plays a project's sound pass on the audio device — ALSA's default PCM, here a
//! file plugin the test points ALSA at, so what reaches the device can be read back: the
//! pass's own samples, in order, the same as `render --sound` writes them; a seek moves the
//! sound with `iTime`. With no device the window says so once and runs on; a broken sound
//! pass is shown with its file and line while the image keeps running.

mod common;

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

use app::App;
use marchlab::app::client::field;

const RATE: usize = 44_100;

/// A chirp on the left and a tone on the right: no stretch of it repeats, so a run of
/// samples says where in the sound it lies.
const SOUND: &str = "vec2 mainSound(int samp, float time) {
    return vec2(0.5 * sin(6.2831853 * (220.0 + 40.0 * time) * time),
                0.25 * sin(6.2831853 * 330.0 * time));
}
";

fn project(dir: &Path) {
    std::fs::create_dir_all(dir).expect("mkdir");
    std::fs::write(
        dir.join("image.glsl"),
        "void mainImage(out vec4 o, in vec2 f) { o = vec4(f / iResolution.xy, 0.5 + 0.5 * sin(iTime), 1.0); }\n",
    )
    .expect("write");
    save(&dir.join("sound.glsl"), SOUND);
}

/// An ALSA configuration whose default PCM writes what it plays into `raw`.
fn file_plugin_conf(dir: &Path, raw: &Path) -> std::path::PathBuf {
    let conf = dir.join("asound.conf");
    std::fs::write(
        &conf,
        format!(
            "pcm.!default {{\n    type file\n    slave {{ pcm {{ type null }} }}\n    file \"{}\"\n    format \"raw\"\n}}\n",
            raw.display()
        ),
    )
    .expect("conf");
    conf
}

/// Save as editors do: a new file renamed over the old (one watcher event).
fn save(file: &Path, text: &str) {
    let tmp = file.with_extension("tmp~");
    std::fs::write(&tmp, text).expect("write");
    std::fs::rename(&tmp, file).expect("rename");
}

fn spawn(display: &str, dir: &Path, alsa_conf: &Path, log: Option<&Path>) -> App {
    let d = dir.to_string_lossy();
    let conf = alsa_conf.to_string_lossy();
    App::spawn_logged(
        display,
        &["run", "--project", &d, "--size", "160x120"],
        &[("ALSA_CONFIG_PATH", &conf)],
        log,
    )
}

fn written(answer: &str) -> f64 {
    field(answer, "written")
        .and_then(|w| w.parse().ok())
        .unwrap_or_else(|| panic!("no written= in `{answer}`"))
}

/// Stereo frames of 16-bit samples.
fn frames(bytes: &[u8]) -> Vec<[i16; 2]> {
    bytes
        .chunks_exact(4)
        .map(|b| {
            [
                i16::from_le_bytes([b[0], b[1]]),
                i16::from_le_bytes([b[2], b[3]]),
            ]
        })
        .collect()
}

/// `played` cut into runs of consecutive frames of `sound`: (where in `sound` each starts,
/// its length). Frames that are no run of at least 64 of `sound`'s are an error.
fn runs(played: &[[i16; 2]], sound: &[[i16; 2]]) -> Vec<(usize, usize)> {
    const KEY: usize = 64;
    let mut out = Vec::new();
    let mut i = 0;
    while i < played.len() {
        let key = &played[i..(i + KEY).min(played.len())];
        let start = sound
            .windows(key.len())
            .position(|w| w == key)
            .unwrap_or_else(|| {
                panic!(
                    "frames from {i} (of {}) are no part of the sound",
                    played.len()
                )
            });
        let len = played[i..]
            .iter()
            .zip(&sound[start..])
            .take_while(|(a, b)| a == b)
            .count();
        out.push((start, len));
        i += len;
    }
    out
}

#[test]
fn the_window_plays_the_sound_pass_sample_for_sample_and_a_seek_moves_it() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("song");
    project(&dir);
    let raw = tmp.path().join("played.raw");
    let conf = file_plugin_conf(tmp.path(), &raw);
    // The reference: the same pass through `render --sound`.
    let wav = tmp.path().join("sound.wav");
    cli::marchlab_ok(
        tmp.path(),
        &[
            "render",
            "--project",
            &dir.to_string_lossy(),
            "--sound",
            &wav.to_string_lossy(),
            "--seconds",
            "12",
        ],
    );
    let sound: Vec<[i16; 2]> = {
        let r = hound::WavReader::open(&wav).expect("wav");
        let s: Vec<i16> = r.into_samples().map(|s| s.expect("sample")).collect();
        s.chunks_exact(2).map(|c| [c[0], c[1]]).collect()
    };

    let x = xvfb::Xvfb::start();
    let mut app = spawn(&x.display, &dir, &conf, None);
    let state = app.cmd("sound");
    assert!(
        state.starts_with("ok sound=playing device=default"),
        "ALSA (libasound2, which .ci/run's ffmpeg brings) plays into the file plugin: {state}"
    );
    let first = app.cmd("wait-sound 0.5 60");
    assert!(first.starts_with("ok sound written="), "{first}");
    assert_eq!(app.cmd("pause"), "ok");
    let paused = written(&app.cmd("sound"));
    assert_eq!(app.cmd("time 10"), "ok");
    assert_eq!(app.cmd("play"), "ok");
    let more = app.cmd(&format!("wait-sound {:.2} 60", paused + 0.5));
    assert!(more.starts_with("ok sound written="), "{more}");
    assert_eq!(app.cmd("quit"), "ok");
    let status = app.client.child().wait().expect("wait");
    assert_eq!(status.code(), Some(0));

    // The device closed as the window did, so the file holds all it was given.
    let played = frames(&std::fs::read(&raw).expect("the file plugin's output"));
    let runs = runs(&played, &sound);
    eprintln!(
        "played {} frames in runs (start, length): {runs:?}",
        played.len()
    );
    let (start, len) = runs[0];
    assert!(
        start < 5 * RATE,
        "playback starts near the window's first iTime: {runs:?}"
    );
    assert!(
        len >= RATE * 2 / 5,
        "then plays on, sample after sample: {runs:?}"
    );
    assert!(
        runs.iter()
            .any(|&(s, l)| (10 * RATE..11 * RATE).contains(&s) && l >= RATE * 2 / 5),
        "after the seek to 10 s it plays from there: {runs:?}"
    );
}

#[test]
fn without_a_device_the_window_says_so_once_and_a_broken_sound_pass_shows_its_line() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("song");
    project(&dir);
    // An ALSA configuration with no default PCM: no device, wherever the test runs.
    let conf = tmp.path().join("asound.conf");
    std::fs::write(&conf, "").expect("conf");
    let log = tmp.path().join("log.txt");
    let x = xvfb::Xvfb::start();
    let mut app = spawn(&x.display, &dir, &conf, Some(&log));
    let state = app.cmd("sound");
    assert!(
        state.starts_with("ok sound=silent (no audio device: cannot open ALSA default"),
        "{state}"
    );
    let wait = app.cmd("wait-sound 0.1 5");
    assert!(
        wait.starts_with("error: no sound is playing (sound=silent"),
        "{wait}"
    );
    // The image runs on.
    let shot = tmp.path().join("shot.png");
    let px = app.screenshot(&shot);
    assert!(px.chunks_exact(4).any(|p| p[0] > 100), "the image is drawn");

    save(
        &dir.join("sound.glsl"),
        "vec2 mainSound(int samp, float time) {\n    return vec2(sin(time)) +;\n}\n",
    );
    app.wait_build(30, |a| a.starts_with("ok"));
    let broken = app.cmd("sound");
    assert!(
        broken.starts_with("ok sound=broken | ") && broken.contains("sound.glsl:2:"),
        "{broken}"
    );
    let diagnostics = app.cmd("diagnostics");
    assert!(diagnostics.contains("sound.glsl:2:"), "{diagnostics}");
    let px = app.screenshot(&shot);
    assert!(px.chunks_exact(4).any(|p| p[0] > 100), "the image runs on");
    save(&dir.join("sound.glsl"), SOUND);
    app.wait_build(30, |a| a.starts_with("ok"));
    let fixed = app.cmd("sound");
    assert!(fixed.starts_with("ok sound=silent"), "{fixed}");
    assert_eq!(app.cmd("quit"), "ok");
    let status = app.client.child().wait().expect("wait");
    assert_eq!(status.code(), Some(0));
    let text = std::fs::read_to_string(&log).expect("log");
    assert_eq!(
        text.matches("sound: no audio device").count(),
        1,
        "said once:\n{text}"
    );
    assert!(text.contains("sound.glsl is not played"), "{text}");
}

/// Each frame's sample index, in the two channels: left `samp % 65535 - 32767`, right
/// `samp / 65535`, each exact in 16 bits.
const COUNTER: &str = "vec2 mainSound(int samp, float time) {
    int lo = samp % 65535;
    int hi = samp / 65535;
    return vec2(float(lo - 32767) / 32767.0, float(hi) / 32767.0);
}
";

fn index_of(frame: [i16; 2]) -> i64 {
    i64::from(frame[1]) * 65535 + i64::from(frame[0]) + 32767
}

#[test]
fn thirty_seconds_play_without_a_dropped_or_repeated_sample_and_a_late_seek_plays_at_once() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("counter");
    project(&dir);
    save(&dir.join("sound.glsl"), COUNTER);
    let raw = tmp.path().join("played.raw");
    let conf = file_plugin_conf(tmp.path(), &raw);
    let x = xvfb::Xvfb::start();
    let mut app = spawn(&x.display, &dir, &conf, None);
    let long = app.cmd("wait-sound 30 90");
    assert!(long.starts_with("ok sound written="), "{long}");
    let before = written(&app.cmd("sound"));
    // Near Shadertoy's end: the block that holds 170 s is drawn first, so sound goes on
    // within a frame or two, not after every block before it.
    assert_eq!(app.cmd("time 170"), "ok");
    let soon = app.cmd(&format!("wait-sound {:.2} 10", before + 1.0));
    assert!(soon.starts_with("ok sound written="), "{soon}");
    // Only the blocks around 0–36 s and 170 s are drawn, not every block up to 170 s.
    let state = app.cmd("sound");
    let drawn: f64 = field(&state, "rendered")
        .and_then(|r| r.parse().ok())
        .unwrap_or_else(|| panic!("{state}"));
    assert!(drawn < 60.0, "blocks drawn after the seek: {state}");
    // Past Shadertoy's 180 s there is no more sound, and the answer says so.
    assert_eq!(app.cmd("pause"), "ok");
    let at_end = written(&app.cmd("sound"));
    assert_eq!(app.cmd("time 181"), "ok");
    assert_eq!(app.cmd("play"), "ok");
    let ended = app.cmd(&format!("wait-sound {:.2} 1", at_end + 5.0));
    assert!(
        ended.starts_with("error: timeout") && ended.contains("the sound ended at 180 s"),
        "{ended}"
    );
    assert_eq!(app.cmd("quit"), "ok");
    assert_eq!(app.client.child().wait().expect("wait").code(), Some(0));

    let played: Vec<i64> = frames(&std::fs::read(&raw).expect("played"))
        .into_iter()
        .map(index_of)
        .collect();
    let jumps: Vec<(usize, i64, i64)> = played
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[1] != w[0] + 1)
        .map(|(i, w)| (i, w[0], w[1]))
        .collect();
    eprintln!(
        "{} frames played; jumps (at, from, to): {jumps:?}",
        played.len()
    );
    let seek = 170 * RATE as i64;
    let before_seek: Vec<_> = jumps.iter().filter(|j| j.2 < seek).collect();
    assert!(
        before_seek.is_empty(),
        "30 s of sound with no sample dropped or repeated: {before_seek:?}"
    );
    let after = jumps.iter().find(|j| j.2 >= seek).expect("the seek");
    assert!(
        after.2 < seek + RATE as i64 / 2,
        "after `time 170` it plays from 170 s: {after:?}"
    );
    assert!(
        played.len() - after.0 >= RATE / 2,
        "and on from there: {} frames",
        played.len() - after.0
    );
}
