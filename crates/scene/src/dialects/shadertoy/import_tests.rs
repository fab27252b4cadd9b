//! The importer on JSON that used to import wrong without a word (issue 19, items 1–9).

use super::*;
use serde_json::json;

const CODE: &str = "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }";

fn image(inputs: Value) -> Value {
    json!({"type": "image", "name": "Image", "code": CODE, "inputs": inputs, "outputs": [{"id": "4dfGRr", "channel": 0}]})
}

fn buffer(name: &str, code: &str, id: Value, inputs: Value) -> Value {
    json!({"type": "buffer", "name": name, "code": code, "inputs": inputs, "outputs": [{"id": id, "channel": 0}]})
}

fn buf_in(id: Value, channel: Value) -> Value {
    json!({"id": id, "src": "/media/previz/buffer00.png", "ctype": "buffer", "channel": channel})
}

/// Import `passes` (written next to `extra` files) into a fresh `out`, with `--noise`.
fn run(
    passes: Value,
    extra: &[(&str, &[u8])],
) -> (tempfile::TempDir, Result<Imported, ImportError>) {
    run_noise(passes, extra, true)
}

/// [`run`], with or without `--noise`.
fn run_noise(
    passes: Value,
    extra: &[(&str, &[u8])],
    noise: bool,
) -> (tempfile::TempDir, Result<Imported, ImportError>) {
    let d = tempfile::tempdir().expect("dir");
    let json_file = d.path().join("s.json");
    std::fs::write(
        &json_file,
        json!({"Shader": {"renderpass": passes}}).to_string(),
    )
    .expect("w");
    for (name, bytes) in extra {
        std::fs::write(d.path().join(name), bytes).expect("w");
    }
    let r = import(&json_file, &d.path().join("out"), noise);
    (d, r)
}

#[test]
fn buffer_letters_come_from_shadertoy_ids_and_names_not_list_order() {
    // Buf B (reads A) listed first; both named the short way.
    let passes = json!([
        buffer(
            "Buf B",
            "// B\n",
            json!("custom-b"),
            json!([buf_in(json!("custom-a"), json!(0))])
        ),
        buffer("Buf A", "// A\n", json!("custom-a"), json!([])),
        image(json!([buf_in(json!("custom-b"), json!(0))])),
    ]);
    let (d, r) = run(passes, &[]);
    r.expect("import");
    let out = d.path().join("out");
    let read = |n: &str| std::fs::read_to_string(out.join(n)).expect(n);
    assert_eq!(read("buffer_a.glsl"), "// A\n");
    assert_eq!(read("buffer_b.glsl"), "// B\n");
    let toml = read("shadertoy.toml");
    assert!(
        toml.contains("[buffer_b]\niChannel0 = { buffer = \"a\""),
        "{toml}"
    );
    assert!(
        toml.contains("[image]\niChannel0 = { buffer = \"b\""),
        "{toml}"
    );
    // Shadertoy's own output id wins over list order and an unhelpful name.
    let passes = json!([
        buffer("second", "// B\n", json!("XsXGR8"), json!([])),
        buffer("first", "// A\n", json!(257), json!([])),
        image(json!([buf_in(json!("XsXGR8"), json!(0))])),
    ]);
    let (d, r) = run(passes, &[]);
    r.expect("import");
    let b = std::fs::read_to_string(d.path().join("out/buffer_b.glsl")).expect("b");
    assert_eq!(b, "// B\n");
}

