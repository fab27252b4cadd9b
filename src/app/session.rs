//! The playground's state between frames: the scene, the build in use and in flight,
//! reload bookkeeping, console answers and timing. GL work goes through [`Engine`].

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::time::Instant;

use super::controls::Controls;
use super::worker::{BuildReply, BuildRequest, Worker};
use crate::camera::Camera;
use crate::engine::Engine;
use crate::scene::{BuildError, Project, SceneConfig};
use crate::shader::uniforms::Widget;
use crate::shader::UniformSpec;
use crate::watch::{DepTracker, Watcher};

/// A build that was asked for and not yet in use.
pub struct InFlight {
    /// Its generation.
    pub generation: u64,
    /// Files whose change caused it (empty: effect/preset change).
    pub files: Vec<PathBuf>,
    /// When the first file event of the save happened.
    pub saved_at: Option<Instant>,
    /// Console line to answer when it finishes (`preset`, `effect`).
    pub answer: bool,
}

/// Installed, waiting to be presented once before the reload counts as done.
pub struct Presenting {
    pub files: Vec<PathBuf>,
    pub saved_at: Option<Instant>,
    pub compile_ms: f64,
    pub answer: bool,
}

/// Overlay state.
#[derive(Default)]
pub struct UiState {
    /// Scene menu open (Esc).
    pub menu_open: bool,
    /// Overlay hidden (Tab).
    pub hidden: bool,
    /// Presets listed by the open scene menu (read when it opens, not every frame).
    pub menu_presets: Option<Vec<(String, PathBuf, crate::preset::Preset)>>,
    /// "Save as" name field.
    pub save_as: String,
    /// Last screenshot / save message.
    pub message: String,
    /// Slider values reset by a reload, and why.
    pub notes: Vec<String>,
}

/// Everything between frames.
pub struct Session {
    pub project: Project,
    pub config: SceneConfig,
    pub engine: Engine,
    pub(super) worker: Worker,
    _watcher: Option<Watcher>,
    pub specs: Vec<UniformSpec>,
    pub(super) deps: DepTracker,
    /// Diagnostics of the newest build (empty when it succeeded), warnings included.
    pub diagnostics: Vec<String>,
    /// The image comes from an older build than the newest attempt.
    pub stale: bool,
    pub compile_ms: f64,
    pub(super) generation: u64,
    pub inflight: Option<InFlight>,
    pub presenting: Option<Presenting>,
    /// Reload outcomes finished in total / when the last console answer went out.
    pub(super) reloads_done: u64,
    pub(super) reloads_answered: u64,
    pub(super) last_outcome: String,
    /// Console lines not yet handled, and what blocks the head of the queue.
    pub(super) queue: VecDeque<String>,
    pub(super) waiting_reload: Option<Instant>,
    pub screenshots: Vec<(PathBuf, bool)>,
    /// `screenshot-window` requests (overlay included).
    pub window_shots: Vec<PathBuf>,
    pub time: f64,
    pub paused: bool,
    pub frame: i32,
    pub last_frame: Instant,
    /// (when, CPU ms) of recent frames.
    pub frame_ms: VecDeque<(Instant, f64)>,
    pub gpu_ms: Option<f64>,
    /// Mean SDF evaluations and marching steps per pixel, sampled every 30 frames.
    pub evals_steps: Option<(f64, f64)>,
    /// Longest frame while a compile was in flight, since the last `fps`.
    pub max_compile_frame_ms: f64,
    pub controls: Controls,
    pub ui: UiState,
    pub quit: bool,
    /// A `resize` the window should apply.
    pub resize: Option<(u32, u32)>,
    pub(super) preset_camera: Camera,
}

impl Session {
    /// Build the opening scene synchronously (there is nothing older to show).
    pub fn new(project: Project, config: SceneConfig, engine: Engine, worker: Worker) -> Self {
        let time = config.time;
        let preset_camera = config.camera;
        let mut s = Self {
            project,
            config,
            engine,
            worker,
            _watcher: None,
            specs: Vec::new(),
            deps: DepTracker::default(),
            diagnostics: Vec::new(),
            stale: false,
            compile_ms: 0.0,
            generation: 0,
            inflight: None,
            presenting: None,
            reloads_done: 0,
            reloads_answered: 0,
            last_outcome: String::new(),
            queue: VecDeque::new(),
            waiting_reload: None,
            screenshots: Vec::new(),
            window_shots: Vec::new(),
            time,
            paused: false,
            frame: 0,
            last_frame: Instant::now(),
            frame_ms: VecDeque::new(),
            gpu_ms: None,
            evals_steps: None,
            max_compile_frame_ms: 0.0,
            controls: Controls::default(),
            ui: UiState::default(),
            quit: false,
            resize: None,
            preset_camera,
        };
        match s.engine.load(&s.project, &s.config) {
            Ok(l) => {
                s.compile_ms = l.compile_ms;
                s.specs = l.assembly.specs.clone();
                s.diagnostics = l.program.warnings.iter().map(|d| d.to_string()).collect();
                let deps = l.assembly.assembled.deps.clone();
                s.deps = DepTracker::new(s.dep_files(&deps));
                eprintln!("loaded {} — compile {:.0} ms", s.title(), s.compile_ms);
            }
            Err(e) => {
                s.fail(&e);
                s.deps = DepTracker::new(s.preset_file());
            }
        }
        s
    }

