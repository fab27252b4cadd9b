//! The inspector's figure (the thesis's Obr. 4): the field on a plane through the primary
//! ray, drawn on the driver by the inspect program (main.glsl, `uInspectSlice = 1`) as a
//! signed colour map with its zero contour. The plane is spanned by the ray and either the
//! camera's up or the hit normal, each made orthogonal to the ray; [`SlicePlane`] maps world
//! points to slice pixels for any overlay (the SVG, the window's painter), and zooms and pans.

use glam::DVec3;
use serde::Serialize;

use super::{vec3, InspectError, Inspection};
use crate::engine::{Engine, FrameClock, RawUniform};
use marchlab_gpu::ColorFormat;
use marchlab_gpu::Target;
use marchlab_scene::scene::SceneConfig;

/// Which second axis spans the plane with the ray.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Plane {
    /// The camera's up.
    #[default]
    Up,
    /// The primary hit's normal (the camera's up when the ray missed or runs along it).
    Normal,
}

/// A plane through the ray and the part of it shown.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct SlicePlane {
    /// World point at (u, v) = (0, 0): the ray's origin.
    pub origin: [f64; 3],
    /// Unit world axis of u: the ray's direction.
    pub u_axis: [f64; 3],
    /// Unit world axis of v, orthogonal to u.
    pub v_axis: [f64; 3],
    /// Shown part (u0, v0, u1, v1) in world units.
    pub window: [f64; 4],
    /// Which axis v is.
    pub plane: Plane,
}

/// How much of the ray the slice spans: to the hit, or for a miss to the farthest point it
/// reached; one world unit when the ray went nowhere (a hit at t = 0, NaN steps).
fn window_length(ray: &super::Ray) -> f64 {
    let reached = ray
        .steps
        .iter()
        .map(|s| s.t)
        .chain(ray.end())
        .filter(|t| t.is_finite() && t.abs() < super::NO_END)
        .fold(0.0, f64::max);
    let length = match ray.end() {
        Some(t) if ray.stop.is_hit() => t,
        _ => reached,
    };
    if length > 1e-3 {
        length
    } else {
        1.0
    }
}

impl SlicePlane {
    /// The plane through `inspection`'s primary ray, showing from 0.1 L before its origin to
    /// 1.1 L, L its length to the hit (a miss: to the farthest point it reached), at the aspect
    /// `size`. `camera_up` is the camera's world up.
    pub fn through(
        inspection: &Inspection,
        plane: Plane,
        camera_up: DVec3,
        size: (u32, u32),
    ) -> Option<Self> {
        let ray = inspection.primary()?;
        let u = vec3(ray.direction).normalize_or_zero();
        let along = |v: DVec3| {
            let w = v - v.dot(u) * u;
            (w.length() > 1e-6).then(|| w.normalize())
        };
        let normal = inspection.hit().and_then(|h| along(vec3(h.direction)));
        let (v, plane) = match (plane, normal) {
            (Plane::Normal, Some(n)) => (n, Plane::Normal),
            _ => (along(camera_up).unwrap_or(DVec3::Z), Plane::Up),
        };
        let length = window_length(ray);
        let half = 0.6 * length * f64::from(size.1) / f64::from(size.0);
        Some(Self {
            origin: ray.origin,
            u_axis: u.to_array(),
            v_axis: v.to_array(),
            window: [-0.1 * length, -half, 1.1 * length, half],
            plane,
        })
    }

    /// Whether the slice fell back to the camera's up (asked for the normal, no hit).
    pub fn fell_back(&self, asked: Plane) -> bool {
        asked == Plane::Normal && self.plane == Plane::Up
    }

    /// World point `p` in this plane's (u, v) (projected onto it).
    pub fn uv(&self, p: DVec3) -> (f64, f64) {
        let q = p - vec3(self.origin);
        (q.dot(vec3(self.u_axis)), q.dot(vec3(self.v_axis)))
    }

    /// (u, v) as a pixel of a `size` slice image (x right, y down).
    pub fn pixel(&self, (u, v): (f64, f64), size: (f64, f64)) -> (f64, f64) {
        let [u0, v0, u1, v1] = self.window;
        ((u - u0) / (u1 - u0) * size.0, (v1 - v) / (v1 - v0) * size.1)
    }

    /// World units per slice pixel of a `width` image.
    pub fn scale(&self, width: f64) -> f64 {
        (self.window[2] - self.window[0]) / width
    }

    /// Zoom by `factor` (> 1 closer) about the fraction (fx, fy) of the image (y down).
    pub fn zoom(&mut self, factor: f64, (fx, fy): (f64, f64)) {
        let [u0, v0, u1, v1] = self.window;
        let (cu, cv) = (u0 + fx * (u1 - u0), v1 - fy * (v1 - v0));
        let f = 1.0 / factor.clamp(1e-3, 1e3);
        self.window = [
            cu + (u0 - cu) * f,
            cv + (v0 - cv) * f,
            cu + (u1 - cu) * f,
            cv + (v1 - cv) * f,
        ];
    }

    /// Move the view by a fraction (dx, dy) of its size (image directions, y down).
    pub fn pan(&mut self, (dx, dy): (f64, f64)) {
        let (du, dv) = (
            -dx * (self.window[2] - self.window[0]),
            dy * (self.window[3] - self.window[1]),
        );
        self.window = [
            self.window[0] + du,
            self.window[1] + dv,
            self.window[2] + du,
            self.window[3] + dv,
        ];
    }
}