#[test]
fn json_that_would_import_wrong_is_refused_by_name() {
    let cases: Vec<(&str, Value, &str)> = vec![
        (
            "two common passes",
            json!([image(json!([])), {"type": "common", "name": "Common", "code": "//1"}, {"type": "common", "name": "Common 2", "code": "//2"}]),
            "is common already",
        ),
        (
            "two image passes",
            json!([image(json!([])), image(json!([]))]),
            "is image already",
        ),
        (
            "two buffers named A",
            json!([
                image(json!([])),
                buffer("Buffer A", CODE, json!("x"), json!([])),
                buffer("Buf A", CODE, json!("y"), json!([]))
            ]),
            "is buffer_a already",
        ),
        (
            "a buffer of no letter",
            json!([
                image(json!([])),
                buffer("Fluid", CODE, json!("x"), json!([]))
            ]),
            "cannot tell which buffer",
        ),
        (
            "two inputs on one channel",
            json!([
                image(json!([
                    buf_in(json!("a1"), json!(0)),
                    buf_in(json!("a1"), json!(0))
                ])),
                buffer("Buffer A", CODE, json!("a1"), json!([]))
            ]),
            "two inputs on one channel",
        ),
        (
            "inputs without a channel",
            json!([
                image(json!([{"id": "a1", "ctype": "buffer"}, {"ctype": "keyboard"}])),
                buffer("Buffer A", CODE, json!("a1"), json!([]))
            ]),
            "has no `channel`",
        ),
        (
            "channel -1",
            json!([
                image(json!([buf_in(json!("a1"), json!(-1))])),
                buffer("Buffer A", CODE, json!("a1"), json!([]))
            ]),
            "`channel` is -1",
        ),
        (
            "channel 4",
            json!([
                image(json!([buf_in(json!("a1"), json!(4))])),
                buffer("Buffer A", CODE, json!("a1"), json!([]))
            ]),
            "`channel` is 4",
        ),
        (
            "two buffers, one output id",
            json!([
                image(json!([buf_in(json!("same"), json!(0))])),
                buffer("Buffer A", CODE, json!("same"), json!([])),
                buffer("Buffer B", CODE, json!("same"), json!([]))
            ]),
            "output id same is buffer_a's too",
        ),
        (
            "a NUL in the code",
            json!([{"type": "image", "name": "Image", "code": "void mainImage(out vec4 c, in vec2 p) {\n c = vec4(1.0);\u{0} }"}]),
            "NUL byte at line 2, column 16",
        ),
    ];
    for (what, passes, want) in cases {
        let (d, r) = run(passes, &[]);
        let e = r.expect_err(what).to_string();
        assert!(e.contains(want), "{what}: {e}");
        assert!(!d.path().join("out").exists(), "{what}: wrote files");
    }
}

#[test]
fn a_string_channel_is_that_channel() {
    let passes = json!([
        image(json!([buf_in(json!("a1"), json!("2"))])),
        buffer("Buffer A", CODE, json!("a1"), json!([]))
    ]);
    let (d, r) = run(passes, &[]);
    r.expect("import");
    let toml = std::fs::read_to_string(d.path().join("out/shadertoy.toml")).expect("toml");
    assert!(toml.contains("iChannel2 = { buffer = \"a\""), "{toml}");
    assert!(!toml.contains("iChannel0"), "{toml}");
}

#[test]
fn no_file_is_overwritten_and_names_do_not_collide() {
    let tex = |src: &str, channel: u32| json!({"id": 9, "src": src, "ctype": "texture", "channel": channel});
    // A texture next to the JSON named like a pass file.
    let (d, r) = run(
        json!([image(json!([tex("/media/a/image.glsl", 0)]))]),
        &[("image.glsl", b"not glsl")],
    );
    let e = r.expect_err("collision").to_string();
    assert!(
        e.contains("two different files would be written as image.glsl"),
        "{e}"
    );
    assert!(!d.path().join("out").exists());
    // One texture on two channels is one file.
    let (_d, r) = run(
        json!([image(json!([
            tex("/media/a/rock.png", 0),
            tex("/media/a/rock.png", 1)
        ]))]),
        &[],
    );
    assert_eq!(
        r.expect("import")
            .files
            .iter()
            .filter(|f| f.ends_with(".png"))
            .count(),
        1
    );
    // An existing user file with a texture's name stays as it is.
    let d = tempfile::tempdir().expect("dir");
    let json_file = d.path().join("s.json");
    let passes = json!([image(json!([tex("/media/a/rock.png", 0)]))]);
    std::fs::write(
        &json_file,
        json!({"Shader": {"renderpass": passes}}).to_string(),
    )
    .expect("w");
    let out = d.path().join("mine");
    std::fs::create_dir(&out).expect("mkdir");
    std::fs::write(out.join("noise_rock.png"), b"my own picture").expect("w");
    let e = import(&json_file, &out, true)
        .expect_err("exists")
        .to_string();
    assert!(e.contains("noise_rock.png exists"), "{e}");
    assert_eq!(
        std::fs::read(out.join("noise_rock.png")).expect("r"),
        b"my own picture"
    );
    assert!(!out.join("image.glsl").exists());
}

