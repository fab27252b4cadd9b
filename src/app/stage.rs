//! The stage in the window: the tempo clock, OSC messages applied at the frame they are due,
//! and the state of the builds that scenes can show (`uCompileFailures`, `uSinceGoodBuild`).
//! What arrives is applied at the start of a frame, so a bundle's messages land together.

use std::time::{Instant, SystemTime};

use marchlab_gpu::stage::StageUniforms;
use marchlab_stage::osc::codec::{Message, Packet};
use marchlab_stage::osc::route::{self, Action, Renames};
use marchlab_stage::osc::server::Server;
use marchlab_stage::tempo::{Tempo, TempoSource};

use super::session::Session;

/// What the window is opened with for the stage.
#[derive(Clone, Debug)]
pub struct StageOptions {
    /// The tempo (`--bpm`).
    pub bpm: f64,
    /// Where to listen for OSC (`--osc`).
    pub osc: Option<std::net::SocketAddr>,
    /// The capture device (`--audio-in`; `None`: the system's default).
    pub audio_in: Option<String>,
    /// `--midi [PORT]`: `Some(None)` every MIDI source, `Some(Some(name))` those named like it.
    pub midi: Option<Option<String>>,
    /// `--output-window [MONITOR]`: `Some(None)` the second monitor (or a window).
    pub output_window: Option<Option<String>>,
}

impl Default for StageOptions {
    fn default() -> Self {
        Self {
            bpm: marchlab_gpu::stage::DEFAULT_BPM,
            osc: None,
            audio_in: None,
            midi: None,
            output_window: None,
        }
    }
}

/// The stage's state between frames.
pub struct Stage {
    /// Beats from scene time.
    pub tempo: Tempo,
    /// The OSC listener, when `--osc` gave a port.
    pub osc: Option<Server>,
    /// Messages received and not yet due (`None`: at the next frame).
    pub due: Vec<(Option<SystemTime>, Vec<Message>)>,
    /// The last message applied or refused, and what came of it.
    pub last_osc: Option<String>,
    /// Messages applied.
    pub applied: u64,
    /// Messages that asked something the scene cannot do.
    pub refused: u64,
    /// Malformed packets already reported in the log.
    malformed_logged: u64,
    /// When malformed packets were last reported (once a second at most).
    malformed_log_at: Option<Instant>,
    /// Saves that failed to build since the last good build.
    pub compile_failures: i32,
    /// When the program on screen was built.
    pub good_build_at: Instant,
    /// Address renames from the preset's `[osc]`.
    pub renames: Renames,
    /// Wall-clock origin of taps and MIDI clock ticks.
    pub epoch: Instant,
    /// Messages applied at the start of one frame the last time any were, and that frame.
    pub last_batch: (u64, i32),
}

impl Stage {
    /// The tempo of `opts`, no listener yet.
    pub fn new(opts: &StageOptions) -> Self {
        let tempo = Tempo::new(opts.bpm).unwrap_or_else(|_| {
            Tempo::new(marchlab_gpu::stage::DEFAULT_BPM).expect("the default tempo is in range")
        });
        Self {
            tempo,
            osc: None,
            due: Vec::new(),
            last_osc: None,
            applied: 0,
            refused: 0,
            malformed_logged: 0,
            malformed_log_at: None,
            compile_failures: 0,
            good_build_at: Instant::now(),
            renames: Renames::new(),
            epoch: Instant::now(),
            last_batch: (0, 0),
        }
    }

    /// Listen for OSC on `addr`, each packet handed to `send` (the event loop).
    pub fn listen(
        &mut self,
        addr: std::net::SocketAddr,
        send: impl Fn(Packet, Instant) + Send + 'static,
    ) {
        match Server::start(addr, send) {
            Ok(s) => {
                super::log::line(format_args!("osc: listening on udp {}", s.addr));
                self.osc = Some(s);
            }
            Err(e) => super::log::line(format_args!("osc: {e}")),
        }
    }

    /// The frame's stage uniforms at scene time `time`.
    pub fn uniforms(&self, time: f64, now: Instant) -> StageUniforms {
        let b = self.tempo.beat_at(time);
        StageUniforms {
            beat: b.beats as f32,
            beat_phase: b.phase as f32,
            bar: b.bar as f32,
            bpm: b.bpm as f32,
            compile_failures: self.compile_failures,
            since_good_build: (now - self.good_build_at).as_secs_f32(),
        }
    }

