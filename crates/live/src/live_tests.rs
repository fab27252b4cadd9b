//! One test per race of the live loop, on real files and the real assembler (no GL): the
//! "worker" here assembles, which reads exactly what a real build reads.

use super::*;
use marchlab_scene::scene::{Project, Source};
use std::fs;

struct Harness {
    dir: tempfile::TempDir,
    project: Project,
    config: SceneConfig,
    live: LiveLoop,
    /// Generations asked for and not yet run, in order.
    queued: Vec<u64>,
    installed: u32,
    answers: Vec<String>,
    logs: Vec<String>,
    diagnostics: Vec<String>,
}

impl Harness {
    /// A scene `scene.glsl` including `lib.glsl`, opened as a preset or as a bare shader.
    fn new(files: &[(&str, &str)], preset: bool) -> Self {
        let dir = tempfile::tempdir().expect("tmp");
        for (name, text) in files {
            let p = dir.path().join(name);
            fs::create_dir_all(p.parent().expect("parent")).expect("mkdir");
            fs::write(p, text).expect("write");
        }
        let project = Project {
            shader_roots: vec![dir.path().canonicalize().expect("canon")],
            presets_dir: dir.path().to_path_buf(),
            fallback_presets: None,
        };
        let (config, live) = if preset {
            let file = dir.path().join("p.toml");
            (
                SceneConfig::from_preset(&file).expect("preset"),
                LiveLoop::new("p", Some(&file)),
            )
        } else {
            (
                SceneConfig::from_shader(&dir.path().join("scene.glsl")),
                LiveLoop::new("scene", None),
            )
        };
        let mut h = Self {
            dir,
            project,
            config,
            live,
            queued: Vec::new(),
            installed: 0,
            answers: Vec::new(),
            logs: Vec::new(),
            diagnostics: Vec::new(),
        };
        let a = h.live.start();
        h.apply(a);
        h
    }

    fn path(&self, name: &str) -> PathBuf {
        self.dir.path().canonicalize().expect("canon").join(name)
    }

    fn write(&self, name: &str, text: &str) {
        fs::write(self.path(name), text).expect("write");
    }

    fn apply(&mut self, actions: Vec<Action>) {
        for a in actions {
            match a {
                Action::Build { generation } => self.queued.push(generation),
                Action::ApplyPreset(fresh) => {
                    let camera = self.config.camera;
                    self.config = *fresh;
                    self.config.camera = camera;
                }
                Action::Install => self.installed += 1,
                Action::Discard => {}
                Action::Diagnostics { lines, .. } => self.diagnostics = lines,
                Action::Log(l) => self.logs.push(l),
                Action::Answer(a) => {
                    self.answers.push(a);
                    self.live.answered();
                }
            }
        }
    }

    /// The worker reads the files now (the bytes on disk at this moment).
    fn read_now(&self) -> (Reads, Outcome) {
        let (result, reads) = self.config.assemble_traced(&self.project);
        let outcome = match result {
            Ok(_) => Outcome::Ok {
                compile_ms: 1.0,
                cached: false,
            },
            Err(e) => Outcome::Failed {
                diagnostics: e.diagnostics(),
            },
        };
        (reads, outcome)
    }

    /// Run the oldest queued build to the end, reading the disk now.
    fn finish_build(&mut self) {
        let generation = self.queued.remove(0);
        let (reads, outcome) = self.read_now();
        let a = self.live.build_finished(generation, reads, outcome);
        self.apply(a);
    }

    fn present(&mut self) {
        let a = self.live.presented(Instant::now(), 1.0);
        self.apply(a);
    }

    fn event(&mut self, names: &[&str]) {
        let paths: Vec<PathBuf> = names.iter().map(|n| self.path(n)).collect();
        let a = self.live.files_changed(&paths, Instant::now());
        self.apply(a);
    }

    /// Run every queued build and present, as the window would between frames.
    fn settle(&mut self) {
        while !self.queued.is_empty() {
            self.finish_build();
            self.present();
        }
    }

    fn wait_reload(&mut self) -> Option<String> {
        let n = self.answers.len();
        let a = self.live.wait_reload(0.0, Instant::now());
        self.apply(a);
        let a = self.live.tick(Instant::now());
        self.apply(a);
        self.answers.get(n).cloned()
    }
}

const LIB: &str = "float lib() { return 1.0; }\n";

fn scene(body: &str) -> String {
    format!("#include \"lib.glsl\"\nvoid main() {{ {body} }}\n")
}