#[test]
fn a_byte_order_mark_is_not_an_error() {
    let d = tempfile::tempdir().expect("dir");
    let json_file = d.path().join("s.json");
    let text = format!(
        "\u{feff}{}",
        json!({"Shader": {"renderpass": [image(json!([]))]}})
    );
    std::fs::write(&json_file, text).expect("w");
    import(&json_file, &d.path().join("out"), false).expect("import");
    assert!(d.path().join("out/image.glsl").is_file());
}

#[test]
fn an_input_of_a_pass_the_json_lacks_is_an_empty_channel_with_a_warning() {
    let (d, r) = run(
        json!([
            image(
                json!([{"id": "nope", "src": "/media/previz/buffer01.png", "ctype": "buffer", "channel": 1}])
            ),
            buffer("Buffer A", CODE, json!("a1"), json!([]))
        ]),
        &[],
    );
    let done = r.expect("imports");
    assert_eq!(done.warnings.len(), 1, "{:?}", done.warnings);
    assert!(
        done.warnings[0].contains("Image iChannel1 reads Buffer B, which this JSON has no pass for: imported as an empty channel"),
        "{}",
        done.warnings[0]
    );
    let toml = std::fs::read_to_string(d.path().join("out/shadertoy.toml")).expect("toml");
    assert!(
        toml.contains("iChannel1 = { missing = \"Buffer B\" }"),
        "{toml}"
    );
    let spec = crate::dialects::shadertoy::ProjectSpec::parse(&d.path().join("out"), Some(&toml))
        .expect("parses");
    let image = spec.passes.last().expect("image");
    assert_eq!(
        image.channels[1],
        Some(crate::channels::Channel::Empty {
            was: "Buffer B".into()
        })
    );
}

#[test]
fn shadertoys_volumes_import_as_the_generated_noise_without_noise_and_others_with_a_warning() {
    let vol = |src: &str, channel: u32| json!({"id": 30 + channel, "src": src, "ctype": "volume", "channel": channel, "sampler": {"filter": "mipmap", "wrap": "repeat"}});
    let passes = json!([image(json!([
        vol(
            "/media/a/27012b4eadd0c3ce12498b867058e4f717ce79e460c92fb3a5ab4ffb20e9dd34.bin",
            0
        ),
        vol(
            "/media/a/aea6b99da1d53055107966b59ac5444fc8bc7b3ce2d0bbb6a4a3cbae1d97f3aa.bin",
            1
        ),
        vol("/media/a/someone-elses.bin", 2),
    ]))]);
    // Without --noise: the volumes are generated anyway.
    let (d, r) = run_noise(passes, &[], false);
    let imported = r.expect("import");
    let toml = std::fs::read_to_string(d.path().join("out/shadertoy.toml")).expect("toml");
    for want in [
        "iChannel0 = { volume = \"noise_gray\", filter = \"mipmap\", wrap = \"repeat\" }",
        "iChannel1 = { volume = \"noise_rgba\", filter = \"mipmap\", wrap = \"repeat\" }",
        "iChannel2 = { volume = \"noise_rgba\"",
    ] {
        assert!(toml.contains(want), "{want} in\n{toml}");
    }
    assert_eq!(imported.warnings.len(), 1, "{:?}", imported.warnings);
    assert!(
        imported.warnings[0].contains("someone-elses.bin"),
        "{:?}",
        imported.warnings
    );
    let spec = crate::dialects::shadertoy::ProjectSpec::parse(
        &d.path().join("out").canonicalize().expect("dir"),
        Some(&toml),
    )
    .expect("parses");
    assert!(matches!(
        spec.passes[0].channels[1],
        Some(crate::channels::Channel::Volume { .. })
    ));
}

