//! A sound-in source that goes away while the window plays, read two ways: through ALSA's
//! JACK plugin (the JACK server is stopped) and from JACK directly (`--audio-in jack:PORT`;
//! the program playing into the port quits). Each is one log line, the `@audio` uniforms read
//! silence, the window runs on, and the sound comes back when the source does. Read from
//! JACK directly, the tone is heard at the server's rate.

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use app::App;
use marchlab::app::client::field;
use marchlab_stage::jack::{Client, DummyServer};

const SCENE: &str = "uniform float uLevel; // @audio(level, attack=0, release=0)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    fragColor = vec4(uLevel, 0.0, 0.0, 1.0);
}
";

/// libjack does not take two servers in one process at once: the tests take turns.
static ONE_SERVER: Mutex<()> = Mutex::new(());

/// ALSA's JACK plugin reading `room:audio_out`, through `plug` for the format.
fn alsa_conf(dir: &Path) -> PathBuf {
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

fn num(answer: &str, name: &str) -> f64 {
    field(answer, name)
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no {name}= in {answer}"))
}

/// A JACK server with the room's tone on it, and the window hearing it as `audio_in`.
struct Stage {
    // Dropped in this order: the window, the tone's client, then its server.
    app: App,
    tone: Option<Client>,
    jack: DummyServer,
    log: PathBuf,
    tmp: tempfile::TempDir,
    _x: xvfb::Xvfb,
}

impl Stage {
    fn start(server: &str, audio_in: &str) -> Self {
        let jack =
            DummyServer::start(server).unwrap_or_else(|e| panic!("{e} (.ci/run installs jackd2)"));
        let tone = Some(room(&jack));
        let x = xvfb::Xvfb::start();
        let tmp = tempfile::tempdir().expect("tmp");
        let scene = tmp.path().join("scene.glsl");
        std::fs::write(&scene, SCENE).expect("scene");
        let conf = alsa_conf(tmp.path()).to_string_lossy().into_owned();
        let log = tmp.path().join("log.txt");
        let scene = scene.to_string_lossy().into_owned();
        let args = [
            "run",
            "--shader",
            &scene,
            "--size",
            "32x24",
            "--audio-in",
            audio_in,
        ];
        let env = [
            ("ALSA_CONFIG_PATH", conf.as_str()),
            ("JACK_DEFAULT_SERVER", &jack.name),
        ];
        let app = App::spawn_logged(&x.display, &args, &env, Some(&log));
        Self {
            app,
            tone,
            jack,
            log,
            tmp,
            _x: x,
        }
    }

    fn log(&self) -> String {
        std::fs::read_to_string(&self.log).expect("log")
    }

    /// The red of the window's picture: the level as the scene drew it.
    fn red(&mut self) -> u8 {
        let shot = self.tmp.path().join("shot.png");
        self.app.screenshot(&shot)[0]
    }

    /// The sound is heard: the tone's level, and the window drawing it.
    fn heard(&mut self) -> String {
        let a = self.app.cmd("wait-audio 0.5 30");
        assert!((num(&a, "level") - 0.354).abs() < 0.03, "{a}");
        a
    }

    /// After the source went: silence, drawn, and the window running on.
    fn silent(&mut self) {
        let a = self.app.ask_until("audio-in", "closed and silent", |a| {
            a.contains("open=false") && num(a, "level") == 0.0
        });
        assert_eq!(num(&a, "level"), 0.0, "{a}");
        assert_eq!(self.red(), 0);
    }

    /// The source is back: heard again.
    fn back(&mut self) {
        let a = self.app.ask_until("audio-in", "back", |a| {
            a.contains("open=true") && num(a, "level") > 0.3
        });
        assert!((num(&a, "level") - 0.354).abs() < 0.03, "{a}");
        assert_eq!(self.app.cmd("quit"), "ok");
    }
}

#[test]
fn an_alsa_device_that_goes_away_is_a_log_line_silence_and_comes_back() {
    let _turn = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let mut s = Stage::start("marchlab-test-gone", "roommic");
    s.heard();

    // The server goes: the device with it.
    s.tone = None;
    s.jack.stop();
    s.silent();
    assert!(
        s.log().contains("audio-in: ALSA roommic went away"),
        "{}",
        s.log()
    );

    // And the sound comes back with the device.
    s.jack = DummyServer::start(&s.jack.name).expect("jackd again");
    s.tone = Some(room(&s.jack));
    s.back();
}

#[test]
fn a_jack_port_is_heard_at_the_servers_rate_and_followed_when_it_goes_and_returns() {
    let _turn = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let mut s = Stage::start("marchlab-test-jack-in", "jack:room:audio_out");
    let a = s.heard();
    // 48 kHz in 1024-sample windows: 47 Hz a bin; read as 44.1 kHz it would be 904 Hz.
    assert!((num(&a, "peak_hz") - 1000.0).abs() < 47.0, "{a}");
    assert!(a.contains("device=jack:room:audio_out open=true"), "{a}");
    let red = s.red();
    assert!((f64::from(red) - 0.354 * 255.0).abs() <= 8.0, "red {red}");

    // The program playing into the port quits: one line, and silence.
    s.tone = None;
    s.silent();
    let log = s.log();
    assert!(
        log.contains("audio-in: listening to JACK room:audio_out"),
        "{log}"
    );
    assert!(
        log.contains("audio-in: JACK room:audio_out went away"),
        "{log}"
    );

    // And it is heard again when it returns.
    s.tone = Some(room(&s.jack));
    s.back();
}
