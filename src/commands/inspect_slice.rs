//! The inspector's figure (the thesis's Obr. 4): the field on the plane through the ray
//! (main.glsl `INSPECT_SLICE`, on the driver) as `slice.png`, and `slice.svg` with the ray,
//! each step's unbounding circle (hover: its row) and where it ended over that image.

use std::path::Path;

use anyhow::{Context, Result};
use marchlab::engine::{Engine, FrameClock};
use marchlab::gpu::target::ColorFormat;
use marchlab::gpu::Target;
use marchlab::scene::{Project, SceneConfig};
use serde::Serialize;

use crate::cli::InspectArgs;

/// One step of the ray.
#[derive(Clone, Debug, Serialize)]
pub struct StepRow {
    /// Step index.
    pub k: u32,
    /// Distance along the ray where the field was read.
    pub t: f64,
    /// The field there.
    pub d: f64,
    /// The step taken: the next t minus this one (negative for a relaxed back-step).
    pub step: f64,
    /// Omega after the step (1 without relaxation).
    pub omega: f64,
    /// Field evaluations this step made.
    pub evals: u32,
}

/// Slice image size (the ray runs along its width, from 0.1 L before the camera to 1.1 L).
pub const SLICE: (u32, u32) = (640, 400);

/// Render the slice through `args.pixel`'s ray of `length` into `args.out`/slice.png.
pub fn slice(
    engine: &mut Engine,
    project: &Project,
    config: &mut SceneConfig,
    args: &InspectArgs,
    length: f64,
) -> Result<()> {
    config.defines.retain(|(n, _)| n != "INSPECT_PASS");
    config.defines.push(("INSPECT_SLICE".into(), "1".into()));
    engine.load(project, config)?;
    let (w, h) = args.size;
    let (sw, sh) = SLICE;
    let target = Target::with(&engine.gl, sw, sh, ColorFormat::Rgba32F, true)?;
    let ints = [
        ("uInspectX", args.pixel.0 as i32),
        ("uInspectY", (h - 1 - args.pixel.1) as i32),
        ("uSliceMilli", (length * 1000.0).round().max(1.0) as i32),
        ("uSliceW", sw as i32),
        ("uSliceH", sh as i32),
    ];
    engine.draw_raw(&target, config, FrameClock::default(), [w, h], &ints);
    let color = target.read_color_f32(&engine.gl);
    target.delete(&engine.gl);
    let rgba: Vec<u8> = color
        .iter()
        .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
        .collect();
    marchlab::capture::write_png(&args.out.join("slice.png"), sw, sh, &rgba, &[])?;
    Ok(())
}

/// slice.svg over slice.png: the ray (dashed), each step's circle of radius |d| (a `<g>`
/// per step whose title is its row), and the end (red).
pub fn write_svg(dir: &Path, steps: &[StepRow], end_t: f64, stop: &str, length: f64) -> Result<()> {
    let (sw, sh) = (f64::from(SLICE.0), f64::from(SLICE.1));
    let scale = sw / (1.2 * length);
    let x = |u: f64| (u / length + 0.1) / 1.2 * sw;
    let y0 = sh / 2.0;
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{sw}\" height=\"{sh}\" viewBox=\"0 0 {sw} {sh}\">\n<image href=\"slice.png\" width=\"{sw}\" height=\"{sh}\"/>\n<line x1=\"{:.2}\" y1=\"{y0}\" x2=\"{:.2}\" y2=\"{y0}\" stroke=\"black\" stroke-dasharray=\"6 4\"/>\n",
        x(0.0),
        x(if end_t.is_finite() { end_t } else { length })
    );
    for s in steps {
        svg.push_str(&format!(
            "<g id=\"step-{k}\"><title>step {k}: t {t:.5}, d {d:.5}, step {st:.5}, omega {o:.3}</title><circle cx=\"{cx:.2}\" cy=\"{y0}\" r=\"{r:.2}\" fill=\"none\" stroke=\"#222\"/><circle cx=\"{cx:.2}\" cy=\"{y0}\" r=\"2\" fill=\"#222\"/></g>\n",
            k = s.k,
            t = s.t,
            d = s.d,
            st = s.step,
            o = s.omega,
            cx = x(s.t),
            r = s.d.abs() * scale
        ));
    }
    if end_t.is_finite() {
        svg.push_str(&format!(
            "<circle cx=\"{:.2}\" cy=\"{y0}\" r=\"4\" fill=\"red\"><title>{stop} at t = {end_t:.5}</title></circle>\n",
            x(end_t)
        ));
    }
    svg.push_str("</svg>\n");
    std::fs::write(dir.join("slice.svg"), svg)
        .with_context(|| format!("{}: cannot write slice.svg", dir.display()))
}
