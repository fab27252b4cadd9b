//! Every output is written whole or not at all (issue 33): stills, tiles, sequence frames and
//! the inspector's four files under a real write failure, leftovers of an interrupted render,
//! and one rule for what an output name means. The write failure is the kernel's own: the
//! child runs under a file size limit (RLIMIT_FSIZE), so its writes fail part way with EFBIG
//! as they would with ENOSPC on a full disk.

#[path = "common/cli.rs"]
mod cli;
mod common;

use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::Command;

use cli::marchlab_in;

fn preset(name: &str) -> String {
    common::root()
        .join(format!("presets/{name}.toml"))
        .display()
        .to_string()
}

/// `marchlab ARGS` in `dir` with writes failing beyond `limit` bytes per file.
fn limited(dir: &Path, args: &[&str], limit: u64) -> (Option<i32>, String) {
    let mut command = Command::new(env!("CARGO_BIN_EXE_marchlab"));
    command.args(args).current_dir(dir);
    // SAFETY: only async-signal-safe calls between fork and exec.
    unsafe {
        command.pre_exec(move || {
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            let lim = libc::rlimit {
                rlim_cur: limit,
                rlim_max: limit,
            };
            if libc::setrlimit(libc::RLIMIT_FSIZE, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    cli::outcome(&command.output().expect("spawn"))
}

#[test]
fn a_failed_write_leaves_the_old_file_whole_for_stills_tiles_and_frames() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    let old = b"the user's own image, 40 bytes long.....";
    let cases: [(&str, Vec<&str>); 3] = [
        ("still.png", vec![]),
        ("tiled.png", vec!["--tiles", "2x2"]),
        ("f_000.png", vec!["--frames", "2"]),
    ];
    let demo1 = preset("demo1");
    for (file, extra) in cases {
        std::fs::write(d.join(file), old).expect("old");
        let out = if file.starts_with("f_") {
            "f_%03d.png"
        } else {
            file
        };
        let mut args = vec![
            "render", "--preset", &demo1, "--size", "96x64", "--out", out,
        ];
        args.extend(extra);
        let (code, text) = limited(d, &args, 2000);
        assert_eq!(code, Some(1), "{file}: {text}");
        assert!(
            text.contains("cannot write") && text.contains("nothing was replaced"),
            "{file}: {text}"
        );
        assert_eq!(
            std::fs::read(d.join(file)).expect("read"),
            old,
            "{file} was touched"
        );
    }
    assert_eq!(
        common::names(d),
        ["f_000.png", "still.png", "tiled.png"],
        "no part files left"
    );
}

#[test]
fn inspect_writes_all_four_files_or_none_and_says_what_it_replaced() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("o");
    std::fs::create_dir(&out).expect("mkdir");
    std::fs::write(out.join("steps.csv"), "mine\n").expect("mine");
    let basic = preset("basic");
    let args = [
        "inspect", "--preset", &basic, "--size", "64x48", "--pixel", "32,30", "--out", "o",
    ];
    // slice.png is far over 4 kB: it fails after steps.csv and steps.json were staged.
    let (code, text) = limited(tmp.path(), &args, 4096);
    assert_eq!(code, Some(1), "{text}");
    assert_eq!(common::names(&out), ["steps.csv"], "{text}");
    assert_eq!(
        std::fs::read_to_string(out.join("steps.csv")).expect("csv"),
        "mine\n"
    );
    let (code, text) = marchlab_in(tmp.path(), &args, &[]);
    assert_eq!(code, Some(0), "{text}");
    assert_eq!(
        common::names(&out),
        ["slice.png", "slice.svg", "steps.csv", "steps.json"]
    );
    assert!(text.contains("replaced existing o/steps.csv"), "{text}");
    assert!(std::fs::read_to_string(out.join("steps.csv"))
        .expect("csv")
        .starts_with("k,t,d,step,omega,evals"));
}

#[test]
fn an_interrupted_render_leaves_no_part_file_and_stale_ones_are_removed() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    // A part file of a process that died before it could clean up.
    let mut gone = Command::new("true").spawn().expect("true");
    let dead = gone.id();
    gone.wait().expect("wait");
    let stale = d.join(format!(".a.gif.{dead}.part.gif"));
    std::fs::write(&stale, b"half").expect("stale");
    let demo1 = preset("demo1");
    let mut child = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args([
            "render", "--preset", &demo1, "--size", "64x48", "--frames", "100000",
        ])
        .args(["--out", "a.gif"])
        .current_dir(d)
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    let part = d.join(format!(".a.gif.{}.part.gif", child.id()));
    // The acknowledgement: the render's own part file exists and has frames in it.
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    while std::fs::metadata(&part).map_or(true, |m| m.len() < 100) {
        assert!(
            std::time::Instant::now() < deadline,
            "no part file appeared"
        );
        assert!(
            child.try_wait().expect("poll").is_none(),
            "render ended early"
        );
        std::thread::yield_now();
    }
    assert!(!stale.exists(), "the dead process's part file was removed");
    // SAFETY: signalling our own child.
    unsafe {
        libc::kill(child.id() as libc::pid_t, libc::SIGINT);
    }
    let status = child.wait().expect("wait");
    assert_eq!(status.code(), Some(130), "{status:?}");
    assert_eq!(
        common::names(d),
        Vec::<String>::new(),
        "nothing left behind"
    );
}

#[test]
fn an_output_name_is_written_in_its_format_or_refused() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    let basic = preset("basic");
    let base = ["render", "--preset", basic.as_str(), "--size", "32x24"];
    let run = |extra: &[&str]| {
        let mut args = base.to_vec();
        args.extend(extra);
        marchlab_in(d, &args, &[])
    };
    let (code, text) = run(&["--out", "y.jpg"]);
    assert_eq!(code, Some(0), "{text}");
    let jpeg = std::fs::read(d.join("y.jpg")).expect("jpg");
    assert_eq!(&jpeg[..3], &[0xFF, 0xD8, 0xFF], "JPEG bytes");
    assert_eq!(
        image::open(d.join("y.jpg"))
            .expect("decodes")
            .to_rgb8()
            .dimensions(),
        (32, 24)
    );
    for (out, frames, want) in [
        ("y.webp", "1", "not an image format"),
        ("y.txt", "1", "not an image format"),
        ("x_%d.gif", "2", "one image per frame"),
        ("a.jpg", "3", "not an animation format"),
    ] {
        let (code, text) = run(&["--out", out, "--frames", frames]);
        assert_eq!(code, Some(1), "{out}: {text}");
        assert!(text.contains(want), "{out}: {text}");
    }
    assert_eq!(common::names(d), ["y.jpg"], "refused names wrote nothing");
    // An APNG carries the render parameters, as a still does.
    let (code, text) = run(&["--out", "anim.png", "--frames", "2"]);
    assert_eq!(code, Some(0), "{text}");
    let p = marchlab_capture::capture::RenderParams::from_png(&d.join("anim.png"))
        .expect("APNG params");
    assert_eq!(p.size, (32, 24));
    std::fs::remove_file(d.join("anim.png")).expect("rm");
    // Animations and video make their folder, as stills and sequences do.
    let (code, text) = run(&["--out", "new/dir/a.gif", "--frames", "2"]);
    assert_eq!(code, Some(0), "{text}");
    assert!(d.join("new/dir/a.gif").is_file());
    let (code, text) = run(&["--out", "other/a.mp4", "--frames", "2"]);
    assert_eq!(code, Some(0), "{text}");
    assert!(d.join("other/a.mp4").is_file());
    assert!(!text.contains(".part"), "no part file named: {text}");
}