#[test]
fn a_save_during_a_build_is_built_again() {
    let mut h = Harness::new(&[("scene.glsl", &scene("A;")), ("lib.glsl", LIB)], false);
    h.settle();
    assert_eq!(h.installed, 1);
    h.write("scene.glsl", &scene("B;"));
    h.event(&["scene.glsl"]);
    assert_eq!(h.queued.len(), 1, "a save starts a build");
    // The worker read B; a second save lands before its result does, and its event
    // arrives only after the result: the result must not count the new save as seen.
    let generation = h.queued.remove(0);
    let (reads, outcome) = h.read_now();
    h.write("scene.glsl", &scene("C;"));
    let a = h.live.build_finished(generation, reads, outcome);
    h.apply(a);
    assert_eq!(h.installed, 1, "the result for B is stale: not installed");
    assert_eq!(h.queued.len(), 1, "a new build is requested at once");
    h.event(&["scene.glsl"]);
    assert_eq!(h.queued.len(), 1, "the late event adds no second build");
    h.settle();
    assert_eq!(h.installed, 2);
    assert!(h.live.shown.changed_on_disk().is_empty(), "on screen: C");
    assert!(h
        .wait_reload()
        .is_some_and(|a| a.starts_with("ok reload ok:")));
    assert_eq!(
        h.wait_reload().as_deref(),
        Some("error: timeout"),
        "one outcome"
    );
}

#[test]
fn two_saves_in_one_debounce_window_build_once() {
    let mut h = Harness::new(&[("scene.glsl", &scene("A;")), ("lib.glsl", LIB)], false);
    h.settle();
    h.write("scene.glsl", &scene("B;"));
    h.write("scene.glsl", &scene("C;"));
    h.event(&["scene.glsl", "scene.glsl"]);
    assert_eq!(h.queued.len(), 1);
    h.settle();
    assert_eq!(h.installed, 2);
    assert!(h.live.shown.changed_on_disk().is_empty());
}

/// With a short debounce, one save written in two steps (a first part, then the rest a few
/// ms later) can arrive as two batches of events: the first builds the half file (its
/// include cut off: a failure, shown as such), and the second must build again and end on
/// the whole file, not stay on the half one's error.
#[test]
fn a_save_split_over_two_event_batches_ends_on_the_whole_file() {
    let mut h = Harness::new(&[("scene.glsl", &scene("A;")), ("lib.glsl", LIB)], false);
    h.settle();
    assert_eq!(h.installed, 1);
    let whole = scene("B;");
    h.write("scene.glsl", &whole[..whole.len() / 2]);
    h.event(&["scene.glsl"]);
    assert_eq!(h.queued.len(), 1, "the first batch builds what is on disk");
    h.settle();
    assert_eq!(h.installed, 1, "the half file fails: A stays on screen");
    assert!(!h.diagnostics.is_empty(), "and its error is shown");
    h.write("scene.glsl", &whole);
    h.event(&["scene.glsl"]);
    assert_eq!(h.queued.len(), 1, "the second batch builds again");
    h.settle();
    assert_eq!(h.installed, 2, "the whole file is installed");
    assert!(
        h.live.shown.changed_on_disk().is_empty(),
        "on screen: the whole file"
    );
    let last = h.logs.last().cloned().unwrap_or_default();
    assert!(
        last.starts_with("reload ok:"),
        "the last outcome: {:?}",
        h.logs
    );
    assert!(
        h.logs.iter().any(|l| l.starts_with("reload failed:")),
        "the half file's outcome: {:?}",
        h.logs
    );
}

#[test]
fn a_file_the_failed_build_never_reached_does_not_rebuild() {
    let mut h = Harness::new(
        &[
            (
                "scene.glsl",
                "#include \"lib.glsl\"\n#include \"late.glsl\"\nvoid main() {}\n",
            ),
            ("lib.glsl", LIB),
            ("late.glsl", "float late;\n"),
        ],
        false,
    );
    h.settle();
    // lib.glsl now includes a file that does not exist: the build stops there.
    h.write("lib.glsl", "#include \"nowhere.glsl\"\n");
    h.event(&["lib.glsl"]);
    h.settle();
    assert!(
        h.diagnostics[0].contains("nowhere.glsl"),
        "{:?}",
        h.diagnostics
    );
    h.write("late.glsl", "float late2;\n");
    h.event(&["late.glsl"]);
    assert!(h.queued.is_empty(), "late.glsl cannot change the outcome");
}

#[test]
fn a_missing_include_created_after_the_failure_rebuilds() {
    let mut h = Harness::new(
        &[("scene.glsl", "#include \"inc/new.glsl\"\nvoid main() {}\n")],
        false,
    );
    h.settle();
    assert!(h.logs[0].starts_with("load failed:"), "{:?}", h.logs);
    fs::create_dir_all(h.path("inc")).expect("mkdir");
    h.write("inc/new.glsl", "float x;\n");
    h.event(&["inc/new.glsl"]);
    assert_eq!(h.queued.len(), 1, "the created include is a dependency");
    h.settle();
    assert_eq!(h.installed, 1);
    assert!(h
        .wait_reload()
        .is_some_and(|a| a.starts_with("ok reload ok:")));
    assert!(
        h.live.folders().contains(&h.path("inc")),
        "the folder of a missing include is watched"
    );
}