/// A rendered slice: RGBA8, top row first, and the signed field per pixel.
pub struct SliceImage {
    /// Width, height.
    pub size: (u32, u32),
    /// Colour.
    pub rgba: Vec<u8>,
    /// The field at each pixel, top row first.
    pub field: Vec<f32>,
}

/// Draw `plane` at `size` with the loaded inspect program.
pub fn slice(
    engine: &mut Engine,
    config: &SceneConfig,
    plane: &SlicePlane,
    size: (u32, u32),
) -> Result<SliceImage, InspectError> {
    let f3 = |v: [f64; 3]| [v[0] as f32, v[1] as f32, v[2] as f32];
    let w = plane.window;
    let raw = [
        ("uInspectSlice", RawUniform::Int(1)),
        ("uSliceOrigin", RawUniform::Vec3(f3(plane.origin))),
        ("uSliceU", RawUniform::Vec3(f3(plane.u_axis))),
        ("uSliceV", RawUniform::Vec3(f3(plane.v_axis))),
        (
            "uSliceWindow",
            RawUniform::Vec4([w[0] as f32, w[1] as f32, w[2] as f32, w[3] as f32]),
        ),
    ];
    let target = Target::with(&engine.gl, size.0, size.1, ColorFormat::Rgba32F, true)?;
    engine.draw_uniforms(
        &target,
        config,
        FrameClock::default(),
        [size.0, size.1],
        &raw,
    );
    let color = target.read_color_f32(&engine.gl);
    let stats = target.read(&engine.gl).stats;
    target.delete(&engine.gl);
    Ok(SliceImage {
        size,
        rgba: color
            .iter()
            .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
            .collect(),
        field: stats.chunks_exact(4).map(|s| s[0]).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plane() -> SlicePlane {
        SlicePlane {
            origin: [0.0, 1.0, 5.0],
            u_axis: [0.0, 0.0, -1.0],
            v_axis: [0.0, 1.0, 0.0],
            window: [-1.0, -2.5, 11.0, 2.5],
            plane: Plane::Up,
        }
    }

    #[test]
    fn world_points_map_to_slice_pixels_and_zoom_and_pan_move_the_window() {
        let p = plane();
        let size = (640.0, 400.0);
        // The origin is 1/12 across and half way down; a point 1 above it is 80 px up.
        let o = p.pixel(p.uv(DVec3::new(0.0, 1.0, 5.0)), size);
        assert!(
            (o.0 - 640.0 / 12.0).abs() < 1e-9 && (o.1 - 200.0).abs() < 1e-9,
            "{o:?}"
        );
        let (_, y) = p.pixel(p.uv(DVec3::new(0.0, 2.0, 5.0)), size);
        assert!((y - 120.0).abs() < 1e-9);
        // Points off the plane project onto it.
        assert_eq!(p.uv(DVec3::new(3.0, 1.0, 4.0)), (1.0, 0.0));
        let mut z = p;
        z.zoom(2.0, (0.5, 0.5));
        let close = |a: [f64; 4], b: [f64; 4]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9);
        assert!(close(z.window, [2.0, -1.25, 8.0, 1.25]), "{:?}", z.window);
        // Zooming about a point keeps it where it was on screen.
        let mut a = p;
        let at = (0.25, 0.75);
        let before = (-1.0 + 0.25 * 12.0, 2.5 - 0.75 * 5.0);
        a.zoom(3.0, at);
        let after = a.pixel(before, size);
        assert!((after.0 - 160.0).abs() < 1e-9 && (after.1 - 300.0).abs() < 1e-9);
        let mut m = p;
        m.pan((0.5, 0.0));
        assert!(
            close(m.window, [-7.0, -2.5, 5.0, 2.5]),
            "dragging right shows what lies left"
        );
        m.pan((0.0, 0.2));
        assert!(
            close(m.window, [-7.0, -1.5, 5.0, 3.5]),
            "dragging down shows what lies above"
        );
        assert!((p.scale(640.0) - 12.0 / 640.0).abs() < 1e-12);
    }

    fn ray(steps: &[(f64, f64)], end_t: f64, stop: super::super::Stop) -> super::super::Ray {
        super::super::Ray {
            kind: super::super::RayKind::Primary,
            index: 0,
            origin: [0.0; 3],
            direction: [0.0, 0.0, -1.0],
            start_t: 0.0,
            resumed_steps: None,
            end_t,
            stop,
            result: 0.0,
            steps: steps
                .iter()
                .enumerate()
                .map(|(k, (t, d))| super::super::Step {
                    k: k as u32,
                    t: *t,
                    d: *d,
                    step: *d,
                    omega: 1.0,
                    evals: 1,
                })
                .collect(),
            material: None,
        }
    }

    #[test]
    fn the_window_spans_the_ray_whatever_it_did() {
        use marchlab_scene::codes::Stop;
        for (what, r, want) in [
            (
                "hit",
                ray(&[(0.0, 2.0), (2.0, 0.5), (2.5, 0.0005)], 2.5, Stop::Hit),
                2.5,
            ),
            // A sky ray: its closest approach is near the camera, its last step far away.
            (
                "sky",
                ray(
                    &[(0.0, 0.0006), (0.0006, 1.0), (117.0, 40.0)],
                    1e30,
                    Stop::FarPlaneOrBound,
                ),
                117.0,
            ),
            ("hit at 0", ray(&[(0.0, -0.1)], 0.0, Stop::Hit), 1.0),
            (
                "NaN",
                ray(&[(f64::NAN, f64::NAN)], f64::NAN, Stop::Hit),
                1.0,
            ),
        ] {
            let got = window_length(&r);
            assert!((got - want).abs() < 1e-12, "{what}: {got}, want {want}");
        }
    }
}
