//! MIDI in the window: the JACK input starts when `--midi` is given or the preset binds a
//! control in `[midi]`; what arrives is applied at the start of the next frame (knobs move
//! controls through their ranges, notes press checkboxes, program changes open presets,
//! the clock drives the tempo). Learn: arm a control, move a knob, it is bound.

use std::collections::BTreeMap;
use std::sync::Arc;
use std::time::Instant;

use marchlab_stage::midi::input::Input;
use marchlab_stage::midi::map::{Action, Mapper, Source};
use marchlab_stage::midi::message::Parser;
use marchlab_stage::tempo::TempoSource;

use super::session::Session;

/// Hands received bytes to the event loop.
pub type Notify = Arc<dyn Fn(Vec<u8>, Instant) + Send + Sync>;

/// MIDI's state between frames.
#[derive(Default)]
pub struct MidiIn {
    /// `--midi`: `Some(None)` every source, `Some(Some(name))` those named like it.
    pub wanted: Option<Option<String>>,
    /// The running input.
    pub input: Option<Input>,
    /// Where the input's bytes go (set when the window opens).
    pub notify: Option<Notify>,
    /// The bindings (the preset's `[midi]` and what was learnt) and learn mode.
    pub mapper: Mapper,
    /// Bindings learnt since the preset was opened: they stay over a reload of it.
    pub learnt: BTreeMap<String, Source>,
    /// The preset they were learnt in.
    learnt_in: Option<std::path::PathBuf>,
    parser: Parser,
    /// Bytes received and when, applied at the next frame.
    pending: Vec<(Vec<u8>, Instant)>,
    /// Messages handled in all.
    pub handled: u64,
    /// The last message and what came of it.
    pub last: Option<String>,
}

/// A binding as one console word: `uBlend=cc1@ch2`.
fn word(name: &str, source: &Source) -> String {
    format!(
        "{name}={}",
        source.to_string().replace(" ch ", "@ch").replace(' ', "")
    )
}

impl MidiIn {
    /// The console's `midi` answer.
    pub fn answer(&self) -> String {
        let Some(input) = &self.input else {
            return "ok midi off (start with --midi [PORT], or bind controls in the preset's [midi])"
                .into();
        };
        let st = input.status();
        let list = |v: Vec<String>| {
            if v.is_empty() {
                "none".to_string()
            } else {
                v.join(",")
            }
        };
        let bindings = self
            .mapper
            .bindings
            .iter()
            .map(|(n, s)| word(n, s))
            .collect();
        let mut out = format!(
            "ok midi input={} connected={} received={} handled={} bindings={} learn={} last={}",
            st.port.as_deref().unwrap_or("none"),
            list(st.connected),
            input.events(),
            self.handled,
            list(bindings),
            self.mapper.learn.as_deref().unwrap_or("none"),
            self.last.as_deref().unwrap_or("none"),
        );
        if let Some(p) = st.problem {
            out.push_str(" problem=");
            out.push_str(&p);
        }
        out
    }
}

impl Session {
    /// Bytes arrived from the MIDI input: applied at the next frame.
    pub fn midi_received(&mut self, bytes: Vec<u8>, at: Instant) {
        self.midi.pending.push((bytes, at));
    }

    /// The preset's `[midi]` bindings, with what was learnt in it on top.
    pub fn midi_bindings(&mut self) {
        let preset = self.config.preset();
        let file = preset.map(|(f, _)| f.to_path_buf());
        let mut bindings = preset.map(|(_, p)| p.midi.clone()).unwrap_or_default();
        if self.midi.learnt_in != file {
            self.midi.learnt.clear();
            self.midi.learnt_in = file;
        }
        bindings.extend(self.midi.learnt.clone());
        self.midi.mapper.bindings = bindings;
    }

    fn wants_midi(&self) -> bool {
        self.midi.wanted.is_some() || !self.midi.mapper.bindings.is_empty()
    }

    /// At the start of a frame: start the input if it is wanted, pass on its log, and
    /// apply what arrived.
    pub fn midi_step(&mut self) {
        if self.midi.input.is_none() && self.wants_midi() {
            if let Some(notify) = self.midi.notify.clone() {
                let wanted = self.midi.wanted.clone().flatten();
                self.midi.input = Some(Input::start(None, wanted, move |bytes, at| {
                    notify(bytes.to_vec(), at)
                }));
            }
        }
        if let Some(input) = &self.midi.input {
            for line in input.take_log() {
                super::log::line(format_args!("{line}"));
            }
        }
        for (bytes, at) in std::mem::take(&mut self.midi.pending) {
            for m in self.midi.parser.feed(&bytes) {
                let text = m.describe();
                let mut outcome = "ok".to_string();
                for action in self.midi.mapper.handle(m) {
                    // Clock ticks are timed by when they came, not by the frame.
                    if let Err(e) = self.midi_action(action, at) {
                        if self.midi.last.as_deref() != Some(&format!("{text}:refused")) {
                            super::log::line(format_args!("midi: {text}: {e}"));
                        }
                        outcome = "refused".into();
                    }
                }
                self.midi.handled += 1;
                self.midi.last = Some(format!("{text}:{outcome}"));
            }
        }
    }

