//! A sound-in device that goes away while the window plays (ALSA's JACK plugin reading a
//! JACK client's tone; the JACK server is stopped): one log line, the `@audio` uniforms read
//! silence, the window runs on, and the sound comes back when the device does.

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use std::path::Path;
use std::time::{Duration, Instant};

use app::App;
use marchlab::app::client::field;
use marchlab_stage::jack::{Client, DummyServer};

const SCENE: &str = "uniform float uLevel; // @audio(level, attack=0, release=0)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    fragColor = vec4(uLevel, 0.0, 0.0, 1.0);
}
";

/// ALSA's JACK plugin reading `room:audio_out`, through `plug` for the format.
fn alsa_conf(dir: &Path) -> std::path::PathBuf {
    let conf = dir.join("asound.conf");
    std::fs::write(
        &conf,
        "pcm.jackin {\n    type jack\n    capture_ports { 0 room:audio_out 1 room:audio_out }\n}\npcm.roommic {\n    type plug\n    slave.pcm \"jackin\"\n}\n",
    )
    .expect("conf");
    conf
}

/// A 1 kHz tone at 0.5 (RMS 0.354) on the server, as the room's microphone.
fn room(jack: &DummyServer) -> Client {
    let room = Client::audio_output("room", Some(&jack.name)).expect("room");
    room.tone(Some((1000.0, 0.5)));
    room
}

/// `audio-in` until `done` accepts its answer (the capture looks again each second).
fn until(app: &mut App, what: &str, done: impl Fn(&str) -> bool) -> String {
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let a = app.cmd("audio-in");
        if done(&a) {
            return a;
        }
        assert!(Instant::now() < deadline, "never {what}: {a}");
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn level(answer: &str) -> f64 {
    field(answer, "level")
        .and_then(|l| l.parse().ok())
        .expect("level=")
}

#[test]
fn a_device_that_goes_away_is_a_log_line_silence_and_comes_back() {
    let mut jack = DummyServer::start("marchlab-test-gone")
        .unwrap_or_else(|e| panic!("{e} (.ci/run installs jackd2)"));
    let tone = room(&jack);
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let scene = tmp.path().join("scene.glsl");
    std::fs::write(&scene, SCENE).expect("scene");
    let conf = alsa_conf(tmp.path());
    let log = tmp.path().join("log.txt");
    let scene_arg = scene.to_string_lossy().into_owned();
    let mut app = App::spawn_logged(
        &x.display,
        &[
            "run",
            "--shader",
            &scene_arg,
            "--size",
            "32x24",
            "--audio-in",
            "roommic",
        ],
        &[
            ("ALSA_CONFIG_PATH", &conf.to_string_lossy()),
            ("JACK_DEFAULT_SERVER", &jack.name),
        ],
        Some(&log),
    );
    let a = app.cmd("wait-audio 0.5 30");
    assert!((level(&a) - 0.354).abs() < 0.03, "{a}");

    // The server goes: the device with it.
    drop(tone);
    jack.stop();
    let a = until(&mut app, "closed", |a| a.contains("open=false"));
    assert_eq!(level(&a), 0.0, "{a}");
    let text = std::fs::read_to_string(&log).expect("log");
    assert!(text.contains("audio-in: ALSA roommic went away"), "{text}");
    // The window runs on, showing the silence.
    let shot = tmp.path().join("silent.png");
    assert_eq!(app.screenshot(&shot)[0], 0);

    // And the sound comes back with the device.
    let jack = DummyServer::start(&jack.name).expect("jackd again");
    let _tone = room(&jack);
    let a = until(&mut app, "back", |a| {
        a.contains("open=true") && level(a) > 0.3
    });
    assert!((level(&a) - 0.354).abs() < 0.03, "{a}");
    assert_eq!(app.cmd("quit"), "ok");
}
