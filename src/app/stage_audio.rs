//! Sound in for the window: the capture starts when the scene asks for it (an `@audio`
//! uniform, a Shadertoy `mic` channel) or `--audio-in` names a device; each frame analyses
//! its latest samples, sets the `@audio` uniforms and fills the `mic` channels' texture. No
//! device: one log line, and silence.

use std::time::Instant;

use marchlab_shader::{UniformValue, Widget};
use marchlab_stage::audio::analysis::{Analysis, Followers};
use marchlab_stage::audio::capture::Capture;

use super::session::Session;

/// The sound in's state between frames.
#[derive(Default)]
pub struct AudioIn {
    /// The device asked for (`None`: the system's default).
    pub device: Option<String>,
    /// The running capture.
    pub capture: Option<Capture>,
    /// The last frame's analysis.
    pub last: Option<Analysis>,
    /// Seconds captured in all, as of the last frame.
    pub captured_s: f64,
    /// The `@audio` uniforms' values as of the last frame.
    pub values: Vec<(String, f64)>,
    followers: Followers,
}

impl AudioIn {
    /// Start capturing (once).
    fn start(&mut self) {
        if self.capture.is_none() {
            let device = self.device.clone().unwrap_or_else(|| "default".into());
            self.capture = Some(Capture::start(&device));
        }
    }

    /// The console's `audio-in` answer.
    pub fn answer(&self) -> String {
        let Some(c) = &self.capture else {
            return "ok audio-in off (no @audio uniform or mic channel in the scene; start with --audio-in NAME)"
                .into();
        };
        let (_, _, open) = c.latest();
        let (level, peak) = self
            .last
            .as_ref()
            .map_or((0.0, 0.0), |a| (a.level, a.peak_hz));
        let values: Vec<String> = self
            .values
            .iter()
            .map(|(n, v)| format!("{n}={v:.4}"))
            .collect();
        format!(
            "ok audio-in device={} open={open} captured_s={:.2} level={level:.4} peak_hz={peak:.1}{}{}",
            c.device,
            self.captured_s,
            if values.is_empty() { "" } else { " " },
            values.join(" ")
        )
    }
}

impl Session {
    /// At the start of a frame: analyse the sound in and set the `@audio` uniforms.
    pub fn audio_step(&mut self, dt: f64) {
        if self.wants_audio() {
            self.audio.start();
        }
        let Some(c) = &self.audio.capture else { return };
        for line in c.take_log() {
            super::log::line(format_args!("{line}"));
        }
        let (samples, total, _) = c.latest();
        let rate = c.rate();
        let a = Analysis::of(&samples, rate);
        let values = self.audio.followers.step(&self.builds.specs, &a, dt);
        for (name, v) in &values {
            self.config
                .values
                .insert(name.clone(), UniformValue::Float(*v));
        }
        self.audio.values = values;
        self.engine.set_mic(&a.texture);
        // Most scenes have none: nothing is copied then.
        let inputs = self.engine.isf_audio().to_vec();
        for (name, fft, width) in inputs {
            let texels = marchlab_stage::audio::isf::texels(&samples, &a, fft, width);
            self.engine.set_isf_audio(&name, &texels);
        }
        self.audio.last = Some(a);
        self.audio.captured_s = total as f64 / rate;
    }

    /// Whether the scene (an `@audio` uniform, a `mic` channel) or `--audio-in` asks for the
    /// sound in.
    fn wants_audio(&self) -> bool {
        self.audio.device.is_some()
            || self.engine.wants_mic()
            || !self.engine.isf_audio().is_empty()
            || self
                .builds
                .specs
                .iter()
                .any(|s| matches!(s.widget, Widget::Audio(_)))
    }

    /// Answer a pending `wait-audio` once that many seconds were captured and a frame was
    /// drawn with them (called after a frame is presented), or when its time is up.
    pub fn check_audio(&mut self, now: Instant) {
        let Some((seconds, deadline)) = self.console.wait_audio else {
            return;
        };
        if self.audio.capture.is_none() && !self.wants_audio() {
            self.console.wait_audio = None;
            self.reply("error: no sound in: the scene has no @audio uniform or mic channel (or start with --audio-in NAME)");
        } else if self.audio.captured_s >= seconds {
            self.console.wait_audio = None;
            let answer = self.audio.answer();
            self.reply(&answer);
        } else if now >= deadline {
            self.console.wait_audio = None;
            let open = self.audio.capture.as_ref().is_some_and(|c| c.latest().2);
            self.reply(&format!(
                "error: timeout (captured_s={:.2} of {seconds}; device open={open})",
                self.audio.captured_s
            ));
        } else {
            return;
        }
        self.pump();
    }

    /// Answer a pending `wait-level` once a presented frame's sound-in level (the RMS that
    /// `@audio(level)` follows) reaches it, or when its time is up.
    pub fn check_level(&mut self, now: Instant) {
        let Some((level, deadline)) = self.console.wait_level else {
            return;
        };
        let heard = self.audio.last.as_ref().map_or(0.0, |a| a.level);
        if self.audio.capture.is_none() && !self.wants_audio() {
            self.console.wait_level = None;
            self.reply("error: no sound in: the scene has no @audio uniform or mic channel (or start with --audio-in NAME)");
        } else if heard >= level {
            self.console.wait_level = None;
            let answer = self.audio.answer();
            self.reply(&answer);
        } else if now >= deadline {
            self.console.wait_level = None;
            self.reply(&format!(
                "error: timeout (level={heard:.4}, waiting for {level})"
            ));
        } else {
            return;
        }
        self.pump();
    }
}