    /// Title of the scene.
    pub fn title(&self) -> String {
        match self.config.preset() {
            Some((_, p)) => p.title.clone(),
            None => match &self.config.source {
                crate::scene::Source::Shader { file } => file.display().to_string(),
                crate::scene::Source::Preset { file, .. } => file.display().to_string(),
            },
        }
    }

    fn preset_file(&self) -> Vec<PathBuf> {
        self.config
            .preset()
            .map(|(f, _)| f.canonicalize().unwrap_or(f.to_path_buf()))
            .into_iter()
            .collect()
    }

    fn dep_files(&self, deps: &std::collections::BTreeSet<PathBuf>) -> Vec<PathBuf> {
        deps.iter().cloned().chain(self.preset_file()).collect()
    }

    /// Watch the shader roots and the preset's folder (directories, recursive).
    pub fn start_watching(&mut self, on_change: impl Fn(Vec<PathBuf>, Instant) + Send + 'static) {
        let mut dirs: Vec<PathBuf> = self.project.shader_roots.clone();
        if let Some((f, _)) = self.config.preset() {
            if let Some(d) = f
                .canonicalize()
                .ok()
                .and_then(|f| f.parent().map(Path::to_path_buf))
            {
                dirs.push(d);
            }
        }
        if let crate::scene::Source::Shader { file } = &self.config.source {
            if let Some(d) = file
                .canonicalize()
                .ok()
                .and_then(|f| f.parent().map(Path::to_path_buf))
            {
                dirs.push(d);
            }
        }
        dirs.sort();
        dirs.dedup_by(|a, b| a.starts_with(&*b));
        match crate::watch::watch(&dirs, on_change) {
            Ok(w) => self._watcher = Some(w),
            Err(e) => eprintln!("warning: {e}; hot reload is off"),
        }
    }

    fn fail(&mut self, e: &BuildError) {
        self.diagnostics = e.diagnostics();
        self.stale = self.engine.loaded().is_some();
        let first = self
            .diagnostics
            .first()
            .cloned()
            .unwrap_or_else(|| "unknown error".into());
        self.last_outcome = format!("reload failed: {first}");
        eprintln!("{}", self.last_outcome);
        for d in self.diagnostics.iter().skip(1) {
            eprintln!("  {d}");
        }
    }

    /// Ask the worker for a build of the current config.
    pub fn rebuild(
        &mut self,
        mut files: Vec<PathBuf>,
        mut saved_at: Option<Instant>,
        mut answer: bool,
    ) {
        self.generation += 1;
        if let Some(old) = self.inflight.take() {
            // Superseded: this newer build reports (and answers) for it too.
            answer |= old.answer;
            saved_at = old.saved_at.or(saved_at);
            for f in old.files {
                if !files.contains(&f) {
                    files.push(f);
                }
            }
        }
        self.inflight = Some(InFlight {
            generation: self.generation,
            files,
            saved_at,
            answer,
        });
        self.worker.request(BuildRequest {
            generation: self.generation,
            config: self.config.clone(),
            project: self.project.clone(),
        });
    }

    /// Files changed on disk.
    pub fn files_changed(&mut self, paths: &[PathBuf], when: Instant) {
        let changed = self.deps.changed(paths);
        if changed.is_empty() {
            return;
        }
        if let Some((file, _)) = self.config.preset() {
            let file = file.to_path_buf();
            if changed
                .iter()
                .any(|c| file.canonicalize().is_ok_and(|f| &f == c))
            {
                self.reload_preset_keep_view(&file);
            }
        }
        self.rebuild(changed, Some(when), false);
    }

    fn reload_preset_keep_view(&mut self, file: &Path) {
        match SceneConfig::from_preset(file) {
            Ok(mut fresh) => {
                fresh.camera = self.config.camera;
                fresh.values.extend(self.config.values.clone());
                fresh.view = self.config.view.clone();
                self.config = fresh;
            }
            Err(e) => eprintln!("reload failed: {e}"),
        }
    }

    /// The worker finished a build.
    pub fn built(&mut self, reply: BuildReply) {
        let generation = match &reply {
            BuildReply::Ok { generation, .. } | BuildReply::Err { generation, .. } => *generation,
        };
        let Some(inflight) = self.inflight.take_if(|f| f.generation == generation) else {
            if let BuildReply::Ok { program, .. } = reply {
                program.delete(&self.engine.gl);
            }
            return;
        };
        match reply {
            BuildReply::Ok {
                program,
                assembly,
                compile_ms,
                ..
            } => {
                let deps = self.dep_files(&assembly.assembled.deps);
                let warnings: Vec<String> =
                    program.warnings.iter().map(|d| d.to_string()).collect();
                let specs = assembly.specs.clone();
                match self.engine.install(program, *assembly, compile_ms) {
                    Ok(_) => {
                        self.carry_values(&specs);
                        self.specs = specs;
                        self.deps = DepTracker::new(deps);
                        self.diagnostics = warnings;
                        self.stale = false;
                        self.compile_ms = compile_ms;
                        self.presenting = Some(Presenting {
                            files: inflight.files,
                            saved_at: inflight.saved_at,
                            compile_ms,
                            answer: inflight.answer,
                        });
                    }
                    Err(e) => self.finish_failed(&e, inflight.answer),
                }
            }
            BuildReply::Err { error, .. } => self.finish_failed(&error, inflight.answer),
        }
    }

