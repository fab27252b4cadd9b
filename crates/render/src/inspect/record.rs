//! Reading the inspector's record target back: the cell layout is inspect.glsl's (header
//! cells 0..3, then one cell per step; ray r is GL row r, read back top row first).

use super::{MaterialRow, Ray, Step};
use marchlab_scene::codes::{RayKind, Stop};

/// A record draw read back: RGBA floats of both attachments, top row first.
pub struct Cells {
    /// fragColor.
    pub color: Vec<f32>,
    /// fragStats.
    pub stats: Vec<f32>,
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
    let recorded = (c0[3].max(0.0) as u32).min(width - marchlab_scene::codes::TRACE_HEADER);
    let mut evals_before = s1[1];
    let steps = (0..recorded)
        .map(|k| {
            let (c, s) = cell(
                cells,
                width,
                rows,
                r,
                marchlab_scene::codes::TRACE_HEADER + k,
            );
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
        resumed_steps: (kind == RayKind::Primary && s2[0] >= 0.0).then_some(s2[0] as u32),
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
