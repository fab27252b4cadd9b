//! MIDI through a real MIDI system in userspace (JACK's dummy backend, no hardware) drives
//! the window: a bound knob moves its slider through its range on the next frame, a key
//! presses a checkbox, learn binds a knob, the binding survives a save and a reload of the
//! preset, program changes switch presets, and MIDI clock at 120 BPM gives the tempo and
//! the beat within 1 % after 4 s. The panel's MIDI button, clicked through the X server,
//! arms learning as the console's `midi learn` does.

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

#[path = "common/wm.rs"]
mod wm;

use std::path::Path;
use std::time::{Duration, Instant};

use app::App;
use marchlab::app::client::field;
use marchlab_stage::jack::Client;
use marchlab_stage::jack::DummyServer;

/// Red from `uBlend`, green from `uGlow` (range 0..2, so the knob's middle is 1), blue
/// while `uFlash` is held.
const TOY: &str = "uniform float uBlend = 0.0; // @slider(0, 1)
uniform float uGlow = 0.0; // @slider(0, 2)
uniform bool uFlash = false;
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    fragColor = vec4(uBlend, uGlow * 0.5, uFlash ? 1.0 : 0.0, 1.0);
}
";

fn scene(dir: &Path) {
    std::fs::write(dir.join("toy.glsl"), TOY).expect("toy");
    std::fs::write(
        dir.join("white.glsl"),
        "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n",
    )
    .expect("white");
    std::fs::write(
        dir.join("a_toy.toml"),
        "title = \"midi\"\nscene = \"toy.glsl\"\n[midi]\nuBlend = \"cc 1\"\nuFlash = \"note 60\"\n",
    )
    .expect("preset");
    std::fs::write(
        dir.join("b_white.toml"),
        "title = \"white\"\nscene = \"white.glsl\"\n",
    )
    .expect("preset");
}

struct Knobs {
    out: Client,
}

fn handled(answer: &str) -> u64 {
    field(answer, "handled")
        .and_then(|h| h.parse().ok())
        .expect("handled=")
}

impl Knobs {
    /// Send one message and answer the window's `wait-midi` once it is handled and shown.
    /// JACK without realtime scheduling drops a cycle a starved client was late for (a
    /// loaded machine: bench-latency lost about 1 message in 270 at 64-frame cycles), so a message
    /// that does not arrive is sent again, at most four times.
    fn deliver(&mut self, app: &mut App, bytes: &[u8]) -> String {
        let mut last = String::new();
        for _ in 0..4 {
            let before = handled(&app.cmd("midi"));
            self.out.send(bytes);
            last = app.cmd(&format!("wait-midi {} 5", before + 1));
            if last.starts_with("ok") {
                return last;
            }
        }
        panic!("{bytes:02x?} never arrived: {last}");
    }
}

fn pixel(app: &mut App, dir: &Path, name: &str) -> [u8; 3] {
    let px = app.screenshot(&dir.join(name));
    [px[0], px[1], px[2]]
}

/// One JACK server at a time in this process: with two dummy servers running at once the
/// window of one test could not reach its own (`status 0x21`, seen when these ran in
/// parallel).
static ONE_SERVER: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn one_server() -> std::sync::MutexGuard<'static, ()> {
    ONE_SERVER.lock().unwrap_or_else(|p| p.into_inner())
}

fn near(got: u8, want: f64) -> bool {
    (f64::from(got) - want * 255.0).abs() <= 1.5
}

