//! `marchlab bench-interactive`: the window as a user drives it. For each preset and size
//! it starts `marchlab run` on a private copy of the shaders, pauses time, flies the
//! camera along a scripted orbit, saves the scene half way (a real compile during the
//! motion), stops, waits for refinement to converge, then samples the process's CPU use
//! from /proc for a few seconds of idling.

use std::path::Path;
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use marchlab::app::client::ConsoleClient;
use marchlab_lab::report::{num, Table};
use marchlab_lab::stats::Summary;
use marchlab_scene::scene::{Project, SceneConfig};
use serde_json::{Map, Value};

use crate::cli::BenchInteractiveArgs;

fn field(answer: &str, key: &str) -> Option<f64> {
    marchlab::app::client::field(answer, key)?.parse().ok()
}

/// User + system CPU seconds of a process.
fn cpu_seconds(pid: u32) -> Result<f64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat"))
        .context("read /proc/PID/stat (Linux only)")?;
    // Fields after the command name (which may contain spaces) start after the last ')'.
    let rest = stat.rsplit_once(')').map(|(_, r)| r).unwrap_or("");
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
    // SAFETY: sysconf has no preconditions.
    let hz = unsafe { libc::sysconf(libc::_SC_CLK_TCK) }.max(1) as f64;
    Ok((ticks(11) + ticks(12)) / hz)
}

pub fn run(project: &Project, args: &BenchInteractiveArgs) -> Result<ExitCode> {
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        bail!("bench-interactive drives the real window and needs a display; run it as `xvfb-run marchlab bench-interactive`");
    }
    let mut table = Table {
        header: vec![format!(
            "orbit for {} s with the camera moved every 33 ms, a scene save half way; budget {} ms, {} samples; CPU after convergence from /proc over {} s (100 % = one core)",
            args.seconds, args.budget_ms, args.samples, args.idle_seconds
        )],
        rows: Vec::new(),
    };
    for preset in &args.presets {
        for &(w, h) in &args.sizes {
            for taa in &args.taa {
                eprintln!("{preset} {w}x{h} taa {taa} ...");
                let row = one(project, args, preset, (w, h), taa)
                    .with_context(|| format!("{preset} {w}x{h}"))?;
                table.rows.push(row);
            }
        }
    }
    print!("{}", table.render(args.format));
    Ok(ExitCode::SUCCESS)
}

fn one(
    project: &Project,
    args: &BenchInteractiveArgs,
    preset: &str,
    (w, h): (u32, u32),
    taa: &str,
) -> Result<Map<String, Value>> {
    let config = SceneConfig::from_preset(&project.preset_path(preset))?;
    let scene_rel = config
        .preset()
        .map(|(_, p)| p.scene.clone())
        .context("a preset")?;
    let library = project.shader_roots.last().context("a shader root")?;
    let tmp =
        std::env::temp_dir().join(format!("marchlab-bench-interactive-{}", std::process::id()));
    super::copy_dir(library, &tmp)?;
    let shots = tmp.join("moving-frames");
    std::fs::create_dir_all(&shots)?;
    let ghost = ghost_run(project, args, &tmp, (w, h), taa);
    let result = drive(
        args,
        preset,
        &config,
        &tmp,
        &tmp.join(&scene_rel),
        (w, h),
        taa,
    )
    .and_then(|(mut row, pngs)| {
        let psnr = super::bench_moving::psnr(project, &pngs)?;
        let mut sorted = psnr.clone();
        sorted.sort_by(f64::total_cmp);
        row.insert("taa".into(), Value::String(taa.to_string()));
        row.insert("psnr_frames".into(), psnr.len().into());
        row.insert(
            "moving_psnr_db".into(),
            num(marchlab_lab::stats::percentile(&sorted, 0.5), 1),
        );
        row.insert(
            "moving_psnr_p10_db".into(),
            num(marchlab_lab::stats::percentile(&sorted, 0.1), 1),
        );
        let ghost = ghost?;
        row.insert(
            "ghost_frames".into(),
            ghost
                .frames
                .map_or(Value::String("> 8".into()), Value::from),
        );
        let line = |v: &[f64]| {
            let ages: Vec<String> = v.iter().map(|p| format!("{p:.1}")).collect();
            Value::String(ages.join(" "))
        };
        row.insert("ghost_psnr_by_age_db".into(), line(&ghost.by_age_db));
        row.insert(
            "ghost_alone_psnr_by_age_db".into(),
            line(&ghost.alone_by_age_db),
        );
        Ok(row)
    });
    let _ = std::fs::remove_dir_all(&tmp);
    result
}

/// What the orbit measured.
struct Figures {
    moving: Vec<f64>,
    during_compile: Vec<f64>,
    scales: Vec<f64>,
    top_ups: Vec<f64>,
    stop_to_converged_ms: f64,
    refine_ms: f64,
    idle_cpu_s: f64,
}

