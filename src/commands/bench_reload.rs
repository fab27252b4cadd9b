//! `marchlab bench-reload`: hot-reload latency measured on the real window. Starts
//! `marchlab run` on a private copy of the shaders, saves the scene file N times (each
//! save changes the source, so every compile is real), and reports save-to-frame against
//! the compile itself and the longest frame during compiles against the median frame.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::time::Duration;

use anyhow::{bail, Context, Result};
use marchlab::app::client::{field, ConsoleClient};
use marchlab::scene::{Project, SceneConfig};
use marchlab::stats::Summary;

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
    let bar = super::progress(args.saves as u64, "saves");
    for i in 0..args.saves {
        std::fs::write(
            scene,
            format!(
                "{original}\n// bench-reload save {i} {}\n",
                std::process::id()
            ),
        )?;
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
        "GL: see `marchlab bench`; window {w}x{h}, preset {}, {} saves (each a real compile)\n",
        args.preset, args.saves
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
}
