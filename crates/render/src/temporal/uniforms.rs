//! The resolve program's passes (one full-screen triangle in a mode) and its uniforms and
//! texture units, set by name.

use glow::HasContext;

use super::Temporal;

impl Temporal {
    /// One full-screen pass in `mode` into `fbo` (its first `attachments` colour
    /// attachments) over `size`; `set` binds the pass's inputs first.
    pub(super) fn pass(
        &self,
        gl: &glow::Context,
        fbo: glow::Framebuffer,
        attachments: usize,
        size: [u32; 2],
        mode: i32,
        set: impl FnOnce(&Self),
    ) {
        // SAFETY: our program, framebuffer and vertex array on the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
            gl.draw_buffers(&[glow::COLOR_ATTACHMENT0, glow::COLOR_ATTACHMENT1][..attachments]);
            gl.viewport(0, 0, size[0] as i32, size[1] as i32);
            gl.disable(glow::BLEND);
            gl.disable(glow::SCISSOR_TEST);
            gl.disable(glow::DEPTH_TEST);
            gl.use_program(Some(self.program));
        }
        set(self);
        self.i(gl, "uMode", mode);
        // SAFETY: as above.
        unsafe {
            gl.bind_vertex_array(Some(self.vao));
            gl.draw_arrays(glow::TRIANGLES, 0, 3);
            gl.bind_vertex_array(None);
            gl.active_texture(glow::TEXTURE0);
        }
    }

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
