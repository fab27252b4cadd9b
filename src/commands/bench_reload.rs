//! `marchlab bench-reload`: hot-reload latency measured on the real window. Starts
//! `marchlab run` on a private copy of the shaders, saves the scene file N times (each
//! save changes a constant of the scene, so every compile is real; `--edit comment` appends
//! a comment instead; the window has an empty Mesa shader cache of its own), and reports
//! save-to-frame against the compile itself and the longest frame during compiles against
//! the median frame; with `--idle-compile`, each save against an uncached compile timed just
//! before it in a process of its own while the window is idle.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::time::Duration;

use anyhow::{bail, Context, Result};
use marchlab::app::client::{field, ConsoleClient};
use marchlab_lab::stats::Summary;
use marchlab_scene::scene::{Project, SceneConfig};

use crate::cli::BenchReloadArgs;

/// Time between saves: frames without a compile, so the median frame is an idle-compile one.
const BETWEEN_SAVES: Duration = Duration::from_millis(300);

/// What the saves measured, in ms.
#[derive(Default)]
struct Samples {
    compile: Vec<f64>,
    save_to_frame: Vec<f64>,
    overhead: Vec<f64>,
    median_frame: f64,
    max_compile_frame: f64,
    /// With `--idle-compile`: the uncached compile timed before each save, the save's
    /// first frame, and save-to-frame / (compile + first frame).
    idle: Vec<f64>,
    first_frame: Vec<f64>,
    ratio: Vec<f64>,
}

pub fn run(project: &Project, args: &BenchReloadArgs) -> Result<ExitCode> {
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        bail!("bench-reload measures the real window and needs a display; run it as `xvfb-run marchlab bench-reload`");
    }
    let config = SceneConfig::from_preset(&project.preset_path(&args.preset))?;
    let scene_rel = config
        .preset()
        .map(|(_, p)| p.scene.clone())
        .context("a preset")?;
    let library = project.shader_roots.last().context("a shader root")?;
    let tmp = std::env::temp_dir().join(format!("marchlab-bench-reload-{}", std::process::id()));
    super::copy_dir(library, &tmp)?;
    let samples = measure(args, &tmp, &tmp.join(&scene_rel));
    let _ = std::fs::remove_dir_all(&tmp);
    report(args, &samples?);
    Ok(ExitCode::SUCCESS)
}

