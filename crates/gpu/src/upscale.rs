//! A scaled, opaque copy of a texture by a bilinear fragment pass: what a linear
//! `glBlitFramebuffer` gives (tested), but alpha is 1 whatever the source keeps there (the
//! temporal history keeps its sample count in alpha), and any texture can be the source.

use glow::HasContext;

use super::target::Target;
use super::GlError;

// Pixel centres map as glBlitFramebuffer maps them: destination centre x + 0.5 samples the
// source at (x + 0.5) * src / dst, with the texture's bilinear filter. Opaque (alpha 1):
// every frame is, and a source may keep other data in alpha (the temporal history).
const FRAGMENT: &str = "#version 330 core\nuniform sampler2D uSource;\nuniform vec2 uDest;\nout vec4 oColor;\nvoid main() { oColor = vec4(texture(uSource, gl_FragCoord.xy / uDest).rgb, 1.0); }\n";

/// The bilinear copy program and its vertex array.
pub struct Upscaler {
    program: glow::Program,
    vao: glow::VertexArray,
    dest: Option<glow::UniformLocation>,
    source: Option<glow::UniformLocation>,
}

impl Upscaler {
    /// Compile on the current context.
    pub fn new(gl: &glow::Context) -> Result<Self, GlError> {
        let program = super::program::fullscreen_program(gl, FRAGMENT, "the upscale pass")?;
        // SAFETY: our program; a vertex array on the current context.
        unsafe {
            let vao = gl.create_vertex_array().map_err(|e| {
                gl.delete_program(program);
                GlError::new("a vertex array", e)
            })?;
            Ok(Self {
                dest: gl.get_uniform_location(program, "uDest"),
                source: gl.get_uniform_location(program, "uSource"),
                program,
                vao,
            })
        }
    }

    /// Copy `src`'s colour over all of `dst`'s, bilinear (as a linear blit would), opaque.
    pub fn draw(&self, gl: &glow::Context, src: &Target, dst: &Target) {
        // SAFETY: state of the current context; `dst`'s framebuffer.
        unsafe {
            gl.disable(glow::BLEND);
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(dst.framebuffer()));
            gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
        }
        self.draw_onto(
            gl,
            src.color_texture(),
            Some(dst.framebuffer()),
            [dst.width, dst.height],
        );
        if dst.has_stats() {
            // SAFETY: as above.
            unsafe {
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(dst.framebuffer()));
                gl.draw_buffers(&[glow::COLOR_ATTACHMENT0, glow::COLOR_ATTACHMENT1]);
            }
        }
        // SAFETY: as above.
        unsafe { gl.bind_framebuffer(glow::FRAMEBUFFER, None) };
    }

    /// Draw texture `src` (bilinear, opaque) over all of framebuffer `fbo` (None: the
    /// window's) of `size`, with whatever blend state and draw buffers are set.
    pub fn draw_onto(
        &self,
        gl: &glow::Context,
        src: glow::Texture,
        fbo: Option<glow::Framebuffer>,
        size: [u32; 2],
    ) {
        // SAFETY: our program and VAO, `src`'s texture, on the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, fbo);
            gl.viewport(0, 0, size[0] as i32, size[1] as i32);
            gl.disable(glow::SCISSOR_TEST);
            gl.use_program(Some(self.program));
            gl.active_texture(glow::TEXTURE0);
            gl.bind_texture(glow::TEXTURE_2D, Some(src));
            gl.uniform_1_i32(self.source.as_ref(), 0);
            gl.uniform_2_f32(self.dest.as_ref(), size[0] as f32, size[1] as f32);
            gl.bind_vertex_array(Some(self.vao));
            gl.draw_arrays(glow::TRIANGLES, 0, 3);
            gl.bind_vertex_array(None);
            gl.bind_texture(glow::TEXTURE_2D, None);
            gl.use_program(None);
        }
    }

    /// Free the program and vertex array.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: ours, unbound.
        unsafe {
            gl.delete_program(self.program);
            gl.delete_vertex_array(self.vao);
        }
    }
}