#[test]
fn a_cubemap_input_needs_noise_and_then_reads_the_generated_sky_said_as_a_stand_in() {
    let cube = json!({"id": 41, "src": "/media/a/0681c014f6c88c356cf9c0394ffe015acc94ec1474924855f45d22c3e70b5785.png", "ctype": "cubemap", "channel": 0, "sampler": {"filter": "mipmap", "wrap": "clamp"}});
    let (d, r) = run(json!([image(json!([cube.clone()]))]), &[]);
    drop(r);
    let json_file = d.path().join("s.json");
    let refused = import(&json_file, &d.path().join("out2"), false).expect_err("no --noise");
    assert!(
        refused
            .to_string()
            .contains("import with --noise (the generated sky stands in)"),
        "{refused}"
    );
    let toml = std::fs::read_to_string(d.path().join("out/shadertoy.toml")).expect("toml");
    assert!(toml.contains("iChannel0 = { cubemap = \"sky\", filter = \"mipmap\", stand_in_for = \"/media/a/0681c0"), "{toml}");
    let spec = crate::dialects::shadertoy::ProjectSpec::parse(
        &d.path().join("out").canonicalize().expect("dir"),
        Some(&toml),
    )
    .expect("parses");
    let project = crate::project::Project {
        shader_roots: Vec::new(),
        presets_dir: d.path().to_path_buf(),
        fallback_presets: None,
    };
    let config = crate::scene::SceneConfig::from_project(&spec.dir);
    let warnings = crate::dialects::shadertoy::folder::assemble_folder(
        &config,
        &spec.dir,
        &project,
        &mut Default::default(),
    );
    let warnings = warnings.expect("assembles").warnings;
    assert!(
        warnings.iter().any(|w| w.contains(
            "iChannel0 reads the generated sky, a stand-in for Shadertoy's cubemap /media/a/0681c0"
        )),
        "{warnings:?}"
    );
}

#[test]
fn a_cube_a_pass_imports_as_cube_a_glsl_and_its_readers_bind_it() {
    let cube_code =
        "void mainCubemap(out vec4 o, in vec2 f, in vec3 ro, in vec3 rd) { o = vec4(rd, 1.0); }";
    let cube = json!({"type": "cubemap", "name": "Cube A", "code": cube_code, "inputs": [], "outputs": [{"id": "4sXGR8", "channel": 0}]});
    let reader = json!({"id": "4sXGR8", "src": "/media/previz/cubemap00.png", "ctype": "cubemap", "channel": 0});
    // No --noise needed: the cube is the project's own pass.
    let (d, r) = run_noise(json!([cube, image(json!([reader]))]), &[], false);
    r.expect("import");
    let out = d.path().join("out");
    assert_eq!(
        std::fs::read_to_string(out.join("cube_a.glsl")).expect("cube_a.glsl"),
        cube_code
    );
    let toml = std::fs::read_to_string(out.join("shadertoy.toml")).expect("toml");
    assert!(
        toml.contains("[image]\niChannel0 = { cubemap = \"cube_a\" }"),
        "{toml}"
    );
    let spec = crate::dialects::shadertoy::ProjectSpec::parse(
        &out.canonicalize().expect("dir"),
        Some(&toml),
    )
    .expect("parses");
    assert_eq!(spec.passes.len(), 2, "Cube A, then the image");
    assert_eq!(spec.passes[0].buffer, Some(crate::channels::CUBE_A));
}

#[test]
fn a_sound_pass_imports_as_sound_glsl_beside_the_image() {
    let sound_code =
        "vec2 mainSound(int samp, float time) { return vec2(sin(6.2831 * 440.0 * time)); }";
    let sound =
        json!({"type": "sound", "name": "Sound", "code": sound_code, "inputs": [], "outputs": []});
    let (d, r) = run(json!([image(json!([])), sound]), &[]);
    r.expect("import");
    let out = d.path().join("out");
    assert_eq!(
        std::fs::read_to_string(out.join("sound.glsl")).expect("sound.glsl"),
        sound_code
    );
    assert!(out.join("image.glsl").is_file());
}