/// The window's answer once its input has connected our source (it looks 4 times a second).
fn connected(app: &mut App) -> String {
    let until = Instant::now() + Duration::from_secs(20);
    loop {
        let a = app.cmd("midi");
        if field(&a, "connected").is_some_and(|c| c.contains("knobs:midi_out")) {
            return a;
        }
        assert!(Instant::now() < until, "never connected: {a}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn midi_moves_controls_learns_switches_presets_and_drives_the_tempo() {
    let _one = one_server();
    let jack = DummyServer::start("marchlab-test-window")
        .unwrap_or_else(|e| panic!("{e} (.ci/run installs jackd2)"));
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    scene(tmp.path());
    let dir = tmp.path().to_string_lossy().into_owned();
    let preset = tmp.path().join("a_toy.toml");
    let preset_arg = preset.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &[
            "--shaders",
            &dir,
            "run",
            "--preset",
            &preset_arg,
            "--size",
            "64x48",
            "--midi",
            "knobs",
        ],
        &[("JACK_DEFAULT_SERVER", jack.name.as_str())],
    );
    let mut knobs = Knobs {
        out: Client::output("knobs", Some(&jack.name)).expect("knobs"),
    };
    let first = connected(&mut app);
    assert!(
        first.contains("bindings=uBlend=cc1,uFlash=note60"),
        "{first}"
    );
    assert_eq!(app.cmd("pause"), "ok");

    // CC 1 = 64: the middle of uBlend's range, on the next frame.
    let a = knobs.deliver(&mut app, &[0xB0, 1, 64]);
    assert!(a.contains("last=cc1=64@ch1:ok"), "{a}");
    let px = pixel(&mut app, tmp.path(), "cc.png");
    assert!(near(px[0], 64.0 / 127.0), "{px:?}");

    // A key held presses uFlash; released, it lets go.
    knobs.deliver(&mut app, &[0x90, 60, 100]);
    assert!(near(pixel(&mut app, tmp.path(), "on.png")[2], 1.0));
    knobs.deliver(&mut app, &[0x80, 60, 0]);
    assert!(near(pixel(&mut app, tmp.path(), "off.png")[2], 0.0));

    // Learn: arm uGlow, move CC 7 on channel 2.
    let a = app.cmd("midi learn uGlow");
    assert!(a.contains("learn=uGlow"), "{a}");
    let a = knobs.deliver(&mut app, &[0xB1, 7, 127]);
    assert!(
        a.contains("uGlow=cc7@ch2") && a.contains("learn=none"),
        "{a}"
    );
    assert!(near(pixel(&mut app, tmp.path(), "learnt.png")[1], 1.0));
    assert!(app
        .cmd("midi learn uNope")
        .starts_with("error: unknown uniform `uNope`"));

    // Saved with the preset, atomically like every preset.
    let a = app.cmd(&format!("save-preset {preset_arg}"));
    assert!(a.starts_with("ok"), "{a}");
    let saved = std::fs::read_to_string(&preset).expect("saved");
    assert!(
        saved.contains("[midi]") && saved.contains("uGlow = \"cc 7 ch 2\""),
        "{saved}"
    );

    // Program 1 opens the second preset of the folder; program 0 the first again, read
    // from the file: the learnt binding came back from it.
    knobs.deliver(&mut app, &[0xC0, 1]);
    assert_eq!(pixel(&mut app, tmp.path(), "white.png"), [255, 255, 255]);
    knobs.deliver(&mut app, &[0xC0, 0]);
    let a = knobs.deliver(&mut app, &[0xB1, 7, 0]);
    assert!(a.contains("uGlow=cc7@ch2"), "{a}");
    assert!(near(pixel(&mut app, tmp.path(), "reloaded.png")[1], 0.0));
    // A program with no preset is refused, nothing changes.
    let a = knobs.deliver(&mut app, &[0xC0, 9]);
    assert!(a.contains("last=program:9@ch1:refused"), "{a}");

    // MIDI clock: start, then 4 s of ticks at 120 BPM (193 ticks: beat 8 on the last).
    // Scene time stands still, so the beat is what the ticks count.
    knobs.deliver(&mut app, &[0xFA]);
    let before = handled(&app.cmd("midi"));
    knobs.out.send_clock(120.0, 193);
    assert!(
        knobs.out.flush(Duration::from_secs(20)),
        "the clock was not sent"
    );
    // Ticks JACK dropped (see `deliver`) cannot be sent again: wait until they stop coming.
    let until = Instant::now() + Duration::from_secs(30);
    let (mut got, mut still) = (0, 0);
    while got < 193 && still < 10 && Instant::now() < until {
        let now = handled(&app.cmd("midi")) - before;
        still = if now == got { still + 1 } else { 0 };
        got = now;
        std::thread::sleep(Duration::from_millis(50));
    }
    assert!(got >= 192, "{got} of 193 ticks arrived");
    app.cmd(&format!("wait-midi {} 10", before + got));
    let t = app.cmd("tempo");
    let bpm: f64 = field(&t, "bpm").and_then(|b| b.parse().ok()).expect("bpm");
    let beat: f64 = field(&t, "beat")
        .and_then(|b| b.parse().ok())
        .expect("beat");
    assert_eq!(field(&t, "source"), Some("midi-clock"), "{t}");
    assert!((bpm - 120.0).abs() <= 1.2, "{t}");
    assert!((beat - 8.0).abs() <= 0.08, "{t}");
    drop(knobs);
    assert_eq!(app.cmd("quit"), "ok");
}

/// The pixel at the middle of a control the overlay drew (`ui-rect`'s answer), asked after
/// two more frames, so the layout is the one the last change made (a binding's label
/// widens its button and can move the rows after it).
fn middle_of(app: &mut App, control: &str) -> (String, String) {
    let waited = app.cmd("wait-frames 2 10");
    assert!(waited.starts_with("ok frames="), "{waited}");
    let a = app.cmd(&format!("ui-rect {control}"));
    let n = |k: &str| -> f64 {
        field(&a, k)
            .and_then(|v| v.parse().ok())
            .expect("ui-rect field")
    };
    let (x, y) = (n("x") + n("w") / 2.0, n("y") + n("h") / 2.0);
    (format!("{x:.0}"), format!("{y:.0}"))
}

/// Move the pointer onto (`x`, `y`) of `window`, let a frame see it there (as a hand
/// arrives before it presses), then click.
fn point_then_click(app: &mut App, hands: &wm::Hands, window: &str, x: &str, y: &str) {
    hands.xdotool(&["mousemove", "--window", window, x, y]);
    let waited = app.cmd("wait-frames 1 10");
    assert!(waited.starts_with("ok frames="), "{waited}");
    hands.xdotool(&["click", "1"]);
}

#[test]
fn the_panels_midi_button_clicked_arms_learning_and_the_next_knob_binds() {
    let _one = one_server();
    let jack = DummyServer::start("marchlab-test-learn")
        .unwrap_or_else(|e| panic!("{e} (.ci/run installs jackd2)"));
    // No window manager: the window is not reparented, so its pixels are the pointer's.
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    scene(tmp.path());
    let shader = tmp.path().join("toy.glsl").to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &[
            "run", "--shader", &shader, "--size", "800x500", "--midi", "knobs",
        ],
        &[("JACK_DEFAULT_SERVER", jack.name.as_str())],
    );
    let mut knobs = Knobs {
        out: Client::output("knobs", Some(&jack.name)).expect("knobs"),
    };
    connected(&mut app);
    let hands = wm::Hands::new(&x.display);
    let window = hands.window("marchlab");
    let (px, py) = middle_of(&mut app, "midi:uGlow");
    point_then_click(&mut app, &hands, &window, &px, &py);
    let mut a = String::new();
    hands.until("the click arms uGlow", || {
        a = app.cmd("midi");
        a.contains("learn=uGlow")
    });
    // The knob moved next is bound to it, and the button shows the binding.
    let a = knobs.deliver(&mut app, &[0xB2, 9, 127]);
    assert!(
        a.contains("uGlow=cc9@ch3") && a.contains("learn=none"),
        "{a}"
    );
    assert!(near(pixel(&mut app, tmp.path(), "clicked.png")[1], 1.0));
    // A second click on an armed button cancels: armed again, then clicked off.
    let (px, py) = middle_of(&mut app, "midi:uBlend");
    point_then_click(&mut app, &hands, &window, &px, &py);
    hands.until("the click arms uBlend", || {
        app.cmd("midi").contains("learn=uBlend")
    });
    hands.xdotool(&["click", "1"]);
    hands.until("a second click cancels", || {
        app.cmd("midi").contains("learn=none")
    });
    drop(knobs);
    assert_eq!(app.cmd("quit"), "ok");
}