/// Start the window on the private copy `shaders`, save `scene` `args.saves` times.
fn measure(args: &BenchReloadArgs, shaders: &Path, scene: &PathBuf) -> Result<Samples> {
    let original = std::fs::read_to_string(scene)
        .with_context(|| format!("{}: cannot read", scene.display()))?;
    let (w, h) = args.size;
    let mut command = Command::new(std::env::current_exe()?);
    command
        .arg("--shaders")
        .arg(shaders)
        .args([
            "run",
            "--preset",
            &args.preset,
            "--size",
            &format!("{w}x{h}"),
        ])
        // An empty shader cache of the run's own: only what this run compiled can be in
        // it (a cache from earlier runs would answer their saves' programs).
        .env("MESA_SHADER_CACHE_DIR", shaders.join(".mesa-shader-cache"))
        .stderr(Stdio::null());
    let mut win = ConsoleClient::spawn(command)?;
    win.ask("wait-converged 120")?;
    // The opening preset's effect toggles compile in the background first; a save while one
    // of those compiles runs would measure the two sharing the cores, not a reload.
    let start = std::time::Instant::now();
    while field(&win.ask("fps")?, "prefetch_pending").is_some_and(|v| v != "0")
        && start.elapsed() < Duration::from_secs(120)
    {
        std::thread::sleep(Duration::from_millis(200));
    }
    let mut out = Samples::default();
    let bar = marchlab_lab::commands::progress(args.saves as u64, "saves");
    for i in 0..args.saves {
        let idle = if args.idle_compile {
            // Paused and converged, the window draws nothing while the compile is timed;
            // time plays again for the save, as a user has it.
            win.ask("pause")?;
            win.ask("wait-converged 120")?;
            let ms = idle_compile(shaders, &args.preset)?;
            // Back to the moving frames a user's window draws before the save lands (the
            // first after the pause sets up the moving frame's targets again).
            win.ask("play")?;
            win.ask("wait-frames 10")?;
            Some(ms)
        } else {
            None
        };
        let saved = match args.edit.as_str() {
            "comment" => format!(
                "{original}\n// bench-reload save {i} {}\n",
                std::process::id()
            ),
            _ => perturb_last_float(&original, i + 1).with_context(|| {
                format!(
                    "{}: no float literal to change (use --edit comment)",
                    scene.display()
                )
            })?,
        };
        std::fs::write(scene, saved)?;
        let r = win.ask("wait-reload 30")?;
        let num = |key: &str| {
            r.split(key)
                .nth(1)
                .and_then(|t| t.split_whitespace().next())
                .and_then(|v| v.parse::<f64>().ok())
        };
        let (Some(c), Some(s)) = (num("compile "), num("save-to-frame ")) else {
            bail!("save {i}: unexpected answer `{r}`");
        };
        out.compile.push(c);
        out.save_to_frame.push(s);
        out.overhead.push(s - c);
        if let (Some(idle), Some(f)) = (idle, num("first frame ")) {
            out.idle.push(idle);
            out.first_frame.push(f);
            out.ratio.push(s / (idle + f));
        }
        std::thread::sleep(BETWEEN_SAVES);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let fps = win.ask("fps")?;
    let _ = win.ask("quit");
    let _ = win.child().wait();
    let value = |key: &str| {
        field(&fps, key)
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    out.median_frame = value("median_ms");
    out.max_compile_frame = value("max_compile_frame_ms");
    Ok(out)
}

/// One uncached compile of `preset`'s scene on `shaders` (assemble, compile, link, warm
/// draw; Mesa's disk cache off), in a `bench-compile` process of its own, ms.
fn idle_compile(shaders: &Path, preset: &str) -> Result<f64> {
    let out = Command::new(std::env::current_exe()?)
        .arg("--shaders")
        .arg(shaders)
        .args(["bench-compile", "--presets", preset, "--repeat", "1"])
        .args(["--format", "json"])
        .stderr(Stdio::null())
        .output()
        .context("bench-compile for the idle compile")?;
    if !out.status.success() {
        bail!("bench-compile for the idle compile failed ({})", out.status);
    }
    let rows: serde_json::Value =
        serde_json::from_slice(&out.stdout).context("bench-compile's JSON")?;
    rows.get(0)
        .and_then(|r| r.get("total_ms"))
        .and_then(serde_json::Value::as_f64)
        .context("bench-compile's total_ms")
}

/// `source` with its last float literal outside comments and preprocessor lines scaled by
/// 1 + n * 1e-6 (the image stays the same to the eye; the program's constants do not).
fn perturb_last_float(source: &str, n: usize) -> Option<String> {
    let mut last = None;
    let mut offset = 0;
    for line in source.split_inclusive('\n') {
        let code = line.split("//").next().unwrap_or("");
        if !code.trim_start().starts_with('#') {
            let bytes = code.as_bytes();
            let mut i = 0;
            while i < bytes.len() {
                let start = i;
                let boundary = start == 0
                    || !(bytes[start - 1].is_ascii_alphanumeric() || bytes[start - 1] == b'_');
                while i < bytes.len() && bytes[i].is_ascii_digit() {
                    i += 1;
                }
                let int_end = i;
                if boundary && int_end > start && bytes.get(i) == Some(&b'.') {
                    i += 1;
                    while i < bytes.len() && bytes[i].is_ascii_digit() {
                        i += 1;
                    }
                    if i > int_end + 1 {
                        last = Some((offset + start, offset + i));
                    }
                }
                i = i.max(start + 1);
            }
        }
        offset += line.len();
    }
    let (a, b) = last?;
    let value: f64 = source[a..b].parse().ok()?;
    let changed = value * (1.0 + n as f64 * 1e-6);
    Some(format!("{}{changed:.9}{}", &source[..a], &source[b..]))
}

/// The table of figures.
fn report(args: &BenchReloadArgs, m: &Samples) {
    let (w, h) = args.size;
    let (c, s, o) = (
        Summary::of(&m.compile),
        Summary::of(&m.save_to_frame),
        Summary::of(&m.overhead),
    );
    let (median_frame, max_compile_frame) = (m.median_frame, m.max_compile_frame);
    println!(
        "GL: see `marchlab bench`; window {w}x{h}, preset {}, {} saves (each a real compile; each changes the scene's {})\n",
        args.preset,
        args.saves,
        if args.edit == "comment" { "comments" } else { "last float constant" }
    );
    println!("| figure | median | max |\n|---|---|---|");
    println!(
        "| compile (worker: assemble, compile, link, warm) ms | {:.1} | {:.1} |",
        c.median_ms, c.max_ms
    );
    println!(
        "| save-to-frame ms | {:.1} | {:.1} |",
        s.median_ms, s.max_ms
    );
    println!(
        "| save-to-frame minus compile ms (goal <= 30) | {:.1} | {:.1} |",
        o.median_ms, o.max_ms
    );
    println!("| frame ms (all frames, last 5 s) | {median_frame:.1} | - |");
    println!("| longest frame during a compile ms (goal <= 2x median) | - | {max_compile_frame:.1} ({:.2}x median) |", max_compile_frame / median_frame);
    if !m.ratio.is_empty() {
        let (i, f, r) = (
            Summary::of(&m.idle),
            Summary::of(&m.first_frame),
            Summary::of(&m.ratio),
        );
        println!(
            "| idle uncached compile before each save (bench-compile) ms | {:.1} | {:.1} |",
            i.median_ms, i.max_ms
        );
        println!(
            "| the save's first frame ms | {:.1} | {:.1} |",
            f.median_ms, f.max_ms
        );
        println!(
            "| save-to-frame / (idle compile + first frame) (goal <= 1.15) | {:.2} | {:.2} |",
            r.median_ms, r.max_ms
        );
        let each: Vec<String> = (0..m.ratio.len())
            .map(|k| {
                format!(
                    "{:.2} ({:.0} / ({:.0} + {:.0}); worker compile {:.0})",
                    m.ratio[k], m.save_to_frame[k], m.idle[k], m.first_frame[k], m.compile[k]
                )
            })
            .collect();
        println!("\nper save: ratio (save-to-frame / (idle compile + first frame); worker compile), ms:\n{}", each.join("\n"));
    }
}

#[cfg(test)]
mod tests {
    use super::perturb_last_float;

    #[test]
    fn the_last_float_literal_of_the_code_changes() {
        let src = "#define K 2.5\nfloat f() { return 0.25 + 1.5 * x2.0; } // 9.75\nvec2 v;\n";
        let out = perturb_last_float(src, 2).expect("a literal");
        assert_eq!(
            out,
            "#define K 2.5\nfloat f() { return 0.25 + 1.500003000 * x2.0; } // 9.75\nvec2 v;\n"
        );
        assert!(perturb_last_float("int i = 3;\n// 1.5\n", 1).is_none());
    }
}
