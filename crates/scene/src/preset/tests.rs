use super::*;
use marchlab_shader::{UniformType, Widget};

const GOOD: &str = r#"title = "T"
description = "D"
figure = "Obr. 3"
scene = "scenes/a.glsl"
effects = ["ao", "soft_shadows"]
marcher = ["relative_eps"]
[camera]
position = [0.0, 1.0, 4.0]
yaw = 10.0
[uniforms]
uMaxSteps = 128
uSky = [0.1, 0.2, 0.3]
"#;

fn spec(name: &str, ty: UniformType) -> UniformSpec {
    UniformSpec {
        name: name.into(),
        ty,
        default: UniformValue::Int(0),
        widget: Widget::Field,
        file: "x".into(),
        line: 1,
    }
}

#[test]
fn good_preset_parses() {
    let p = Preset::parse(GOOD, Path::new("p.toml")).expect("parse");
    assert_eq!(
        p.effects,
        [crate::names::Effect::Ao, crate::names::Effect::SoftShadows]
    );
    assert_eq!(p.camera.fov, 60.0);
    assert_eq!(p.uniforms["uMaxSteps"], UniformValue::Int(128));
    assert_eq!(p.uniforms["uSky"], UniformValue::Vec(vec![0.1, 0.2, 0.3]));
    let specs = [
        spec("uMaxSteps", UniformType::Int),
        spec("uSky", UniformType::Vec3),
    ];
    p.check_uniforms(Path::new("p.toml"), &specs, &[])
        .expect("uniforms fit");
}

#[test]
fn each_error_names_file_line_and_key() {
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            "unknown key",
            "title = \"T\"",
            "title = \"T\"\nbogus = 1",
            "unknown field `bogus`",
        ),
        (
            "unknown effect",
            r#"effects = ["ao", "soft_shadows"]"#,
            r#"effects = ["ao", "warp"]"#,
            "unknown effect `warp`",
        ),
        (
            "wrong type",
            r#"effects = ["ao", "soft_shadows"]"#,
            r#"effects = "ao""#,
            "invalid type",
        ),
        (
            "unknown marcher",
            r#"marcher = ["relative_eps"]"#,
            r#"marcher = ["fast"]"#,
            "unknown marcher feature `fast`",
        ),
        (
            "camera key",
            "yaw = 10.0",
            "yaw = 10.0\nroll = 3.0",
            "unknown field `roll`",
        ),
        (
            "fov range",
            "yaw = 10.0",
            "yaw = 10.0\nfov = 500.0",
            "not a field of view",
        ),
        ("syntax", "[uniforms]", "[uniforms", "expected"),
        (
            "uniform type",
            "uMaxSteps = 128",
            "uMaxSteps = \"many\"",
            "uMaxSteps",
        ),
    ];
    for (what, find, replace, want) in cases {
        let text = GOOD.replacen(find, replace, 1);
        assert_ne!(text, GOOD, "{what}: pattern not found");
        let err = Preset::parse(&text, Path::new("presets/x.toml")).expect_err(what);
        let msg = err.to_string();
        assert!(msg.starts_with("presets/x.toml:"), "{what}: {msg}");
        assert!(msg.contains(want), "{what}: {msg}");
        let line: usize = msg
            .split(':')
            .nth(1)
            .and_then(|l| l.parse().ok())
            .unwrap_or(0);
        assert!(line > 0, "{what}: no line in {msg}");
    }
}

#[test]
fn missing_key_is_an_error() {
    let text = GOOD.replace("scene = \"scenes/a.glsl\"\n", "");
    let msg = Preset::parse(&text, Path::new("p.toml"))
        .expect_err("no scene")
        .to_string();
    assert!(msg.contains("missing field `scene`"), "{msg}");
}

#[test]
fn uniform_errors_name_the_key() {
    let p = Preset::parse(GOOD, Path::new("p.toml")).expect("parse");
    let dir = tempfile::tempdir().expect("dir");
    let f = dir.path().join("p.toml");
    std::fs::write(&f, GOOD).expect("write");
    let wrong = [
        spec("uMaxSteps", UniformType::Int),
        spec("uSky", UniformType::Vec2),
    ];
    let msg = p
        .check_uniforms(&f, &wrong, &[])
        .expect_err("type")
        .to_string();
    assert!(
        msg.contains("`uniforms.uSky`") && msg.contains(":12:"),
        "{msg}"
    );
    let unknown = [spec("uMaxSteps", UniformType::Int)];
    let msg = p
        .check_uniforms(&f, &unknown, &[])
        .expect_err("unknown")
        .to_string();
    assert!(
        msg.contains("declares no annotated uniform `uSky`"),
        "{msg}"
    );
}

