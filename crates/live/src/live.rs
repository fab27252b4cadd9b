//! The live loop as a state machine: file events, build requests, build results and preset
//! reloads go in; "build", "install", "show these diagnostics", "log", "answer" come out.
//! It touches files (to hash them) but no GL and no window, so every race is a unit test.
//!
//! The invariant: after the last save, the program on screen is built from the bytes on
//! disk at that moment, or that build's error is shown. Content is tracked by what each
//! build actually read ([`Reads`]), never by re-reading after it; a build whose inputs
//! changed while it ran is discarded and run again.

use std::path::{Path, PathBuf};
use std::time::Instant;

use marchlab_scene::scene::SceneConfig;
use marchlab_shader::{Reads, Seen};

/// What the host must do, in order.
#[derive(Debug)]
pub enum Action {
    /// Build the current config as this generation (on the compile worker).
    Build {
        /// Replies carry it back; older ones are stale.
        generation: u64,
    },
    /// The preset file changed and parsed: use it, keeping the camera, values and view.
    ApplyPreset(Box<SceneConfig>),
    /// Install the program of the build just reported, and present it.
    Install,
    /// Throw the program of the build just reported away (stale or superseded).
    Discard,
    /// Show these diagnostics; `stale`: the image is from an older, good build.
    Diagnostics {
        /// One message per entry, `file:line: error: …` first.
        lines: Vec<String>,
        /// An older program keeps rendering.
        stale: bool,
    },
    /// A line for the log (stderr).
    Log(String),
    /// A console answer line (`ok …` / `error: …`).
    Answer(String),
}

/// How a build ended.
#[derive(Debug)]
pub enum Outcome {
    /// Linked and warmed; `compile_ms` is the worker's whole cost.
    Ok {
        /// Assemble + compile + link + warm draw (0 when cached).
        compile_ms: f64,
        /// Taken from the program cache.
        cached: bool,
    },
    /// Failed with these messages (first is the headline).
    Failed {
        /// The diagnostics.
        diagnostics: Vec<String>,
    },
}

/// A build asked for and not finished.
#[derive(Debug)]
struct Pending {
    generation: u64,
    /// Files whose change caused it (for the log); empty: a config change.
    files: Vec<PathBuf>,
    /// First event of the save it shows.
    saved_at: Option<Instant>,
    /// A save seen while it ran (the next build, if any, shows that one).
    later_save: Option<Instant>,
    /// A console command waits for its result.
    answer: bool,
    /// Effects, preset or view changed: the files alone do not describe it.
    config_changed: bool,
}

/// Installed, waiting for its first frame.
#[derive(Debug)]
struct Presenting {
    files: Vec<PathBuf>,
    saved_at: Option<Instant>,
    compile_ms: f64,
    cached: bool,
    answer: bool,
}

/// The reload bookkeeping of one window.
#[derive(Debug)]
pub struct LiveLoop {
    title: String,
    /// The preset file in use (canonical), when the scene is a preset.
    preset: Option<PathBuf>,
    /// What the newest finished attempt read: the program on screen, or the failure shown.
    shown: Reads,
    generation: u64,
    pending: Option<Pending>,
    presenting: Option<Presenting>,
    has_program: bool,
    started: bool,
    preset_broken: bool,
    answers: Answers,
    /// A file the shown result read was gone at the last event: if it is still gone then,
    /// it was deleted (or renamed away), and the build must see that.
    gone_check: Option<Instant>,
}

/// What the console has been told: reload outcomes so far, how many were answered, the
/// latest one's line, and a `wait-reload` deadline.
#[derive(Debug, Default)]
struct Answers {
    outcomes: u64,
    answered: u64,
    last: String,
    waiting: Option<Instant>,
}

/// How long a read file may stay gone before it counts as deleted: editors that save by
/// delete-and-recreate write the new file within milliseconds.
pub const GONE_GRACE: std::time::Duration = std::time::Duration::from_millis(300);

fn canonical(p: &Path) -> PathBuf {
    p.canonicalize().unwrap_or_else(|_| p.to_path_buf())
}

