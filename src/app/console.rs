//! The scriptable console: one command per stdin line, exactly one answer line on stdout
//! starting with `ok` or `error:`. Parsing is GL-free and unit-tested.

use std::path::PathBuf;

use super::console_args::{self as args, num};
pub use super::console_args::{ConsoleError, RecordSpec, MAX_WAIT_S};
use marchlab_render::progressive::TaaMode;

/// A parsed console command.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// `screenshot PATH`
    Screenshot(PathBuf),
    /// `screenshot-window PATH`: the whole window, overlay included.
    ScreenshotWindow(PathBuf),
    /// `screenshot-output PATH [CONTROL_PATH]`: the output window as the audience sees it;
    /// with CONTROL_PATH the control window too, from the same frame (one answer a file,
    /// the control window's first).
    ScreenshotOutput(PathBuf, Option<PathBuf>),
    /// `overlay on|off`: the control window's panels shown or hidden (Tab).
    Overlay(bool),
    /// `set NAME VALUE`
    Set(String, String),
    /// `preset NAME`
    Preset(String),
    /// `effect NAME on|off`
    Effect(marchlab_scene::scene::Effect, bool),
    /// `marcher NAME on|off`
    Marcher(marchlab_scene::scene::Marcher, bool),
    /// `camera X Y Z YAW PITCH`
    Camera([f64; 3], f64, f64),
    /// `time SECONDS`
    Time(f64),
    /// `key CODE down|up`: a key (JavaScript keyCode) for Shadertoy's keyboard texture.
    Key(u8, bool),
    /// `export-shadertoy PATH`: the scene as shown, as Shadertoy runs it (.json or .glsl).
    ExportShadertoy(PathBuf, bool),
    /// `save-preset PATH`: the current camera, values and effects, saved atomically.
    SavePreset(PathBuf),
    /// `resize W H`: the window's inner size in physical pixels.
    Resize(u32, u32),
    /// `pause`
    Pause,
    /// `play`
    Play,
    /// `wait-reload [SECONDS]` (default 10 s)
    WaitReload(f64),
    /// `fps`
    Fps,
    /// `diagnostics`: what the diagnostics window shows, on one line.
    Diagnostics,
    /// `frame-log`: the last 5 s of drawn frames, `ms:c` each (c = 1 while a compile ran).
    FrameLog,
    /// `budget MS`: the frame budget while the image changes (0: full resolution).
    Budget(f64),
    /// `scale S|auto`: hold changing frames at scale S per axis (1/8..1), or let the budget
    /// pick it again.
    Scale(Option<f64>),
    /// `wait-converged [SECONDS]` (default 30 s): until refinement is done.
    WaitConverged(f64),
    /// `wait-frames N [SECONDS]` (default 30 s): until N more frames have been drawn.
    WaitFrames(u32, f64),
    /// `sound`: the sound pass and the audio device, on one line.
    Sound,
    /// `wait-sound S [SECONDS]` (default 30 s): until S seconds of sound have gone to the
    /// audio device.
    WaitSound(f64, f64),
    /// `path-key`: a camera-path key at the current camera and time.
    PathKey,
    /// `path-clear`: no camera path.
    PathClear,
    /// `path-play on|off`: the camera follows the path as time runs.
    PathPlay(bool),
    /// `record FILE START END FPS [WxH] [SAMPLES]`: an animation rendered offscreen.
    Record(RecordSpec),
    /// `record-cancel`: stop the recording; its part file is removed.
    RecordCancel,
    /// `inspect X Y`: replay window pixel (X, Y) (from the top-left) in the inspector.
    Inspect(u32, u32),
    /// `numerics`: the numerics check of the scene as it is now.
    Numerics,
    /// `taa on|off|weight|nofill`: temporal reprojection while moving (weight: show the
    /// history's weight instead of the image; nofill: without the fill of new pixels).
    Taa(TaaMode),
    /// `osc`: the OSC listener and the last message, on one line.
    Osc,
    /// `audio-in`: the capture device, the level and the `@audio` uniforms, on one line.
    AudioIn,
    /// `wait-audio S [SECONDS]` (default 30 s): until S seconds of sound in were captured
    /// and a frame drawn with them.
    WaitAudio(f64, f64),
    /// `wait-osc N [SECONDS]` (default 30 s): until N OSC messages in all have been handled
    /// and the frame that applied the last of them is on screen.
    WaitOsc(u64, f64),
    /// `tempo [BPM|tap]`: show the tempo and beat, set the tempo, or tap.
    Tempo(TempoCommand),
    /// `midi`, `midi learn NAME`, `midi learn off`
    Midi(MidiCommand),
    /// `wait-midi N [SECONDS]`: answers once N MIDI messages in all are handled and shown.
    WaitMidi(u64, f64),
    /// `wait-level LEVEL [SECONDS]`: answers once a presented frame's sound-in level reaches
    /// LEVEL (0..1).
    WaitLevel(f64, f64),
    /// `ui-rect NAME`: where the last overlay frame drew a control (`midi:NAME`: a
    /// control's MIDI learn button), in the control window's pixels from its top left.
    UiRect(String),
    /// `quit`
    Quit,
}

