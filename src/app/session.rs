//! The playground's state between frames: the scene, the program in use, console answers
//! and timing. Reload decisions belong to [`LiveLoop`]; the session only carries its
//! actions out (worker requests, installs, logs, answers). GL work goes through [`Engine`].

use std::path::{Path, PathBuf};
use std::time::Instant;

use super::state::{Builds, Clock, ConsoleIo, FrameStats};
use super::worker::Worker;
use marchlab_live::live::LiveLoop;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};
use marchlab_shader::UniformSpec;
use marchlab_shader::Widget;

/// Overlay state.
#[derive(Default)]
pub struct UiState {
    /// Scene menu open (Esc).
    pub menu_open: bool,
    /// Overlay hidden (Tab).
    pub hidden: bool,
    /// An output window is open (`--output-window`).
    pub output_window: bool,
    /// F11 was pressed: the window that shows the image goes fullscreen or back.
    pub toggle_fullscreen: bool,
    /// Presets listed by the open scene menu (read when it opens, not every frame).
    pub menu_presets: Option<Vec<(String, PathBuf, marchlab_scene::preset::Preset)>>,
    /// "Save as" name field.
    pub save_as: String,
    /// Last screenshot / save message.
    pub message: String,
    /// Slider values reset by a reload, and why.
    pub notes: Vec<String>,
    /// Frame times and scene time as shown (refreshed a few times a second).
    pub live: super::state::LiveFigures,
    /// Where the last overlay frame drew the controls `ui-rect` names.
    pub rects: super::ui_rects::WidgetRects,
}

/// Everything between frames: the scene, the engine and the reload loop, and the parts
/// in [`super::state`] each with one job.
pub struct Session {
    /// Where shaders and presets are found.
    pub(super) project: Project,
    /// The scene as the user has it now.
    pub(super) config: SceneConfig,
    /// The camera it opened with, its path and an animation being recorded.
    pub(super) motion: super::motion_state::Motion,
    /// The renderer.
    pub(super) engine: Engine,
    /// Reload decisions: what to build, install, report and answer.
    pub(super) live: LiveLoop,
    /// The worker, the watcher and the newest builds' results.
    pub(super) builds: Builds,
    /// Console lines and the requests that hold answers back.
    pub(super) console: ConsoleIo,
    /// Scene time and frames.
    pub(super) clock: Clock,
    /// Recent frames' figures.
    pub(super) stats: FrameStats,
    /// Overlay state.
    pub(super) ui: UiState,
    /// The frame rules: scale while changing, refinement, idling.
    pub(super) frames: marchlab_render::progressive::Progressive,
    /// The ray inspector and the numerics check.
    pub(super) inspector: super::inspector::Inspector,
    /// The sound pass, played on the audio device.
    pub(super) sound: super::sound::Sound,
    /// Tempo, OSC and the builds' state for the stage.
    pub(super) stage: super::stage::Stage,
    /// Sound in.
    pub(super) audio: super::stage_audio::AudioIn,
    /// MIDI in.
    pub(super) midi: super::stage_midi::MidiIn,
}

impl Session {
    /// Start the opening build on the worker (the window shows at once; the console waits
    /// for that first build).
    pub fn new(project: Project, mut config: SceneConfig, engine: Engine, worker: Worker) -> Self {
        // The window flies its camera; a path is followed once `path-play on` says so.
        config.follow_path = false;
        let live = LiveLoop::new(&title_of(&config), config.preset().map(|(f, _)| f));
        let mut s = Self {
            clock: Clock::new(config.time),
            motion: super::motion_state::Motion::of(&config),
            builds: Builds::new(worker, config.preset().is_some()),
            project,
            config,
            engine,
            live,
            console: ConsoleIo::default(),
            stats: FrameStats::default(),
            ui: UiState::default(),
            inspector: super::inspector::Inspector::default(),
            sound: super::sound::Sound::default(),
            stage: super::stage::Stage::new(&super::stage::StageOptions::default()),
            audio: super::stage_audio::AudioIn::default(),
            midi: super::stage_midi::MidiIn::default(),
            frames: marchlab_render::progressive::Progressive::new(
                marchlab_render::progressive::DEFAULT_BUDGET_MS,
                marchlab_render::progressive::DEFAULT_SAMPLES,
            ),
        };
        s.remove_stale_temps();
        let start = s.live.start();
        s.apply(start, &mut None);
        s
    }

