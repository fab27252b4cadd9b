//! The compile worker: one thread with its own headless GL context builds every target of
//! the files that changed, exactly as the playground does, and publishes what it found.
//! Requests never wait for it. A newer edit supersedes an older check: the files still to
//! build are taken up again with the newer texts, and a result that a newer edit made stale
//! is dropped instead of shown.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::panic::AssertUnwindSafe;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};

use lsp_server::Message;
use lsp_types::Url;
use marchlab_gpu::HeadlessContext;
use marchlab_render::engine::{build_programs, Engine};
use marchlab_shader::{Severity, Unsaved};

use super::messages::{of_build_error, of_diagnostics, of_scene_error, of_warnings, Found};
use super::publish::{notification, Board};
use super::queue::{Job, Queue};
use super::settings::Settings;
use super::targets::{place_of, targets_of, Reach, Target};
use super::{log, show};

/// What a check reads: the editor's texts, the URIs it names files by, the settings.
#[derive(Clone, Debug, Default)]
pub struct Snapshot {
    /// Open files' texts.
    pub unsaved: Unsaved,
    /// Open files' URIs (messages go to the URI the editor used).
    pub uris: BTreeMap<PathBuf, Url>,
    /// Open files' versions, when the client reads them in published diagnostics.
    pub versions: BTreeMap<PathBuf, i32>,
    /// The client's settings (a workspace's file adds to them).
    pub settings: Settings,
}

struct Shared {
    queue: Mutex<Queue>,
    wake: Condvar,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, Queue> {
        self.queue.lock().unwrap_or_else(|p| p.into_inner())
    }
}

/// Sends a message to the editor.
pub type Send = Box<dyn Fn(Message) + std::marker::Send>;

