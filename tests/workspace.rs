//! The installed tool and workspaces (issue 19, items 23–26): a workspace keeps the
//! embedded presets, `init` writes all or nothing, an unusable MARCHLAB_HOME is an error
//! naming it, and an edited written-out library is written again.

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

fn run(cwd: &Path, home: &std::ffi::OsStr, args: &[&str]) -> (i32, String) {
    let (code, text) = cli::marchlab_in(cwd, args, &[("MARCHLAB_HOME", home)]);
    (code.unwrap_or(-1), text)
}

#[test]
fn a_workspace_has_its_own_presets_and_the_embedded_ones() {
    let tmp = tempfile::tempdir().expect("tmp");
    let home = tmp.path().join("home");
    let (rc, text) = run(
        tmp.path(),
        home.as_os_str(),
        &["init", "ws", "--name", "my_scene"],
    );
    assert_eq!(rc, 0, "{text}");
    let ws = tmp.path().join("ws");
    let (rc, text) = run(&ws, home.as_os_str(), &["presets"]);
    assert_eq!(rc, 0, "{text}");
    for name in ["my_scene", "demo1", "fractal"] {
        assert!(text.contains(name), "{name}: {text}");
    }
    let (rc, text) = run(&ws, home.as_os_str(), &["check", "demo1", "my_scene"]);
    assert_eq!(rc, 0, "{text}");
    assert!(
        text.contains("ok demo1") && text.contains("ok my_scene"),
        "{text}"
    );
}

#[test]
fn init_writes_everything_or_nothing_and_quotes_its_hint() {
    let tmp = tempfile::tempdir().expect("tmp");
    let home = tmp.path().join("home");
    let long = "n".repeat(300);
    let (rc, text) = run(
        tmp.path(),
        home.as_os_str(),
        &["init", "ws", "--name", &long],
    );
    assert_eq!(rc, 1, "{text}");
    assert!(text.contains("use at most 200"), "{text}");
    assert!(!tmp.path().join("ws").exists(), "nothing written");
    let (rc, text) = run(
        tmp.path(),
        home.as_os_str(),
        &["init", "my ws", "--name", "a"],
    );
    assert_eq!(rc, 0, "{text}");
    assert!(
        text.contains("run it:   marchlab run --preset 'my ws/presets/a.toml'"),
        "{text}"
    );
    let left: Vec<_> = std::fs::read_dir(tmp.path())
        .expect("ls")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".marchlab-init"))
        .collect();
    assert!(left.is_empty(), "staging left behind: {left:?}");
}

#[test]
fn an_unusable_marchlab_home_is_an_error_naming_it() {
    let tmp = tempfile::tempdir().expect("tmp");
    let file = tmp.path().join("home_is_a_file");
    std::fs::write(&file, "x").expect("w");
    let (rc, text) = run(tmp.path(), file.as_os_str(), &["presets"]);
    assert_eq!(rc, 1, "{text}");
    assert!(
        text.contains("home_is_a_file: cannot write the embedded shader library there"),
        "{text}"
    );
    let (rc, text) = run(tmp.path(), std::ffi::OsStr::new(""), &["check"]);
    assert_eq!(rc, 1, "{text}");
    assert!(text.contains("MARCHLAB_HOME is set but empty"), "{text}");
    let names: Vec<_> = std::fs::read_dir(tmp.path())
        .expect("ls")
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(
        names.len(),
        1,
        "nothing written in the current folder: {names:?}"
    );
}

#[test]
fn an_edited_or_incomplete_written_out_library_is_written_again() {
    let tmp = tempfile::tempdir().expect("tmp");
    let home = tmp.path().join("home");
    let render = |out: &str| {
        run(
            tmp.path(),
            home.as_os_str(),
            &[
                "render", "--preset", "basic", "--size", "16x12", "--out", out,
            ],
        )
    };
    let (rc, text) = render("a.png");
    assert_eq!(rc, 0, "{text}");
    let lib = std::fs::read_dir(&home)
        .expect("home")
        .flatten()
        .map(|e| e.path())
        .find(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("library-"))
        })
        .expect("library folder");
    let preset = lib.join("presets/basic.toml");
    let original = std::fs::read(&preset).expect("preset");
    let sdf = lib.join("shaders/lib/sdf.glsl");
    std::fs::write(&sdf, "this is not GLSL\n").expect("edit");
    let (rc, text) = render("b.png");
    assert_eq!(rc, 0, "{text}");
    assert!(
        text.contains("shaders/lib/sdf.glsl differ from this marchlab's library; writing it again"),
        "{text}"
    );
    assert_ne!(std::fs::read(&sdf).expect("sdf"), b"this is not GLSL\n");
    let a = image::open(tmp.path().join("a.png")).expect("a").to_rgba8();
    let b = image::open(tmp.path().join("b.png")).expect("b").to_rgba8();
    assert_eq!(a.as_raw(), b.as_raw(), "the shipped library rendered");
    std::fs::remove_file(lib.join(".complete")).expect("rm marker");
    std::fs::write(&preset, "broken = [\n").expect("edit");
    let (rc, text) = render("c.png");
    assert_eq!(rc, 0, "{text}");
    assert_eq!(std::fs::read(&preset).expect("preset"), original);
    assert!(lib.join(".complete").is_file());
}
