//! The console side of a session: queueing command lines, answering each with exactly one
//! `ok` / `error:` line on stdout, and holding answers back while a screenshot, a reload or a
//! `wait-reload` is pending (a `record`'s answer comes when its file is written, while later
//! commands are answered).

use crate::app::console::ConsoleError;
use std::time::Instant;

use super::console::{self, Command};
use super::session::Session;
use marchlab_render::progressive::TaaMode;
use marchlab_scene::scene::SceneConfig;

impl Session {
    pub(super) fn reply(&mut self, line: &str) {
        use std::io::Write;
        let mut out = std::io::stdout().lock();
        let _ = writeln!(out, "{line}");
        let _ = out.flush();
        self.live.answered();
    }

    fn blocked(&self) -> bool {
        self.live.blocks_console()
            || self.frames.converged_deadline().is_some()
            || self.console.screenshots.iter().any(|(_, console)| *console)
            || !self.console.window_shots.is_empty()
            || !self.console.output_shots.is_empty()
            || self.console.resize_ack.is_some()
            || self.console.wait_frames.is_some()
            || self.console.wait_osc.is_some()
            || self.console.wait_audio.is_some()
            || self.console.wait_midi.is_some()
            || self.console.wait_level.is_some()
            || self.console.wait_sound.is_some()
            // A recording answers when its file is written; the console keeps answering
            // meanwhile. Only its start (the next frame) holds the queue.
            || self.motion.pending.is_some()
            || self.inspector.shown_answer.is_some()
    }

    /// Answer a pending `wait-frames` once its frames are drawn (or its time is up).
    pub fn check_frames(&mut self, now: Instant) {
        let Some((target, deadline)) = self.console.wait_frames else {
            return;
        };
        if self.clock.frame >= target {
            self.console.wait_frames = None;
            self.reply(&format!("ok frames={}", self.clock.frame));
        } else if now >= deadline {
            self.console.wait_frames = None;
            let why = if self.frames.idle() {
                "the window is idle: nothing changes"
            } else {
                "frames are slow"
            };
            self.reply(&format!(
                "error: timeout (frames={}; {why})",
                self.clock.frame
            ));
        } else {
            return;
        }
        self.pump();
    }

    /// Answer a pending `wait-sound` once that much sound has gone to the device (or its
    /// time is up).
    pub fn check_sound(&mut self, now: Instant) {
        let Some((want, deadline)) = self.console.wait_sound else {
            return;
        };
        let written = self.sound.written_s();
        if written >= want {
            self.reply(&format!("ok sound written={written:.2}"));
        } else if now >= deadline {
            let why = if self.clock.time >= super::sound::SECONDS as f64 {
                "the sound ended at 180 s, Shadertoy's length; `time 0` plays it again"
            } else if self.clock.paused {
                "time is paused"
            } else {
                "the device takes sound slowly"
            };
            self.reply(&format!(
                "error: timeout (sound written={written:.2}; {why})"
            ));
        } else {
            return;
        }
        self.console.wait_sound = None;
        self.pump();
    }

    /// The window is `size` at `now`: answer a pending `resize` that it matches, or that
    /// the window manager did not grant in time.
    pub fn check_resize(&mut self, size: (u32, u32), now: Instant) {
        let Some((want, deadline)) = self.console.resize_ack else {
            return;
        };
        if size == want {
            self.console.resize_ack = None;
            self.reply("ok");
        } else if now >= deadline {
            self.console.resize_ack = None;
            self.reply(&format!(
                "error: resize: the window is {}x{}, not {}x{} (the window manager kept its size)",
                size.0, size.1, want.0, want.1
            ));
        } else {
            return;
        }
        self.pump();
    }

    /// A console line arrived (`Err`: it was not UTF-8).
    pub fn console(&mut self, line: Result<String, ConsoleError>) {
        self.console.queue.push_back(line);
        self.pump();
    }

    pub(super) fn pump(&mut self) {
        while !self.blocked() {
            let Some(line) = self.console.queue.pop_front() else {
                break;
            };
            self.handle(&line);
        }
    }

