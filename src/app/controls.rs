//! Fly-camera controls (thesis 4.6): WASD to fly, Q/E or Space/Ctrl for down/up, hold the
//! right mouse button to look, Shift for speed, R to reset to the preset's camera.

use std::collections::HashSet;

use glam::DVec3;
use winit::keyboard::KeyCode;

use marchlab_scene::camera::Camera;

/// Held keys and mouse-look state.
#[derive(Default)]
pub struct Controls {
    held: HashSet<KeyCode>,
    looking: bool,
    last_cursor: Option<(f64, f64)>,
}

/// Units per second at normal speed.
const SPEED: f64 = 2.5;
/// Degrees per pixel of mouse motion.
const LOOK: f64 = 0.2;

impl Controls {
    /// Key went down or up.
    pub fn key(&mut self, code: KeyCode, pressed: bool) {
        if pressed {
            self.held.insert(code);
        } else {
            self.held.remove(&code);
        }
    }

    /// A key is held (the camera may be flying): frames must keep coming.
    pub fn active(&self) -> bool {
        !self.held.is_empty()
    }

    /// Forget held keys (focus lost).
    pub fn release_all(&mut self) {
        self.held.clear();
        self.looking = false;
    }

    /// Right mouse button.
    pub fn look_button(&mut self, pressed: bool) {
        self.looking = pressed;
        self.last_cursor = None;
    }

    /// Cursor moved: turn the camera while looking. Returns whether it turned.
    pub fn cursor(&mut self, camera: &mut Camera, x: f64, y: f64) -> bool {
        let turned = match (self.looking, self.last_cursor) {
            (true, Some((lx, ly))) => {
                camera.look((x - lx) * LOOK, -(y - ly) * LOOK);
                true
            }
            _ => false,
        };
        self.last_cursor = Some((x, y));
        turned
    }

    /// Move by the held keys over `dt` seconds. Returns whether it moved.
    pub fn fly(&self, camera: &mut Camera, dt: f64) -> bool {
        let axis = |pos: KeyCode, neg: KeyCode| {
            f64::from(u8::from(self.held.contains(&pos)))
                - f64::from(u8::from(self.held.contains(&neg)))
        };
        let up = axis(KeyCode::KeyE, KeyCode::KeyQ) + axis(KeyCode::Space, KeyCode::ControlLeft);
        let local = DVec3::new(
            axis(KeyCode::KeyD, KeyCode::KeyA),
            up.clamp(-1.0, 1.0),
            axis(KeyCode::KeyW, KeyCode::KeyS),
        );
        if local == DVec3::ZERO {
            return false;
        }
        let fast =
            self.held.contains(&KeyCode::ShiftLeft) || self.held.contains(&KeyCode::ShiftRight);
        camera.fly(local.normalize(), dt * SPEED * if fast { 5.0 } else { 1.0 });
        true
    }
}