    /// Temp files of preset saves killed mid-write, in the folders this window saves to.
    fn remove_stale_temps(&self) {
        let mut dirs = vec![self.project.presets_dir.clone()];
        if let Some(d) = self.config.preset().and_then(|(f, _)| f.parent()) {
            dirs.push(d.to_path_buf());
        }
        dirs.dedup();
        for d in dirs {
            let age = std::time::Duration::from_secs(60);
            for p in marchlab_scene::preset::remove_stale_temps(&d, age) {
                super::log::line(format_args!(
                    "removed {}: left by an interrupted preset save",
                    p.display()
                ));
            }
        }
    }

    /// Title of the scene.
    pub fn title(&self) -> String {
        title_of(&self.config)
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
        if let marchlab_scene::scene::Source::Shader { file } = &self.config.source {
            if let Some(d) = file
                .canonicalize()
                .ok()
                .and_then(|f| f.parent().map(Path::to_path_buf))
            {
                dirs.push(d);
            }
        }
        if let marchlab_scene::scene::Source::Project { dir } = &self.config.source {
            if let Ok(d) = dir.canonicalize() {
                dirs.push(d);
            }
        }
        dirs.sort();
        dirs.dedup_by(|a, b| a.starts_with(&*b));
        match marchlab_live::watch::watch(&dirs, on_change) {
            Ok(w) => self.builds.watcher = Some(w),
            Err(e) => super::log::line(format_args!("warning: {e}; hot reload is off")),
        }
        self.cover_folders();
    }

    /// Keep slider values by name while type and range still fit; note the others.
    pub(super) fn carry_values(&mut self, specs: &[UniformSpec]) {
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
            super::log::line(format_args!("note: {n}"));
        }
        if !notes.is_empty() {
            self.ui.notes = notes;
        }
    }

    /// After a frame (drawn in `frame_ms`; `drew`: the scene was) was presented: finish
    /// reloads and waits.
    pub fn after_present(&mut self, presented: Instant, frame_ms: f64, drew: bool) {
        // An event (a button, ISF's `event`) was true for the frame just drawn.
        if drew {
            marchlab_shader::settle_events(&self.builds.specs, &mut self.config.values);
        }
        // What the frame skipped shows in the diagnostics window (and `diagnostics`), and
        // every 60th drawn frame a project's buffers are read back and checked for NaN/Inf.
        let mut warnings = self.engine.take_warnings();
        if drew && self.engine.is_multipass() && self.clock.frame % 60 == 1 {
            warnings.extend(self.engine.nonfinite_buffers(self.clock.frame));
        }
        for w in warnings {
            let line = w.to_string();
            // A newer NaN count of the same buffer replaces the older line.
            let key = line.split(" at frame ").next().unwrap_or(&line).to_string();
            self.builds.diagnostics.retain(|d| !d.starts_with(&key));
            self.builds.diagnostics.push(line);
        }
        if self.live.presenting() {
            self.builds.first_frame_ms = frame_ms;
        }
        let a = self.live.presented(presented, frame_ms);
        self.apply(a, &mut None);
    }

    /// Switch scene, keeping nothing of the old one but the view mode.
    pub fn load_config(&mut self, mut c: SceneConfig) {
        c.follow_path = false;
        // Held keys and the mouse stay with the window, not the scene.
        let input = std::mem::take(&mut self.motion.input);
        self.motion = super::motion_state::Motion::of(&c);
        self.motion.input = input;
        self.clock.time = c.time;
        self.config = c;
        self.builds.specs.clear();
        self.stage_from_preset();
        let title = self.title();
        self.live
            .switch(&title, self.config.preset().map(|(f, _)| f));
    }

    /// Compile an effect in or out (takes effect with the next build).
    pub fn set_effect(&mut self, effect: marchlab_scene::scene::Effect, on: bool) {
        self.config.effects.retain(|e| *e != effect);
        if on {
            self.config.effects.push(effect);
        }
    }

    /// Turn marcher feature `feature` on or off (rebuilt by the caller).
    pub fn set_marcher(&mut self, feature: marchlab_scene::scene::Marcher, on: bool) {
        self.config.marcher.retain(|m| *m != feature);
        if on {
            self.config.marcher.push(feature);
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
        self.console.screenshots.push((path, console));
    }

    /// Answer for screenshots taken this frame.
    pub fn screenshot_done(
        &mut self,
        path: &Path,
        console: bool,
        result: Result<(), super::errors::ScreenshotError>,
    ) {
        let msg = match &result {
            Ok(()) => format!("ok {}", path.display()),
            Err(e) => format!("error: {e}"),
        };
        super::log::line(format_args!("screenshot: {msg}"));
        self.ui.message = msg.clone();
        if console {
            self.reply(&msg);
        }
    }

    /// Something needs a frame even though the image is converged: a screenshot, a reload
    /// waiting to be presented, a held key or mouse look.
    pub fn wants_frame(&self) -> bool {
        !self.console.screenshots.is_empty()
            || !self.console.window_shots.is_empty()
            || !self.console.output_shots.is_empty()
            || self.live.presenting()
            || self.motion.input.controls.active()
            || self.motion.recording.is_some()
            || self.motion.pending.is_some()
            || self.inspector.shown_answer.is_some()
            // The sound in moves the @audio uniforms every frame.
            || self.audio.capture.is_some()
    }

    /// The earliest console deadline (`wait-reload`, `wait-converged`): an idle window
    /// wakes up then to answer `error: timeout`.
    pub fn next_deadline(&self) -> Option<Instant> {
        [
            self.live.waiting_until(),
            self.frames.converged_deadline(),
            self.console.resize_ack.map(|(_, t)| t),
            self.console.wait_frames.map(|(_, t)| t),
            self.console.wait_osc.map(|(_, t)| t),
            self.console.wait_audio.map(|(_, t)| t),
            self.console.wait_midi.map(|(_, t)| t),
            self.console.wait_level.map(|(_, t)| t),
            self.console.wait_sound.map(|(_, t)| t),
            self.stage_deadline(),
            // Playing sound: wake to draw the next block in time.
            (self.sound.playing() && !self.clock.paused)
                .then(|| Instant::now() + std::time::Duration::from_millis(500)),
        ]
        .into_iter()
        .flatten()
        .min()
    }

    /// Answer a pending `wait-converged` once refinement is done (or its time is up).
    pub fn check_converged(&mut self, now: Instant) {
        let settled = !self.live.building() && !self.live.presenting();
        if let Some(line) = self.frames.converged_answer(now, settled) {
            self.reply(&line);
            self.pump();
        }
    }

    /// Back to the preset's camera.
    pub fn reset_camera(&mut self) {
        self.config.camera = self.motion.preset_camera;
    }

    /// Save the current camera, values and effects to `file` atomically.
    pub fn save_preset(&mut self, file: &Path) -> Result<(), super::errors::SavePresetError> {
        let (from, base) = self
            .config
            .preset()
            .ok_or(super::errors::SavePresetError::NotAPreset)?;
        // Texture paths are relative to the preset's folder: keep them naming the same files.
        let mut p = base.rebased(from, file);
        p.camera = self.config.camera.spec();
        p.camera.keys = self.motion.keys.clone();
        p.camera.easing = self.motion.easing;
        p.effects = self.config.effects.clone();
        p.marcher = self.config.marcher.clone();
        p.uniforms = self.config.values.clone();
        p.midi = self.midi.mapper.bindings.clone();
        // What the sound in sets changes every frame: not a value to keep.
        for (name, _) in &self.audio.values {
            p.uniforms.remove(name);
        }
        p.time = self.clock.time;
        Ok(p.save(file)?)
    }
}