#[test]
fn a_start_up_failure_reloads_when_fixed() {
    // A malformed slider annotation: the file was read whole, and the build failed.
    let broken = "uniform float uK = 1.0; // @slider(oops)\nvoid main() {}\n";
    let mut h = Harness::new(&[("scene.glsl", broken)], false);
    assert!(
        h.live.blocks_console(),
        "the console waits for the first build"
    );
    h.settle();
    assert!(!h.live.blocks_console());
    assert_eq!(h.installed, 0);
    assert!(
        h.logs[0].starts_with("load failed:") && h.logs[0].contains("scene.glsl:1"),
        "{:?}",
        h.logs
    );
    assert_eq!(
        h.wait_reload().as_deref(),
        Some("error: timeout"),
        "start-up is no reload"
    );
    h.write("scene.glsl", "void main() {}\n");
    h.event(&["scene.glsl"]);
    assert_eq!(
        h.queued.len(),
        1,
        "the shader is watched although its first build failed"
    );
    h.settle();
    assert_eq!(h.installed, 1);
    assert!(h
        .wait_reload()
        .is_some_and(|a| a.starts_with("ok reload ok:")));
}

const PRESET: &str = "title = \"P\"\ndescription = \"d\"\nscene = \"scene.glsl\"\n";

#[test]
fn a_broken_preset_is_a_failure_until_fixed() {
    let mut h = Harness::new(
        &[
            ("scene.glsl", &scene("A;")),
            ("lib.glsl", LIB),
            ("p.toml", PRESET),
        ],
        true,
    );
    h.settle();
    h.write("p.toml", "title = \"P\"\ndescription = \"d\"\nscene = \n");
    h.event(&["p.toml"]);
    assert!(h.queued.is_empty(), "nothing to build from a broken preset");
    let r = h.wait_reload().expect("an outcome");
    assert!(
        r.starts_with("ok reload failed: ") && r.contains("p.toml:3"),
        "{r}"
    );
    assert!(h
        .logs
        .iter()
        .any(|l| l.starts_with("reload failed:") && l.contains("p.toml:3")));
    assert!(
        !h.logs.iter().any(|l| l.starts_with("reload ok")),
        "{:?}",
        h.logs
    );
    assert!(h.diagnostics[0].contains("p.toml:3"), "{:?}", h.diagnostics);
    // A scene save while the preset is broken still reports the preset.
    h.write("scene.glsl", &scene("B;"));
    h.event(&["scene.glsl"]);
    assert!(h.queued.is_empty());
    assert!(h.wait_reload().is_some_and(|a| a.contains("p.toml:3")));
    h.write("p.toml", &format!("{PRESET}effects = [\"ao\"]\n"));
    h.event(&["p.toml"]);
    assert_eq!(h.queued.len(), 1);
    assert_eq!(
        h.config.effects,
        vec![marchlab_scene::scene::Effect::Ao],
        "the fixed preset is applied"
    );
    h.settle();
    assert!(h
        .wait_reload()
        .is_some_and(|a| a.starts_with("ok reload ok:")));
}

#[test]
fn a_save_that_restores_the_shown_content_needs_no_build() {
    let mut h = Harness::new(&[("scene.glsl", &scene("A;")), ("lib.glsl", LIB)], false);
    h.settle();
    let builds = h.installed;
    h.write("scene.glsl", &scene("B;"));
    h.event(&["scene.glsl"]);
    let generation = h.queued.remove(0);
    let (reads, outcome) = h.read_now();
    h.write("scene.glsl", &scene("A;"));
    h.event(&["scene.glsl"]);
    let a = h.live.build_finished(generation, reads, outcome);
    h.apply(a);
    assert!(
        h.queued.is_empty(),
        "A is what the program on screen was built from"
    );
    assert_eq!(h.installed, builds, "B is never shown");
    assert_eq!(
        h.wait_reload().as_deref(),
        Some("error: timeout"),
        "nothing changed"
    );
    assert!(
        h.logs.last().is_some_and(|l| l.contains("unchanged")),
        "{:?}",
        h.logs
    );
    assert!(h.live.shown.changed_on_disk().is_empty(), "no stale state");
    // Touching the file with the same bytes does nothing at all.
    h.write("scene.glsl", &scene("A;"));
    h.event(&["scene.glsl"]);
    assert!(h.queued.is_empty());
}