impl LiveLoop {
    /// For a scene titled `title`, from `preset` (a file) or a bare shader (`None`).
    pub fn new(title: &str, preset: Option<&Path>) -> Self {
        Self {
            title: title.to_string(),
            preset: preset.map(canonical),
            shown: Reads::default(),
            generation: 0,
            pending: None,
            presenting: None,
            has_program: false,
            started: false,
            preset_broken: false,
            answers: Answers::default(),
            gone_check: None,
        }
    }

    /// The opening build (asynchronous too: the window appears at once).
    pub fn start(&mut self) -> Vec<Action> {
        self.request(Vec::new(), None, false, true)
    }

    /// A new scene (console `preset NAME`): its file is watched from now on.
    pub fn switch(&mut self, title: &str, preset: Option<&Path>) {
        self.title = title.to_string();
        self.preset = preset.map(canonical);
        self.preset_broken = false;
    }

    /// Ask for a build of the current config (effect toggle, preset switch, a save).
    pub fn request(
        &mut self,
        mut files: Vec<PathBuf>,
        mut saved_at: Option<Instant>,
        mut answer: bool,
        mut config_changed: bool,
    ) -> Vec<Action> {
        self.generation += 1;
        if let Some(old) = self.pending.take() {
            // Superseded: the newer build reports (and answers) for it too.
            answer |= old.answer;
            config_changed |= old.config_changed;
            saved_at = old.later_save.or(old.saved_at).or(saved_at);
            for f in old.files {
                if !files.contains(&f) {
                    files.push(f);
                }
            }
        }
        self.pending = Some(Pending {
            generation: self.generation,
            files,
            saved_at,
            later_save: None,
            answer,
            config_changed,
        });
        vec![Action::Build {
            generation: self.generation,
        }]
    }

    /// The watcher saw `paths` change; `when` is the first event of the batch.
    pub fn files_changed(&mut self, paths: &[PathBuf], when: Instant) -> Vec<Action> {
        let relevant = paths
            .iter()
            .any(|p| self.shown.concerns(p) || self.preset.as_deref() == Some(p.as_path()));
        if let Some(p) = self.pending.as_mut() {
            // What the running build read is known only when it ends; it is checked then.
            p.later_save = Some(p.later_save.map_or(when, |t| t.min(when)));
            return Vec::new();
        }
        if !relevant || !self.started {
            return Vec::new();
        }
        let changed = self.shown.changed_on_disk();
        if changed.is_empty() {
            if !self.shown.gone_on_disk().is_empty() {
                self.gone_check = Some(when + GONE_GRACE);
            }
            return Vec::new();
        }
        self.gone_check = None;
        self.rebuild_for(changed, Some(when), false, false)
    }

    /// At `now`, files still gone since the grace began were deleted: build without them.
    fn check_gone(&mut self, now: Instant) -> Vec<Action> {
        match self.gone_check {
            Some(at) if now >= at && self.pending.is_none() => {}
            _ => return Vec::new(),
        }
        self.gone_check = None;
        let gone = self.shown.gone_on_disk();
        if gone.is_empty() {
            return Vec::new();
        }
        let mut out = vec![Action::Log(format!(
            "{} deleted; building without it",
            names(&gone)
        ))];
        out.extend(self.rebuild_for(gone, Some(now), false, false));
        out
    }

    /// Files changed: re-read the preset first if it is one of them (or is broken), then build.
    fn rebuild_for(
        &mut self,
        changed: Vec<PathBuf>,
        saved_at: Option<Instant>,
        answer: bool,
        config_changed: bool,
    ) -> Vec<Action> {
        let mut out = Vec::new();
        if let Some(preset) = self.preset.clone() {
            if self.preset_broken || changed.contains(&preset) {
                match SceneConfig::from_preset(&preset) {
                    Ok(fresh) => {
                        self.preset_broken = false;
                        out.push(Action::ApplyPreset(Box::new(fresh)));
                    }
                    Err(e) => {
                        self.preset_broken = true;
                        self.shown.files.insert(preset.clone(), Seen::now(&preset));
                        out.extend(self.fail(e.diagnostics(), answer));
                        return out;
                    }
                }
            }
        }
        out.extend(self.request(changed, saved_at, answer, config_changed));
        out
    }

