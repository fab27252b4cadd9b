//! `marchlab check --numerics`: is the scene's field safe to sphere-trace? The measurement is
//! [`marchlab::inspect::numerics`] (shared with the window's diagnostics); this prints its
//! figures per scene and exits 1 when an overshoot is proven.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Result};
use marchlab::inspect::numerics::{self, numerics_config, Figures, SLOPE_TOLERANCE};
use marchlab::report::{num, Format, Table};
use marchlab::scene::{Project, SceneConfig};
use serde_json::{Map, Value};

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

fn measure(project: &Project, config: &mut SceneConfig, size: (u32, u32)) -> Result<Figures> {
    *config = numerics_config(config)?;
    let (_ctx, mut engine) = super::headless_engine(project, config, &[])?;
    Ok(numerics::measure(&mut engine, config, size)?)
}

fn row(name: &str, f: &Figures) -> Map<String, Value> {
    let mut row = Map::new();
    row.insert("scene".into(), Value::String(name.to_string()));
    row.insert("max_slope".into(), num(f.max_slope, 4));
    row.insert(
        "rays_over_1_pct".into(),
        num(100.0 * f.over_one as f64 / f.pixels as f64, 2),
    );
    row.insert("safe_factor".into(), num(f.safe_factor(), 4));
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
