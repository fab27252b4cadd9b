//! The build side of a session: carrying out the live loop's actions (worker requests,
//! cache hits, installs, diagnostics, logs, answers), prefetching effect toggles, and
//! routing the worker's replies. Decisions are [`marchlab_live::live::LiveLoop`]'s; this only executes them.

use std::path::PathBuf;
use std::time::Instant;

use super::session::Session;
use super::worker::{BuildReply, BuildRequest, Built};
use marchlab_live::live::{Action, Outcome};

impl Session {
    /// Make sure the watcher sees every folder the newest build read from or looked in.
    pub(super) fn cover_folders(&mut self) {
        let Some(w) = self.builds.watcher.as_mut() else {
            return;
        };
        for dir in self.live.folders() {
            if let Err(e) = w.cover(&dir) {
                super::log::line(format_args!("warning: {e}"));
            }
        }
    }

    /// Carry out what the live loop decided; `built` is the program of the reply being
    /// handled, if any.
    pub(super) fn apply(&mut self, actions: Vec<Action>, built: &mut Option<Built>) {
        for action in actions {
            match action {
                Action::Build { generation } => self.build(generation),
                Action::ApplyPreset(fresh) => {
                    let mut fresh = *fresh;
                    fresh.camera = self.config.camera;
                    fresh.values.extend(self.config.values.clone());
                    fresh.view = self.config.view;
                    self.config = fresh;
                    self.stage_from_preset();
                }
                Action::Install => {
                    let Some(b) = built.take() else { continue };
                    self.install(b);
                    self.stage_build(false);
                }
                Action::Discard => {
                    if let Some(b) = built.take() {
                        b.program.delete(&self.engine.gl);
                    }
                }
                Action::Diagnostics { lines, stale } => {
                    if !lines.is_empty() {
                        self.stage_build(true);
                    }
                    self.builds.diagnostics = lines;
                    self.builds.stale = stale;
                }
                Action::Log(line) => super::log::line(format_args!("{line}")),
                Action::Answer(line) => self.reply(&line),
            }
        }
        if let Some(b) = built.take() {
            b.program.delete(&self.engine.gl);
        }
        self.cover_folders();
        self.pump();
    }

    /// Build generation `generation` of the current config: from the program cache when
    /// its assembled source was built before (no compile at all), else on the worker.
    fn build(&mut self, generation: u64) {
        let (assembly, reads) = self.config.assemble_traced(&self.project);
        if let Ok(assembly) = assembly {
            if let Some(program) = self.engine.take_cached(&assembly) {
                self.built(BuildReply {
                    generation,
                    reads,
                    result: Ok(Built {
                        program,
                        assembly: Box::new(assembly),
                        compile_ms: 0.0,
                        cached: true,
                    }),
                    background: None,
                });
                return;
            }
        }
        self.builds.worker.request(BuildRequest {
            generation,
            config: self.config.clone(),
            project: self.project.clone(),
            background: None,
        });
    }

    /// Prefetch, on the low-priority worker, the program of every effect toggle of the
    /// scene (each known effect flipped), so that the first toggle is a cache hit.
    fn prefetch_toggles(&mut self) {
        let mut reqs = Vec::new();
        for fx in <marchlab_scene::scene::Effect as marchlab_scene::scene::Named>::ALL {
            let mut config = self.config.clone();
            let on = !config.effects.contains(fx);
            config.effects.retain(|e| e != fx);
            if on {
                config.effects.push(*fx);
            }
            let Ok(assembly) = config.assemble(&self.project) else {
                continue;
            };
            if self.engine.has_program_for(&assembly) {
                continue;
            }
            let label = format!("effect {fx} {}", if on { "on" } else { "off" });
            reqs.push(BuildRequest {
                generation: 0,
                config,
                project: self.project.clone(),
                background: Some(label),
            });
        }
        self.builds.worker.prefetch(reqs);
    }

    fn install(&mut self, b: Built) {
        let mut warnings: Vec<String> = b.program.warnings.iter().map(|d| d.to_string()).collect();
        warnings.extend(b.assembly.warnings.iter().cloned());
        let specs = b.assembly.specs.clone();
        let compiled_out = b.assembly.compiled_out.clone();
        match self.engine.install(b.program, *b.assembly, b.compile_ms) {
            Ok(_) => {
                self.carry_values(&specs);
                self.builds.specs = specs;
                self.builds.compiled_out = compiled_out;
                self.builds.diagnostics = warnings;
                self.builds.stale = false;
                self.builds.compile_ms = b.compile_ms;
                self.inspector.numerics_due = self.inspector.numerics_after_reload;
                if std::mem::take(&mut self.builds.prefetch_pending) {
                    self.prefetch_toggles();
                }
            }
            Err(e) => {
                let more = self.live.install_failed(e.diagnostics());
                self.apply(more, &mut None);
            }
        }
    }

    /// Ask for a build of the current config; `answer`: a console command waits for it.
    pub fn request_build(&mut self, answer: bool) {
        let a = self.live.request(Vec::new(), None, answer, true);
        self.apply(a, &mut None);
    }

    /// Files changed on disk.
    pub fn files_changed(&mut self, paths: &[PathBuf], when: Instant) {
        let a = self.live.files_changed(paths, when);
        self.apply(a, &mut None);
    }

    /// The worker finished a build.
    pub fn built(&mut self, reply: BuildReply) {
        if let Some(label) = reply.background {
            match reply.result {
                Ok(b) => {
                    super::log::line(format_args!(
                        "prefetched: {label} — compile {:.0} ms",
                        b.compile_ms
                    ));
                    self.engine.cache_program(&b.assembly, b.program);
                }
                Err(e) => super::log::line(format_args!(
                    "prefetch failed: {label}: {}",
                    e.diagnostics().first().cloned().unwrap_or_default()
                )),
            }
            return;
        }
        // A save of sound.glsl is a read of the project's build: every build reads the sound
        // pass afresh (a failed image build too), before the build is answered.
        self.sound_refresh();
        let (outcome, mut built) = match reply.result {
            Ok(b) => (
                Outcome::Ok {
                    compile_ms: b.compile_ms,
                    cached: b.cached,
                },
                Some(b),
            ),
            Err(e) => {
                if let Some(log) = e
                    .driver_log()
                    .filter(|_| std::env::var_os("MARCHLAB_DRIVER_LOG").is_some())
                {
                    super::log::line(format_args!("driver log:\n{log}"));
                }
                (
                    Outcome::Failed {
                        diagnostics: e.diagnostics(),
                    },
                    None,
                )
            }
        };
        let a = self
            .live
            .build_finished(reply.generation, reply.reads, outcome);
        self.apply(a, &mut built);
    }
}
