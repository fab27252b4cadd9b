//! OSC over UDP on 127.0.0.1 drives the window: every address changes what it names (seen
//! on screenshots and in the console's `osc` and `tempo` answers), a preset's `[osc]` table
//! renames an address, a bundle lands in one frame, values beyond a slider are clamped, and
//! a thousand malformed packets change nothing and crash nothing.

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use std::net::UdpSocket;
use std::path::Path;

use app::App;
use marchlab::app::client::field;
use marchlab_stage::osc::codec::{encode, Arg, Message, Packet};

/// Red from `uBlend`, green from `uTint`, blue from the beat: each address shows.
const TOY: &str = "uniform float uBlend = 0.5; // @slider(0, 1)
uniform vec3 uTint = vec3(0.0, 0.0, 0.0); // @color
uniform float uBeat;
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    fragColor = vec4(uBlend, uTint.g, fract(uBeat * 0.125), 1.0);
}
";

/// The other preset's scene: all white.
const WHITE: &str =
    "void mainImage(out vec4 fragColor, in vec2 fragCoord) { fragColor = vec4(1.0); }\n";

fn scene(dir: &Path) {
    std::fs::write(dir.join("toy.glsl"), TOY).expect("toy");
    std::fs::write(dir.join("white.glsl"), WHITE).expect("white");
    std::fs::write(
        dir.join("toy.toml"),
        "title = \"osc\"\nscene = \"toy.glsl\"\n[osc]\n\"/fader/1\" = \"uBlend\"\n",
    )
    .expect("preset");
    std::fs::write(
        dir.join("white.toml"),
        "title = \"white\"\nscene = \"white.glsl\"\n",
    )
    .expect("preset");
}

fn msg(address: &str, args: Vec<Arg>) -> Packet {
    Packet::Message(Message {
        address: address.into(),
        args,
    })
}

struct Osc {
    socket: UdpSocket,
    to: String,
    sent: u64,
}

impl Osc {
    /// Send `p` (its messages count towards `wait-osc`).
    fn send(&mut self, p: &Packet, messages: u64) {
        self.socket.send_to(&encode(p), &self.to).expect("send");
        self.sent += messages;
    }
}

fn pixel(app: &mut App, dir: &Path, name: &str) -> [u8; 4] {
    let px = app.screenshot(&dir.join(name));
    [px[0], px[1], px[2], px[3]]
}

fn near(got: u8, want: f64) -> bool {
    (f64::from(got) - want * 255.0).abs() <= 1.5
}

