//! The fly camera: position in f64, yaw/pitch in degrees, vertical fov.
//!
//! Frames: `world_from_view` maps view space (x right, y up, -z forward) to world space.

use glam::{DMat3, DVec3};

use crate::preset::CameraSpec;

/// Camera state the host owns and sends as uniforms each frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// World position (f64 so far-away cameras keep precision on the host).
    pub position: DVec3,
    /// Degrees; 0 looks down -Z, positive turns right.
    pub yaw: f64,
    /// Degrees, clamped to ±89.
    pub pitch: f64,
    /// Vertical field of view in degrees.
    pub fov: f64,
}

impl From<&CameraSpec> for Camera {
    fn from(s: &CameraSpec) -> Self {
        Self {
            position: DVec3::from_array(s.position),
            yaw: s.yaw,
            pitch: s.pitch,
            fov: s.fov,
        }
    }
}

impl Camera {
    /// Back to a preset's spec form.
    pub fn spec(&self) -> CameraSpec {
        CameraSpec {
            position: self.position.to_array(),
            yaw: self.yaw,
            pitch: self.pitch,
            fov: self.fov,
            keys: Vec::new(),
            easing: crate::camera_path::Easing::None,
        }
    }

    /// Rotation from view space to world space (columns: right, up, back).
    pub fn world_from_view(&self) -> DMat3 {
        let (yaw, pitch) = (
            self.yaw.to_radians(),
            self.pitch.clamp(-89.0, 89.0).to_radians(),
        );
        let forward = DVec3::new(
            yaw.sin() * pitch.cos(),
            pitch.sin(),
            -yaw.cos() * pitch.cos(),
        );
        let right = forward.cross(DVec3::Y).normalize_or(DVec3::X);
        let up = right.cross(forward);
        DMat3::from_cols(right, up, -forward)
    }

    /// The primary ray through the centre of pixel (`x`, `y`) (from the top-left) of an image
    /// `size` pixels large, as main.glsl's `cameraRay` makes it; unit, world space.
    pub fn pixel_ray(&self, (x, y): (u32, u32), (w, h): (u32, u32)) -> DVec3 {
        let tan = (self.fov.to_radians() * 0.5).tan();
        let fc = (f64::from(x) + 0.5, f64::from(h - 1 - y) + 0.5);
        let uv = DVec3::new(
            (2.0 * fc.0 - f64::from(w)) / f64::from(h) * tan,
            (2.0 * fc.1 - f64::from(h)) / f64::from(h) * tan,
            -1.0,
        );
        (self.world_from_view() * uv).normalize()
    }

    /// Unit view direction in world space.
    pub fn forward(&self) -> DVec3 {
        -self.world_from_view().z_axis
    }

    /// Move by `local` (x right, y world up, z forward) scaled by `distance`.
    pub fn fly(&mut self, local: DVec3, distance: f64) {
        let m = self.world_from_view();
        let delta = m.x_axis * local.x + DVec3::Y * local.y + self.forward() * local.z;
        self.position += delta * distance;
    }

    /// Turn by mouse motion in degrees.
    pub fn look(&mut self, d_yaw: f64, d_pitch: f64) {
        self.yaw = (self.yaw + d_yaw).rem_euclid(360.0);
        self.pitch = (self.pitch + d_pitch).clamp(-89.0, 89.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_rays_go_through_pixel_centres() {
        let cam = Camera::from(&CameraSpec {
            yaw: 30.0,
            pitch: -10.0,
            ..CameraSpec::default()
        });
        // The middle pixel of an odd image looks straight ahead.
        assert!((cam.pixel_ray((2, 1), (5, 3)) - cam.forward()).length() < 1e-12);
        // The top-left pixel's centre, by hand, in view space.
        let tan = 30f64.to_radians().tan();
        let view = DVec3::new(-4.0 / 3.0 * tan, 2.0 / 3.0 * tan, -1.0).normalize();
        let want = cam.world_from_view() * view;
        assert!((cam.pixel_ray((0, 0), (5, 3)) - want).length() < 1e-12);
    }

    #[test]
    fn default_looks_down_negative_z_and_is_orthonormal() {
        let c = Camera {
            position: DVec3::ZERO,
            yaw: 0.0,
            pitch: 0.0,
            fov: 60.0,
        };
        assert!((c.forward() - DVec3::NEG_Z).length() < 1e-12);
        let c = Camera {
            yaw: 37.0,
            pitch: -20.0,
            ..c
        };
        let m = c.world_from_view();
        for (a, b) in [
            (m.x_axis, m.y_axis),
            (m.y_axis, m.z_axis),
            (m.x_axis, m.z_axis),
        ] {
            assert!(a.dot(b).abs() < 1e-12);
        }
        assert!((m.determinant() - 1.0).abs() < 1e-12);
    }
}