    /// The worker finished build `generation`, having read `reads`.
    pub fn build_finished(
        &mut self,
        generation: u64,
        reads: Reads,
        outcome: Outcome,
    ) -> Vec<Action> {
        if self
            .pending
            .as_ref()
            .is_none_or(|p| p.generation != generation)
        {
            return vec![Action::Discard];
        }
        let Some(p) = self.pending.take() else {
            return vec![Action::Discard];
        };
        let stale = reads.changed_on_disk();
        if !stale.is_empty() {
            let mut out = vec![
                Action::Discard,
                Action::Log(format!(
                    "reload superseded: {} changed during the build; building again",
                    names(&stale)
                )),
            ];
            let saved_at = p.later_save.or(p.saved_at);
            let on_screen_current = self.started
                && !p.config_changed
                && !self.preset_broken
                && self.shown.changed_on_disk().is_empty();
            if on_screen_current {
                // The save put back what the shown result was built from: nothing to build,
                // and nothing new to report (as for any save that changes no content).
                out.push(Action::Log(format!(
                    "reload skipped: {} — unchanged, the image on screen was built from these bytes",
                    names(&stale)
                )));
                return out;
            }
            let mut files = p.files;
            for f in stale {
                if !files.contains(&f) {
                    files.push(f);
                }
            }
            out.extend(self.rebuild_for(files, saved_at, p.answer, p.config_changed));
            return out;
        }
        self.shown = reads;
        match outcome {
            Outcome::Ok { compile_ms, cached } => {
                self.presenting = Some(Presenting {
                    files: p.files,
                    saved_at: p.saved_at,
                    compile_ms,
                    cached,
                    answer: p.answer,
                });
                vec![Action::Install]
            }
            Outcome::Failed { diagnostics } => {
                let mut out = vec![Action::Discard];
                out.extend(self.fail(diagnostics, p.answer));
                out
            }
        }
    }

    /// The host could not install the program it was told to (e.g. a texture failed).
    pub fn install_failed(&mut self, diagnostics: Vec<String>) -> Vec<Action> {
        let answer = self.presenting.take().is_some_and(|p| p.answer);
        self.fail(diagnostics, answer)
    }

    fn fail(&mut self, diagnostics: Vec<String>, answer: bool) -> Vec<Action> {
        let first = diagnostics
            .first()
            .cloned()
            .unwrap_or_else(|| "unknown error".into());
        let verb = if self.started { "reload" } else { "load" };
        let mut out = vec![
            Action::Diagnostics {
                lines: diagnostics.clone(),
                stale: self.has_program,
            },
            Action::Log(format!("{verb} failed: {first}")),
        ];
        out.extend(
            diagnostics
                .iter()
                .skip(1)
                .map(|d| Action::Log(format!("  {d}"))),
        );
        self.record(format!("reload failed: {first}"));
        out.extend(self.answer_for(answer, false));
        out
    }

    /// An outcome happened (the start-up one does not count for `wait-reload`).
    fn record(&mut self, outcome: String) {
        self.answers.last = outcome;
        if self.started {
            self.answers.outcomes += 1;
        }
        self.started = true;
    }

    fn answer_for(&mut self, answer: bool, ok: bool) -> Vec<Action> {
        let mut out = Vec::new();
        if answer {
            let prefix = if ok { "ok" } else { "error:" };
            out.push(Action::Answer(format!("{prefix} {}", self.answers.last)));
        }
        if let Some(w) = self.answers.waiting {
            out.extend(self.tick(w.min(Instant::now())));
        }
        out
    }

