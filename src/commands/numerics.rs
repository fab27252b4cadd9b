//! `marchlab check --numerics`: is the scene's field safe to sphere-trace? The measurement is
//! [`marchlab_render::inspect::numerics`] (shared with the window's diagnostics); this prints its
//! figures per scene and exits 1 when an overshoot is proven, the field reads NaN / Inf, or a target cannot be
//! checked (every target still gets its row).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Result};
use marchlab_lab::report::{finite, Format, Table};
use marchlab_render::inspect::numerics::{self, numerics_config, Figures, SLOPE_TOLERANCE};
use marchlab_scene::scene::{Project, SceneConfig};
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
    let mut unsafe_or_failed = false;
    for (name, path) in &targets {
        // Every target gets its row: one that cannot be checked says why in its row.
        let checked = if path.extension().is_some_and(|x| x == "glsl") {
            Ok(SceneConfig::from_shader(path))
        } else {
            SceneConfig::from_preset(path).map_err(anyhow::Error::from)
        }
        .and_then(|mut config| measure(project, &mut config, size));
        match checked {
            Ok(figures) => {
                unsafe_or_failed |= figures.unsafe_field();
                table.rows.push(row(name, &figures));
            }
            Err(e) => {
                eprintln!("error: {e:#}");
                unsafe_or_failed = true;
                table.rows.push(failed_row(name, &format!("{e:#}")));
            }
        }
    }
    print!("{}", table.render(format));
    Ok(if unsafe_or_failed {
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
    row.insert("max_slope".into(), finite(f.max_slope, 4));
    row.insert(
        "rays_over_1_pct".into(),
        finite(100.0 * f.over_one as f64 / f.pixels as f64, 2),
    );
    row.insert("safe_factor".into(), finite(f.safe_factor(), 4));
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
    row.insert("error".into(), Value::Null);
    row
}

/// The row of a target that could not be checked: no figures, the reason.
fn failed_row(name: &str, why: &str) -> Map<String, Value> {
    let mut row = Map::new();
    row.insert("scene".into(), Value::String(name.to_string()));
    for key in [
        "max_slope",
        "rays_over_1_pct",
        "safe_factor",
        "overshoot_pixels",
        "nan_pixels",
        "step_limit_pixels",
        "worst",
    ] {
        row.insert(key.into(), Value::Null);
    }
    row.insert("error".into(), Value::String(why.replace('\n', " ")));
    row
}
