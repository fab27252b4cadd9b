//! `marchlab inspect`: one pixel's primary ray replayed on the GL driver. The scene's own
//! program is built with `INSPECT_PASS` (main.glsl): fragment k of an N x 1 target runs the
//! library's marcher for k steps and records step k, so every step is the driver's own
//! arithmetic, not a CPU re-implementation. Writes `steps.csv`, `steps.json` and the slice
//! through the ray (`inspect_slice.rs`: `slice.png`, `slice.svg`).

use std::path::Path;
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use marchlab::engine::FrameClock;
use marchlab::gpu::target::ColorFormat;
use marchlab::gpu::Target;
use marchlab::scene::Source;
use serde::Serialize;

pub use super::inspect_slice::StepRow;
use crate::cli::InspectArgs;

/// The most steps recorded (the marcher's own limit is `uMaxSteps`).
const MAX_STEPS: u32 = 4096;

/// The whole replay.
#[derive(Debug, Serialize)]
struct Report {
    pixel: (u32, u32),
    size: (u32, u32),
    camera: [f64; 3],
    direction_note: &'static str,
    steps: Vec<StepRow>,
    stop: &'static str,
    end_t: f64,
}

pub fn run(project: &marchlab::scene::Project, args: &InspectArgs) -> Result<ExitCode> {
    let (w, h) = args.size;
    let (x, y) = args.pixel;
    if x >= w || y >= h {
        bail!(
            "--pixel {x},{y}: outside the {w}x{h} image; use 0..{} , 0..{}",
            w - 1,
            h - 1
        );
    }
    let mut config = super::scene_config(project, &args.scene)?;
    if matches!(config.source, Source::Project { .. }) {
        bail!("--project: a Shadertoy project's passes have no marchlab marcher to replay; inspect a preset or a marchlab shader");
    }
    config.view = marchlab::scene::View::Color;
    config.defines.push(("INSPECT_PASS".into(), "1".into()));
    let (_ctx, mut engine) = super::headless_engine(project, &mut config, &args.scene.set)?;
    let target = Target::with(&engine.gl, MAX_STEPS, 1, ColorFormat::Rgba32F, true)?;
    let ints = [("uInspectX", x as i32), ("uInspectY", (h - 1 - y) as i32)];
    engine.draw_raw(&target, &config, FrameClock::default(), [w, h], &ints);
    let color = target.read_color_f32(&engine.gl);
    let stats = target.read(&engine.gl).stats;
    target.delete(&engine.gl);
    let report = collect(
        &color,
        &stats,
        args,
        config.render_camera().position.to_array(),
    )?;
    write(&args.out, &report)?;
    // A hit: the slice spans the ray to it; a miss: to half again past its closest approach
    // (the far plane would shrink the scene to a dot).
    let closest = report
        .steps
        .iter()
        .min_by(|a, b| a.d.abs().total_cmp(&b.d.abs()))
        .map_or(1.0, |s| s.t * 1.5);
    let length = if report.stop == "hit" {
        report.end_t
    } else {
        closest
    }
    .max(1e-3);
    super::inspect_slice::slice(&mut engine, project, &mut config, args, length)?;
    super::inspect_slice::write_svg(&args.out, &report.steps, report.end_t, report.stop, length)?;
    eprintln!(
        "wrote {0}/steps.csv, {0}/steps.json, {0}/slice.png, {0}/slice.svg ({1} steps, {2} at t = {3})",
        args.out.display(),
        report.steps.len(),
        report.stop,
        report.end_t
    );
    Ok(ExitCode::SUCCESS)
}

fn collect(color: &[f32], stats: &[f32], args: &InspectArgs, camera: [f64; 3]) -> Result<Report> {
    let mut steps = Vec::new();
    let mut stop = "steps recorded ran out";
    let mut end_t = f64::NAN;
    for (k, (c, s)) in color.chunks_exact(4).zip(stats.chunks_exact(4)).enumerate() {
        if c[0] < 0.5 {
            break;
        }
        steps.push(StepRow {
            k: k as u32,
            t: f64::from(s[0]),
            d: f64::from(s[1]),
            step: f64::from(s[3]),
            omega: f64::from(s[2]),
            evals: c[3] as u32,
        });
        end_t = f64::from(c[2]);
        stop = match c[1] as u32 {
            0 => continue,
            1 => "hit",
            2 => "far plane or bound",
            3 => "step limit",
            4 => "stall (d below float resolution)",
            _ => "analytic plane",
        };
    }
    if steps.is_empty() {
        stop = "no step: the ray left the scene's bound at once";
    }
    Ok(Report {
        pixel: args.pixel,
        size: args.size,
        camera,
        direction_note: "the pixel's centre, no jitter; a cone pre-pass start is not applied",
        steps,
        stop,
        end_t,
    })
}

fn write(dir: &Path, report: &Report) -> Result<()> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    let mut csv = String::from("k,t,d,step,omega,evals\n");
    for s in &report.steps {
        csv.push_str(&format!(
            "{},{},{},{},{},{}\n",
            s.k, s.t, s.d, s.step, s.omega, s.evals
        ));
    }
    std::fs::write(dir.join("steps.csv"), csv)
        .with_context(|| format!("{}: cannot write steps.csv", dir.display()))?;
    let json = serde_json::to_string_pretty(report)?;
    std::fs::write(dir.join("steps.json"), json)
        .with_context(|| format!("{}: cannot write steps.json", dir.display()))?;
    Ok(())
}
