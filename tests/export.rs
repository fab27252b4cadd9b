//! Animation out: `render --frames N --fps F --out FILE` as GIF, APNG and (with ffmpeg) MP4,
//! each frame at exactly `--time + k / F`; camera paths from `[[camera.keys]]` followed
//! frame by frame; a failed render leaves nothing under the asked name.

#[path = "common/cli.rs"]
mod cli;
mod common;

use std::path::Path;

use cli::marchlab_in;
use marchlab_scene::scene::SceneConfig;

fn render(dir: &Path, args: &[&str]) -> String {
    let (code, out) = marchlab_in(dir, args, &[]);
    assert_eq!(code, Some(0), "{args:?}: {out}");
    out
}

fn preset_arg() -> String {
    common::root()
        .join("presets/demo1.toml")
        .display()
        .to_string()
}

/// An APNG's width, height, frames (RGBA8 each) and delays (numerator, denominator).
type Apng = (u32, u32, Vec<Vec<u8>>, Vec<(u16, u16)>);

fn apng_frames(file: &Path) -> Apng {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(file).expect("open"),
    ));
    let mut reader = decoder.read_info().expect("png");
    let info = reader.info();
    let (w, h) = (info.width, info.height);
    let frames = info.animation_control.expect("an APNG").num_frames;
    let mut out = Vec::new();
    let mut delays = Vec::new();
    for _ in 0..frames {
        let mut buf = vec![0; reader.output_buffer_size().expect("size")];
        reader.next_frame(&mut buf).expect("frame");
        let fc = reader.info().frame_control.expect("fcTL");
        delays.push((fc.delay_num, fc.delay_den));
        out.push(buf);
    }
    (w, h, out, delays)
}

#[test]
fn apng_frames_are_the_single_renders_at_time_plus_k_over_fps() {
    let dir = tempfile::tempdir().expect("tmp");
    let p = preset_arg();
    render(
        dir.path(),
        &[
            "render", "--preset", &p, "--size", "64x48", "--frames", "3", "--fps", "4", "--time",
            "1.5", "--out", "anim.png",
        ],
    );
    let (w, h, frames, delays) = apng_frames(&dir.path().join("anim.png"));
    assert_eq!((w, h, frames.len()), (64, 48, 3));
    assert!(delays.iter().all(|d| *d == (1, 4)), "{delays:?}");
    for (k, frame) in frames.iter().enumerate() {
        let time = format!("{}", 1.5 + k as f64 / 4.0);
        let name = format!("single{k}.png");
        render(
            dir.path(),
            &[
                "render", "--preset", &p, "--size", "64x48", "--time", &time, "--out", &name,
            ],
        );
        let single = image::open(dir.path().join(&name)).expect("png").to_rgba8();
        assert!(
            single.as_raw() == frame,
            "frame {k} differs from the render at t = {time}"
        );
    }
    assert_ne!(frames[0], frames[2], "the animation moves");
}

#[test]
fn gif_has_the_frames_delays_and_size_and_loops() {
    use image::AnimationDecoder;
    let dir = tempfile::tempdir().expect("tmp");
    render(
        dir.path(),
        &[
            "render",
            "--preset",
            &preset_arg(),
            "--size",
            "64x48",
            "--frames",
            "4",
            "--fps",
            "25",
            "--out",
            "a.gif",
        ],
    );
    let bytes = std::fs::read(dir.path().join("a.gif")).expect("gif");
    // NETSCAPE2.0 with a loop count of 0: forever.
    let at = bytes
        .windows(11)
        .position(|w| w == b"NETSCAPE2.0")
        .expect("a loop extension");
    assert_eq!(&bytes[at + 11..at + 15], &[3, 1, 0, 0], "loops forever");
    let decoder = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(bytes)).expect("decode");
    let frames = decoder.into_frames().collect_frames().expect("frames");
    assert_eq!(frames.len(), 4);
    for f in &frames {
        assert_eq!(f.buffer().dimensions(), (64, 48));
        assert_eq!(
            f.delay().numer_denom_ms(),
            (40, 1),
            "4 hundredths at 25 fps"
        );
    }
}

#[test]
fn mp4_through_ffmpeg_decodes_to_its_frames() {
    let dir = tempfile::tempdir().expect("tmp");
    if std::process::Command::new("ffprobe")
        .arg("-version")
        .output()
        .is_err()
    {
        // .ci/run installs ffmpeg; a machine without it opts out by name, never silently.
        assert!(
            std::env::var_os("MARCHLAB_SKIP_FFMPEG").is_some(),
            "ffmpeg/ffprobe not on PATH: install ffmpeg (docs/install.md lists it) or set MARCHLAB_SKIP_FFMPEG=1"
        );
        eprintln!("SKIPPED: ffmpeg not on PATH and MARCHLAB_SKIP_FFMPEG is set");
        return;
    }
    render(
        dir.path(),
        &[
            "render",
            "--preset",
            &preset_arg(),
            "--size",
            "64x48",
            "--frames",
            "3",
            "--fps",
            "10",
            "--out",
            "a.mp4",
        ],
    );
    let probe = std::process::Command::new("ffprobe")
        .args([
            "-v",
            "error",
            "-count_frames",
            "-select_streams",
            "v:0",
            "-show_entries",
            "stream=nb_read_frames,width,height",
            "-of",
            "csv=p=0",
        ])
        .arg(dir.path().join("a.mp4"))
        .output()
        .expect("ffprobe");
    assert_eq!(String::from_utf8_lossy(&probe.stdout).trim(), "64,48,3");
}