/// The handle the request loop holds.
pub struct Checker {
    shared: Arc<Shared>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Checker {
    /// Start the worker; it opens its GL context itself (a failure is told to the editor,
    /// and checks go on without the driver: assembly, includes, annotations, presets).
    pub fn start(send: Send) -> std::io::Result<Self> {
        let shared = Arc::new(Shared {
            queue: Mutex::new(Queue::default()),
            wake: Condvar::new(),
        });
        let worker_shared = shared.clone();
        let thread = std::thread::Builder::new()
            .name("marchlab-lsp-check".into())
            .stack_size(marchlab_gpu::COMPILER_STACK)
            .spawn(move || Worker::new(worker_shared, send).run())?;
        Ok(Self {
            shared,
            thread: Some(thread),
        })
    }

    /// `file` changed (opened, edited, saved or closed): check its targets with `snapshot`.
    pub fn submit(&self, file: PathBuf, snapshot: Snapshot) {
        self.shared.lock().submit(file, snapshot);
        self.shared.wake.notify_all();
    }
}

impl Drop for Checker {
    /// Stop the worker after the compile in flight (the driver cannot be interrupted).
    fn drop(&mut self) {
        self.shared.lock().stop = true;
        self.shared.wake.notify_all();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// One target's outcome.
struct Checked {
    found: Vec<Found>,
    /// The program built: the numerics check may run on it.
    built: bool,
}

struct Worker {
    shared: Arc<Shared>,
    send: Send,
    gl: Option<(HeadlessContext, Engine)>,
    board: Board,
    /// Outcomes by program identity: a source the driver has compiled is not compiled again.
    outcomes: HashMap<u64, Vec<Found>>,
    /// Which presets read which files.
    reach: Reach,
    /// What each file without targets was last told (said once, not at every keystroke).
    told: BTreeMap<PathBuf, String>,
}

impl Worker {
    fn new(shared: Arc<Shared>, send: Send) -> Self {
        let gl = match HeadlessContext::new() {
            Ok(ctx) => match Engine::new(ctx.gl.clone()) {
                Ok(engine) => Some((ctx, engine)),
                Err(e) => {
                    show(&send, lsp_types::MessageType::ERROR, &format!("marchlab lsp: no GL driver to compile on ({e}); includes, annotations and presets are still checked"));
                    None
                }
            },
            Err(e) => {
                show(&send, lsp_types::MessageType::ERROR, &format!("marchlab lsp: no headless GL context ({e}); includes, annotations and presets are still checked"));
                None
            }
        };
        Self {
            shared,
            send,
            gl,
            board: Board::default(),
            outcomes: HashMap::new(),
            reach: Reach::default(),
            told: BTreeMap::new(),
        }
    }

    fn run(mut self) {
        while let Some(Job {
            files,
            snapshot,
            generation,
        }) = self.next()
        {
            let targets = self.targets(&files, &snapshot);
            let mut built = Vec::new();
            let mut touched: BTreeSet<PathBuf> = files.clone();
            let mut superseded = false;
            for (target, project) in &targets {
                if self.superseded(generation) {
                    superseded = true;
                    break;
                }
                log(&self.send, &format!("checking {}", target.label()));
                let start = std::time::Instant::now();
                let checked = std::panic::catch_unwind(AssertUnwindSafe(|| {
                    self.check(target, project, &snapshot)
                }))
                .unwrap_or_else(|_| Checked {
                    found: vec![internal(target)],
                    built: false,
                });
                if self.superseded(generation) {
                    superseded = true;
                    break;
                }
                let errors = checked
                    .found
                    .iter()
                    .filter(|f| f.severity == Severity::Error)
                    .count();
                log(
                    &self.send,
                    &format!(
                        "checked {} in {:.0} ms: {errors} errors",
                        target.label(),
                        start.elapsed().as_secs_f64() * 1e3
                    ),
                );
                if checked.built {
                    built.push((target.clone(), project.clone()));
                }
                touched.extend(self.board.set(target, "build", checked.found));
            }
            if superseded {
                log(&self.send, "a newer edit came in: the rest of this check is dropped and done again with it");
                self.shared.lock().give_back(files);
                continue;
            }
            // Once a check, every file it touched: the changed files hear back even when
            // clean (the editor clears old messages, and knows its edit has been checked).
            self.publish(&touched, &snapshot);
            if snapshot.settings.numerics {
                self.numerics(&built, &snapshot, generation);
            }
        }
    }

    /// The next job; `None` when the server stops.
    fn next(&self) -> Option<Job> {
        let mut q = self.shared.lock();
        loop {
            if q.stop {
                return None;
            }
            if let Some(job) = q.take() {
                return Some(job);
            }
            q = self.shared.wake.wait(q).unwrap_or_else(|p| p.into_inner());
        }
    }

    fn superseded(&self, generation: u64) -> bool {
        self.shared.lock().superseded(generation)
    }

    /// Every target of `files`, each once, with the project it builds in.
    fn targets(
        &mut self,
        files: &BTreeSet<PathBuf>,
        snapshot: &Snapshot,
    ) -> BTreeMap<Target, marchlab_scene::scene::Project> {
        let mut all = BTreeMap::new();
        for file in files {
            let found = place_of(file).and_then(|place| {
                let settings = match place.project.presets_dir.parent() {
                    Some(ws) if place.in_workspace => snapshot.settings.in_workspace(ws)?,
                    _ => snapshot.settings.clone(),
                };
                let targets = targets_of(
                    file,
                    &place,
                    &snapshot.unsaved,
                    &settings.presets,
                    &mut self.reach,
                )?;
                Ok((place, targets))
            });
            match found {
                Ok((place, targets)) => {
                    self.told.remove(file);
                    for t in targets {
                        all.insert(t, place.project.clone());
                    }
                }
                Err(why) => {
                    let text = format!("{}: not checked: {why}", file.display());
                    if self.told.get(file) != Some(&text) {
                        show(&self.send, lsp_types::MessageType::WARNING, &text);
                        self.told.insert(file.clone(), text);
                    }
                }
            }
        }
        all
    }

    /// Build `target` as the playground does and say what the driver and the assembler said.
    fn check(
        &mut self,
        target: &Target,
        project: &marchlab_scene::scene::Project,
        snapshot: &Snapshot,
    ) -> Checked {
        let fallback = target.file();
        let failed = |found| Checked {
            found,
            built: false,
        };
        let config = match target.config(&snapshot.unsaved) {
            Ok(c) => c,
            Err(e) => return failed(of_scene_error(&e, &fallback)),
        };
        let assembly = match config.assemble(project) {
            Ok(a) => a,
            Err(e) => return failed(of_scene_error(&e, &fallback)),
        };
        let mut key = program_identity(&assembly);
        if let Target::Project(dir) = target {
            // The sound pass is built beside the image: its text is part of the outcome.
            let sound = dir.join(marchlab_scene::dialects::shadertoy::sound::SOUND);
            let text = snapshot.unsaved.read(&sound).unwrap_or_default();
            key = key.rotate_left(7) ^ marchlab_shader::content_hash(&text);
        }
        if let Some(found) = self.outcomes.get(&key) {
            let built = !found.iter().any(|f| f.severity == Severity::Error);
            return Checked {
                found: found.clone(),
                built,
            };
        }
        let mut found = of_warnings(&assembly.warnings, &fallback);
        let Some((_, engine)) = &self.gl else {
            return Checked {
                found,
                built: false,
            };
        };
        let built = match build_programs(&engine.gl, &assembly) {
            Ok(program) => {
                found.extend(of_diagnostics(&program.warnings, &fallback));
                program.delete(&engine.gl);
                true
            }
            Err(e) => {
                found.extend(of_build_error(&e, &fallback));
                false
            }
        };
        if let Target::Project(dir) = target {
            found.extend(sound_found(&engine.gl, dir, project, &snapshot.unsaved));
        }
        if self.outcomes.len() >= 64 {
            self.outcomes.clear();
        }
        self.outcomes.insert(key, found.clone());
        Checked { found, built }
    }

    /// After a build, while nothing newer waits: the field's slope and overshoot, as
    /// `check --numerics` measures them, as a warning at the scene's `sceneObjects`.
    fn numerics(
        &mut self,
        built: &[(Target, marchlab_scene::scene::Project)],
        snapshot: &Snapshot,
        generation: u64,
    ) {
        for (target, project) in built {
            if self.superseded(generation) {
                return;
            }
            let Target::Preset(..) = target else { continue };
            let Some((_, engine)) = &mut self.gl else {
                return;
            };
            let Some(found) = super::numerics::check(engine, target, project, snapshot) else {
                continue;
            };
            if self.superseded(generation) {
                return;
            }
            let touched = self.board.set(target, "numerics", found);
            self.publish(&touched, snapshot);
        }
    }

    fn publish(&self, files: &BTreeSet<PathBuf>, snapshot: &Snapshot) {
        for file in files {
            let uri = snapshot
                .uris
                .get(file)
                .cloned()
                .or_else(|| super::documents::uri_of(file));
            if let Some(uri) = uri {
                let version = snapshot.versions.get(file).copied();
                (self.send)(notification(
                    uri,
                    self.board.on(file, &snapshot.unsaved),
                    version,
                ));
            }
        }
    }
}

/// The assembled sources and the files they came from: equal identity, equal messages.
fn program_identity(assembly: &marchlab_scene::scene::Assembly) -> u64 {
    let mut key = assembly.program_key();
    for dep in &assembly.assembled.deps {
        key =
            key.rotate_left(5) ^ marchlab_shader::content_hash(dep.as_os_str().as_encoded_bytes());
    }
    key
}

fn internal(target: &Target) -> Found {
    Found {
        file: target.file(),
        line: 0,
        column: None,
        severity: Severity::Error,
        message: "internal error: marchlab lsp failed while checking this; the server goes on (please report it with the file)".into(),
    }
}

/// A project's sound pass, built as the window builds it: its errors on `sound.glsl`.
fn sound_found(
    gl: &glow::Context,
    dir: &Path,
    project: &marchlab_scene::scene::Project,
    unsaved: &Unsaved,
) -> Vec<Found> {
    use marchlab_scene::dialects::shadertoy::sound::{assemble_sound_unsaved, SOUND};
    let file = dir.join(SOUND);
    match assemble_sound_unsaved(dir, &project.shader_roots, unsaved) {
        Ok(None) => Vec::new(),
        Ok(Some(assembled)) => {
            match marchlab_render::engine::sound::SoundPass::new(gl, &assembled, &file) {
                Ok(pass) => {
                    pass.delete(gl);
                    Vec::new()
                }
                Err(e) => of_build_error(&e, &file),
            }
        }
        Err(e) => of_scene_error(&e, &file),
    }
}
