//! A scaled copy between [`Target`]s (or onto the window) by a bilinear fragment pass. `glBlitFramebuffer` with
//! scaling runs a slow generic path on llvmpipe (1024x700 from 128x88: 8–11 ms measured),
//! while this pass costs ~1 ms: a moving frame is upscaled every frame, so it matters.

use glow::HasContext;

use super::target::Target;
use super::GlError;

const VERTEX: &str = "#version 330 core\nvoid main() { vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";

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
        // SAFETY: objects created and used on the current context.
        unsafe {
            let program = gl
                .create_program()
                .map_err(|e| GlError::new("the upscale program", e))?;
            for (kind, src) in [
                (glow::VERTEX_SHADER, VERTEX),
                (glow::FRAGMENT_SHADER, FRAGMENT),
            ] {
                let s = gl
                    .create_shader(kind)
                    .map_err(|e| GlError::new("the upscale shader", e))?;
                gl.shader_source(s, src);
                gl.compile_shader(s);
                let ok = gl.get_shader_compile_status(s);
                let log = gl.get_shader_info_log(s);
                gl.attach_shader(program, s);
                gl.delete_shader(s);
                if !ok {
                    gl.delete_program(program);
                    return Err(GlError::new("the upscale shader", log));
                }
            }
            gl.link_program(program);
            if !gl.get_program_link_status(program) {
                let log = gl.get_program_info_log(program);
                gl.delete_program(program);
                return Err(GlError::new("the upscale program", log));
            }
            let vao = gl
                .create_vertex_array()
                .map_err(|e| GlError::new("a vertex array", e))?;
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
