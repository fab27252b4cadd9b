//! The VS Code Shader Toy extension's files run unchanged: our own files (tests/browser/
//! vscode/: a buffer pass in its own file reading itself with `"self"`, read by the image
//! between its texels with the `::MagFilter` it asks for; an image pass reading itself) rendered
//! by marchlab from the files as they are, and by headless Chromium as the Shadertoy project
//! the extension makes of them (Shadertoy's run order and buffers, tests/browser/page.html),
//! at two times over four frames. The extension itself is a VS Code webview, not a package a
//! test can load: it emulates Shadertoy, so Shadertoy's semantics are the judge. Then through
//! the binary: `#iUniform` as a control `--set` moves, `#iKeyboard`'s functions, and errors at
//! the directive's line.

#[path = "common/browser.rs"]
mod browser;
#[path = "common/cli.rs"]
mod cli;
mod common;

use marchlab_render::engine::{FrameClock, RenderRequest};
use marchlab_scene::scene::SceneConfig;
use serde_json::json;

const FRAMES: u32 = 4;

/// The file as the browser compiles it: directive lines left empty (the extension reads them
/// itself), every other line as it is.
fn without_directives(path: &std::path::Path) -> String {
    std::fs::read_to_string(path)
        .expect("read")
        .lines()
        .map(|l| {
            if marchlab_shader::dialects::vscode::is_directive(l) {
                ""
            } else {
                l
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn buffer_input(channel: usize, filter: &str) -> serde_json::Value {
    json!({"channel": channel, "type": "buffer", "id": "4dXGR8", "sampler": {"filter": filter, "wrap": "clamp"}})
}

#[test]
fn vscode_files_give_shadertoys_picture_of_the_project_they_describe() {
    let dir = tempfile::tempdir().expect("dir");
    let root = common::root().join("tests/browser/vscode");
    let trail = root.join("trail");
    let mirror = root.join("mirror");
    let projects = [
        (
            trail.join("main.glsl"),
            json!([
                {"type": "buffer", "name": "Buffer A", "code": without_directives(&trail.join("trail.glsl")), "inputs": [buffer_input(0, "linear")], "outputs": [{"id": "4dXGR8"}]},
                {"type": "image", "name": "Image", "code": without_directives(&trail.join("main.glsl")), "inputs": [buffer_input(0, "nearest")], "outputs": []}
            ]),
        ),
        (
            mirror.join("main.glsl"),
            json!([
                {"type": "buffer", "name": "Buffer A", "code": without_directives(&mirror.join("main.glsl")), "inputs": [buffer_input(0, "linear")], "outputs": [{"id": "4dXGR8"}]},
                {"type": "image", "name": "Image", "code": marchlab_scene::dialects::vscode::SELF_COPY, "inputs": [buffer_input(0, "nearest")], "outputs": []}
            ]),
        ),
    ];
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let (mut items, mut wants) = (Vec::new(), Vec::new());
    for (file, passes) in projects {
        let stem = file
            .parent()
            .and_then(|p| p.file_name())
            .expect("folder")
            .to_string_lossy()
            .into_owned();
        for start in [0.5, 2.25] {
            let name = format!("{stem} from {start} s");
            let mut config = SceneConfig::from_shader(&file);
            let assembly = config.assemble(&project).expect("assemble");
            assert!(
                assembly
                    .warnings
                    .iter()
                    .any(|w| w.contains("note: read as VS Code Shader Toy")),
                "{name}: {:?}",
                assembly.warnings
            );
            engine.load(&project, &config).expect("load");
            let mut image = None;
            for f in 0..FRAMES {
                config.time = start + f64::from(f) / 60.0;
                let request = RenderRequest::new(common::W, common::H)
                    .clock(FrameClock::of_sequence(f, 60.0));
                image = Some(engine.render(&config, &request).expect("render"));
            }
            let image = image.expect("frames");
            assert!(common::luminance_spread(&image) > 5.0, "{name}: flat");
            wants.push((name.clone(), image.color));
            items.push(json!({"name": name, "json": {"Shader": {"renderpass": passes}}, "width": common::W, "height": common::H, "time": start, "frames": FRAMES, "fps": 60.0}));
        }
    }
    let result = browser::run_page(dir.path(), &items);
    browser::assert_same_pictures(&result, &wants);
}

#[test]
fn uniforms_keys_and_bad_directives_through_the_binary() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    let write = |name: &str, text: &str| std::fs::write(d.join(name), text).expect("write");
    write("main.glsl", "#iUniform float gain = 0.5 in { 0.0, 2.0 }\n#iKeyboard\nvoid mainImage(out vec4 c, in vec2 p) {\n    c = vec4(gain * 0.5, isKeyDown(Key_A) || isKeyReleased(Key_Space) ? 1.0 : 0.0, float(Key_Z) / 255.0, 1.0);\n}\n");
    let red = |args: &[&str]| {
        let mut all = vec![
            "render",
            "--shader",
            "main.glsl",
            "--size",
            "8x6",
            "--out",
            "o.png",
        ];
        all.extend(args);
        let (code, out) = cli::marchlab_in(d, &all, &[]);
        assert_eq!(code, Some(0), "{out}");
        assert!(
            out.contains("main.glsl:1: note: read as VS Code Shader Toy"),
            "{out}"
        );
        assert!(!out.contains("also looks like"), "{out}");
        image::open(d.join("o.png"))
            .expect("png")
            .to_rgba8()
            .get_pixel(4, 3)
            .0
    };
    let p = red(&[]);
    assert!((i32::from(p[0]) - 64).abs() <= 1, "{p:?}");
    assert_eq!(p[1], 0, "no key down");
    assert_eq!(p[2], 90, "Key_Z is 90");
    let p = red(&["--set", "gain=2"]);
    assert!((i32::from(p[0]) - 255).abs() <= 1, "{p:?}");
    // A directive that cannot run is refused at its line, and nothing is written.
    std::fs::remove_file(d.join("o.png")).expect("rm");
    write("bad.glsl", "// a texture from the web\n\n#iChannel0 \"https://example.org/a.png\"\nvoid mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, p); }\n");
    for cmd in [
        vec!["check", "bad.glsl"],
        vec![
            "render", "--shader", "bad.glsl", "--size", "8x6", "--out", "o.png",
        ],
    ] {
        let (code, out) = cli::marchlab_in(d, &cmd, &[]);
        assert_eq!(code, Some(1), "{out}");
        assert!(
            out.contains("bad.glsl:3: error:") && out.contains("marchlab reads no network"),
            "{out}"
        );
        assert!(!d.join("o.png").exists());
    }
    write("gone.glsl", "#iChannel0 \"file://buffer_a.glsl\"\nvoid mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, p); }\n");
    let (code, out) = cli::marchlab_in(d, &["check", "gone.glsl"], &[]);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("gone.glsl:1: error:") && out.contains("buffer_a.glsl is not there"),
        "{out}"
    );
}