    /// A frame was presented at `now`, drawn in `frame_ms`: an installed build is on screen
    /// (its first frame, where llvmpipe may still JIT-compile, counts in the log).
    pub fn presented(&mut self, now: Instant, frame_ms: f64) -> Vec<Action> {
        let mut out = Vec::new();
        if let Some(p) = self.presenting.take() {
            self.has_program = true;
            let what = if p.files.is_empty() {
                "scene".to_string()
            } else {
                names(&p.files)
            };
            let s2f = p
                .saved_at
                .map(|t| format!("{:.0}", (now - t).as_secs_f64() * 1e3))
                .unwrap_or_else(|| "-".into());
            let cached = if p.cached { " (cached)" } else { "" };
            let line = format!(
                "reload ok: {what} — compile {:.0} ms{cached} + first frame {frame_ms:.0} ms, save-to-frame {s2f} ms",
                p.compile_ms
            );
            if self.started {
                out.push(Action::Log(line.clone()));
            } else {
                out.push(Action::Log(format!(
                    "loaded {} — compile {:.0} ms (assemble, compile, link, warm draw){cached} + first frame {frame_ms:.0} ms",
                    self.title, p.compile_ms
                )));
            }
            self.record(line);
            out.extend(self.answer_for(p.answer, true));
        }
        out.extend(self.tick(now));
        out
    }

    /// `wait-reload SECONDS`: answer with the next outcome not yet answered, or time out.
    pub fn wait_reload(&mut self, secs: f64, now: Instant) -> Vec<Action> {
        if self.answers.outcomes > self.answers.answered {
            return vec![Action::Answer(format!("ok {}", self.answers.last))];
        }
        let secs = if secs.is_finite() {
            secs.clamp(0.0, 86_400.0)
        } else {
            0.0
        };
        self.answers.waiting = Some(now + std::time::Duration::from_secs_f64(secs));
        Vec::new()
    }

    /// Check a pending `wait-reload` and a file that went away, at `now`.
    pub fn tick(&mut self, now: Instant) -> Vec<Action> {
        let mut out = self.check_gone(now);
        let Some(deadline) = self.answers.waiting else {
            return out;
        };
        if self.answers.outcomes > self.answers.answered {
            self.answers.waiting = None;
            out.push(Action::Answer(format!("ok {}", self.answers.last)));
        } else if now >= deadline {
            self.answers.waiting = None;
            out.push(Action::Answer("error: timeout".into()));
        }
        out
    }

    /// Every console answer consumes the outcomes so far (`wait-reload` waits for a new one).
    pub fn answered(&mut self) {
        self.answers.answered = self.answers.outcomes;
    }

    /// Console lines must wait: start-up, a `wait-reload`, or a command awaiting its build.
    pub fn blocks_console(&self) -> bool {
        !self.started
            || self.answers.waiting.is_some()
            || self.pending.as_ref().is_some_and(|p| p.answer)
            || self.presenting.as_ref().is_some_and(|p| p.answer)
    }

    /// When [`Self::tick`] has something to do: a `wait-reload` times out, or a gone file
    /// counts as deleted.
    pub fn waiting_until(&self) -> Option<Instant> {
        match (self.answers.waiting, self.gone_check) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// An installed program waits for its first frame.
    pub fn presenting(&self) -> bool {
        self.presenting.is_some()
    }

    /// A build is running (frames during it count as compile frames).
    pub fn building(&self) -> bool {
        self.pending.is_some()
    }

    /// Reload outcomes so far (start-up excluded).
    pub fn outcomes(&self) -> u64 {
        self.answers.outcomes
    }

    /// Folders the watcher must cover: where every read (or missing) file lives.
    pub fn folders(&self) -> Vec<PathBuf> {
        let mut dirs = self.shown.folders();
        if let Some(d) = self.preset.as_ref().and_then(|p| p.parent()) {
            dirs.push(d.to_path_buf());
        }
        dirs.sort();
        dirs.dedup();
        dirs
    }
}

fn names(files: &[PathBuf]) -> String {
    files
        .iter()
        .map(|f| marchlab_shader::display_path(f))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
#[path = "live_tests.rs"]
mod tests;
