//! marchlab as an installed tool: the binary copied out of the build tree and run from a
//! folder with no checkout around renders a preset (from the embedded library) and `init`
//! creates a workspace that passes `check`.

use std::path::Path;
use std::process::Command;

fn run(bin: &Path, cwd: &Path, home: &Path, args: &[&str]) -> (bool, String) {
    let out = Command::new(bin)
        .args(args)
        .current_dir(cwd)
        .env("MARCHLAB_HOME", home)
        .output()
        .expect("spawn");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}

#[test]
fn the_copied_binary_runs_anywhere_and_init_makes_a_workspace() {
    let tmp = tempfile::tempdir().expect("tmp");
    let bin_dir = tmp.path().join("bin");
    let work = tmp.path().join("elsewhere");
    let home = tmp.path().join("home");
    std::fs::create_dir_all(&bin_dir).expect("bin");
    std::fs::create_dir_all(&work).expect("work");
    let bin = bin_dir.join("marchlab");
    std::fs::copy(env!("CARGO_BIN_EXE_marchlab"), &bin).expect("copy binary");

    let (ok, text) = run(
        &bin,
        &work,
        &home,
        &[
            "render",
            "--preset",
            "basic",
            "--size",
            "32x24",
            "--out",
            "basic.png",
        ],
    );
    assert!(ok, "{text}");
    let img = image::open(work.join("basic.png")).expect("png").to_rgba8();
    assert_eq!(img.dimensions(), (32, 24));
    assert!(
        img.pixels().any(|p| p.0[0] != img.get_pixel(0, 0).0[0]),
        "not a flat image"
    );
    // The library came from the binary, written out under MARCHLAB_HOME.
    let libs: Vec<_> = std::fs::read_dir(&home).expect("home").flatten().collect();
    assert!(
        libs.iter()
            .any(|e| e.path().join("shaders/lib/prelude.glsl").is_file()),
        "no written-out library in {}",
        home.display()
    );
    let (ok, text) = run(&bin, &work, &home, &["presets"]);
    assert!(ok && text.contains("demo1"), "{text}");

    let (ok, text) = run(&bin, &work, &home, &["init", "ws", "--name", "first"]);
    assert!(ok, "{text}");
    assert!(work.join("ws/shaders/scenes/first.glsl").is_file());
    assert!(work.join("ws/shaders/lib/prelude.glsl").is_file());
    let (ok, text) = run(&bin, &work, &home, &["check", "ws/presets/first.toml"]);
    assert!(ok, "{text}");
    // The workspace's own library is used: a change there shows up.
    let lib = work.join("ws/shaders/lib/sdf.glsl");
    let mut sdf = std::fs::read_to_string(&lib).expect("sdf");
    sdf.push_str("\nfloat workspaceOnly( { }\n");
    std::fs::write(&lib, sdf).expect("edit");
    let (ok, text) = run(&bin, &work, &home, &["check", "ws/presets/first.toml"]);
    assert!(!ok && text.contains("ws/shaders/lib/sdf.glsl:"), "{text}");
    // init refuses a folder that is not empty, and writes nothing.
    let (ok, text) = run(&bin, &work, &home, &["init", "ws"]);
    assert!(!ok && text.contains("not empty"), "{text}");
}