fn drive(
    args: &BenchInteractiveArgs,
    preset: &str,
    config: &SceneConfig,
    shaders: &Path,
    scene: &Path,
    (w, h): (u32, u32),
    taa: &str,
) -> Result<(Map<String, Value>, Vec<std::path::PathBuf>)> {
    let mut command = Command::new(std::env::current_exe()?);
    command
        .arg("--shaders")
        .arg(shaders)
        .args(["run", "--preset", preset, "--size", &format!("{w}x{h}")])
        .args([
            "--budget-ms",
            &args.budget_ms.to_string(),
            "--samples",
            &args.samples.to_string(),
        ])
        .stderr(Stdio::null());
    let mut win = ConsoleClient::spawn(command)?;
    let pid = win.child().id();
    win.ask("pause")?;
    win.ask(&format!("taa {}", taa_mode(taa)))?;
    if taa == "reuse" {
        win.ask("marcher depth_reuse on")?;
    }
    win.ask("wait-converged 120")?;
    let (scales, top_ups, shots) = orbit(
        &mut win,
        args,
        config,
        scene,
        &shaders.join("moving-frames"),
    )?;
    let (moving, during_compile) = frame_log(&win.ask("frame-log")?);
    let stopped = Instant::now();
    let conv = win.ask("wait-converged 120")?;
    let stop_to_converged_ms = stopped.elapsed().as_secs_f64() * 1e3;
    let cpu0 = cpu_seconds(pid)?;
    std::thread::sleep(Duration::from_secs_f64(args.idle_seconds));
    let cpu1 = cpu_seconds(pid)?;
    let _ = win.ask("quit");
    let _ = win.child().wait();
    let figures = Figures {
        moving,
        during_compile,
        scales,
        top_ups,
        stop_to_converged_ms,
        refine_ms: field(&conv, "ms").unwrap_or(f64::NAN),
        idle_cpu_s: cpu1 - cpu0,
    };
    Ok((row(args, preset, (w, h), &figures), shots))
}

/// Fly the orbit for `args.seconds`, saving `scene` half way; the scale and top-up
/// allowance of each moment and screenshots of moving frames (`args.psnr_frames` of them,
/// evenly spaced at k / (N + 1) of the orbit for k = 1..N: none at its start, where no
/// history exists yet).
fn orbit(
    win: &mut ConsoleClient,
    args: &BenchInteractiveArgs,
    config: &SceneConfig,
    scene: &Path,
    shots_dir: &Path,
) -> Result<(Vec<f64>, Vec<f64>, Vec<std::path::PathBuf>)> {
    let original = std::fs::read_to_string(scene)?;
    let cam = config.camera;
    let start = Instant::now();
    let total = Duration::from_secs_f64(args.seconds);
    let mut saved = false;
    let (mut scales, mut top_ups) = (Vec::new(), Vec::new());
    let mut shots = Vec::new();
    let every = total.div_f64(f64::from(args.psnr_frames.max(1)) + 1.0);
    let mut next_shot = every;
    while start.elapsed() < total {
        let f = start.elapsed().as_secs_f64() / args.seconds;
        let a = f * std::f64::consts::TAU;
        let p = cam.position + glam::DVec3::new(a.sin(), 0.0, a.cos() - 1.0) * 0.6;
        win.ask(&format!(
            "camera {} {} {} {} {}",
            p.x,
            p.y,
            p.z,
            cam.yaw + 15.0 * a.sin(),
            cam.pitch
        ))?;
        if !saved && f >= 0.5 {
            std::fs::write(
                scene,
                format!(
                    "{original}\n// bench-interactive {} {}\n",
                    std::process::id(),
                    start.elapsed().as_nanos()
                ),
            )?;
            saved = true;
        }
        let fps = win.ask("fps")?;
        scales.extend(field(&fps, "scale"));
        top_ups.extend(field(&fps, "top_up"));
        if args.psnr_frames > 0
            && start.elapsed() >= next_shot
            && shots.len() < args.psnr_frames as usize
        {
            // The frame after the camera moved: a moving frame (the answer waits for it).
            let path = shots_dir.join(format!("moving-{:03}.png", shots.len()));
            win.ask(&format!("screenshot {}", path.display()))?;
            shots.push(path);
            next_shot += every;
        }
        std::thread::sleep(Duration::from_millis(33));
    }
    Ok((scales, top_ups, shots))
}

/// The `frame-log` answer (`ok MS:C, …`): every frame's ms, and those drawn during a compile.
fn frame_log(log: &str) -> (Vec<f64>, Vec<f64>) {
    let frames: Vec<(f64, bool)> = log
        .trim_start_matches("ok")
        .split(',')
        .filter_map(|e| {
            let (ms, c) = e.trim().split_once(':')?;
            Some((ms.parse().ok()?, c == "1"))
        })
        .collect();
    let all = frames.iter().map(|(ms, _)| *ms).collect();
    let compiling = frames
        .iter()
        .filter(|(_, c)| *c)
        .map(|(ms, _)| *ms)
        .collect();
    (all, compiling)
}

