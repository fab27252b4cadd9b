//! `marchlab inspect`: one pixel's rays replayed on the GL driver by the scene's own program
//! ([`marchlab_render::inspect`], shared with the window). Writes `steps.csv` (the primary ray),
//! `steps.json` (every ray: primary, shadow rays, AO samples, normal taps, reflection and
//! refraction segments) and the slice through the ray (`inspect_slice.rs`: `slice.png`,
//! `slice.svg`).

use std::process::ExitCode;

use anyhow::{Context, Result};
use marchlab_render::inspect::slice::{slice, SlicePlane};
use marchlab_render::inspect::{self, Inspection, Ray, Step};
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
    /// None (null) when the ray has no end point (the far plane's sentinel, NaN).
    end_t: Option<f64>,
    hit: Option<&'a Ray>,
    rays: &'a [Ray],
    rays_traced: u32,
    slice: Option<&'a SlicePlane>,
}

pub fn run(project: &marchlab_scene::scene::Project, args: &InspectArgs) -> Result<ExitCode> {
    let (w, h) = args.size;
    let (x, y) = args.pixel;
    if x >= w || y >= h {
        return Err(inspect::InspectError::PixelOutside { x, y, w, h }.into());
    }
    let config = super::scene_config(project, &args.scene)?;
    let mut config = inspect::inspect_config(&config)?;
    let (_ctx, mut engine) = super::headless_engine(project, &mut config, &args.scene.set)?;
    let found = inspect::record_sample(&mut engine, &config, args.pixel, args.size, args.sample)?;
    let up = config.render_camera().world_from_view().col(1);
    let asked = marchlab_render::inspect::slice::Plane::from(args.plane);
    let plane = SlicePlane::through(&found, asked, up, SLICE);
    if plane.as_ref().is_some_and(|p| p.fell_back(asked)) {
        eprintln!("note: --plane normal: the ray hit nothing, so the slice is through the camera's up instead");
    }
    let mut files = vec![
        (args.out.join("steps.csv"), steps_csv(&found).into_bytes()),
        (
            args.out.join("steps.json"),
            steps_json(&found, plane.as_ref(), args.sample)?.into_bytes(),
        ),
    ];
    if let Some(plane) = &plane {
        let image = slice(&mut engine, &config, plane, SLICE)?;
        let mut png = Vec::new();
        marchlab_capture::capture::encode_png(&mut png, SLICE, &image.rgba, &[])
            .context("encoding slice.png")?;
        files.push((args.out.join("slice.png"), png));
        files.push((
            args.out.join("slice.svg"),
            super::inspect_slice::svg(&found, plane, SLICE).into_bytes(),
        ));
    }
    // All of them or none: a failed write leaves the folder as it was.
    let replaced = marchlab_output::write_set(&files)?;
    let primary = found.primary();
    let names: Vec<String> = files.iter().map(|(p, _)| p.display().to_string()).collect();
    eprintln!(
        "wrote {} ({} steps, {}; {} rays)",
        names.join(", "),
        primary.map_or(0, |r| r.steps.len()),
        primary.map_or("no primary ray".to_string(), |r| r.end_words()),
        found.rays_traced
    );
    if !replaced.0.is_empty() {
        let names: Vec<String> = replaced.0.iter().map(|p| p.display().to_string()).collect();
        eprintln!("replaced existing {}", names.join(", "));
    }
    Ok(ExitCode::SUCCESS)
}

/// `steps.csv`: the primary ray's steps.
fn steps_csv(found: &Inspection) -> String {
    let primary = found.primary();
    let steps = primary.map_or(&[][..], |r| &r.steps);
    // resumed: 0 when the march started at the camera; else depth_reuse started it where the
    // first sample proved it may (the first row's t), resuming that many of its steps (at
    // least one: a proof takes a step).
    let resumed = primary.and_then(|r| r.resumed_steps).unwrap_or(0);
    let mut csv = String::from("k,t,d,step,omega,evals,resumed\n");
    for s in steps {
        csv.push_str(&format!(
            "{},{},{},{},{},{},{resumed}\n",
            s.k, s.t, s.d, s.step, s.omega, s.evals
        ));
    }
    csv
}

/// `steps.json`: the primary ray's steps at the top, then every ray.
fn steps_json(found: &Inspection, plane: Option<&SlicePlane>, sample: u32) -> Result<String> {
    let primary = found.primary();
    let report = Report {
        pixel: found.pixel,
        size: found.size,
        camera: found.camera,
        direction_note: if sample == 0 {
            "the pixel's centre, no jitter; a cone pre-pass start is not applied"
        } else {
            "refinement sample --sample of the pixel (its jitter); a depth_reuse start is applied, a cone pre-pass start is not"
        },
        steps: primary.map_or(&[][..], |r| &r.steps),
        stop: primary.map_or("no step: the ray left the scene's bound at once", |r| {
            r.stop.words()
        }),
        end_t: primary.and_then(|r| r.end()),
        hit: found.hit(),
        rays: &found.rays,
        rays_traced: found.rays_traced,
        slice: plane,
    };
    Ok(serde_json::to_string_pretty(&report)?)
}
