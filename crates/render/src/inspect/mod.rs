//! The ray inspector, shared by `marchlab inspect` and the window: one pixel's rays replayed
//! on the GL driver by the scene's own program built with `INSPECT_PASS` (main.glsl; the
//! recorder is shaders/lib/inspect.glsl). Cell (column, row) of the record target keeps one
//! record of ray `row`: its header or one step, so the primary ray, each light's shadow ray,
//! the AO samples, the normal taps and every reflection / refraction segment come back with
//! the driver's own values. [`slice`] draws the field on a plane through the ray.

use glam::DVec3;
use serde::Serialize;

use crate::engine::{BuildError, Engine, FrameClock, RawUniform};
use marchlab_gpu::Target;
use marchlab_gpu::{ColorFormat, TargetError};
use marchlab_scene::scene::{SceneConfig, Source};

pub mod numerics;
mod record;
pub mod slice;

use marchlab_scene::codes::{RayKind, Stop, TRACE_HEADER};
/// The most rays recorded (rows of the record target).
pub const MAX_RAYS: u32 = 32;
/// The most steps recorded per ray.
pub const MAX_STEPS: u32 = 4096;

/// Why a pixel could not be inspected.
#[derive(Debug, thiserror::Error)]
pub enum InspectError {
    /// The pixel lies outside the image.
    #[error("--pixel {x},{y}: outside the {w}x{h} image; use 0..{} , 0..{}", w - 1, h - 1)]
    PixelOutside {
        /// Column.
        x: u32,
        /// Row.
        y: u32,
        /// Image width.
        w: u32,
        /// Image height.
        h: u32,
    },
    /// A Shadertoy project has no marchlab marcher.
    #[error("--project: a Shadertoy project's passes have no marchlab marcher to replay; inspect a preset or a marchlab shader")]
    Project,
    /// The program has no marchlab marcher (its own `main`, or a Shadertoy `mainImage`):
    /// the inspector and the numerics check would read targets it never wrote.
    #[error("{}: has no marchlab marcher ({why}); the inspector and the numerics check replay marchlab's marcher only: use a preset, or a scene that includes lib/prelude.glsl and defines sceneObjects", entry.display())]
    NoMarcher {
        /// The program's entry file.
        entry: std::path::PathBuf,
        /// What it has instead.
        why: &'static str,
    },
    /// The inspect program did not build.
    #[error(transparent)]
    Build(#[from] BuildError),
    /// The record target could not be made.
    #[error(transparent)]
    Target(#[from] TargetError),
}

/// One step of a ray.
#[derive(Clone, Debug, Serialize)]
pub struct Step {
    /// Step index.
    pub k: u32,
    /// Where the field was read: distance along the ray (AO: along the normal; normal taps:
    /// the tap's index).
    pub t: f64,
    /// The field there (signed: inside a refractive object the inverted field is marched).
    pub d: f64,
    /// The step taken: the next t minus this one (negative for a relaxed back-step).
    pub step: f64,
    /// Omega after the step (primary rays; 1 unrelaxed), the penumbra so far (shadow rays),
    /// the sample's occlusion term (AO) or the tap offset (normal).
    pub omega: f64,
    /// Field evaluations this step made.
    pub evals: u32,
}

/// A surface's material, as the shading read it.
#[derive(Clone, Debug, Serialize)]
pub struct MaterialRow {
    /// Base colour (textured).
    pub color: [f64; 3],
    /// Reflected share.
    pub reflectivity: f64,
    /// Refracted share.
    pub refractivity: f64,
    /// Index of refraction.
    pub ior: f64,
    /// Specular strength.
    pub specular: f64,
    /// Blinn-Phong exponent.
    pub shininess: f64,
}

/// One recorded ray.
#[derive(Clone, Debug, Serialize)]
pub struct Ray {
    /// What it is.
    pub kind: RayKind,
    /// Shadow rays: the light; normal taps and AO: their count.
    pub index: u32,
    /// Where it starts (normal taps, AO: the surface point).
    pub origin: [f64; 3],
    /// Its unit direction (normal taps: the normal they give).
    pub direction: [f64; 3],
    /// Where the march started along it.
    pub start_t: f64,
    /// A primary ray of a later refinement sample that started where `depth_reuse` proved
    /// it may: the steps of the first sample's march it resumes (None: it started afresh).
    pub resumed_steps: Option<u32>,
    /// Where it ended (JSON: null when it has no end point, see [`Ray::end`]).
    #[serde(serialize_with = "end_or_null")]
    pub end_t: f64,
    /// Why it ended.
    pub stop: Stop,
    /// Hit (1) or not (0) for marched rays, the light reaching the point for shadow rays,
    /// the AO factor for AO.
    pub result: f64,
    /// Its steps, in order.
    pub steps: Vec<Step>,
    /// Normal taps: the material of that surface point.
    pub material: Option<MaterialRow>,
}

fn end_or_null<S: serde::Serializer>(t: &f64, s: S) -> Result<S::Ok, S::Error> {
    if t.is_finite() && t.abs() < NO_END {
        s.serialize_some(t)
    } else {
        s.serialize_none()
    }
}

/// The marcher's "no end" (its `INF`, 1e30): an end t at or beyond this is not a distance.
pub const NO_END: f64 = 1e29;

impl Ray {
    /// Where it ended, when that is a distance (not NaN, not the far plane's sentinel).
    pub fn end(&self) -> Option<f64> {
        (self.end_t.is_finite() && self.end_t.abs() < NO_END).then_some(self.end_t)
    }

    /// Where a drawing of the ray ends: its end, or its last step when it recorded none.
    pub fn drawn_end(&self) -> f64 {
        match self.end() {
            Some(t) if t > 0.0 => t,
            _ => self
                .steps
                .iter()
                .rev()
                .map(|s| s.t)
                .find(|t| t.is_finite() && t.abs() < NO_END)
                .unwrap_or(0.0),
        }
    }

    /// How it ended, in words: "hit at t = 3.689000", "far plane or bound (no end point)".
    pub fn end_words(&self) -> String {
        match self.end() {
            Some(t) => format!("{} at t = {t:.6}", self.stop.words()),
            None => format!("{} (no end point)", self.stop.words()),
        }
    }
}

/// Everything recorded for one pixel.
#[derive(Clone, Debug, Serialize)]
pub struct Inspection {
    /// The pixel (from the top-left).
    pub pixel: (u32, u32),
    /// The image it belongs to.
    pub size: (u32, u32),
    /// Camera position (as sent to the GPU).
    pub camera: [f64; 3],
    /// Every ray render() traced for it, in order (at most [`MAX_RAYS`]).
    pub rays: Vec<Ray>,
    /// Rays traced in all (more than `rays.len()` when some were past [`MAX_RAYS`]).
    pub rays_traced: u32,
}

impl Inspection {
    /// The primary ray (the first recorded).
    pub fn primary(&self) -> Option<&Ray> {
        self.rays.first().filter(|r| r.kind == RayKind::Primary)
    }

    /// The primary hit's normal taps ray (surface point, normal, material).
    pub fn hit(&self) -> Option<&Ray> {
        let primary = self.primary()?;
        if primary.stop.is_hit() {
            self.rays.get(1).filter(|r| r.kind == RayKind::Normal)
        } else {
            None
        }
    }
}

/// The scene config `config` inspected: its own program plus the recorder, colour view.
pub fn inspect_config(config: &SceneConfig) -> Result<SceneConfig, InspectError> {
    pass_config(config, "INSPECT_PASS")
}

/// `config`'s colour program with `pass` defined (the inspector's and the numerics check's
/// passes); a Shadertoy project has no marchlab marcher to run them.
pub(crate) fn pass_config(config: &SceneConfig, pass: &str) -> Result<SceneConfig, InspectError> {
    if matches!(config.source, Source::Project { .. }) {
        return Err(InspectError::Project);
    }
    let mut c = config.clone();
    c.view = marchlab_scene::scene::View::Color;
    c.defines.retain(|(n, _)| n != pass);
    c.defines.push((pass.into(), "1".into()));
    Ok(c)
}

/// A frame's SDF evaluations and steps per pixel as a line, or why there are none to count:
/// a program without marchlab's marcher (a Shadertoy pass, a glslCanvas, Sandbox or ISF file,
/// a `main` of its own) writes no counters, and its zeros are not a figure.
pub fn counters_line(engine: &Engine, evals: f64, steps: f64) -> String {
    if require_marcher(engine).is_err() {
        return "no SDF counters: the program has no marchlab marcher".into();
    }
    format!("{evals:.1} SDF evaluations, {steps:.1} steps per pixel")
}

/// The loaded program runs marchlab's marcher (lib/main.glsl is its `main`), so a pass
/// define makes it write the records and figures the host reads back.
pub fn require_marcher(engine: &Engine) -> Result<(), InspectError> {
    let Some(loaded) = engine.loaded() else {
        return Ok(());
    };
    let assembled = &loaded.assembly.assembled;
    let has_main = assembled.deps.iter().any(|p| {
        p.file_name().is_some_and(|n| n == "main.glsl")
            && p.parent()
                .and_then(|d| d.file_name())
                .is_some_and(|d| d == "lib")
    });
    let why = if assembled.shadertoy {
        "a Shadertoy mainImage"
    } else if !has_main {
        "it defines its own main"
    } else {
        return Ok(());
    };
    Err(InspectError::NoMarcher {
        entry: loaded.assembly.entry.clone(),
        why,
    })
}

/// Replay pixel `pixel` of a `size` image with the loaded inspect program (built from
/// [`inspect_config`]): one draw sizes the record (headers only), a second records it.
pub fn record(
    engine: &mut Engine,
    config: &SceneConfig,
    pixel: (u32, u32),
    size: (u32, u32),
) -> Result<Inspection, InspectError> {
    record_sample(engine, config, pixel, size, 0)
}

/// [`record`] for refinement sample `sample` of the pixel (its jitter; 0: the centre). With
/// `depth_reuse`, a later sample's primary ray starts where the first sample proved it may.
pub fn record_sample(
    engine: &mut Engine,
    config: &SceneConfig,
    pixel: (u32, u32),
    size: (u32, u32),
    sample: u32,
) -> Result<Inspection, InspectError> {
    let ((x, y), (w, h)) = (pixel, size);
    let jitter = crate::refine::jitter(sample);
    if x >= w || y >= h {
        return Err(InspectError::PixelOutside { x, y, w, h });
    }
    require_marcher(engine)?;
    let heads = draw_cells(
        engine,
        config,
        (pixel, jitter),
        size,
        TRACE_HEADER,
        MAX_RAYS,
    )?;
    let traced = record::rays_traced(&heads, TRACE_HEADER);
    let rows = traced.clamp(1, MAX_RAYS);
    let longest = (0..rows)
        .map(|r| record::header(&heads, TRACE_HEADER, MAX_RAYS, r).steps)
        .max()
        .unwrap_or(0)
        .min(MAX_STEPS);
    let width = TRACE_HEADER + longest.max(1);
    let cells = draw_cells(engine, config, (pixel, jitter), size, width, rows)?;
    let rays = (0..traced.min(rows))
        .map(|r| record::ray(&cells, width, rows, r))
        .collect();
    Ok(Inspection {
        pixel,
        size,
        camera: config.render_camera().position.to_array(),
        rays,
        rays_traced: traced,
    })
}

/// Colour and stats of a `width` x `rows` record draw, top row first.
fn draw_cells(
    engine: &mut Engine,
    config: &SceneConfig,
    ((x, y), jitter): ((u32, u32), [f32; 2]),
    (w, h): (u32, u32),
    width: u32,
    rows: u32,
) -> Result<record::Cells, InspectError> {
    let target = Target::with(&engine.gl, width, rows, ColorFormat::Rgba32F, true)?;
    let raw = [
        ("uInspectSlice", RawUniform::Int(0)),
        ("uInspectX", RawUniform::Int(x as i32)),
        ("uInspectY", RawUniform::Int((h - 1 - y) as i32)),
    ];
    let clock = FrameClock {
        jitter,
        ..FrameClock::default()
    };
    engine.draw_uniforms(&target, config, clock, [w, h], &raw);
    let color = target.read_color_f32(&engine.gl);
    let stats = target.read(&engine.gl).stats;
    target.delete(&engine.gl);
    Ok(record::Cells { color, stats })
}

/// `v` as a world vector.
pub(crate) fn vec3(v: [f64; 3]) -> DVec3 {
    DVec3::from_array(v)
}
