//! Animation from the running window: `record` renders offscreen through the engine while
//! the window keeps running and gives the frames `render --frames` gives; camera-path keys
//! added from the console are saved into the preset.

mod common;

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use app::App;

fn apng_frames(file: &std::path::Path) -> Vec<Vec<u8>> {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(file).expect("open"),
    ));
    let mut reader = decoder.read_info().expect("png");
    let n = reader.info().animation_control.expect("an APNG").num_frames;
    (0..n)
        .map(|_| {
            let mut buf = vec![0; reader.output_buffer_size().expect("size")];
            reader.next_frame(&mut buf).expect("frame");
            buf
        })
        .collect()
}

#[test]
fn record_gives_the_frames_of_the_headless_render() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let mut app = App::start(&x.display, &common::root().join("shaders"), "demo1");
    let recorded = tmp.path().join("rec.png");
    let answer = app.cmd(&format!("record {} 0.5 1.25 4 64x48", recorded.display()));
    assert_eq!(answer, format!("ok {} frames=3", recorded.display()));
    // The window kept drawing: frames were counted while it recorded.
    assert!(app.cmd("fps").starts_with("ok"));
    let headless = tmp.path().join("headless.png");
    let preset = common::root()
        .join("presets/demo1.toml")
        .display()
        .to_string();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args([
            "render", "--preset", &preset, "--size", "64x48", "--frames", "3", "--fps", "4",
            "--time", "0.5", "--out",
        ])
        .arg(&headless)
        .output()
        .expect("render");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (a, b) = (apng_frames(&recorded), apng_frames(&headless));
    assert_eq!(a.len(), 3);
    for (k, (a, b)) in a.iter().zip(&b).enumerate() {
        assert!(a == b, "frame {k}: record differs from render --frames");
    }
    let refused = app.cmd(&format!(
        "record {} 0 1 4",
        tmp.path().join("x.avi").display()
    ));
    assert!(
        refused.starts_with("error: record:") && refused.contains(".gif"),
        "{refused}"
    );
    assert!(!tmp.path().join("x.avi").exists());
    app.cmd("quit");
}

#[test]
fn path_keys_from_the_console_make_a_path_that_is_saved() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let mut app = App::start(&x.display, &common::root().join("shaders"), "demo1");
    assert_eq!(app.cmd("pause"), "ok");
    assert_eq!(app.cmd("time 0"), "ok");
    assert_eq!(app.cmd("path-key"), "ok keys=1");
    let one = app.cmd("path-play on");
    assert!(
        one.starts_with("error: path-play: a camera path needs two keys (it has 1)"),
        "{one}"
    );
    assert_eq!(app.cmd("time 2"), "ok");
    assert_eq!(app.cmd("camera 1 2 3 40 -10"), "ok");
    assert_eq!(app.cmd("path-key"), "ok keys=2");
    assert_eq!(app.cmd("path-play on"), "ok");
    let saved = tmp.path().join("with_path.toml");
    assert_eq!(
        app.cmd(&format!("save-preset {}", saved.display())),
        format!("ok {}", saved.display())
    );
    let text = std::fs::read_to_string(&saved).expect("saved preset");
    assert_eq!(text.matches("[[camera.keys]]").count(), 2, "{text}");
    let preset = marchlab_scene::preset::Preset::load(&saved).expect("the saved preset loads");
    let path = preset.camera_path().expect("a path");
    let end = path.at(2.0);
    assert_eq!(end.position, glam::DVec3::new(1.0, 2.0, 3.0));
    assert_eq!((end.yaw, end.pitch), (40.0, -10.0));
    assert_eq!(app.cmd("path-clear"), "ok keys=0");
    app.cmd("quit");
}

#[test]
fn record_takes_quoted_paths_and_patterns_and_the_console_answers_while_it_runs() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("a dir");
    std::fs::create_dir(&dir).expect("mkdir");
    let mut app = App::start(&x.display, &common::root().join("shaders"), "basic");
    // A %d pattern writes numbered stills, as `render --out` does for the same name.
    let pattern = dir.join("s_%03d.png");
    let answer = app.cmd(&format!("record \"{}\" 0 0.3 10 32x24", pattern.display()));
    assert_eq!(answer, format!("ok {} frames=3", pattern.display()));
    assert_eq!(common::names(&dir), ["s_000.png", "s_001.png", "s_002.png"]);
    let p =
        marchlab_capture::capture::RenderParams::from_png(&dir.join("s_002.png")).expect("params");
    assert_eq!((p.sequence.frame, p.size), (2, (32, 24)));
    // A long recording: the console keeps answering, record-cancel stops it.
    let long = dir.join("long.gif");
    app.send(&format!("record \"{}\" 0 1000 10 32x24", long.display()));
    assert!(app.cmd("fps").starts_with("ok fps="));
    let pid = app.client.child().id();
    let part = dir.join(format!(".long.gif.{pid}.part.gif"));
    assert!(
        part.exists(),
        "the recording's part file: {:?}",
        common::names(&dir)
    );
    app.send("record-cancel");
    let cancelled = app.answer();
    assert!(
        cancelled.starts_with("error: record: cancelled after "),
        "{cancelled}"
    );
    assert_eq!(app.answer(), "ok");
    assert_eq!(
        app.cmd("record-cancel"),
        "error: record-cancel: no recording is running"
    );
    assert!(
        !part.exists() && !long.exists(),
        "{:?}",
        common::names(&dir)
    );
    // `quit` during a recording ends it the same way.
    app.send(&format!("record \"{}\" 0 1000 10 32x24", long.display()));
    assert!(app.cmd("fps").starts_with("ok fps="));
    app.send("quit");
    assert!(app.answer().starts_with("error: record: cancelled by quit"));
    assert_eq!(app.answer(), "ok");
    let _ = app.client.child().wait();
    assert_eq!(common::names(&dir), ["s_000.png", "s_001.png", "s_002.png"]);
}