#[test]
fn missing_files_are_errors() {
    let dir = tempfile::tempdir().expect("dir");
    let f = dir.path().join("p.toml");
    std::fs::write(&f, GOOD).expect("write");
    let p = Preset::load(&f).expect("load");
    let msg = p
        .resolve_files(&f, &[dir.path().to_path_buf()])
        .expect_err("scene")
        .to_string();
    assert!(msg.contains(":4: error: `scene`"), "{msg}");
    let msg = Preset::load(&dir.path().join("none.toml"))
        .expect_err("io")
        .to_string();
    assert!(
        msg.contains("none.toml: error: cannot read preset"),
        "{msg}"
    );
}

#[test]
fn save_is_atomic_and_round_trips() {
    let dir = tempfile::tempdir().expect("dir");
    let f = dir.path().join("p.toml");
    let p = Preset::parse(GOOD, &f).expect("parse");
    p.save(&f).expect("save");
    let back = Preset::load(&f).expect("load");
    assert_eq!(p, back);
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .expect("ls")
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn a_failed_save_leaves_no_temp_file() {
    let dir = tempfile::tempdir().expect("dir");
    let p = Preset::parse(GOOD, &dir.path().join("p.toml")).expect("parse");
    // Renaming a file over a folder fails after the temp file was written.
    let target = dir.path().join("taken.toml");
    std::fs::create_dir(&target).expect("mkdir");
    std::fs::write(target.join("keep"), "x").expect("w");
    assert!(p.save(&target).is_err());
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .expect("ls")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, vec!["taken.toml".to_string()]);
}

#[test]
fn stale_save_temps_are_removed_and_nothing_else() {
    let dir = tempfile::tempdir().expect("dir");
    let old = std::time::SystemTime::now() - std::time::Duration::from_secs(120);
    let make = |name: &str, aged: bool| {
        let p = dir.path().join(name);
        std::fs::write(&p, "x").expect("w");
        if aged {
            std::fs::File::options()
                .write(true)
                .open(&p)
                .expect("open")
                .set_modified(old)
                .expect("mtime");
        }
        p
    };
    let stale = make(".demo.toml.4242.tmp", true);
    let fresh = make(".demo.toml.4243.tmp", false);
    let others = [
        make("demo.toml", true),
        make(".notes.tmp", true),
        make(".demo.toml.12ab.tmp", true),
        make(".x.glsl.77.tmp", true),
    ];
    let removed = remove_stale_temps(dir.path(), std::time::Duration::from_secs(60));
    assert_eq!(removed, vec![stale.clone()]);
    assert!(
        !stale.exists() && fresh.exists(),
        "a save in progress is kept"
    );
    assert!(others.iter().all(|p| p.exists()));
}

#[test]
fn saving_elsewhere_rebases_texture_paths() {
    let dir = tempfile::tempdir().expect("dir");
    let root = dir.path().canonicalize().expect("canonical");
    std::fs::create_dir_all(root.join("a/tex")).expect("mkdir");
    std::fs::create_dir_all(root.join("b/c")).expect("mkdir");
    std::fs::write(root.join("a/tex/wood.png"), b"png").expect("write");
    let mut p = Preset::parse(GOOD, Path::new("p.toml")).expect("parse");
    p.textures.insert("uWood".into(), "tex/wood.png".into());
    let from = root.join("a/p.toml");
    let to = root.join("b/c/q.toml");
    let moved = p.rebased(&from, &to);
    assert_eq!(
        moved.textures["uWood"],
        PathBuf::from("../../a/tex/wood.png")
    );
    assert_eq!(
        moved
            .texture_path(&to, &moved.textures["uWood"])
            .canonicalize()
            .expect("resolves"),
        root.join("a/tex/wood.png")
    );
    // Same folder: unchanged.
    let same = p.rebased(&from, &root.join("a/copy.toml"));
    assert_eq!(same.textures["uWood"], PathBuf::from("tex/wood.png"));
}

