//! The resolve program's uniforms and texture units, set by name.

use glow::HasContext;

use super::Temporal;

impl Temporal {
    /// (GL calls on the current context.)
    pub(super) fn bind(&self, gl: &glow::Context, name: &str, unit: u32, texture: glow::Texture) {
        // SAFETY: the program or texture is ours, on the current context.
        unsafe {
            gl.active_texture(glow::TEXTURE0 + unit);
            gl.bind_texture(glow::TEXTURE_2D, Some(texture));
            if let Some(loc) = gl.get_uniform_location(self.program, name) {
                gl.uniform_1_i32(Some(&loc), unit as i32);
            }
        }
    }

    /// (GL calls on the current context.)
    pub(super) fn f(&self, gl: &glow::Context, name: &str, v: &[f32]) {
        // SAFETY: the program or texture is ours, on the current context.
        unsafe {
            if let Some(loc) = gl.get_uniform_location(self.program, name) {
                match v.len() {
                    1 => gl.uniform_1_f32(Some(&loc), v[0]),
                    2 => gl.uniform_2_f32(Some(&loc), v[0], v[1]),
                    _ => gl.uniform_3_f32(Some(&loc), v[0], v[1], v[2]),
                }
            }
        }
    }

    /// (GL calls on the current context.)
    pub(super) fn m3(&self, gl: &glow::Context, name: &str, m: &[f32; 9]) {
        // SAFETY: the program or texture is ours, on the current context.
        unsafe {
            if let Some(loc) = gl.get_uniform_location(self.program, name) {
                gl.uniform_matrix_3_f32_slice(Some(&loc), false, m);
            }
        }
    }

    /// (GL calls on the current context.)
    pub(super) fn i(&self, gl: &glow::Context, name: &str, v: i32) {
        // SAFETY: the program or texture is ours, on the current context.
        unsafe {
            if let Some(loc) = gl.get_uniform_location(self.program, name) {
                gl.uniform_1_i32(Some(&loc), v);
            }
        }
    }
}
