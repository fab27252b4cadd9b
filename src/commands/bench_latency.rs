//! `marchlab bench-latency`: how long a performer's gesture takes to reach the screen. It
//! starts a private JACK server (jackd's dummy backend), a MIDI source and an audio source
//! on it, and `marchlab run` with `--osc`, `--midi` and `--audio-in` (the audio source's
//! JACK port, or with `--audio-path alsa` ALSA's JACK plugin reading it); then, interleaved and at random moments, it sends an OSC
//! message, a MIDI control change and a sound onset, and times each from the moment it was
//! sent to the console's answer that the frame applying it was presented (`wait-osc`,
//! `wait-midi`, `wait-level`). Medians and p95 against the goal: one frame plus the budget.

use std::net::UdpSocket;
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use marchlab::app::client::{field, ConsoleClient};
use marchlab_lab::report::{num, Table};
use marchlab_lab::stats::percentile;
use marchlab_stage::jack::{Client, DummyServer};
use marchlab_stage::osc::codec::{encode, Arg, Message, Packet};
use serde_json::{Map, Value};

use crate::cli::{AudioPath, BenchLatencyArgs};

/// Level a sound onset must reach in the analysis (its burst reaches about 0.2).
const ONSET_LEVEL: f64 = 0.05;

/// A small generator of the random moments events are sent at (no dependency for it).
struct Jitter(u64);

impl Jitter {
    /// A pause of 0..`max_ms`.
    fn pause(&mut self, max_ms: f64) -> Duration {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        Duration::from_secs_f64((self.0 >> 11) as f64 / (1u64 << 53) as f64 * max_ms / 1e3)
    }
}

/// Everything the run needs, stopped when dropped.
struct Rig {
    win: ConsoleClient,
    osc: UdpSocket,
    osc_to: String,
    knobs: Client,
    room: Client,
    _jack: DummyServer,
    _tmp: tempfile::TempDir,
}

pub fn run(args: &BenchLatencyArgs) -> Result<ExitCode> {
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        bail!("bench-latency drives the real window and needs a display; run it as `xvfb-run marchlab bench-latency`");
    }
    let mut rig = start(args)?;
    let mut jitter = Jitter(0x5eed);
    let (mut osc, mut midi, mut sound) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..args.events {
        std::thread::sleep(jitter.pause(args.frame_ms_max));
        osc.push(osc_event(&mut rig, &args.control, i)?);
        std::thread::sleep(jitter.pause(args.frame_ms_max));
        midi.push(midi_event(&mut rig)?);
        std::thread::sleep(jitter.pause(args.frame_ms_max));
        sound.push(sound_event(&mut rig)?);
    }
    let fps = rig.win.ask("fps")?;
    let _ = rig.win.ask("quit");
    let _ = rig.win.child().wait();
    let figure = |name: &str| {
        field(&fps, name)
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    let (frame_ms, p95_frame_ms) = (figure("median_ms"), figure("p95_ms"));
    let goal = frame_ms + args.budget_ms;
    let mut table = Table {
        header: vec![format!(
            "{} events of each kind, sent at random moments, interleaved; preset {} at {}x{}, budget {} ms, median frame {frame_ms:.1} ms (p95 {p95_frame_ms:.1} ms, the last 5 s); JACK cycles of {} frames at 48 kHz; goal: p95 at most one frame plus the budget ({goal:.1} ms)",
            args.events, args.preset, args.size.0, args.size.1, args.budget_ms, args.jack_period
        )],
        rows: Vec::new(),
    };
    for (kind, path, ms) in [
        ("OSC message", "UDP 127.0.0.1 → frame presented", osc),
        ("MIDI CC", "JACK (dummy) → frame presented", midi),
        (
            "sound onset",
            match args.audio_path {
                AudioPath::Jack => "JACK → input port → level → frame presented",
                AudioPath::Alsa => "JACK → ALSA jack plugin → capture → level → frame presented",
            },
            sound,
        ),
    ] {
        table.rows.push(row(kind, path, &ms, goal));
    }
    print!("{}", table.render(args.format));
    Ok(ExitCode::SUCCESS)
}

/// An event's time to the screen, or `None` when it never arrived (JACK without realtime
/// scheduling drops a cycle a starved client was late for).
type Latency = Option<f64>;

/// How long an event may take before it counts as lost.
const LOST_AFTER_S: f64 = 2.0;

fn row(kind: &str, path: &str, events: &[Latency], goal: f64) -> Map<String, Value> {
    let ms: Vec<f64> = events.iter().flatten().copied().collect();
    let lost = events.len() - ms.len();
    let mut sorted = ms.clone();
    sorted.sort_by(f64::total_cmp);
    let p95 = percentile(&sorted, 0.95);
    let mut r = Map::new();
    r.insert("event".into(), kind.into());
    r.insert("path".into(), path.into());
    r.insert("events".into(), events.len().into());
    r.insert("lost".into(), lost.into());
    r.insert("median_ms".into(), num(percentile(&sorted, 0.5), 1));
    r.insert("p95_ms".into(), num(p95, 1));
    r.insert(
        "max_ms".into(),
        num(sorted.last().copied().unwrap_or(f64::NAN), 1),
    );
    r.insert("goal_met".into(), (p95 <= goal).into());
    r
}