#[test]
fn non_finite_numbers_are_refused() {
    for (what, text) in [
        (
            "camera",
            GOOD.replace("position = [0.0, 1.0, 4.0]", "position = [nan, 1.0, 4.0]"),
        ),
        ("yaw", GOOD.replace("yaw = 10.0", "yaw = inf")),
        ("time", format!("time = -inf\n{GOOD}")),
        (
            "uniform",
            GOOD.replace("uMaxSteps = 128", "uMaxSteps = 128\nuK = nan"),
        ),
        ("vector", GOOD.replace("[0.1, 0.2, 0.3]", "[0.1, nan, 0.3]")),
    ] {
        let err = Preset::parse(&text, Path::new("p.toml")).expect_err(what);
        assert!(err.to_string().contains("finite"), "{what}: {err}");
    }
}

#[test]
fn camera_keys_make_a_path_and_bad_keys_name_their_line() {
    let keys = |body: &str| GOOD.replacen("[uniforms]", &format!("{body}[uniforms]"), 1);
    let two = keys(
        "[[camera.keys]]\ntime = 0.0\nposition = [0.0, 1.0, 4.0]\nyaw = 0.0\npitch = 0.0\n[[camera.keys]]\ntime = 2.0\nposition = [1.0, 1.0, 2.0]\npitch = 0.0\nyaw = 30.0\n",
    );
    let p = Preset::parse(&two, Path::new("p.toml")).expect("two keys");
    let path = p.camera_path().expect("a path");
    assert_eq!(path.keys().len(), 2);
    assert_eq!(path.at(2.0).yaw, 30.0);
    // The keys are enough: without [camera] position the camera opens at the first key.
    let keys_only = "title = \"t\"\nscene = \"scenes/basic.glsl\"\n[camera]\nfov = 55\n[[camera.keys]]\ntime = 0.0\nposition = [2.0, 1.5, 4.0]\nyaw = 20.0\npitch = -5.0\n[[camera.keys]]\ntime = 3.0\nposition = [1.0, 1.0, 2.0]\nyaw = 0.0\npitch = 0.0\n";
    let p = Preset::parse(keys_only, Path::new("p.toml")).expect("keys without a position");
    assert_eq!(p.camera.position, [2.0, 1.5, 4.0]);
    assert_eq!(
        (p.camera.yaw, p.camera.pitch, p.camera.fov),
        (20.0, -5.0, 55.0)
    );
    let none = Preset::parse(
        "title = \"t\"\nscene = \"scenes/basic.glsl\"\n[camera]\nfov = 55\n",
        Path::new("p.toml"),
    )
    .expect_err("no position, no keys")
    .to_string();
    assert!(
        none.contains("missing field `position`") && none.contains("[[camera.keys]]"),
        "{none}"
    );
    let cases = [
        ("one key", "[[camera.keys]]\ntime = 0.0\nposition = [0.0, 1.0, 4.0]\nyaw = 0.0\npitch = 0.0\n", 10, "at least two keys"),
        (
            "out of order",
            "[[camera.keys]]\ntime = 1.0\nposition = [0.0, 1.0, 4.0]\nyaw = 0.0\npitch = 0.0\n[[camera.keys]]\ntime = 0.5\nposition = [1.0, 1.0, 2.0]\nyaw = 0.0\npitch = 0.0\n",
            15,
            "key 1: time 0.5 is not after the previous key's 1",
        ),
        (
            "nan",
            "[[camera.keys]]\ntime = 0.0\nposition = [0.0, 1.0, 4.0]\nyaw = 0.0\npitch = 0.0\n[[camera.keys]]\ntime = 1.0\nposition = [1.0, nan, 2.0]\nyaw = 0.0\npitch = 0.0\n",
            15,
            "key 1: position is not a finite number",
        ),
    ];
    for (what, body, line, want) in cases {
        let msg = Preset::parse(&keys(body), Path::new("p.toml"))
            .expect_err(what)
            .to_string();
        assert!(msg.starts_with(&format!("p.toml:{line}:")), "{what}: {msg}");
        assert!(msg.contains(want), "{what}: {msg}");
    }
}

#[test]
fn a_presets_bad_midi_source_is_an_error_at_its_line() {
    let text = "scene = \"s.glsl\"\n[midi]\nuBlend = \"cc 1\"\nuGlow = \"knob 3\"\n";
    let file = std::path::Path::new("p.toml");
    let e = Preset::parse(text, file)
        .expect_err("a bad source")
        .to_string();
    assert!(e.contains("p.toml:4:"), "{e}");
    assert!(e.contains("`knob 3` is not a MIDI source"), "{e}");
}