/// What `midi` asks.
#[derive(Clone, Debug, PartialEq)]
pub enum MidiCommand {
    /// `midi`
    Show,
    /// `midi learn NAME`
    Learn(String),
    /// `midi learn off`
    LearnOff,
}

/// What `tempo` asks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TempoCommand {
    /// `tempo`
    Show,
    /// `tempo BPM`
    Set(f64),
    /// `tempo tap`
    Tap,
}

impl Command {
    /// Whether the command can change what the window shows.
    pub fn may_change_image(&self) -> bool {
        matches!(
            self,
            Self::Set(..)
                | Self::Preset(_)
                | Self::Effect(..)
                | Self::Marcher(..)
                | Self::Camera(..)
                | Self::Time(_)
                | Self::Key(..)
                | Self::Resize(..)
                | Self::Pause
                | Self::Play
                | Self::PathPlay(_)
                | Self::Taa(_)
        )
    }
}

const EXPORT_USAGE: &str = "export-shadertoy FILE.json|FILE.glsl [--force]";

/// Parse one line.
/// `on` or `off`, the switch of `effect` and `marcher`.
fn on_off(word: &str) -> Result<bool, ConsoleError> {
    match word {
        "on" => Ok(true),
        "off" => Ok(false),
        other => Err(format!("`{other}`: use on or off").into()),
    }
}