fn start(args: &BenchLatencyArgs) -> Result<Rig> {
    let jack = DummyServer::start_with_period("marchlab-bench", args.jack_period)
        .map_err(anyhow::Error::msg)?;
    let tmp = tempfile::tempdir()?;
    let conf = tmp.path().join("asound.conf");
    std::fs::write(
        &conf,
        "pcm.jackin {\n    type jack\n    capture_ports { 0 room:audio_out 1 room:audio_out }\n}\npcm.roommic {\n    type plug\n    slave.pcm \"jackin\"\n}\n",
    )?;
    let room = Client::audio_output("room", Some(&jack.name)).map_err(anyhow::Error::msg)?;
    let knobs = Client::output("bench", Some(&jack.name)).map_err(anyhow::Error::msg)?;
    let mut command = Command::new(std::env::current_exe()?);
    command
        .args(["run", "--preset", &args.preset])
        .args(["--size", &format!("{}x{}", args.size.0, args.size.1)])
        .args(["--budget-ms", &args.budget_ms.to_string()])
        .args(["--osc", "0", "--midi", "bench", "--audio-in"])
        .arg(match args.audio_path {
            AudioPath::Jack => "jack:room:audio_out",
            AudioPath::Alsa => "roommic",
        })
        .env("JACK_DEFAULT_SERVER", &jack.name)
        .env("ALSA_CONFIG_PATH", &conf)
        .stderr(match std::env::var_os("MARCHLAB_BENCH_LOG") {
            Some(p) => Stdio::from(std::fs::File::create(p)?),
            None => Stdio::null(),
        });
    let mut win = ConsoleClient::spawn(command)?;
    let osc_answer = win.ask("osc")?;
    let osc_to = field(&osc_answer, "listening")
        .context("the window's OSC port")?
        .trim_start_matches("udp:")
        .to_string();
    wait_connected(&mut win)?;
    let a = win.ask(&format!("midi learn {}", args.control))?;
    if a.starts_with("error") {
        bail!("{a} (give --control, a slider of the preset)");
    }
    // jackd without realtime scheduling may drop a cycle's message (the bench counts those as
    // lost); the one that proves the binding is sent again until one arrives.
    let mut bound = false;
    for _ in 0..5 {
        knobs.send(&[0xB0, 1, 64]);
        if win.ask("wait-midi 1 4")?.starts_with("ok") {
            bound = true;
            break;
        }
    }
    if !bound {
        bail!("the window never received the MIDI source's control change (5 tries); see `midi`");
    }
    ensure_ok(win.ask("wait-audio 0.5 20")?)?;
    Ok(Rig {
        win,
        osc: UdpSocket::bind("127.0.0.1:0")?,
        osc_to,
        knobs,
        room,
        _jack: jack,
        _tmp: tmp,
    })
}

fn ensure_ok(answer: String) -> Result<String> {
    if answer.starts_with("ok") {
        Ok(answer)
    } else {
        bail!("the window answered: {answer}")
    }
}

/// The window's MIDI input connects sources four times a second.
fn wait_connected(win: &mut ConsoleClient) -> Result<()> {
    let deadline = Instant::now() + Duration::from_secs(20);
    while Instant::now() < deadline {
        let a = win.ask("midi")?;
        if field(&a, "connected").is_some_and(|c| c.contains("bench:midi_out")) {
            return Ok(());
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    bail!("the window's MIDI input never connected bench:midi_out")
}

fn osc_event(rig: &mut Rig, control: &str, i: u32) -> Result<Latency> {
    let value = if i.is_multiple_of(2) { 0.25 } else { 0.75 };
    let packet = Packet::Message(Message {
        address: "/marchlab/set".into(),
        args: vec![Arg::Str(control.into()), Arg::Float(value)],
    });
    let bytes = encode(&packet);
    let sent = Instant::now();
    rig.osc.send_to(&bytes, &rig.osc_to)?;
    ensure_ok(rig.win.ask(&format!("wait-osc {} 10", i + 1))?)?;
    Ok(Some(sent.elapsed().as_secs_f64() * 1e3))
}

fn midi_event(rig: &mut Rig) -> Result<Latency> {
    let before = handled(&rig.win.ask("midi")?);
    let value = if before.is_multiple_of(2) { 32 } else { 96 };
    let sent = Instant::now();
    rig.knobs.send(&[0xB0, 1, value]);
    let a = rig
        .win
        .ask(&format!("wait-midi {} {LOST_AFTER_S}", before + 1))?;
    if a.starts_with("ok") {
        return Ok(Some(sent.elapsed().as_secs_f64() * 1e3));
    }
    if !rig.knobs.sent() {
        bail!("{a}; the MIDI source never wrote the message: is its JACK client still running?");
    }
    Ok(None)
}

fn handled(answer: &str) -> u64 {
    field(answer, "handled")
        .and_then(|h| h.parse().ok())
        .unwrap_or(0)
}

/// A 30 ms burst of a 1 kHz tone at 0.5, timed to the frame whose level reacts; then the
/// level is let fall back below the threshold before the next.
fn sound_event(rig: &mut Rig) -> Result<Latency> {
    let rate = rig.room.rate();
    let n = (rate * 0.03) as usize;
    let burst: Vec<f32> = (0..n)
        .map(|k| 0.5 * (std::f64::consts::TAU * 1000.0 * k as f64 / rate).sin() as f32)
        .collect();
    let sent = Instant::now();
    rig.room.play(&burst);
    let a = rig
        .win
        .ask(&format!("wait-level {ONSET_LEVEL} {LOST_AFTER_S}"))?;
    let ms = a
        .starts_with("ok")
        .then(|| sent.elapsed().as_secs_f64() * 1e3);
    let deadline = Instant::now() + Duration::from_secs(5);
    loop {
        let a = rig.win.ask("audio-in")?;
        let level: f64 = field(&a, "level")
            .and_then(|l| l.parse().ok())
            .unwrap_or(1.0);
        if level < ONSET_LEVEL / 2.0 {
            return Ok(ms);
        }
        if Instant::now() > deadline {
            bail!("the sound in never fell silent after an onset: {a}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}