/// One table row of the figures.
fn row(
    args: &BenchInteractiveArgs,
    preset: &str,
    (w, h): (u32, u32),
    m: &Figures,
) -> Map<String, Value> {
    let s = Summary::of(&m.moving);
    let over = m
        .during_compile
        .iter()
        .filter(|ms| **ms > 2.0 * s.median_ms)
        .count();
    let scale = Summary::of(&m.scales);
    let mut row = Map::new();
    row.insert("preset".into(), Value::String(preset.to_string()));
    row.insert("size".into(), Value::String(format!("{w}x{h}")));
    row.insert("moving_frames".into(), m.moving.len().into());
    row.insert("moving_median_ms".into(), num(s.median_ms, 1));
    row.insert("moving_fps".into(), num(1000.0 / s.median_ms, 1));
    row.insert("moving_max_ms".into(), num(s.max_ms, 1));
    row.insert("scale_median".into(), num(scale.median_ms, 3));
    let top_up = Summary::of(&m.top_ups);
    row.insert("top_up_median".into(), num(top_up.median_ms, 2));
    row.insert("compile_frames".into(), m.during_compile.len().into());
    row.insert("compile_frames_over_2x_median".into(), over.into());
    row.insert(
        "stop_to_converged_ms".into(),
        num(m.stop_to_converged_ms, 0),
    );
    row.insert("refine_ms".into(), num(m.refine_ms, 0));
    row.insert(
        "full_res_frame_ms".into(),
        num(m.refine_ms / f64::from(args.samples.max(1)), 1),
    );
    row.insert(
        "idle_cpu_pct".into(),
        num(m.idle_cpu_s / args.idle_seconds * 100.0, 2),
    );
    row
}

/// The ghosting run: a sphere crossing a still background ([`marchlab_lab::ghosting::GHOST_SCENE`])
/// in its own window with time playing, 24 consecutive frames captured after 20 to settle;
/// then the same of the background alone (the baseline).
fn ghost_run(
    project: &Project,
    args: &BenchInteractiveArgs,
    shaders: &Path,
    size: (u32, u32),
    taa: &str,
) -> Result<marchlab_lab::ghosting::GhostScore> {
    let shader = shaders.join("ghost.glsl");
    std::fs::write(&shader, marchlab_lab::ghosting::GHOST_SCENE)?;
    let alone = shaders.join("ghost-alone.glsl");
    std::fs::write(
        &alone,
        format!(
            "#define {} 1\n{}",
            marchlab_lab::ghosting::NO_SPHERE,
            marchlab_lab::ghosting::GHOST_SCENE
        ),
    )?;
    // Both windows at the scale the first one settles on: a different scale is another
    // history resolution, not a ghost.
    let (with_shots, scale) = ghost_shots(args, shaders, &shader, size, (taa, None))?;
    let (alone_shots, _) = ghost_shots(args, shaders, &alone, size, (taa, Some(scale)))?;
    super::bench_moving::ghosting(project, &shader, &with_shots, &alone_shots)
}

/// 24 consecutive window frames of `shader` (time playing from 0, after 20 frames), taken
/// at `scale` (None: the one the budget settles on in those 20, then held); and that scale.
fn ghost_shots(
    args: &BenchInteractiveArgs,
    shaders: &Path,
    shader: &Path,
    (w, h): (u32, u32),
    (taa, scale): (&str, Option<f64>),
) -> Result<(Vec<std::path::PathBuf>, f64)> {
    let mut command = Command::new(std::env::current_exe()?);
    command
        .arg("--shaders")
        .arg(shaders)
        .arg("run")
        .arg("--shader")
        .arg(shader)
        .args([
            "--size",
            &format!("{w}x{h}"),
            "--budget-ms",
            &args.budget_ms.to_string(),
        ])
        .stderr(Stdio::null());
    let mut win = ConsoleClient::spawn(command)?;
    win.ask(&format!("taa {}", taa_mode(taa)))?;
    if let Some(s) = scale {
        win.ask(&format!("scale {s}"))?;
    }
    win.ask("time 0")?;
    win.ask("wait-frames 20")?;
    let settled = match scale {
        Some(s) => s,
        None => {
            let s = field(&win.ask("fps")?, "scale").context("the fps line's scale")?;
            win.ask(&format!("scale {s}"))?;
            s
        }
    };
    let stem = shader
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("ghost");
    let dir = shaders.join(format!("{stem}-frames"));
    std::fs::create_dir_all(&dir)?;
    let mut shots = Vec::new();
    for k in 0..24 {
        let path = dir.join(format!("{stem}-{k:03}.png"));
        win.ask(&format!("screenshot {}", path.display()))?;
        shots.push(path);
    }
    let _ = win.ask("quit");
    let _ = win.child().wait();
    Ok((shots, settled))
}

/// The console's `taa` mode for a row (`reuse` is `on` with the marcher feature depth_reuse).
fn taa_mode(row: &str) -> &str {
    if row == "reuse" {
        "on"
    } else {
        row
    }
}
