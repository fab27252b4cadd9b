//! `marchlab bench-reload`: hot-reload latency measured on the real window. Starts
//! `marchlab run` on a private copy of the shaders, saves the scene file N times (each
//! save changes the source, so every compile is real), and reports save-to-frame against
//! the compile itself and the longest frame during compiles against the median frame.

use std::io::{BufRead, BufReader, Write};
use std::process::{Command, ExitCode, Stdio};

use anyhow::{bail, Context, Result};
use marchlab::scene::{Project, SceneConfig};
use marchlab::stats::Summary;

use crate::cli::BenchReloadArgs;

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
    let scene = tmp.join(&scene_rel);
    let original = std::fs::read_to_string(&scene)
        .with_context(|| format!("{}: cannot read", scene.display()))?;
    let exe = std::env::current_exe()?;
    let (w, h) = args.size;
    let mut child = Command::new(exe)
        .arg("--shaders")
        .arg(&tmp)
        .args([
            "run",
            "--preset",
            &args.preset,
            "--size",
            &format!("{w}x{h}"),
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .context("start marchlab run")?;
    let mut stdin = child.stdin.take().context("stdin")?;
    let mut stdout = BufReader::new(child.stdout.take().context("stdout")?);
    let mut ask = |line: &str| -> Result<String> {
        writeln!(stdin, "{line}")?;
        stdin.flush()?;
        let mut a = String::new();
        stdout.read_line(&mut a)?;
        Ok(a.trim().to_string())
    };
    std::thread::sleep(std::time::Duration::from_millis(1500));
    ask("fps")?;
    let (mut compile, mut s2f, mut overhead) = (Vec::new(), Vec::new(), Vec::new());
    let bar = super::progress(args.saves as u64, "saves");
    for i in 0..args.saves {
        std::fs::write(
            &scene,
            format!(
                "{original}\n// bench-reload save {i} {}\n",
                std::process::id()
            ),
        )?;
        let r = ask("wait-reload 30")?;
        let num = |key: &str| {
            r.split(key)
                .nth(1)
                .and_then(|t| t.split_whitespace().next())
                .and_then(|v| v.parse::<f64>().ok())
        };
        match (num("compile "), num("save-to-frame ")) {
            (Some(c), Some(s)) => {
                compile.push(c);
                s2f.push(s);
                overhead.push(s - c);
            }
            _ => bail!("save {i}: unexpected answer `{r}`"),
        }
        std::thread::sleep(std::time::Duration::from_millis(300));
        bar.inc(1);
    }
    bar.finish_and_clear();
    let fps = ask("fps")?;
    let _ = ask("quit");
    let _ = child.wait();
    let _ = std::fs::remove_dir_all(&tmp);
    let field = |key: &str| {
        fps.split(key)
            .nth(1)
            .and_then(|t| t.split_whitespace().next())
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    let (median_frame, max_compile_frame) = (field("median_ms="), field("max_compile_frame_ms="));
    let (c, s, o) = (
        Summary::of(&compile),
        Summary::of(&s2f),
        Summary::of(&overhead),
    );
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
    Ok(ExitCode::SUCCESS)
}
