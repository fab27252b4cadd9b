//! glslCanvas's `BUFFER_N` and glslViewer's `DOUBLE_BUFFER_N` in marchlab, against values
//! worked out by hand (glslCanvas's own picture of `BUFFER_N` is compared in
//! tests/glslcanvas.rs; glslViewer is a native program with no package to run here): a
//! buffer every program reads as the last frame left it, a double buffer the main program
//! reads as this frame left it, both fed back for five frames; five buffers refused at the
//! fifth's line; an error inside a buffer's branch named at its own line by `check`.

mod common;

#[path = "common/cli.rs"]
mod cli;

use marchlab_render::engine::{FrameClock, RenderRequest};
use marchlab_scene::scene::SceneConfig;

/// Red: `BUFFER_0` adds 0.1 a frame to its last frame; green: `DOUBLE_BUFFER_0` the same.
const FEEDBACK: &str = "#ifdef GL_ES
precision mediump float;
#endif
uniform vec2 u_resolution;
uniform sampler2D u_buffer0;
uniform sampler2D u_doubleBuffer0;
void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
#if defined(BUFFER_0)
    gl_FragColor = texture2D(u_buffer0, st) + vec4(0.1, 0.0, 0.0, 0.0);
#elif defined(DOUBLE_BUFFER_0)
    gl_FragColor = texture2D(u_doubleBuffer0, st) + vec4(0.0, 0.1, 0.0, 0.0);
#else
    gl_FragColor = vec4(texture2D(u_buffer0, st).r, texture2D(u_doubleBuffer0, st).g, 0.0, 1.0);
#endif
}
";

#[test]
fn a_buffer_is_read_a_frame_late_and_a_double_buffer_this_frame() {
    let dir = tempfile::tempdir().expect("dir");
    let file = dir.path().join("feedback.frag");
    std::fs::write(&file, FEEDBACK).expect("write");
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let config = SceneConfig::from_shader(&file);
    let assembly = config.assemble(&project).expect("assemble");
    assert_eq!(assembly.passes.len(), 2, "one pass a buffer");
    engine.load(&project, &config).expect("load");
    let frames = 5;
    let mut image = None;
    for f in 0..frames {
        let request = RenderRequest::new(8, 6).clock(FrameClock::of_sequence(f, 60.0));
        image = Some(engine.render(&config, &request).expect("render"));
    }
    let image = image.expect("a frame");
    // After frames 0..4 each buffer holds 0.5; the main program of frame 4 sees the
    // buffer as frame 3 left it (0.4) and the double buffer as frame 4 did (0.5).
    let want = [0.4_f64, 0.5].map(|v| (v * 255.0).round());
    for px in image.color.chunks_exact(4) {
        for (got, want) in px[..2].iter().zip(want) {
            assert!((f64::from(*got) - want).abs() <= 1.0, "{px:?} vs {want:?}");
        }
    }
}

#[test]
fn a_fifth_buffer_is_refused_at_its_line() {
    let dir = tempfile::tempdir().expect("dir");
    let file = dir.path().join("five.frag");
    let text = "uniform vec2 u_resolution;\nvoid main() {\n#ifdef BUFFER_0\n#elif defined(BUFFER_1)\n#elif defined(BUFFER_2)\n#elif defined(BUFFER_3)\n#elif defined(BUFFER_4)\n#endif\n    gl_FragColor = vec4(1.0);\n}\n";
    std::fs::write(&file, text).expect("write");
    let err = SceneConfig::from_shader(&file)
        .assemble(&common::project())
        .expect_err("five buffers");
    let msg = err.to_string();
    assert!(
        msg.contains("five.frag:7")
            && msg
                .contains("`BUFFER_4` is buffer 5 of this file; marchlab draws at most 4 buffers"),
        "{msg}"
    );
}

#[test]
fn a_buffer_branch_without_main_is_named_at_its_marker() {
    let dir = tempfile::tempdir().expect("dir");
    let file = dir.path().join("nomain.frag");
    let text = "precision highp float;\nuniform vec2 u_resolution;\nuniform sampler2D u_buffer0;\n#ifdef BUFFER_0\nfloat f() { return 1.0; }\n#else\nvoid main() { gl_FragColor = texture2D(u_buffer0, gl_FragCoord.xy / u_resolution); }\n#endif\n";
    std::fs::write(&file, text).expect("write");
    let msg = SceneConfig::from_shader(&file)
        .assemble(&common::project())
        .expect_err("no main for the buffer")
        .to_string();
    assert!(
        msg.contains("nomain.frag:4")
            && msg.contains("with `#define BUFFER_0` the file has no `void main()`"),
        "{msg}"
    );
}

#[test]
fn an_error_in_a_buffers_branch_is_named_at_its_line() {
    let dir = tempfile::tempdir().expect("dir");
    let file = dir.path().join("broken.frag");
    let text = "uniform vec2 u_resolution;\nuniform sampler2D u_buffer0;\nvoid main() {\n#ifdef BUFFER_0\n    gl_FragColor = vec4(nope);\n#else\n    gl_FragColor = texture2D(u_buffer0, gl_FragCoord.xy / u_resolution);\n#endif\n}\n";
    std::fs::write(&file, text).expect("write");
    let (code, out) = cli::marchlab_in(dir.path(), &["check", "broken.frag"], &[]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("broken.frag:5"), "{out}");
    assert!(out.contains("nope"), "{out}");
}
