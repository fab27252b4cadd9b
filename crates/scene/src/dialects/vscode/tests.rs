#![allow(clippy::unwrap_used)]

use super::*;

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.canonicalize().unwrap()
}

const PASS: &str = "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n";

#[test]
fn buffers_run_after_what_they_read_and_self_reads_the_last_frame() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let b = write(d, "b.glsl", &format!("#iChannel0 \"self\"\n{PASS}"));
    let a = write(
        d,
        "a.glsl",
        &format!("#iChannel0 \"file://b.glsl\"\n#iChannel1 \"file://./a.glsl\"\n{PASS}"),
    );
    std::fs::write(d.join("tex.png"), b"png").unwrap();
    let entry = write(d, "main.glsl", &format!("#iChannel0 \"file://a.glsl\"\n#iChannel1 \"file://tex.png\"\n#iChannel1::MagFilter \"Nearest\"\n#iChannel1::WrapMode \"Clamp\"\n#iChannel2 \"file://b.glsl\"\n{PASS}"));
    let spec = project(&entry, &Unsaved::default()).unwrap();
    let files: Vec<_> = spec
        .passes
        .iter()
        .map(|p| (p.buffer, p.file.clone()))
        .collect();
    assert_eq!(files, vec![(Some(0), b), (Some(1), a), (None, entry)]);
    assert!(spec.vscode && spec.virtual_files.is_empty());
    let buffer = |c: &Option<Channel>| match c {
        Some(Channel::Buffer { index, .. }) => Some(*index),
        _ => None,
    };
    assert_eq!(
        buffer(&spec.passes[0].channels[0]),
        Some(0),
        "b reads itself"
    );
    assert_eq!(buffer(&spec.passes[1].channels[0]), Some(0));
    assert_eq!(
        buffer(&spec.passes[1].channels[1]),
        Some(1),
        "a names itself by file"
    );
    let image = &spec.passes[2].channels;
    assert_eq!(buffer(&image[0]), Some(1));
    assert_eq!(buffer(&image[2]), Some(0));
    match &image[1] {
        Some(Channel::Texture {
            filter,
            wrap,
            vflip,
            ..
        }) => {
            assert_eq!(
                (*filter, *wrap, *vflip),
                (Filter::Nearest, Wrap::Clamp, true)
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_image_reading_itself_is_a_buffer_shown_by_a_copy_pass() {
    let tmp = tempfile::tempdir().unwrap();
    let entry = write(
        tmp.path(),
        "trail.glsl",
        &format!("#iChannel0 \"self\"\n{PASS}"),
    );
    let spec = project(&entry, &Unsaved::default()).unwrap();
    assert_eq!(spec.passes.len(), 2);
    assert_eq!(
        (spec.passes[0].buffer, &spec.passes[0].file),
        (Some(0), &entry)
    );
    assert!(matches!(
        spec.passes[0].channels[0],
        Some(Channel::Buffer { index: 0, .. })
    ));
    let shown = &spec.passes[1];
    assert_eq!(shown.buffer, None);
    assert_eq!(
        spec.virtual_files,
        vec![(shown.file.clone(), SELF_COPY.to_string())]
    );
    assert!(!shown.file.exists(), "never written");
}

#[test]
fn bad_channels_are_errors_at_their_file_and_line() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    std::fs::write(d.join("notes.txt"), "x").unwrap();
    write(
        d,
        "loop.glsl",
        &format!("// reads the image\n#iChannel0 \"file://main.glsl\"\n{PASS}"),
    );
    for (text, line, says) in [
        (
            "\n\n#iChannel0 \"file://gone.png\"\n",
            3,
            "gone.png is not there",
        ),
        (
            "#iChannel1 \"file://notes.txt\"\n",
            1,
            "a shader (.glsl), a picture",
        ),
        (
            "#iChannel0 \"file://loop.glsl\"\n",
            2,
            "cannot read the image pass",
        ),
        (
            "#iChannel0 \"file://x.png\"\n#iChannel0::WrapMode \"Mirror\"\n",
            1,
            "x.png is not there",
        ),
    ] {
        let entry = write(d, "main.glsl", &format!("{text}{PASS}"));
        let e = project(&entry, &Unsaved::default())
            .unwrap_err()
            .to_string();
        let file = if says.contains("image pass") {
            "loop.glsl"
        } else {
            "main.glsl"
        };
        assert!(e.contains(&format!("{file}:{line}: error:")), "{text}: {e}");
        assert!(e.contains(says), "{text}: {e}");
    }
    std::fs::write(d.join("x.png"), b"png").unwrap();
    let entry = write(
        d,
        "main.glsl",
        &format!("#iChannel0 \"file://x.png\"\n#iChannel0::WrapMode \"Mirror\"\n{PASS}"),
    );
    let e = project(&entry, &Unsaved::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("main.glsl:2: error:") && e.contains("Clamp or Repeat"),
        "{e}"
    );
    let mut five = String::new();
    for (i, n) in ["b1", "b2", "b3", "b4", "b5"].iter().enumerate() {
        let next = ["b2", "b3", "b4", "b5", ""][i];
        let text = if next.is_empty() {
            PASS.to_string()
        } else {
            format!("#iChannel0 \"file://{next}.glsl\"\n{PASS}")
        };
        write(d, &format!("{n}.glsl"), &text);
        five = format!("#iChannel0 \"file://b1.glsl\"\n{PASS}");
    }
    let entry = write(d, "main.glsl", &five);
    let e = project(&entry, &Unsaved::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("5 buffer passes; Shadertoy runs at most four"),
        "{e}"
    );
}
