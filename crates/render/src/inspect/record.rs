//! Reading the inspector's record target back: the cell layout is inspect.glsl's (header
//! cells 0..3, then one cell per step; ray r is GL row r, read back top row first).

use serde::Serialize;

use super::{MaterialRow, Ray, Step};

/// A record draw read back: RGBA floats of both attachments, top row first.
pub struct Cells {
    /// fragColor.
    pub color: Vec<f32>,
    /// fragStats.
    pub stats: Vec<f32>,
}

/// What a recorded ray is (inspect.glsl `TRACE_*`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RayKind {
    /// The pixel's camera ray.
    Primary,
    /// A reflected ray, or the ray leaving a refractive object.
    Bounce,
    /// The Fresnel reflection off a refractive surface.
    Fresnel,
    /// The march inside a refractive object (inverted field).
    Inside,
    /// A shadow ray towards a light.
    Shadow,
    /// The ambient-occlusion samples along the normal.
    Ao,
    /// The normal's taps at a hit.
    Normal,
}

impl RayKind {
    fn from_code(c: f32) -> Self {
        match c as i32 {
            0 => Self::Primary,
            1 => Self::Bounce,
            2 => Self::Fresnel,
            3 => Self::Inside,
            4 => Self::Shadow,
            5 => Self::Ao,
            _ => Self::Normal,
        }
    }

    /// Its name in tables and files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Primary => "primary",
            Self::Bounce => "bounce",
            Self::Fresnel => "fresnel",
            Self::Inside => "inside",
            Self::Shadow => "shadow",
            Self::Ao => "ao",
            Self::Normal => "normal",
        }
    }

    /// Whether the marcher traced it (a segment of the image's own ray).
    pub fn is_marched(self) -> bool {
        matches!(
            self,
            Self::Primary | Self::Bounce | Self::Fresnel | Self::Inside
        )
    }
}

/// Why a ray ended (inspect.glsl stop codes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stop {
    /// It hit a surface.
    Hit,
    /// It left through the far plane or the scene's bound.
    FarPlaneOrBound,
    /// It ran out of steps.
    StepLimit,
    /// Its distance fell below float resolution at t.
    Stall,
    /// It hit the analytic ground plane.
    AnalyticPlane,
    /// A shadow ray met an occluder.
    Occluded,
    /// A shadow ray reached the light (or the end of the shadow range).
    ReachedLight,
    /// No shadow ray was needed (the bound test or no caster).
    NotNeeded,
    /// The light is behind the surface.
    LightBehind,
    /// AO samples or normal taps, all taken.
    Done,
    /// No stop recorded.
    Unknown,
}

impl Stop {
    fn from_code(c: f32) -> Self {
        match c as i32 {
            1 => Self::Hit,
            2 => Self::FarPlaneOrBound,
            3 => Self::StepLimit,
            4 => Self::Stall,
            5 => Self::AnalyticPlane,
            6 => Self::Occluded,
            7 => Self::ReachedLight,
            8 => Self::NotNeeded,
            9 => Self::LightBehind,
            10 => Self::Done,
            _ => Self::Unknown,
        }
    }

    /// Whether the ray ended on a surface.
    pub fn is_hit(self) -> bool {
        matches!(self, Self::Hit | Self::Stall | Self::AnalyticPlane)
    }

    /// In words, as `steps.json` and the window say it.
    pub fn words(self) -> &'static str {
        match self {
            Self::Hit => "hit",
            Self::FarPlaneOrBound => "far plane or bound",
            Self::StepLimit => "step limit",
            Self::Stall => "stall (d below float resolution)",
            Self::AnalyticPlane => "analytic plane",
            Self::Occluded => "occluded",
            Self::ReachedLight => "reached the light",
            Self::NotNeeded => "no ray needed (outside the bound)",
            Self::LightBehind => "light behind the surface",
            Self::Done => "done",
            Self::Unknown => "not recorded",
        }
    }
}

/// Cell `c` of ray (GL row) `r`: (colour, stats).
fn cell(cells: &Cells, width: u32, rows: u32, r: u32, c: u32) -> ([f32; 4], [f32; 4]) {
    let i = (((rows - 1 - r) * width + c) * 4) as usize;
    let get = |v: &[f32]| [v[i], v[i + 1], v[i + 2], v[i + 3]];
    (get(&cells.color), get(&cells.stats))
}

/// Rays traced in all, as every header says.
pub fn rays_traced(cells: &Cells, width: u32) -> u32 {
    let (_, stats) = cell(cells, width, super::MAX_RAYS, 0, 1);
    stats[2].max(0.0) as u32
}

/// The header fields the sizing draw needs.
pub struct Header {
    /// Steps the ray took.
    pub steps: u32,
}

/// Ray `r`'s header from a `width` x `rows` draw.
pub fn header(cells: &Cells, width: u32, rows: u32, r: u32) -> Header {
    let (c0, _) = cell(cells, width, rows, r, 0);
    Header {
        steps: c0[3].max(0.0) as u32,
    }
}

/// Ray `r` whole from a draw wide enough for its steps.
pub fn ray(cells: &Cells, width: u32, rows: u32, r: u32) -> Ray {
    let (c0, s0) = cell(cells, width, rows, r, 0);
    let (c1, s1) = cell(cells, width, rows, r, 1);
    let (c2, s2) = cell(cells, width, rows, r, 2);
    let kind = RayKind::from_code(c0[0]);
    let f = |v: f32| f64::from(v);
    let recorded = (c0[3].max(0.0) as u32).min(width - super::HEADER);
    let mut evals_before = s1[1];
    let steps = (0..recorded)
        .map(|k| {
            let (c, s) = cell(cells, width, rows, r, super::HEADER + k);
            let evals = (c[1] - evals_before).max(0.0) as u32;
            evals_before = c[1];
            Step {
                k,
                t: f(s[0]),
                d: f(s[1]),
                step: f(s[3]),
                omega: f(s[2]),
                evals,
            }
        })
        .collect();
    Ray {
        kind,
        index: c0[1].max(0.0) as u32,
        origin: [f(s0[0]), f(s0[1]), f(s0[2])],
        direction: [f(c1[0]), f(c1[1]), f(c1[2])],
        start_t: f(s0[3]),
        end_t: f(c1[3]),
        stop: Stop::from_code(c0[2]),
        result: f(s1[0]),
        steps,
        // A refraction's exit reads the normal only: no material (inspect.glsl's flag).
        material: (kind == RayKind::Normal && s1[3] > 0.5).then(|| MaterialRow {
            color: [f(c2[0]), f(c2[1]), f(c2[2])],
            reflectivity: f(c2[3]),
            refractivity: f(s2[0]),
            ior: f(s2[1]),
            specular: f(s2[2]),
            shininess: f(s2[3]),
        }),
    }
}