#[test]
fn a_failed_animation_leaves_nothing_under_the_asked_name() {
    let dir = tempfile::tempdir().expect("tmp");
    let p = preset_arg();
    let cases: &[(&[&str], &str)] = &[
        (
            &["--size", "65x48", "--frames", "3", "--out", "odd.mp4"],
            "even width and height",
        ),
        (
            &["--frames", "3", "--out", "a.avi"],
            "not an animation format for --frames 3",
        ),
        (
            &["--frames", "3", "--set", "uNope=1", "--out", "bad.gif"],
            "uNope",
        ),
    ];
    for (args, want) in cases {
        let mut all = vec!["render", "--preset", &p];
        all.extend_from_slice(args);
        let (code, out) = marchlab_in(dir.path(), &all, &[]);
        assert_eq!(code, Some(1), "{args:?}: {out}");
        assert!(out.contains(want), "{args:?}: {out}");
    }
    std::fs::create_dir(dir.path().join("folder.gif")).expect("dir");
    let (code, out) = marchlab_in(
        dir.path(),
        &[
            "render",
            "--preset",
            &p,
            "--frames",
            "2",
            "--out",
            "folder.gif",
        ],
        &[],
    );
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("--out folder.gif: is a folder"), "{out}");
    let left: Vec<String> = std::fs::read_dir(dir.path())
        .expect("dir")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .collect();
    assert_eq!(
        left,
        vec!["folder.gif".to_string()],
        "no partial files: {left:?}"
    );
}

/// A preset with a camera path through three keys.
fn path_preset(dir: &Path) -> std::path::PathBuf {
    let text = std::fs::read_to_string(common::root().join("presets/demo1.toml")).expect("demo1");
    let keys = "\n[[camera.keys]]\ntime = 0.0\nposition = [0.0, 1.5, 6.0]\nyaw = 0.0\npitch = -5.0\n[[camera.keys]]\ntime = 1.0\nposition = [2.0, 2.0, 4.0]\nyaw = 25.0\npitch = -10.0\n[[camera.keys]]\ntime = 2.0\nposition = [3.0, 1.0, 1.0]\nyaw = 60.0\npitch = 0.0\n";
    let file = dir.join("path.toml");
    std::fs::write(&file, insert_keys(&text, keys)).expect("write");
    file
}

/// `keys` appended to the preset's `[camera]` table (before the next table).
fn insert_keys(text: &str, keys: &str) -> String {
    let at = text.find("[camera]").expect("a camera table");
    let rest = &text[at + 8..];
    let end = rest.find("\n[").map_or(text.len(), |i| at + 8 + i);
    format!("{}{}{}", &text[..end], keys, &text[end..])
}

#[test]
fn a_path_render_is_the_single_render_at_the_interpolated_camera() {
    let dir = tempfile::tempdir().expect("tmp");
    let file = path_preset(dir.path());
    let (_ctx, mut engine) = common::engine();
    let on_path = SceneConfig::from_preset(&file).expect("path preset");
    let path = on_path.path.clone().expect("the preset has a path");
    for time in [0.0, 0.35, 1.0, 1.8] {
        let mut follow = on_path.clone();
        follow.time = time;
        let mut fixed = follow.clone();
        fixed.path = None;
        let pose = path.at(time);
        fixed.camera.position = pose.position;
        fixed.camera.yaw = pose.yaw;
        fixed.camera.pitch = pose.pitch;
        let a = common::render(&mut engine, &follow, 64, 48);
        let b = common::render(&mut engine, &fixed, 64, 48);
        assert!(
            a.color == b.color,
            "t = {time}: the path frame differs from the fixed camera"
        );
    }
    // The CLI follows it too: frame 1 of a 2-frame APNG at 1 fps is the camera at t = 1.
    let f = file.display().to_string();
    render(
        dir.path(),
        &[
            "render", "--preset", &f, "--size", "64x48", "--frames", "2", "--fps", "1", "--time",
            "0", "--out", "p.png",
        ],
    );
    let (_, _, frames, _) = apng_frames(&dir.path().join("p.png"));
    let mut at_key = on_path.clone();
    at_key.time = 1.0;
    let want = common::render(&mut engine, &at_key, 64, 48);
    assert!(
        frames[1] == want.color,
        "the CLI's frame 1 is the path at its middle key"
    );
}

#[test]
fn an_interrupted_render_leaves_nothing_under_the_asked_name() {
    let dir = tempfile::tempdir().expect("tmp");
    // Known, not waited for: the watcher reports the partial file when frames are written.
    use notify::Watcher;
    let (tx, rx) = std::sync::mpsc::channel();
    let mut watcher = notify::recommended_watcher(tx).expect("watcher");
    watcher
        .watch(dir.path(), notify::RecursiveMode::NonRecursive)
        .expect("watch");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args([
            "render",
            "--preset",
            &preset_arg(),
            "--size",
            "160x120",
            "--frames",
            "2000",
            "--out",
            "long.gif",
        ])
        .current_dir(dir.path())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    let partial = loop {
        let event = rx
            .recv_timeout(std::time::Duration::from_secs(60))
            .expect("no partial file within 60 s")
            .expect("watch event");
        let found = event
            .paths
            .iter()
            .filter_map(|p| p.file_name())
            .map(|n| n.to_string_lossy().to_string())
            .find(|n| n.starts_with(".long.gif.") && n.ends_with(".part.gif"));
        if let Some(name) = found {
            break name;
        }
    };
    child.kill().expect("kill");
    child.wait().expect("wait");
    assert!(
        !dir.path().join("long.gif").exists(),
        "a half-written long.gif after the kill"
    );
    assert!(
        dir.path().join(&partial).exists(),
        "the partial file stays hidden under its own name"
    );
}