    /// The console's `osc` answer.
    pub fn osc_answer(&self) -> String {
        let Some(s) = &self.osc else {
            return "ok osc off (start with --osc PORT)".into();
        };
        let c = &s.counters;
        let malformed = c.malformed.load(std::sync::atomic::Ordering::Relaxed);
        format!(
            "ok osc listening=udp:{} packets={} applied={} refused={} malformed={} batch={}@{} last={}",
            s.addr,
            c.packets.load(std::sync::atomic::Ordering::Relaxed),
            self.applied,
            self.refused,
            malformed,
            self.last_batch.0,
            self.last_batch.1,
            self.last_osc.as_deref().unwrap_or("none"),
        )
    }

    /// The console's `tempo` answer at scene time `time`.
    pub fn tempo_answer(&self, time: f64) -> String {
        let b = self.tempo.beat_at(time);
        format!(
            "ok tempo bpm={:.2} beat={:.3} phase={:.3} bar={} source={}",
            b.bpm,
            b.beats,
            b.phase,
            b.bar,
            self.tempo.source.word()
        )
    }

    /// Report malformed packets in the log, once a second at most.
    fn log_malformed(&mut self, now: Instant) {
        let Some(s) = &self.osc else { return };
        let total = s
            .counters
            .malformed
            .load(std::sync::atomic::Ordering::Relaxed);
        let recent = self
            .malformed_log_at
            .is_some_and(|t| (now - t).as_secs_f64() < 1.0);
        if total > self.malformed_logged && !recent {
            let last = s
                .counters
                .last_error
                .lock()
                .map(|e| e.clone())
                .unwrap_or_default();
            super::log::line(format_args!(
                "osc: {} malformed packet(s) ignored ({total} in all; last: {last})",
                total - self.malformed_logged
            ));
            self.malformed_logged = total;
            self.malformed_log_at = Some(now);
        }
    }
}

/// A message as the console shows it: the address and its arguments.
fn describe(m: &Message) -> String {
    // One word, so the console's `last=` field stays whole.
    let args: Vec<String> = m
        .args
        .iter()
        .map(|a| format!("{a:?}").replace(' ', ""))
        .collect();
    let address = m.address.replace(char::is_whitespace, "_");
    if args.is_empty() {
        address
    } else {
        format!("{address}({})", args.join(","))
    }
}

impl Session {
    /// A packet arrived: its messages wait for the frame they are due in.
    pub fn osc_received(&mut self, packet: Packet) {
        self.stage.due.extend(route::flatten(packet));
    }

    /// At the start of a frame: apply the messages that are due (each bundle whole) and
    /// report malformed packets.
    pub fn stage_step(&mut self, now: Instant) {
        let wall = SystemTime::now();
        let (ready, later): (Vec<_>, Vec<_>) = std::mem::take(&mut self.stage.due)
            .into_iter()
            .partition(|(due, _)| due.is_none_or(|t| t <= wall));
        self.stage.due = later;
        let mut batch = 0;
        for (_, messages) in ready {
            for m in messages {
                self.osc_apply(&m, now);
                batch += 1;
            }
        }
        if batch > 0 {
            self.stage.last_batch = (batch, self.clock.frame);
        }
        self.stage.log_malformed(now);
    }

    /// Whether OSC messages wait for a later time (the window wakes for them).
    pub fn stage_deadline(&self) -> Option<Instant> {
        let wall = SystemTime::now();
        self.stage
            .due
            .iter()
            .map(|(due, _)| {
                let wait = due
                    .and_then(|t| t.duration_since(wall).ok())
                    .unwrap_or_default();
                Instant::now() + wait
            })
            .min()
    }

    fn osc_apply(&mut self, m: &Message, now: Instant) {
        let result = route::route(m, &self.stage.renames).map_err(|e| e.to_string());
        let outcome = result.and_then(|action| self.stage_action(action, now));
        let text = describe(m);
        match outcome {
            Ok(None) => {
                self.stage.applied += 1;
                self.stage.last_osc = Some(format!("{text}:ok"));
            }
            Ok(Some(warning)) => {
                self.stage.applied += 1;
                super::log::line(format_args!("osc: warning: {warning}"));
                self.stage.last_osc = Some(format!("{text}:clamped"));
            }
            Err(e) => {
                self.stage.refused += 1;
                super::log::line(format_args!("osc: {text}: {e}"));
                self.stage.last_osc = Some(format!("{text}:refused"));
            }
        }
    }

