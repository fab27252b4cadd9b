use super::*;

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
            "cubemap inputs are not supported",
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
