//! `marchlab check --numerics`: is the scene's field safe to sphere-trace? Every pixel's
//! primary ray and its shadow rays are marched by the scene's own program with
//! `NUMERICS_PASS` (common.glsl): the largest secant slope |Δd| / |Δt| between consecutive
//! samples (above 1 the field overstates the distance there), whether a step of at most d
//! landed at d < 0 (a proven overshoot), NaN/Inf in the field, rays that ran out of steps.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Result};
use glam::DVec3;
use marchlab::engine::FrameClock;
use marchlab::gpu::target::ColorFormat;
use marchlab::gpu::Target;
use marchlab::report::{num, Format, Table};
use marchlab::scene::{Project, SceneConfig};
use serde_json::{Map, Value};

/// Above 1 by more than this, a slope proves the field is not 1-Lipschitz (f32 noise aside).
pub const SLOPE_TOLERANCE: f64 = 1e-3;

pub fn run(
    project: &Project,
    items: &[String],
    dirs: &[PathBuf],
    size: (u32, u32),
    format: Format,
) -> Result<ExitCode> {
    if !dirs.is_empty() {
        bail!("--numerics with --project: a Shadertoy project's passes have no marchlab marcher to check; check a preset or a marchlab shader");
    }
    let targets = super::check::targets(project, items);
    let mut table = Table {
        header: vec![format!("numerics along every primary and shadow ray at {}x{}; slope = the largest |Δd|/|Δt| between consecutive samples (above 1 + {SLOPE_TOLERANCE}: not a distance there); safe factor = 1 / slope", size.0, size.1)],
        rows: Vec::new(),
    };
    let mut overshoots = false;
    for (name, path) in &targets {
        let mut config = if path.extension().is_some_and(|x| x == "glsl") {
            SceneConfig::from_shader(path)
        } else {
            SceneConfig::from_preset(path)?
        };
        let figures = measure(project, &mut config, size)?;
        overshoots |= figures.overshoot_pixels > 0;
        table.rows.push(row(name, &figures));
    }
    print!("{}", table.render(format));
    Ok(if overshoots {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

/// One scene's figures.
struct Figures {
    max_slope: f64,
    over_one: usize,
    pixels: usize,
    overshoot_pixels: usize,
    bad_pixels: usize,
    exhausted: usize,
    worst: Vec<(u32, u32, f64, Option<DVec3>)>,
}

fn measure(project: &Project, config: &mut SceneConfig, (w, h): (u32, u32)) -> Result<Figures> {
    config.view = marchlab::scene::View::Color;
    config.defines.push(("NUMERICS_PASS".into(), "1".into()));
    let (_ctx, mut engine) = super::headless_engine(project, config, &[])?;
    let target = Target::with(&engine.gl, w, h, ColorFormat::Rgba32F, true)?;
    engine.draw(&target, config, FrameClock::default(), [w, h], [0, 0]);
    let color = target.read_color_f32(&engine.gl);
    let stats = target.read(&engine.gl).stats;
    target.delete(&engine.gl);
    let cam = config.render_camera();
    let mut f = Figures {
        max_slope: 0.0,
        over_one: 0,
        pixels: (w * h) as usize,
        overshoot_pixels: 0,
        bad_pixels: 0,
        exhausted: 0,
        worst: Vec::new(),
    };
    let mut all = Vec::new();
    for (i, (c, s)) in color.chunks_exact(4).zip(stats.chunks_exact(4)).enumerate() {
        let slope = f64::from(s[0]);
        f.max_slope = f.max_slope.max(slope);
        f.over_one += usize::from(slope > 1.0 + SLOPE_TOLERANCE);
        f.overshoot_pixels += usize::from(s[1] > 0.5);
        f.bad_pixels += usize::from(s[2] > 0.5);
        f.exhausted += usize::from(c[2] > 0.5);
        all.push((slope, i, f64::from(c[0])));
    }
    all.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (slope, i, t) in all
        .into_iter()
        .take(3)
        .filter(|a| a.0 > 1.0 + SLOPE_TOLERANCE)
    {
        // Readback rows are top first.
        let (x, y) = ((i as u32) % w, (i as u32) / w);
        let rd = cam.pixel_ray((x, y), (w, h));
        let at = (t >= 0.0).then(|| cam.position + rd * t);
        f.worst.push((x, y, slope, at));
    }
    Ok(f)
}

fn row(name: &str, f: &Figures) -> Map<String, Value> {
    let mut row = Map::new();
    row.insert("scene".into(), Value::String(name.to_string()));
    row.insert("max_slope".into(), num(f.max_slope, 4));
    row.insert(
        "rays_over_1_pct".into(),
        num(100.0 * f.over_one as f64 / f.pixels as f64, 2),
    );
    let factor = if f.max_slope > 1.0 + SLOPE_TOLERANCE {
        1.0 / f.max_slope
    } else {
        1.0
    };
    row.insert("safe_factor".into(), num(factor, 4));
    row.insert("overshoot_pixels".into(), f.overshoot_pixels.into());
    row.insert("nan_pixels".into(), f.bad_pixels.into());
    row.insert("step_limit_pixels".into(), f.exhausted.into());
    let worst: Vec<String> = f
        .worst
        .iter()
        .map(|(x, y, s, at)| match at {
            Some(p) => format!("({x},{y}) {s:.3} at ({:.3}, {:.3}, {:.3})", p.x, p.y, p.z),
            None => format!("({x},{y}) {s:.3} on a shadow ray"),
        })
        .collect();
    row.insert("worst".into(), Value::String(worst.join("; ")));
    row
}