    /// Carry out what a live message asks; `Ok(Some(w))`: done with a warning.
    pub(super) fn stage_action(
        &mut self,
        action: Action,
        now: Instant,
    ) -> Result<Option<String>, String> {
        let time = self.clock.time;
        match action {
            Action::Set(name, _) if self.builds.compiled_out.contains(&name) => Err(format!(
                "{name} is compiled out by the enabled effects; turn its effect on first"
            )),
            Action::Set(name, numbers) => marchlab_stage::control::set_from_numbers(
                &mut self.config,
                &self.builds.specs,
                &name,
                &numbers,
            ),
            Action::Preset(name) => {
                let file = self.project.preset_path(&name);
                let c = marchlab_scene::scene::SceneConfig::from_preset(&file)
                    .map_err(|e| e.to_string())?;
                self.load_config(c);
                self.request_build(false);
                Ok(None)
            }
            Action::Time(t) => {
                self.clock.time = t;
                self.stage.tempo.time_set(t);
                Ok(None)
            }
            Action::Tempo(bpm) => self
                .stage
                .tempo
                .set_bpm(bpm, time, TempoSource::Osc)
                .map(|_| None)
                .map_err(|e| e.to_string()),
            Action::Tap => {
                self.tap(now);
                Ok(None)
            }
            Action::Play => {
                self.clock.paused = false;
                Ok(None)
            }
            Action::Pause => {
                self.clock.paused = true;
                Ok(None)
            }
        }
    }

    /// A tap of tap tempo (the B key, `tempo tap`, `/marchlab/tap`).
    pub fn tap(&mut self, now: Instant) {
        let wall = now
            .saturating_duration_since(self.stage.epoch)
            .as_secs_f64();
        if let Some(bpm) = self.stage.tempo.tap(wall, self.clock.time) {
            super::log::line(format_args!("tempo: {bpm:.1} BPM (tap)"));
        }
    }

    /// The console's `tempo`: answer with the tempo and beat after what it asks.
    pub(super) fn tempo_command(&mut self, t: super::console::TempoCommand) {
        use super::console::TempoCommand;
        let time = self.clock.time;
        match t {
            TempoCommand::Show => {}
            TempoCommand::Tap => self.tap(Instant::now()),
            TempoCommand::Set(bpm) => {
                if let Err(e) = self.stage.tempo.set_bpm(bpm, time, TempoSource::Set) {
                    return self.reply(&format!("error: {e}"));
                }
            }
        }
        let answer = self.stage.tempo_answer(time);
        self.reply(&answer);
    }

    /// Answer a pending `wait-osc` once that many messages are handled and shown (called
    /// after a frame is presented), or when its time is up.
    pub fn check_osc(&mut self, now: Instant) {
        let Some((target, deadline)) = self.console.wait_osc else {
            return;
        };
        let handled = self.stage.applied + self.stage.refused;
        // A preset switch is handled once its program is built and drawn.
        if handled >= target && !self.live.building() {
            self.console.wait_osc = None;
            let answer = self.stage.osc_answer();
            self.reply(&answer);
        } else if now >= deadline {
            self.console.wait_osc = None;
            self.reply(&format!(
                "error: timeout (handled={handled} of {target}; is --osc set and the sender on that port?)"
            ));
        } else {
            return;
        }
        self.pump();
    }

    /// The preset's `[osc]` renames and `[midi]` bindings (none for a shader or project).
    pub fn stage_from_preset(&mut self) {
        self.stage.renames = self
            .config
            .preset()
            .map(|(_, p)| p.osc.clone())
            .unwrap_or_default();
        self.midi_bindings();
    }

    /// A build finished: count a failure, or start the clock of the good build.
    pub fn stage_build(&mut self, failed: bool) {
        if failed {
            self.stage.compile_failures = self.stage.compile_failures.saturating_add(1);
        } else {
            self.stage.compile_failures = 0;
            self.stage.good_build_at = Instant::now();
        }
    }
}