#[test]
fn every_osc_address_changes_what_it_names() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    scene(tmp.path());
    let dir = tmp.path().to_string_lossy().into_owned();
    let preset = tmp.path().join("toy.toml").to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &[
            "--shaders",
            &dir,
            "run",
            "--preset",
            &preset,
            "--size",
            "64x48",
            "--osc",
            "0",
            "--bpm",
            "120",
        ],
        &[],
    );
    let first = app.cmd("osc");
    let port = field(&first, "listening").expect("listening=");
    let mut osc = Osc {
        socket: UdpSocket::bind("127.0.0.1:0").expect("bind"),
        to: port.trim_start_matches("udp:").to_string(),
        sent: 0,
    };
    assert_eq!(app.cmd("pause"), "ok");
    assert_eq!(app.cmd("time 0"), "ok");

    // /marchlab/set NAME VALUE
    osc.send(
        &msg(
            "/marchlab/set",
            vec![Arg::Str("uBlend".into()), Arg::Float(0.25)],
        ),
        1,
    );
    let a = app.cmd(&format!("wait-osc {} 20", osc.sent));
    assert!(
        a.contains("last=/marchlab/set(Str(\"uBlend\"),Float(0.25)):ok"),
        "{a}"
    );
    assert!(near(pixel(&mut app, tmp.path(), "set.png")[0], 0.25));

    // An address per control, and a colour.
    osc.send(&msg("/uBlend", vec![Arg::Double(0.75)]), 1);
    osc.send(
        &msg(
            "/marchlab/set",
            vec![Arg::Str("uTint".into()), Arg::Color([0, 255, 0, 255])],
        ),
        1,
    );
    app.cmd(&format!("wait-osc {} 20", osc.sent));
    let p = pixel(&mut app, tmp.path(), "control.png");
    assert!(near(p[0], 0.75) && p[1] == 255, "{p:?}");

    // The preset's rename.
    osc.send(&msg("/fader/1", vec![Arg::Float(0.5)]), 1);
    app.cmd(&format!("wait-osc {} 20", osc.sent));
    assert!(near(pixel(&mut app, tmp.path(), "renamed.png")[0], 0.5));

    // Beyond the slider: clamped, said in the answer.
    osc.send(&msg("/uBlend", vec![Arg::Float(3.0)]), 1);
    let a = app.cmd(&format!("wait-osc {} 20", osc.sent));
    assert!(a.contains(":clamped"), "{a}");
    assert_eq!(pixel(&mut app, tmp.path(), "clamped.png")[0], 255);

    // A bundle's messages land in one frame.
    let bundle = Packet::Bundle(
        1,
        vec![
            msg("/uBlend", vec![Arg::Float(0.0)]),
            msg(
                "/uTint",
                vec![Arg::Float(0.0), Arg::Float(0.0), Arg::Float(0.0)],
            ),
            msg("/marchlab/tempo", vec![Arg::Float(60.0)]),
        ],
    );
    osc.send(&bundle, 3);
    let a = app.cmd(&format!("wait-osc {} 20", osc.sent));
    assert!(
        field(&a, "batch").is_some_and(|b| b.starts_with("3@")),
        "{a}"
    );
    let p = pixel(&mut app, tmp.path(), "bundle.png");
    assert!(p[0] == 0 && p[1] == 0, "{p:?}");
    let t = app.cmd("tempo");
    assert!(t.contains("bpm=60.00") && t.contains("source=osc"), "{t}");

    // Time: beat 4 at 60 BPM is blue 0.5.
    osc.send(&msg("/marchlab/time", vec![Arg::Float(4.0)]), 1);
    app.cmd(&format!("wait-osc {} 20", osc.sent));
    assert!(app.cmd("tempo").contains("beat=4.000"));
    assert!(near(pixel(&mut app, tmp.path(), "time.png")[2], 0.5));

    // Play, then pause: the beat moves on only while playing.
    osc.send(&msg("/marchlab/play", vec![]), 1);
    app.cmd(&format!("wait-osc {} 20", osc.sent));
    assert!(app.cmd("wait-frames 3").starts_with("ok"));
    osc.send(&msg("/marchlab/pause", vec![]), 1);
    app.cmd(&format!("wait-osc {} 20", osc.sent));
    let beat = |app: &mut App| -> f64 {
        field(&app.cmd("tempo"), "beat")
            .and_then(|b| b.parse().ok())
            .expect("beat=")
    };
    let paused_at = beat(&mut app);
    assert!(paused_at > 4.0, "{paused_at}");
    assert!(app.cmd("wait-frames 3").starts_with("ok"));
    assert_eq!(beat(&mut app), paused_at, "paused: the beat holds");

    // A thousand malformed packets: counted, nothing changes, nothing crashes. Sent in
    // bursts of 50, each followed by a valid message whose handling says the burst was
    // read (a burst of a thousand would overflow the socket's receive buffer: UDP drops).
    let before = pixel(&mut app, tmp.path(), "before_garbage.png");
    let mut x: u64 = 0x2545_F491_4F6C_DD1D;
    let mut a = String::new();
    for burst in 0..20 {
        for i in 0..50 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let n = 4 * (1 + (x % 16) as usize) + usize::from((burst + i) % 3 == 0);
            let bytes: Vec<u8> = (0..n).map(|k| (x >> (k % 8 * 8)) as u8 ^ k as u8).collect();
            osc.socket.send_to(&bytes, &osc.to).expect("send");
        }
        osc.send(&msg("/marchlab/pause", vec![]), 1);
        a = app.cmd(&format!("wait-osc {} 20", osc.sent));
        assert!(a.starts_with("ok"), "{a}");
    }
    let malformed: u64 = field(&a, "malformed")
        .and_then(|m| m.parse().ok())
        .expect("malformed=");
    let refused: u64 = field(&a, "refused")
        .and_then(|m| m.parse().ok())
        .expect("refused=");
    assert_eq!(malformed + refused, 1000, "{a}");
    assert_eq!(pixel(&mut app, tmp.path(), "after_garbage.png"), before);

    // A preset by name (here its path): answered once its program is built and shown.
    let white = tmp.path().join("white.toml").to_string_lossy().into_owned();
    osc.send(&msg("/marchlab/preset", vec![Arg::Str(white)]), 1);
    let a = app.cmd(&format!("wait-osc {} 30", osc.sent));
    assert!(a.contains(":ok"), "{a}");
    assert_eq!(
        pixel(&mut app, tmp.path(), "white.png"),
        [255, 255, 255, 255]
    );
    assert_eq!(app.cmd("quit"), "ok");
    assert_eq!(app.client.child().wait().expect("wait").code(), Some(0));
}