    fn handle(&mut self, line: &Result<String, ConsoleError>) {
        let line = match line {
            Ok(l) => l,
            Err(e) => return self.reply(&format!("error: {e}")),
        };
        let cmd = match console::parse(line) {
            Ok(c) => c,
            Err(e) => return self.reply(&format!("error: {e}")),
        };
        if cmd.may_change_image() {
            // Not converged until a frame has looked at the new state (a `wait-converged`
            // right after must not answer for the image before the change).
            self.frames.restart();
        }
        // A console command never ends the window: a bug inside one is its error answer.
        let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.dispatch(cmd)));
        if let Err(panic) = run {
            let why = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            let word = line.split_whitespace().next().unwrap_or("");
            self.reply(&format!(
                "error: `{word}` failed inside marchlab ({why}); the window goes on: please report it"
            ));
        }
    }

    /// The table from a console command to what it does (each answers, or holds its answer
    /// until what it waits for happens).
    fn dispatch(&mut self, cmd: Command) {
        match cmd {
            Command::Screenshot(path) => self.request_screenshot(Some(path)),
            Command::ScreenshotWindow(path) => self.console.window_shots.push(path),
            Command::ScreenshotOutput(_, _) if !self.ui.output_window => {
                self.reply("error: no output window; start with run --output-window [MONITOR]")
            }
            Command::ScreenshotOutput(path, control) => {
                self.console.output_shots.push(path);
                self.console.window_shots.extend(control);
            }
            Command::Overlay(on) => {
                self.ui.hidden = !on;
                self.reply("ok");
            }
            Command::Set(name, _) if self.builds.compiled_out.contains(&name) => self.reply(&format!(
                "error: {name} is compiled out by the enabled effects; turn its effect on first (effect NAME on)"
            )),
            Command::Set(name, value) => match self.config.set_value(&self.builds.specs, &name, &value) {
                Ok(note) => match note.warning(&name, &value) {
                    None => self.reply("ok"),
                    Some(w) => self.reply(&format!("ok warning: {w}")),
                },
                Err(e) => self.reply(&format!("error: {e}")),
            },
            Command::Preset(name) => {
                let file = self.project.preset_path(&name);
                match SceneConfig::from_preset(&file) {
                    Ok(c) => {
                        self.load_config(c);
                        self.request_build(true);
                    }
                    Err(e) => self.reply(&format!("error: {e}")),
                }
            }
            Command::Effect(name, on) => {
                let before = self.config.effects.clone();
                self.set_effect(name, on);
                if let Some(e) = self.config.project_option_error() {
                    // Refused before a build: the program on screen stays as it is.
                    self.config.effects = before;
                    return self.reply(&format!("error: {e}"));
                }
                self.request_build(true);
            }
            Command::Marcher(feature, on) => {
                let before = self.config.marcher.clone();
                self.set_marcher(feature, on);
                if let Some(e) = self.config.project_option_error() {
                    self.config.marcher = before;
                    return self.reply(&format!("error: {e}"));
                }
                self.request_build(true);
            }
            Command::Camera(pos, yaw, pitch) => {
                self.config.camera.position = glam::DVec3::from_array(pos);
                self.config.camera.yaw = yaw;
                self.config.camera.pitch = pitch;
                self.reply("ok");
            }
            Command::PathKey => {
                let n = self.path_key();
                self.reply(&format!("ok keys={n}"));
            }
            Command::PathClear => {
                self.path_clear();
                self.reply("ok keys=0");
            }
            Command::PathPlay(on) => match self.path_play(on) {
                Ok(()) => self.reply("ok"),
                Err(e) => self.reply(&format!("error: {e}")),
            },
            // Started by the next frame, which knows the window's size.
            Command::Record(spec) => self.motion.pending = Some(spec),
            Command::ExportShadertoy(path, force) => match self.export_shadertoy(&path, force) {
                Ok(done) => self.reply(&format!("ok {done}")),
                Err(e) => self.reply(&format!("error: {}", format!("{e:#}").replace('\n', " "))),
            },
            Command::SavePreset(path) => match self.save_preset(&path) {
                Ok(()) => self.reply(&format!("ok {}", path.display())),
                Err(e) => self.reply(&format!("error: {e}")),
            },
            Command::Resize(w, h) => {
                // Answered once the window has the size (`check_resize`): a script's next
                // command sees it.
                self.console.resize = Some((w, h));
                self.console.resize_ack =
                    Some(((w, h), Instant::now() + std::time::Duration::from_secs(5)));
            }
            Command::Time(t) => {
                self.clock.time = t;
                self.stage.tempo.time_set(t);
                self.reply("ok");
            }
            Command::WaitOsc(n, secs) => {
                let deadline = Instant::now() + std::time::Duration::from_secs_f64(secs);
                self.console.wait_osc = Some((n, deadline));
                self.check_osc(Instant::now());
            }
            Command::WaitAudio(secs, timeout) => {
                let deadline = Instant::now() + std::time::Duration::from_secs_f64(timeout);
                self.console.wait_audio = Some((secs, deadline));
                self.check_audio(Instant::now());
            }
            Command::AudioIn => {
                let answer = self.audio.answer();
                self.reply(&answer);
            }
            Command::WaitMidi(n, secs) => {
                let deadline = Instant::now() + std::time::Duration::from_secs_f64(secs);
                self.console.wait_midi = Some((n, deadline));
                self.check_midi(Instant::now());
            }
            Command::Midi(m) => self.midi_command(m),
            Command::WaitLevel(level, secs) => {
                let deadline = Instant::now() + std::time::Duration::from_secs_f64(secs);
                self.console.wait_level = Some((level, deadline));
                self.check_level(Instant::now());
            }
            Command::Osc => {
                let answer = self.stage.osc_answer();
                self.reply(&answer);
            }
            Command::Tempo(t) => self.tempo_command(t),
            Command::Key(code, down) => {
                self.engine.key(code, down);
                self.reply("ok");
            }
            Command::Pause => {
                self.clock.paused = true;
                self.reply("ok");
            }
            Command::Play => {
                self.clock.paused = false;
                self.reply("ok");
            }
            Command::WaitReload(secs) => {
                let a = self.live.wait_reload(secs, Instant::now());
                self.apply(a, &mut None);
            }
            Command::UiRect(name) => {
                let line = self.ui.rects.answer(&name);
                self.reply(&line);
            }
            Command::Fps => {
                let line = self.fps_line();
                self.stats.max_compile_frame_ms = 0.0;
                self.reply(&line);
            }
            Command::Diagnostics => {
                let line = self.diagnostics_line();
                self.reply(&line);
            }
            Command::FrameLog => {
                let line = self.frame_log_line();
                self.reply(&line);
            }
            Command::Budget(ms) => {
                self.frames.set_budget(ms);
                self.reply("ok");
            }
            Command::Scale(s) => {
                self.frames.pin_scale(s);
                self.reply("ok");
            }
            Command::WaitConverged(secs) => {
                // `secs` is 0..MAX_WAIT_S (console::parse refuses anything else).
                self.frames
                    .wait_converged(Instant::now() + std::time::Duration::from_secs_f64(secs));
                self.check_converged(Instant::now());
            }
            Command::WaitFrames(n, secs) => {
                let target = self.clock.frame.saturating_add(n as i32);
                let deadline = Instant::now() + std::time::Duration::from_secs_f64(secs);
                self.console.wait_frames = Some((target, deadline));
            }
            Command::Sound => {
                let line = format!("ok {}", self.sound.state());
                self.reply(&line);
            }
            Command::WaitSound(secs, timeout) => {
                if self.sound.playing() {
                    let deadline = Instant::now() + std::time::Duration::from_secs_f64(timeout);
                    self.console.wait_sound = Some((secs, deadline));
                } else {
                    let line = format!("error: no sound is playing ({})", self.sound.state());
                    self.reply(&line);
                }
            }
            Command::Inspect(x, y) => self.answer_inspect(x, y),
            Command::Numerics => self.answer_numerics(),
            Command::Taa(mode) => {
                self.frames.set_taa(mode);
                self.reply("ok");
            }
            Command::RecordCancel => {
                if self.cancel_recording("cancelled") {
                    self.reply("ok");
                } else {
                    self.reply("error: record-cancel: no recording is running");
                }
            }
            Command::Quit => {
                self.cancel_recording("cancelled by quit");
                self.reply("ok");
                self.console.quit = true;
            }
        }
    }

    /// `diagnostics`: the count, whether the image is stale, then each message on the line.
    fn diagnostics_line(&self) -> String {
        let shown: Vec<&String> = self
            .builds
            .diagnostics
            .iter()
            .chain(&self.sound.error)
            .collect();
        let mut line = format!("ok count={} stale={}", shown.len(), self.builds.stale);
        for d in shown {
            line.push_str(" | ");
            line.push_str(&d.replace('\n', " "));
        }
        line
    }

    /// `frame-log`: `ms:c` of each frame of the last 5 s.
    fn frame_log_line(&self) -> String {
        let log: Vec<String> = self
            .stats
            .frame_ms
            .iter()
            .map(|(_, ms, c)| format!("{ms:.2}:{}", u8::from(*c)))
            .collect();
        format!("ok {}", log.join(","))
    }

    /// Median and latest frame figures as one `ok` line.
    pub fn fps_line(&self) -> String {
        let recent: Vec<f64> = self.stats.frame_ms.iter().map(|(_, ms, _)| *ms).collect();
        let s = marchlab_lab::stats::Summary::of(&recent);
        let f = self.frames.status();
        let span = match (self.stats.frame_ms.front(), self.stats.frame_ms.back()) {
            (Some(a), Some(b)) if self.stats.frame_ms.len() > 1 => {
                (b.0 - a.0).as_secs_f64() / (self.stats.frame_ms.len() - 1) as f64
            }
            _ => f64::NAN,
        };
        let gpu = self
            .stats
            .gpu_ms
            .map(|g| format!("{g:.2}"))
            .unwrap_or_else(|| "n/a".into());
        // Before the first timed frame every figure reads 0, never NaN (scripts parse them).
        let z = |v: f64| if v.is_finite() { v } else { 0.0 };
        let (evals, steps) = self.stats.evals_steps.unwrap_or((0.0, 0.0));
        let (evals, steps) = (z(evals), z(steps));
        format!(
            "ok fps={:.1} frame_ms={:.2} median_ms={:.2} p95_ms={:.2} max_ms={:.2} max_compile_frame_ms={:.2} gpu_ms={gpu} compile_ms={:.0} evals_per_pixel={evals:.1} steps_per_pixel={steps:.1} frames={} reloads={} cached_programs={} prefetch_pending={} scale={:.3} samples={} bands={} idle={} top_up={:.2} sdf_counters={} taa={}",
            if span.is_finite() && span > 0.0 { 1.0 / span } else { 0.0 },
            z(recent.last().copied().unwrap_or(0.0)),
            z(s.median_ms),
            z(s.p95_ms),
            z(s.max_ms),
            self.stats.max_compile_frame_ms,
            self.builds.compile_ms,
            self.clock.frame,
            self.live.outcomes(),
            self.engine.cached_programs(),
            self.builds.worker.prefetch_pending(),
            f.scale,
            f.samples,
            f.bands,
            self.frames.idle(),
            f.top_up,
            // Without marchlab's marcher the evaluations read 0 and are not a figure.
            if marchlab_render::inspect::require_marcher(&self.engine).is_ok() {
                "yes"
            } else {
                "no"
            },
            match f.taa {
                TaaMode::Off => "off",
                TaaMode::NoFill => "nofill",
                TaaMode::On | TaaMode::Weight => "on",
            }
        )
    }
}