    fn finish_failed(&mut self, e: &BuildError, answer: bool) {
        self.fail(e);
        self.reloads_done += 1;
        if answer {
            self.reply(&format!("error: {}", self.last_outcome));
        }
        self.pump();
    }

    /// Keep slider values by name while type and range still fit; note the others.
    fn carry_values(&mut self, specs: &[UniformSpec]) {
        let mut notes = Vec::new();
        self.config
            .values
            .retain(|name, v| match specs.iter().find(|s| &s.name == name) {
                None => true,
                Some(s) if !v.fits(s.ty) => {
                    notes.push(format!("{name} reset: its type is now {}", s.ty.glsl()));
                    false
                }
                Some(s) => match &s.widget {
                    Widget::Slider { min, max, .. }
                        if v.as_f32s()
                            .iter()
                            .any(|x| f64::from(*x) < *min || f64::from(*x) > *max) =>
                    {
                        notes.push(format!(
                            "{name} reset: {v} is outside the new range {min}..{max}"
                        ));
                        false
                    }
                    _ => true,
                },
            });
        for n in &notes {
            eprintln!("note: {n}");
        }
        if !notes.is_empty() {
            self.ui.notes = notes;
        }
    }

    /// After a frame was presented: finish reloads, screenshots and waits.
    pub fn after_present(&mut self, presented: Instant) {
        if let Some(p) = self.presenting.take() {
            let names: Vec<String> = p
                .files
                .iter()
                .map(|f| crate::shader::diagnostics::display_path(f))
                .collect();
            let what = if names.is_empty() {
                "scene".to_string()
            } else {
                names.join(", ")
            };
            let s2f = p
                .saved_at
                .map(|t| format!("{:.0}", (presented - t).as_secs_f64() * 1e3))
                .unwrap_or_else(|| "-".into());
            self.last_outcome = format!(
                "reload ok: {what} — compile {:.0} ms, save-to-frame {s2f} ms",
                p.compile_ms
            );
            eprintln!("{}", self.last_outcome);
            self.reloads_done += 1;
            if p.answer {
                self.reply(&format!("ok {}", self.last_outcome));
            }
        }
        if let Some(deadline) = self.waiting_reload {
            if self.reloads_done > self.reloads_answered {
                self.waiting_reload = None;
                self.reply(&format!("ok {}", self.last_outcome));
            } else if Instant::now() > deadline {
                self.waiting_reload = None;
                self.reply("error: timeout");
            }
        }
        self.pump();
    }

    /// Switch scene, keeping nothing of the old one but the view mode.
    pub fn load_config(&mut self, c: SceneConfig) {
        self.preset_camera = c.camera;
        self.time = c.time;
        self.config = c;
        self.specs.clear();
    }

    /// Compile an effect in or out (takes effect with the next build).
    pub fn set_effect(&mut self, name: &str, on: bool) {
        self.config.effects.retain(|e| e != name);
        if on {
            self.config.effects.push(name.to_string());
        }
    }

    /// Queue a screenshot of the next frame (no overlay); `None`: a timestamped file.
    pub fn request_screenshot(&mut self, path: Option<PathBuf>) {
        let console = path.is_some();
        let path = path.unwrap_or_else(|| {
            let secs = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_secs())
                .unwrap_or(0);
            PathBuf::from(format!("marchlab-{secs}.png"))
        });
        self.screenshots.push((path, console));
    }

    /// Answer for screenshots taken this frame.
    pub fn screenshot_done(&mut self, path: &Path, console: bool, result: Result<(), String>) {
        let msg = match &result {
            Ok(()) => format!("ok {}", path.display()),
            Err(e) => format!("error: {e}"),
        };
        eprintln!("screenshot: {msg}");
        self.ui.message = msg.clone();
        if console {
            self.reply(&msg);
        }
    }

    /// Back to the preset's camera.
    pub fn reset_camera(&mut self) {
        self.config.camera = self.preset_camera;
    }

    /// Save the current camera, values and effects to `file` atomically.
    pub fn save_preset(&mut self, file: &Path) -> Result<(), String> {
        let (_, base) = self
            .config
            .preset()
            .ok_or("only a preset can be saved (this is a bare shader)")?;
        let mut p = base.clone();
        p.camera = self.config.camera.spec();
        p.effects = self.config.effects.clone();
        p.marcher = self.config.marcher.clone();
        p.uniforms = self.config.values.clone();
        p.time = self.time;
        p.save(file).map_err(|e| e.to_string())
    }
}