    fn midi_action(&mut self, action: Action, now: Instant) -> Result<(), String> {
        let wall = now
            .saturating_duration_since(self.stage.epoch)
            .as_secs_f64();
        let time = self.clock.time;
        match action {
            Action::Set(name, _) if self.builds.compiled_out.contains(&name) => Err(format!(
                "{name} is compiled out by the enabled effects; turn its effect on first"
            )),
            Action::Set(name, unit) => marchlab_stage::control::set_from_unit(
                &mut self.config,
                &self.builds.specs,
                &name,
                unit,
            ),
            Action::Program(n) => {
                let presets = self.program_presets();
                let file = presets.get(usize::from(n)).ok_or_else(|| {
                    format!(
                        "program {n} has no preset ({} in the set: program 0 opens the first by name)",
                        presets.len()
                    )
                })?;
                let file = file.to_string_lossy().into_owned();
                self.stage_action(marchlab_stage::osc::route::Action::Preset(file), now)
                    .map(|_| ())
            }
            Action::Clock => {
                let was = self.stage.tempo.source;
                if self.stage.tempo.clock_tick(wall, time).is_some()
                    && was != TempoSource::MidiClock
                {
                    super::log::line(format_args!(
                        "tempo: following MIDI clock ({:.1} BPM)",
                        self.stage.tempo.bpm()
                    ));
                }
                Ok(())
            }
            Action::Start => {
                self.stage.tempo.clock_start();
                Ok(())
            }
            Action::Continue | Action::Stop => {
                self.stage.tempo.clock_reset();
                Ok(())
            }
            Action::Learned(name, source) => {
                super::log::line(format_args!("midi: learnt {name} <- {source}"));
                self.midi.learnt.insert(name, source);
                Ok(())
            }
        }
    }

    /// The set program changes choose from, sorted by name: the presets in the open
    /// preset's folder (a performer's set), else the project's.
    fn program_presets(&self) -> Vec<std::path::PathBuf> {
        let folder = self
            .config
            .preset()
            .and_then(|(f, _)| f.parent().map(std::path::Path::to_path_buf));
        let Some(folder) = folder else {
            return self
                .project
                .preset_files()
                .into_iter()
                .map(|(_, f)| f)
                .collect();
        };
        let folder = if folder.as_os_str().is_empty() {
            std::path::PathBuf::from(".")
        } else {
            folder
        };
        let mut files: Vec<_> = std::fs::read_dir(&folder)
            .into_iter()
            .flatten()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        files.sort();
        files
    }

    /// Arm `name` for learning (the next knob or key moved is bound to it), or stop.
    pub fn midi_learn(&mut self, name: Option<String>) -> Result<(), String> {
        if let Some(n) = &name {
            let spec = self
                .builds
                .specs
                .iter()
                .find(|s| &s.name == n)
                .ok_or_else(|| {
                    let known: Vec<&str> =
                        self.builds.specs.iter().map(|s| s.name.as_str()).collect();
                    format!("unknown uniform `{n}`; known: {}", known.join(", "))
                })?;
            if matches!(spec.widget, marchlab_shader::Widget::Audio(_)) {
                return Err(format!(
                    "{n} follows the sound in (@audio); it cannot also follow MIDI"
                ));
            }
            // Learning needs the input running.
            if self.midi.wanted.is_none() {
                self.midi.wanted = Some(None);
            }
        }
        self.midi.mapper.learn = name;
        Ok(())
    }

    /// The console's `midi`: answer with the input's state after what it asks.
    pub(super) fn midi_command(&mut self, m: super::console::MidiCommand) {
        use super::console::MidiCommand;
        let learn = match m {
            MidiCommand::Show => None,
            MidiCommand::Learn(name) => Some(Some(name)),
            MidiCommand::LearnOff => Some(None),
        };
        if let Some(name) = learn {
            if let Err(e) = self.midi_learn(name) {
                return self.reply(&format!("error: {e}"));
            }
            // The input starts at the next frame; the answer comes now.
        }
        let answer = self.midi.answer();
        self.reply(&answer);
    }

    /// Answer a pending `wait-midi` once that many messages are handled and shown (called
    /// after a frame is presented), or when its time is up.
    pub fn check_midi(&mut self, now: Instant) {
        let Some((target, deadline)) = self.console.wait_midi else {
            return;
        };
        if self.midi.handled >= target && !self.live.building() {
            self.console.wait_midi = None;
            let answer = self.midi.answer();
            self.reply(&answer);
        } else if now >= deadline {
            self.console.wait_midi = None;
            self.reply(&format!(
                "error: timeout (handled={} of {target}; is a MIDI source connected? see `midi`)",
                self.midi.handled
            ));
        } else {
            return;
        }
        self.pump();
    }
}