#[test]
fn an_explicit_fps_wins_over_the_stored_one_and_the_counts_read_right() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    let basic = preset("basic");
    let args = [
        "render", "--preset", &basic, "--size", "32x24", "--frames", "2", "--fps", "4", "--out",
        "f_%d.png",
    ];
    let (code, text) = marchlab_in(d, &args, &[]);
    assert_eq!(code, Some(0), "{text}");
    let args = [
        "render",
        "--from-png",
        "f_1.png",
        "--frames",
        "3",
        "--fps",
        "2",
        "--out",
        "g_%d.png",
    ];
    let (code, text) = marchlab_in(d, &args, &[]);
    assert_eq!(code, Some(0), "{text}");
    let stored =
        marchlab_capture::capture::RenderParams::from_png(&d.join("g_0.png")).expect("params");
    assert_eq!(
        stored.sequence.fps,
        Some(2.0),
        "--fps 2 wins over the stored 4"
    );
    let (code, text) = marchlab_in(
        d,
        &[
            "render", "--preset", &basic, "--size", "32x24", "--out", "a.gif",
        ],
        &[],
    );
    assert_eq!(code, Some(0), "{text}");
    assert!(text.contains("(1 frame of 32x24"), "{text}");
}

#[test]
fn negative_times_and_pixels_are_read_as_numbers() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    let basic = preset("basic");
    for time in ["-2", "-0.5"] {
        let args = [
            "render", "--preset", &basic, "--size", "16x12", "--time", time, "--out", "t.png",
        ];
        let (code, text) = marchlab_in(d, &args, &[]);
        assert_eq!(code, Some(0), "--time {time}: {text}");
    }
    for (pixel, want) in [
        ("-1,5", "`-1` is negative; pixels count from 0"),
        ("5,5,5", "give two numbers (e.g. 300,200), not 3"),
    ] {
        let args = [
            "inspect", "--preset", &basic, "--size", "16x12", "--pixel", pixel, "--out", "o",
        ];
        let (code, text) = marchlab_in(d, &args, &[]);
        assert_eq!(code, Some(2), "{pixel}: {text}");
        assert!(text.contains(want), "{pixel}: {text}");
    }
}
