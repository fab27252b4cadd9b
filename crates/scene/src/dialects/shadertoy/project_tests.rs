use super::*;
use crate::channels::{buffer_index, Filter, Wrap};
use std::path::Path;

fn folder(files: &[(&str, &str)]) -> tempfile::TempDir {
    let d = tempfile::tempdir().expect("dir");
    for (name, text) in files {
        std::fs::write(d.path().join(name), text).expect("write");
    }
    d
}

const IMG: &str = "void mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, p); }";

#[test]
fn passes_run_buffers_in_order_then_the_image() {
    let d = folder(&[
        ("image.glsl", IMG),
        ("buffer_b.glsl", IMG),
        ("buffer_a.glsl", IMG),
        ("common.glsl", ""),
    ]);
    let toml = "[buffer_a]\niChannel0 = { buffer = \"a\", filter = \"nearest\" }\n[image]\niChannel0 = { buffer = \"B\" }\niChannel1 = { keyboard = true }\n";
    let p = ProjectSpec::parse(d.path(), Some(toml)).expect("parse");
    let order: Vec<Option<usize>> = p.passes.iter().map(|p| p.buffer).collect();
    assert_eq!(order, [Some(0), Some(1), None]);
    assert!(p.common.is_some());
    assert_eq!(
        p.passes[0].channels[0],
        Some(Channel::Buffer {
            index: 0,
            filter: Filter::Nearest,
            wrap: Wrap::Clamp
        })
    );
    assert_eq!(p.passes[2].channels[1], Some(Channel::Keyboard));
}

#[test]
fn each_bad_binding_names_the_line() {
    let d = folder(&[
        ("image.glsl", IMG),
        ("buffer_a.glsl", IMG),
        ("pic.png", "x"),
    ]);
    let cases = [
        (
            "[image]\niChannel0 = { buffer = \"c\" }\n",
            2,
            "has no buffer_c.glsl",
        ),
        (
            "[image]\niChannel0 = { buffer = \"image\" }\n",
            2,
            "the image pass cannot be read",
        ),
        (
            "[image]\niChannel4 = { keyboard = true }\n",
            2,
            "use iChannel0",
        ),
        (
            "[image]\niChannel0 = { cubemap = \"x\" }\n",
            2,
            "cubemap \"x\": use cubemap = \"sky\", \"cube_a\" (the Cube A pass), one image \"env.png\" (a 2:1 panorama or a 4:3 / 3:4 cross) or six face images",
        ),
        (
            "[image]\niChannel0 = { volume = \"noise\" }\n",
            2,
            "volume noise: No such file or directory (os error 2); use noise_gray, noise_rgba",
        ),
        (
            "[image]\niChannel0 = { video = \"x\" }\n",
            2,
            "video x: No such file or directory (os error 2); fix the path",
        ),
        (
            "[image]\niChannel0 = { webcam = true }\n",
            2,
            "webcam inputs are not supported offline; bind a video file instead",
        ),
        (
            "[image]\niChannel0 = { texture = \"gone.png\" }\n",
            2,
            "texture gone.png",
        ),
        (
            "[image]\niChannel0 = { texture = \"../x.png\" }\n",
            2,
            "texture ../x.png",
        ),
        (
            "[image]\niChannel0 = { texture = \"pic.png\", filter = \"cubic\" }\n",
            2,
            "filter `cubic`",
        ),
        (
            "[image]\niChannel0 = { texture = \"pic.png\", buffer = \"a\" }\n",
            2,
            "exactly one of",
        ),
        (
            "[buffer_c]\niChannel0 = { buffer = \"a\" }\n",
            1,
            "buffer_c.glsl does not exist",
        ),
        ("[sound]\n", 1, "unknown pass"),
        ("[image\n", 1, ""),
    ];
    for (toml, line, want) in cases {
        let e = ProjectSpec::parse(d.path(), Some(toml))
            .expect_err(toml)
            .to_string();
        assert!(
            e.contains(&format!("shadertoy.toml:{line}:")),
            "{toml}: {e}"
        );
        assert!(e.contains(want), "{toml}: {e}");
    }
    let e = ProjectSpec::parse(&d.path().join("nope"), None)
        .expect_err("missing")
        .to_string();
    assert!(e.contains("not a project folder"), "{e}");
}

#[test]
fn buffer_names() {
    for (n, i) in [
        ("a", Some(0)),
        ("B", Some(1)),
        ("buffer_c", Some(2)),
        ("Buffer D", Some(3)),
        ("e", None),
    ] {
        assert_eq!(buffer_index(n), i, "{n}");
    }
}

#[test]
fn errors_point_at_the_line_however_the_toml_is_written() {
    let d = folder(&[("image.glsl", IMG), ("buffer_a.glsl", IMG)]);
    let cases = [
        ("# c\n\"iChannel0\" = { buffer = \"q\" }\n", 2, "unknown pass"),
        ("[image]\n\"iChannel0\" = { buffer = \"q\" }\n", 2, "buffer `q`"),
        ("# c\n\nimage = { iChannel0 = { buffer = \"z\" } }\n", 3, "buffer `z`"),
        ("[buffer_a]\niChannel0 = { buffer = \"a\" }\n[ image ]\niChannel0 = { buffer = \"z\" }\n", 4, "buffer `z`"),
        ("# c\n\nimage.iChannel1 = { buffer = \"z\" }\n[buffer_a]\niChannel0 = { buffer = \"a\" }\n", 3, "buffer `z`"),
        ("[ sound ]\n", 1, "unknown pass"),
    ];
    for (toml, line, want) in cases {
        let e = ProjectSpec::parse(d.path(), Some(toml))
            .expect_err(toml)
            .to_string();
        assert!(
            e.contains(&format!("shadertoy.toml:{line}:")),
            "{toml}: {e}"
        );
        assert!(e.contains(want), "{toml}: {e}");
    }
}

/// Assemble a project folder the way every command does.
fn assemble(d: &Path) -> Result<(), String> {
    let mut reads = marchlab_shader::Reads::default();
    super::super::assemble::assemble_project(d, &[], &[], &Default::default(), &mut reads)
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn a_pass_with_main_is_told_to_define_main_image() {
    let d = folder(&[
        ("image.glsl", IMG),
        (
            "buffer_a.glsl",
            "// A\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n",
        ),
    ]);
    let e = assemble(d.path()).expect_err("main");
    assert!(
        e.contains("buffer_a.glsl:3: error: a project pass defines `void main()`"),
        "{e}"
    );
    assert!(
        e.contains("define `void mainImage(out vec4 fragColor, in vec2 fragCoord)`"),
        "{e}"
    );
}

#[test]
fn every_failing_pass_is_reported_at_once() {
    let d = folder(&[
        ("image.glsl", "#include \"gone_i.glsl\"\n"),
        ("buffer_a.glsl", "#include \"gone_a.glsl\"\n"),
        ("buffer_b.glsl", "void main() {}\n"),
    ]);
    let e = assemble(d.path()).expect_err("three");
    for want in ["image.glsl:1:", "buffer_a.glsl:1:", "buffer_b.glsl:1:"] {
        assert!(e.contains(want), "{want}: {e}");
    }
}

#[test]
fn a_settings_folder_is_an_error_not_an_empty_binding() {
    let d = folder(&[("image.glsl", IMG)]);
    std::fs::create_dir(d.path().join("shadertoy.toml")).expect("mkdir");
    let e = assemble(d.path()).expect_err("dir");
    assert!(e.contains("shadertoy.toml must be a file"), "{e}");
}