pub fn parse(line: &str) -> Result<Command, ConsoleError> {
    let words: Vec<&str> = line.split_whitespace().collect();
    let arity = |n: usize, usage: &str| {
        if words.len() == n + 1 {
            Ok(())
        } else {
            Err(format!("usage: {usage}").into())
        }
    };
    let path = |usage: &str| args::path(line, usage);
    let wait = |usage: &str, default: f64| args::wait(&words, usage, default);
    match words.first().copied() {
        None => Err("empty command; try fps, screenshot PATH, set NAME VALUE, quit".into()),
        Some("screenshot") => Ok(Command::Screenshot(path("screenshot PATH")?)),
        Some("export-shadertoy") => {
            let (p, force) = args::path_then_flag(line, "--force", EXPORT_USAGE)?;
            Ok(Command::ExportShadertoy(p, force))
        }
        Some("screenshot-window") => Ok(Command::ScreenshotWindow(path("screenshot-window PATH")?)),
        Some("screenshot-output") => {
            let (a, b) = args::one_or_two_paths(line, "screenshot-output PATH [CONTROL_PATH]")?;
            Ok(Command::ScreenshotOutput(a, b))
        }
        Some("overlay") => match words.get(1..) {
            Some([w]) => on_off(w).map(Command::Overlay),
            _ => Err("usage: overlay on|off".into()),
        },
        Some("set") => {
            if words.len() < 3 {
                return Err("usage: set NAME VALUE".into());
            }
            Ok(Command::Set(words[1].into(), words[2..].join(" ")))
        }
        Some("preset") => {
            arity(1, "preset NAME")?;
            Ok(Command::Preset(words[1].into()))
        }
        Some("effect") => {
            arity(2, "effect NAME on|off")?;
            let on = on_off(words[2])?;
            let effect = <marchlab_scene::scene::Effect as marchlab_scene::scene::Named>::parse_name(words[1])
                .map_err(|e| e.to_string())?;
            Ok(Command::Effect(effect, on))
        }
        Some("marcher") => {
            arity(2, "marcher NAME on|off")?;
            let on = on_off(words[2])?;
            let feature = <marchlab_scene::scene::Marcher as marchlab_scene::scene::Named>::parse_name(words[1])
                .map_err(|e| e.to_string())?;
            Ok(Command::Marcher(feature, on))
        }
        Some("camera") => {
            arity(5, "camera X Y Z YAW PITCH")?;
            Ok(Command::Camera([num(words[1])?, num(words[2])?, num(words[3])?], num(words[4])?, num(words[5])?))
        }
        Some("key") => {
            arity(2, "key CODE down|up")?;
            let code = words[1]
                .parse::<u8>()
                .map_err(|_| format!("`{}` is not a key code (0..255, JavaScript keyCode)", words[1]))?;
            let down = match words[2] {
                "down" => true,
                "up" => false,
                other => return Err(format!("`{other}`: use down or up").into()),
            };
            Ok(Command::Key(code, down))
        }
        Some("save-preset") => Ok(Command::SavePreset(path("save-preset PATH")?)),
        Some("resize") => {
            arity(2, "resize W H")?;
            let px = |s: &str| s.parse::<u32>().ok().filter(|v| (1..=16384).contains(v)).ok_or_else(|| format!("`{s}` is not a size in pixels (1..16384)"));
            Ok(Command::Resize(px(words[1])?, px(words[2])?))
        }
        Some("time") => {
            arity(1, "time SECONDS")?;
            Ok(Command::Time(num(words[1])?))
        }
        Some("pause") => arity(0, "pause").map(|_| Command::Pause),
        Some("play") => arity(0, "play").map(|_| Command::Play),
        Some("wait-reload") => Ok(Command::WaitReload(wait("wait-reload [SECONDS]", 10.0)?)),
        Some("fps") => arity(0, "fps").map(|_| Command::Fps),
        Some("ui-rect") => {
            arity(1, "ui-rect NAME")?;
            Ok(Command::UiRect(words[1].to_string()))
        }
        Some("diagnostics") => arity(0, "diagnostics").map(|_| Command::Diagnostics),
        Some("frame-log") => arity(0, "frame-log").map(|_| Command::FrameLog),
        Some("budget") => {
            arity(1, "budget MS")?;
            let ms = num(words[1])?;
            if !(0.0..=10_000.0).contains(&ms) {
                return Err(format!("{ms} ms: use 0 (always full resolution) up to 10000").into());
            }
            Ok(Command::Budget(ms))
        }
        Some("scale") => {
            arity(1, "scale S|auto")?;
            if words[1] == "auto" {
                return Ok(Command::Scale(None));
            }
            let s = num(words[1])?;
            if !(0.125..=1.0).contains(&s) {
                return Err(format!("{s}: use a scale from 0.125 to 1, or auto").into());
            }
            Ok(Command::Scale(Some(s)))
        }
        Some("wait-converged") => Ok(Command::WaitConverged(wait("wait-converged [SECONDS]", 30.0)?)),
        Some("wait-frames") => {
            let (n, secs) = args::value_then_wait(&words, "wait-frames N [SECONDS]", "N from 1 to 100000", |n: &u32| (1..=100_000).contains(n))?;
            Ok(Command::WaitFrames(n, secs))
        }
        Some("sound") => arity(0, "sound").map(|_| Command::Sound),
        Some("osc") => arity(0, "osc").map(|_| Command::Osc),
        Some("audio-in") => arity(0, "audio-in").map(|_| Command::AudioIn),
        Some("wait-audio") => {
            let what = format!("S: seconds of sound in, 0 to {MAX_WAIT_S}");
            let (s, secs) = args::value_then_wait(&words, "wait-audio S [SECONDS]", &what, |s: &f64| s.is_finite() && *s >= 0.0 && *s <= MAX_WAIT_S)?;
            Ok(Command::WaitAudio(s, secs))
        }
        Some("midi") => match words.get(1..) {
            Some([]) => Ok(Command::Midi(MidiCommand::Show)),
            Some(["learn", "off"]) => Ok(Command::Midi(MidiCommand::LearnOff)),
            Some(["learn", name]) => Ok(Command::Midi(MidiCommand::Learn(name.to_string()))),
            _ => Err("usage: midi [learn NAME|learn off]".into()),
        },
        Some("wait-level") => {
            let (level, secs) = args::value_then_wait(&words, "wait-level LEVEL [SECONDS]", "LEVEL: an RMS from 0 to 1", |l: &f64| (0.0..=1.0).contains(l))?;
            Ok(Command::WaitLevel(level, secs))
        }
        Some("wait-midi") => {
            let (n, secs) = args::value_then_wait(&words, "wait-midi N [SECONDS]", "N: messages handled in all, from 1", |n: &u64| *n >= 1)?;
            Ok(Command::WaitMidi(n, secs))
        }
        Some("wait-osc") => {
            let (n, secs) = args::value_then_wait(&words, "wait-osc N [SECONDS]", "N: messages handled in all, from 1", |n: &u64| *n >= 1)?;
            Ok(Command::WaitOsc(n, secs))
        }
        Some("tempo") => match words.get(1..) {
            Some([]) => Ok(Command::Tempo(TempoCommand::Show)),
            Some(["tap"]) => Ok(Command::Tempo(TempoCommand::Tap)),
            Some([bpm]) => num(bpm).map(|b| Command::Tempo(TempoCommand::Set(b))),
            _ => Err("usage: tempo [BPM|tap]".into()),
        },
        Some("wait-sound") => {
            let usage = "wait-sound S [SECONDS]";
            let s = match words.get(1) {
                Some(s) => args::seconds(words[0], s)?,
                None => return Err(format!("usage: {usage}").into()),
            };
            let secs = match &words[2..] {
                [] => 30.0,
                [t] => args::seconds(words[0], t)?,
                _ => return Err(format!("usage: {usage}").into()),
            };
            Ok(Command::WaitSound(s, secs))
        }
        Some("path-key") => arity(0, "path-key").map(|_| Command::PathKey),
        Some("path-clear") => arity(0, "path-clear").map(|_| Command::PathClear),
        Some("path-play") => {
            arity(1, "path-play on|off")?;
            match words[1] {
                "on" => Ok(Command::PathPlay(true)),
                "off" => Ok(Command::PathPlay(false)),
                other => Err(format!("`{other}`: use on or off").into()),
            }
        }
        Some("record") => args::record(line).map(Command::Record),
        Some("record-cancel") => arity(0, "record-cancel").map(|_| Command::RecordCancel),
        Some("inspect") => {
            arity(2, "inspect X Y")?;
            let px = |s: &str| s.parse::<u32>().map_err(|_| format!("`{s}` is not a pixel coordinate (X and Y from the window's top-left)"));
            Ok(Command::Inspect(px(words[1])?, px(words[2])?))
        }
        Some("numerics") => arity(0, "numerics").map(|_| Command::Numerics),
        Some("taa") => {
            arity(1, "taa on|off|weight|nofill")?;
            match words[1] {
                "on" => Ok(Command::Taa(TaaMode::On)),
                "off" => Ok(Command::Taa(TaaMode::Off)),
                "weight" => Ok(Command::Taa(TaaMode::Weight)),
                "nofill" => Ok(Command::Taa(TaaMode::NoFill)),
                other => Err(format!("`{other}`: use on, off, weight or nofill").into()),
            }
        }
        Some("quit") => arity(0, "quit").map(|_| Command::Quit),
        Some(other) => Err(format!("unknown command `{other}`; commands: screenshot screenshot-window screenshot-output overlay set preset effect marcher camera time key resize save-preset pause play wait-reload wait-converged wait-frames sound wait-sound budget scale fps frame-log diagnostics path-key path-clear path-play record record-cancel inspect numerics taa osc wait-osc midi wait-midi tempo audio-in wait-audio wait-level export-shadertoy ui-rect quit").into()),
    }
}