#[test]
fn an_editor_mid_save_waits_for_the_content() {
    let mut h = Harness::new(&[("scene.glsl", &scene("A;")), ("lib.glsl", LIB)], false);
    h.settle();
    h.write("scene.glsl", "");
    h.event(&["scene.glsl"]);
    assert!(h.queued.is_empty(), "a truncated file is not built");
    fs::remove_file(h.path("scene.glsl")).expect("rm");
    h.event(&["scene.glsl"]);
    assert!(h.queued.is_empty(), "a deleted file is not built");
    h.write("scene.glsl", &scene("B;"));
    h.event(&["scene.glsl"]);
    assert_eq!(h.queued.len(), 1);
}

#[test]
fn a_config_change_during_a_build_is_not_lost() {
    let mut h = Harness::new(&[("scene.glsl", &scene("A;")), ("lib.glsl", LIB)], false);
    h.settle();
    h.write("scene.glsl", &scene("B;"));
    h.event(&["scene.glsl"]);
    let a = h.live.request(Vec::new(), None, true, true);
    h.apply(a);
    assert!(
        h.live.blocks_console(),
        "the effect command waits for its build"
    );
    // The superseded build's result is dropped; the newer one answers for both.
    let first = h.queued.remove(0);
    let (reads, outcome) = h.read_now();
    let a = h.live.build_finished(first, reads, outcome);
    h.apply(a);
    assert_eq!(h.installed, 1);
    h.settle();
    assert_eq!(h.installed, 2);
    assert!(h
        .answers
        .last()
        .is_some_and(|a| a.starts_with("ok reload ok:")));
    assert!(matches!(h.config.source, Source::Shader { .. }));
}

/// Deleting (or renaming away) a file the shown build read rebuilds once the grace for an
/// editor's delete-and-recreate is over; a recreate within it builds nothing extra.
#[test]
fn a_deleted_or_renamed_file_rebuilds_after_the_grace() {
    let mut h = Harness::new(
        &[
            (
                "image.glsl",
                "void mainImage(out vec4 o, in vec2 p) { o = vec4(helper()); }\n",
            ),
            ("common.glsl", "float helper() { return 1.0; }\n"),
            (
                "buffer_b.glsl",
                "void mainImage(out vec4 o, in vec2 p) { o = vec4(helper()); }\n",
            ),
            (
                "shadertoy.toml",
                "[image]\niChannel0 = { buffer = \"b\" }\n",
            ),
            // Harness::new opens scene.glsl first; the test switches to the project.
            ("scene.glsl", "void main() {}\n"),
        ],
        false,
    );
    h.settle();
    h.config = SceneConfig::from_project(h.dir.path());
    let a = h.live.request(Vec::new(), None, false, true);
    h.apply(a);
    h.settle();
    assert!(h.diagnostics.is_empty(), "{:?}", h.diagnostics);
    let built = h.installed;
    // An editor deletes and writes again: nothing to build, before or after the grace.
    let common = h.path("common.glsl");
    fs::remove_file(&common).expect("rm");
    h.event(&["common.glsl"]);
    fs::write(&common, "float helper() { return 1.0; }\n").expect("w");
    h.event(&["common.glsl"]);
    let a = h.live.tick(Instant::now() + GONE_GRACE);
    h.apply(a);
    assert!(h.queued.is_empty(), "same bytes back: no build");
    // Renamed away: no build at the event, one after the grace, and it fails by name.
    fs::rename(h.path("buffer_b.glsl"), h.path("buffer_b_old.glsl")).expect("mv");
    h.event(&["buffer_b.glsl", "buffer_b_old.glsl"]);
    assert!(h.queued.is_empty(), "maybe an editor mid-save");
    assert!(
        h.live.waiting_until().is_some(),
        "the window wakes for the check"
    );
    let a = h.live.tick(Instant::now() + GONE_GRACE);
    h.apply(a);
    assert_eq!(h.queued.len(), 1, "gone after the grace: deleted");
    h.settle();
    assert!(
        h.logs.iter().any(|l| l.contains("buffer_b.glsl deleted")),
        "{:?}",
        h.logs
    );
    assert!(
        h.diagnostics
            .iter()
            .any(|d| d.contains("buffer `b` has no buffer_b.glsl")),
        "{:?}",
        h.diagnostics
    );
    assert_eq!(h.installed, built);
    // Settings deleted: the project builds without the bindings.
    fs::rename(h.path("buffer_b_old.glsl"), h.path("buffer_b.glsl")).expect("mv");
    h.event(&["buffer_b.glsl"]);
    h.settle();
    assert_eq!(h.installed, built + 1);
    fs::remove_file(h.path("shadertoy.toml")).expect("rm");
    h.event(&["shadertoy.toml"]);
    let a = h.live.tick(Instant::now() + GONE_GRACE);
    h.apply(a);
    h.settle();
    assert_eq!(h.installed, built + 2, "rebuilt without shadertoy.toml");
}
