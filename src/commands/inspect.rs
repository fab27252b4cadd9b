//! `marchlab inspect`: one pixel's rays replayed on the GL driver by the scene's own program
//! ([`marchlab::inspect`], shared with the window). Writes `steps.csv` (the primary ray),
//! `steps.json` (every ray: primary, shadow rays, AO samples, normal taps, reflection and
//! refraction segments) and the slice through the ray (`inspect_slice.rs`: `slice.png`,
//! `slice.svg`).

use std::path::Path;
use std::process::ExitCode;

use anyhow::{Context, Result};
use marchlab::inspect::slice::{slice, SlicePlane};
use marchlab::inspect::{self, Inspection, Ray, Step};
use serde::Serialize;

use crate::cli::InspectArgs;

/// Slice image size (the ray runs along its width, from 0.1 L before the camera to 1.1 L).
pub const SLICE: (u32, u32) = (640, 400);

/// `steps.json`: the primary ray's steps at the top (as `steps.csv`), then every ray.
#[derive(Serialize)]
struct Report<'a> {
    pixel: (u32, u32),
    size: (u32, u32),
    camera: [f64; 3],
    direction_note: &'static str,
    steps: &'a [Step],
    stop: &'static str,
    end_t: f64,
    hit: Option<&'a Ray>,
    rays: &'a [Ray],
    rays_traced: u32,
    slice: Option<&'a SlicePlane>,
}

pub fn run(project: &marchlab::scene::Project, args: &InspectArgs) -> Result<ExitCode> {
    let (w, h) = args.size;
    let (x, y) = args.pixel;
    if x >= w || y >= h {
        return Err(inspect::InspectError::PixelOutside { x, y, w, h }.into());
    }
    let config = super::scene_config(project, &args.scene)?;
    let mut config = inspect::inspect_config(&config)?;
    let (_ctx, mut engine) = super::headless_engine(project, &mut config, &args.scene.set)?;
    let found = inspect::record(&mut engine, &config, args.pixel, args.size)?;
    let up = config.render_camera().world_from_view().col(1);
    let plane = SlicePlane::through(&found, args.plane.into(), up, SLICE);
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("{}: cannot create the folder", args.out.display()))?;
    write(&args.out, &found, plane.as_ref())?;
    if let Some(plane) = &plane {
        let image = slice(&mut engine, &config, plane, SLICE)?;
        marchlab::capture::write_png(
            &args.out.join("slice.png"),
            SLICE.0,
            SLICE.1,
            &image.rgba,
            &[],
        )?;
        super::inspect_slice::write_svg(&args.out, &found, plane, SLICE)?;
    }
    let primary = found.primary();
    eprintln!(
        "wrote {0}/steps.csv, {0}/steps.json, {0}/slice.png, {0}/slice.svg ({1} steps, {2} at t = {3}; {4} rays)",
        args.out.display(),
        primary.map_or(0, |r| r.steps.len()),
        primary.map_or("no primary ray", |r| r.stop.words()),
        primary.map_or(f64::NAN, |r| r.end_t),
        found.rays_traced
    );
    Ok(ExitCode::SUCCESS)
}

fn write(dir: &Path, found: &Inspection, plane: Option<&SlicePlane>) -> Result<()> {
    let primary = found.primary();
    let steps = primary.map_or(&[][..], |r| &r.steps);
    let mut csv = String::from("k,t,d,step,omega,evals\n");
    for s in steps {
        csv.push_str(&format!(
            "{},{},{},{},{},{}\n",
            s.k, s.t, s.d, s.step, s.omega, s.evals
        ));
    }
    std::fs::write(dir.join("steps.csv"), csv)
        .with_context(|| format!("{}: cannot write steps.csv", dir.display()))?;
    let report = Report {
        pixel: found.pixel,
        size: found.size,
        camera: found.camera,
        direction_note: "the pixel's centre, no jitter; a cone pre-pass start is not applied",
        steps,
        stop: primary.map_or("no step: the ray left the scene's bound at once", |r| {
            r.stop.words()
        }),
        end_t: primary.map_or(f64::NAN, |r| r.end_t),
        hit: found.hit(),
        rays: &found.rays,
        rays_traced: found.rays_traced,
        slice: plane,
    };
    let json = serde_json::to_string_pretty(&report)?;
    std::fs::write(dir.join("steps.json"), json)
        .with_context(|| format!("{}: cannot write steps.json", dir.display()))?;
    Ok(())
}