impl Session {
    /// Export what the window shows (camera, slider values, time) as Shadertoy runs it, to
    /// `file` (`.json` or `.glsl`), compiled as Shadertoy compiles it first; an existing
    /// file is replaced only with `force`. The answer names the file and size.
    pub fn export_shadertoy(&self, file: &Path, force: bool) -> anyhow::Result<String> {
        let mut config = self.config.clone();
        config.time = self.clock.time;
        let opts = marchlab_scene::dialects::shadertoy::export::ExportOptions::default();
        let exported = marchlab_scene::export::shadertoy(&config, &self.project, opts)?;
        let written = crate::export_write::write(
            &self.engine.gl,
            &exported,
            file,
            force,
            crate::export_write::Asked::Console,
        )?;
        let mut answer = format!("{} ({written} bytes)", file.display());
        for note in &exported.notes {
            answer.push_str("; ");
            answer.push_str(note);
        }
        Ok(answer)
    }

    /// The scene's file name without extension (an export's default name).
    pub fn scene_stem(&self) -> String {
        let path = match &self.config.source {
            marchlab_scene::scene::Source::Preset { file, .. }
            | marchlab_scene::scene::Source::Shader { file } => file,
            marchlab_scene::scene::Source::Project { dir } => dir,
        };
        path.file_stem()
            .map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned())
    }
}

/// The preset's title, else the shader file or project folder.
fn title_of(config: &SceneConfig) -> String {
    match config.preset() {
        Some((_, p)) => p.title.clone(),
        None => match &config.source {
            marchlab_scene::scene::Source::Shader { file } => file.display().to_string(),
            marchlab_scene::scene::Source::Preset { file, .. } => file.display().to_string(),
            marchlab_scene::scene::Source::Project { dir } => dir.display().to_string(),
        },
    }
}