/// A save that fails to compile while playing: the clock runs on (the beat keeps rising,
/// frames keep coming), the last good program keeps drawing and shows the failure count
/// through `uCompileFailures`, and a good save sets it back to 0.
#[test]
fn a_failed_save_never_stops_the_clock_and_the_scene_can_show_it() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let toy = tmp.path().join("live.glsl");
    let good = "uniform int uCompileFailures;\nuniform float uSinceGoodBuild;\nvoid mainImage(out vec4 o, in vec2 f) {\n    o = vec4(0.0, float(uCompileFailures) * 0.25, 0.0, 1.0);\n}\n";
    std::fs::write(&toy, good).expect("write");
    let toy_path = toy.to_string_lossy().into_owned();
    let mut app = App::spawn(
        &x.display,
        &["run", "--shader", &toy_path, "--size", "32x24"],
        &[],
    );
    let beat = |app: &mut App| -> f64 {
        field(&app.cmd("tempo"), "beat")
            .and_then(|b| b.parse().ok())
            .expect("beat=")
    };
    assert_eq!(pixel(&mut app, tmp.path(), "good.png")[1], 0);
    let before = beat(&mut app);
    std::fs::write(&toy, good.replace("o = vec4", "o = vec5")).expect("write");
    let r = app.wait_build(20, |r| r.contains("failed") && r.contains("live.glsl"));
    assert!(r.contains("vec5") || r.contains("live.glsl:4"), "{r}");
    let frames = |app: &mut App| -> u64 {
        field(&app.cmd("fps"), "frames")
            .and_then(|f| f.parse().ok())
            .expect("frames=")
    };
    let f0 = frames(&mut app);
    assert!(app.cmd("wait-frames 5").starts_with("ok"));
    let after = beat(&mut app);
    assert!(after > before, "the beat went on: {before} -> {after}");
    assert!(frames(&mut app) > f0);
    assert_eq!(
        pixel(&mut app, tmp.path(), "failed.png")[1],
        64,
        "one failure shown"
    );
    std::fs::write(&toy, good.replace("0.25", "0.5")).expect("write");
    app.wait_build(20, |r| {
        r.starts_with("ok reload ok") && r.contains("live.glsl")
    });
    assert_eq!(
        pixel(&mut app, tmp.path(), "fixed.png")[1],
        0,
        "a good build: 0 failures"
    );
    assert!(beat(&mut app) > after);
    assert_eq!(app.cmd("quit"), "ok");
}
