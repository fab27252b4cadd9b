//! The resolve's passes (one full-screen triangle of one of its programs) and their
//! uniforms and texture units, set by name.

use glow::HasContext;

use super::{Mode, Temporal};

/// The program of one pass, to set its inputs.
pub(super) struct Inputs<'a> {
    gl: &'a glow::Context,
    program: glow::Program,
}

impl Temporal {
    /// One full-screen pass of `mode`'s program into `fbo` (its first `attachments`
    /// colour attachments) over `size`; `set` binds the pass's inputs first.
    pub(super) fn pass(
        &self,
        gl: &glow::Context,
        fbo: glow::Framebuffer,
        attachments: usize,
        size: [u32; 2],
        mode: Mode,
        set: impl FnOnce(&Inputs),
    ) {
        self.pass_over(gl, (fbo, attachments), size, &[], mode, set);
    }

    /// [`Self::pass`] over `rects` of `size` only (pixels: x0, y0, x1, y1; empty: all).
    pub(super) fn pass_over(
        &self,
        gl: &glow::Context,
        (fbo, attachments): (glow::Framebuffer, usize),
        size: [u32; 2],
        rects: &[[u32; 4]],
        mode: Mode,
        set: impl FnOnce(&Inputs),
    ) {
        let program = self.programs[mode as usize];
        let all = [
            glow::COLOR_ATTACHMENT0,
            glow::COLOR_ATTACHMENT1,
            glow::COLOR_ATTACHMENT2,
        ];
        // SAFETY: our program, framebuffer and vertex array on the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
            gl.draw_buffers(&all[..attachments]);
            gl.viewport(0, 0, size[0] as i32, size[1] as i32);
            gl.disable(glow::BLEND);
            gl.disable(glow::SCISSOR_TEST);
            gl.disable(glow::DEPTH_TEST);
            gl.use_program(Some(program));
        }
        let inputs = Inputs { gl, program };
        set(&inputs);
        // SAFETY: as above.
        unsafe {
            gl.bind_vertex_array(Some(self.vao));
            let quads = marchlab_gpu::clip_rects(rects, size);
            let locations = [inputs.location("uQuads"), inputs.location("uQuadRects")];
            marchlab_gpu::draw_covering(gl, locations, &quads);
            gl.bind_vertex_array(None);
            gl.active_texture(glow::TEXTURE0);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
    }
}

impl Inputs<'_> {
    fn location(&self, name: &str) -> Option<glow::UniformLocation> {
        // SAFETY: our program on the current context.
        unsafe { self.gl.get_uniform_location(self.program, name) }
    }

    /// Sampler `name` reads `texture` on `unit`.
    pub(super) fn bind(&self, name: &str, unit: u32, texture: glow::Texture) {
        // SAFETY: the program and texture are ours, on the current context.
        unsafe {
            self.gl.active_texture(glow::TEXTURE0 + unit);
            self.gl.bind_texture(glow::TEXTURE_2D, Some(texture));
            if let Some(loc) = self.location(name) {
                self.gl.uniform_1_i32(Some(&loc), unit as i32);
            }
        }
    }

    /// A float, vec2 or vec3 uniform.
    pub(super) fn f(&self, name: &str, v: &[f32]) {
        let Some(loc) = self.location(name) else {
            return;
        };
        // SAFETY: the program is ours, on the current context.
        unsafe {
            match v.len() {
                1 => self.gl.uniform_1_f32(Some(&loc), v[0]),
                2 => self.gl.uniform_2_f32(Some(&loc), v[0], v[1]),
                _ => self.gl.uniform_3_f32(Some(&loc), v[0], v[1], v[2]),
            }
        }
    }

    /// A mat3 uniform, column-major.
    pub(super) fn m3(&self, name: &str, m: &[f32; 9]) {
        if let Some(loc) = self.location(name) {
            // SAFETY: the program is ours, on the current context.
            unsafe { self.gl.uniform_matrix_3_f32_slice(Some(&loc), false, m) };
        }
    }

    /// An int uniform.
    pub(super) fn i(&self, name: &str, v: i32) {
        if let Some(loc) = self.location(name) {
            // SAFETY: the program is ours, on the current context.
            unsafe { self.gl.uniform_1_i32(Some(&loc), v) };
        }
    }
}