/// A line that is not UTF-8 gets this answer (after `error: `); the next line still works.
pub const NOT_UTF8: &str = "not UTF-8";

/// Read stdin lines (as bytes) on a thread and hand each to `send`, `Err` for a line that is
/// not UTF-8; EOF calls `closed` and ends the thread, not the app. Empty lines are passed
/// on too: every line gets exactly one answer.
pub fn spawn_reader(
    send: impl Fn(Result<String, ConsoleError>) + Send + 'static,
    closed: impl FnOnce() + Send + 'static,
) {
    std::thread::spawn(move || {
        use std::io::BufRead;
        let mut stdin = std::io::stdin().lock();
        let mut buf = Vec::new();
        loop {
            buf.clear();
            match stdin.read_until(b'\n', &mut buf) {
                Ok(0) | Err(_) => {
                    closed();
                    break;
                }
                Ok(_) => {
                    while buf.last().is_some_and(|b| *b == b'\n' || *b == b'\r') {
                        buf.pop();
                    }
                    send(String::from_utf8(buf.clone()).map_err(|_| ConsoleError::from(NOT_UTF8)));
                }
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_parse() {
        let cases = [
            (
                "screenshot out/a.png",
                Command::Screenshot("out/a.png".into()),
            ),
            (
                "screenshot-window w.png",
                Command::ScreenshotWindow("w.png".into()),
            ),
            (
                "set uColor 1 0.5 0",
                Command::Set("uColor".into(), "1 0.5 0".into()),
            ),
            ("preset fractal", Command::Preset("fractal".into())),
            (
                "effect ao off",
                Command::Effect(marchlab_scene::scene::Effect::Ao, false),
            ),
            (
                "marcher depth_reuse on",
                Command::Marcher(marchlab_scene::scene::Marcher::DepthReuse, true),
            ),
            (
                "camera 1 2 3 45 -10",
                Command::Camera([1.0, 2.0, 3.0], 45.0, -10.0),
            ),
            ("time 2.5", Command::Time(2.5)),
            ("resize 200 150", Command::Resize(200, 150)),
            ("save-preset p.toml", Command::SavePreset("p.toml".into())),
            ("pause", Command::Pause),
            ("play", Command::Play),
            ("wait-reload", Command::WaitReload(10.0)),
            ("wait-reload 3", Command::WaitReload(3.0)),
            ("fps", Command::Fps),
            ("ui-rect midi:uGlow", Command::UiRect("midi:uGlow".into())),
            ("diagnostics", Command::Diagnostics),
            ("budget 20", Command::Budget(20.0)),
            ("frame-log", Command::FrameLog),
            ("wait-converged", Command::WaitConverged(30.0)),
            ("wait-converged 5", Command::WaitConverged(5.0)),
            ("  quit  ", Command::Quit),
            (
                "screenshot shots/a b.png",
                Command::Screenshot("shots/a b.png".into()),
            ),
            (
                "save-preset \"my shots/a b.toml\"",
                Command::SavePreset("my shots/a b.toml".into()),
            ),
            ("wait-converged 0", Command::WaitConverged(0.0)),
            ("scale 0.25", Command::Scale(Some(0.25))),
            ("scale auto", Command::Scale(None)),
            ("wait-reload 3600", Command::WaitReload(3600.0)),
            ("wait-frames 30", Command::WaitFrames(30, 30.0)),
            ("sound", Command::Sound),
            ("wait-sound 0.5", Command::WaitSound(0.5, 30.0)),
            ("wait-sound 2 10", Command::WaitSound(2.0, 10.0)),
            ("wait-frames 1 2", Command::WaitFrames(1, 2.0)),
            ("osc", Command::Osc),
            ("wait-osc 3", Command::WaitOsc(3, 30.0)),
            ("wait-osc 12 5", Command::WaitOsc(12, 5.0)),
            ("tempo", Command::Tempo(TempoCommand::Show)),
            ("midi", Command::Midi(MidiCommand::Show)),
            (
                "midi learn uBlend",
                Command::Midi(MidiCommand::Learn("uBlend".into())),
            ),
            ("midi learn off", Command::Midi(MidiCommand::LearnOff)),
            (
                "screenshot-output out.png",
                Command::ScreenshotOutput("out.png".into(), None),
            ),
            (
                "screenshot-output out.png \"my shots/c.png\"",
                Command::ScreenshotOutput("out.png".into(), Some("my shots/c.png".into())),
            ),
            ("overlay off", Command::Overlay(false)),
            ("wait-midi 4", Command::WaitMidi(4, 30.0)),
            ("wait-level 0.1 2", Command::WaitLevel(0.1, 2.0)),
            ("wait-midi 4 2.5", Command::WaitMidi(4, 2.5)),
            ("tempo tap", Command::Tempo(TempoCommand::Tap)),
            ("tempo 128.5", Command::Tempo(TempoCommand::Set(128.5))),
            ("path-key", Command::PathKey),
            ("path-clear", Command::PathClear),
            ("path-play on", Command::PathPlay(true)),
            (
                "record out/a.gif 0 1.5 10 64x48 4",
                Command::Record(RecordSpec {
                    file: "out/a.gif".into(),
                    start: 0.0,
                    end: 1.5,
                    fps: 10.0,
                    size: Some((64, 48)),
                    samples: 4,
                }),
            ),
            (
                "record \"/tmp/a dir/rec.gif\" 0 1 10",
                Command::Record(RecordSpec {
                    file: "/tmp/a dir/rec.gif".into(),
                    start: 0.0,
                    end: 1.0,
                    fps: 10.0,
                    size: None,
                    samples: 1,
                }),
            ),
            (
                "screenshot \"/tmp/a dir/s.png\"",
                Command::Screenshot("/tmp/a dir/s.png".into()),
            ),
            ("record-cancel", Command::RecordCancel),
            (
                "export-shadertoy out/a b.json",
                Command::ExportShadertoy("out/a b.json".into(), false),
            ),
            (
                "export-shadertoy out/a b.json --force",
                Command::ExportShadertoy("out/a b.json".into(), true),
            ),
            (
                "export-shadertoy \"out/a --force.json\" --force",
                Command::ExportShadertoy("out/a --force.json".into(), true),
            ),
        ];
        for (line, want) in cases {
            assert_eq!(parse(line), Ok(want), "{line}");
        }
    }

    #[test]
    fn malformed_commands_are_errors() {
        for line in [
            "",
            "fly",
            "screenshot",
            "set x",
            "effect ao maybe",
            "camera 1 2",
            "time soon",
            "pause now",
            "wait-reload a",
            "budget -1",
            "budget fast",
            "scale 2",
            "scale 0.01",
            "scale",
            "quit 1",
            "camera nan nan nan 0 0",
            "camera 1 2 3 inf 0",
            "time inf",
            "time nan",
            "wait-reload nan",
        ] {
            assert!(parse(line).is_err(), "{line}");
        }
        let refused = [
            (
                "wait-converged 1e300",
                "wait-converged 1e300: use 0 to 3600 seconds",
            ),
            (
                "wait-reload 1e300",
                "wait-reload 1e300: use 0 to 3600 seconds",
            ),
            (
                "wait-converged -5",
                "wait-converged -5: use 0 to 3600 seconds",
            ),
            ("wait-reload -0.1", "use 0 to 3600 seconds"),
            (
                "save-preset shots/",
                "shots/ is a folder; give a file name in it, e.g. shots/name.toml",
            ),
            ("screenshot /tmp", "/tmp is a folder"),
            ("save-preset \"a b.toml", "unclosed quote"),
            (
                "record \"a b.gif 0 1 10",
                "unclosed quote; usage: record FILE START END FPS",
            ),
            ("wait-frames 0", "N from 1 to 100000"),
            ("wait-osc 0", "N: messages handled in all"),
            ("wait-osc", "usage: wait-osc N [SECONDS]"),
            ("tempo fast", "is not a finite number"),
            ("tempo 1 2", "usage: tempo [BPM|tap]"),
            ("osc now", "usage: osc"),
            ("midi learn", "usage: midi [learn NAME|learn off]"),
            ("ui-rect", "usage: ui-rect NAME"),
            ("midi forget uBlend", "usage: midi [learn NAME|learn off]"),
            ("wait-midi 0", "N: messages handled in all"),
            ("wait-level 2", "LEVEL: an RMS from 0 to 1"),
            (
                "screenshot-output",
                "usage: screenshot-output PATH [CONTROL_PATH]",
            ),
            (
                "screenshot-output a.png \"b.png\" c.png",
                "`c.png` after the second path",
            ),
            ("overlay maybe", "use on or off"),
            ("wait-frames 5 1e9", "use 0 to 3600 seconds"),
            ("path-play maybe", "use on or off"),
            (
                "record a.gif 0 1",
                "usage: record FILE START END FPS [WxH] [SAMPLES]",
            ),
            ("record a.gif 2 1 10", "END 1 is not after START 2"),
            ("record a.gif 0 1 nan", "is not a finite number"),
            ("record a.gif 0 1 10 0x48", "not a size WxH"),
            ("record a.gif 0 1 10 lots", "neither WxH nor SAMPLES"),
            ("record a.gif 0 1e9 240", "at most 100000"),
        ];
        for (line, want) in refused {
            let e = parse(line).expect_err(line);
            assert!(e.0.contains(want), "{line}: {e}");
        }
    }
}
