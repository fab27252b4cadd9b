//! Keys and the mouse as the session takes them: flying, Shadertoy's keyboard and
//! `iMouse`, and the window's shortcuts (Esc, Tab, F11, F12, R, P, T, B, I: inspect mode).

use winit::keyboard::KeyCode;

use super::keyboard;
use super::session::Session;

impl Session {
    /// A key went down or up (not one egui took). `echo`: the key's auto-repeat, or one
    /// winit reports for a key already held when a window gains focus (F11 itself makes the
    /// window manager move focus to the output window while F11 is still down: that press
    /// must not toggle it back).
    pub(super) fn key_event(&mut self, code: KeyCode, pressed: bool, echo: bool) {
        self.motion.input.controls.key(code, pressed);
        if let Some(js) = keyboard::js_key_code(code) {
            self.engine.key(js, pressed);
        }
        if pressed && !echo {
            self.shortcut(code);
        }
    }

    /// What a shortcut key does.
    fn shortcut(&mut self, code: KeyCode) {
        match code {
            KeyCode::Escape => {
                self.ui.menu_open = !self.ui.menu_open;
                self.ui.menu_presets = None;
            }
            KeyCode::Tab => self.ui.hidden = !self.ui.hidden,
            KeyCode::F12 => self.request_screenshot(None),
            KeyCode::F11 => self.ui.toggle_fullscreen = true,
            KeyCode::KeyR => self.reset_camera(),
            KeyCode::KeyP => self.clock.paused = !self.clock.paused,
            KeyCode::KeyB => self.tap(std::time::Instant::now()),
            KeyCode::KeyI => self.inspector.mode = !self.inspector.mode,
            KeyCode::KeyT => {
                self.clock.time = 0.0;
                self.clock.frame_origin = self.clock.frame;
            }
            _ => {}
        }
    }

    /// The cursor moved to window pixel (`x`, `y`) of a window `height` pixels high
    /// (`iMouse` counts from the bottom); mouse look turns the camera.
    pub(super) fn cursor_moved(&mut self, x: f64, y: f64, height: f32) {
        self.motion.input.cursor = [x as f32, height - y as f32];
        if self.motion.input.mouse[2] > 0.0 {
            self.motion.input.mouse[0] = self.motion.input.cursor[0];
            self.motion.input.mouse[1] = self.motion.input.cursor[1];
        }
        let mut cam = self.config.camera;
        if self.motion.input.controls.cursor(&mut cam, x, y) {
            self.config.camera = cam;
        }
    }

    /// The left button went down or up over the image: in inspect mode a press inspects
    /// the pixel under the cursor, else it is Shadertoy's `iMouse` click.
    pub(super) fn left_button(&mut self, down: bool) {
        if self.inspector.mode {
            if down {
                let h = self.inspector.window_size.1 as f32;
                let x = self.motion.input.cursor[0].max(0.0) as u32;
                let y = (h - self.motion.input.cursor[1]).max(0.0) as u32;
                if let Err(e) = self.inspect_pixel((x, y)) {
                    super::log::line(format_args!("error: inspect {x} {y}: {e}"));
                }
            }
            return;
        }
        self.motion.input.mouse =
            keyboard::mouse_button(self.motion.input.mouse, self.motion.input.cursor, down);
    }
}
