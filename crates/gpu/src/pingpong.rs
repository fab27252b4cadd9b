//! A pair of RGBA32F textures with framebuffers: one is drawn while the other is read
//! (Shadertoy buffers, the cone pre-pass).

use glow::HasContext;

use super::renderer::DrawTarget;

/// What a [`PingPong`]'s texels hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Texels {
    /// 32-bit floats (Shadertoy's buffers), repeating unless a sampler says otherwise.
    Rgba32F,
    /// 32-bit floats, clamped at the edges (ISF's `FLOAT` targets).
    Rgba32FClamped,
    /// 8 bits a channel, clamped at the edges (ISF's targets).
    Rgba8,
    /// 8 bits a channel, clamped, sampled nearest (GLSL Sandbox's backbuffer).
    Rgba8Nearest,
}

/// Two textures and framebuffers; `front` holds the latest finished frame.
pub struct PingPong {
    textures: [glow::Texture; 2],
    fbos: [glow::Framebuffer; 2],
    front: usize,
    width: u32,
    height: u32,
}

/// The back half of a [`PingPong`], drawn into.
pub struct Back<'a>(&'a PingPong);

impl DrawTarget for Back<'_> {
    fn bind_target(&self, gl: &glow::Context) {
        // SAFETY: our framebuffer on the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(self.0.fbos[1 - self.0.front]));
            gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
            gl.viewport(0, 0, self.0.width as i32, self.0.height as i32);
        }
    }
    fn has_stats(&self) -> bool {
        false
    }
    fn width(&self) -> u32 {
        self.0.width
    }
}

impl PingPong {
    /// Two cleared RGBA32F textures of `width` x `height`.
    pub fn new(gl: &glow::Context, width: u32, height: u32) -> Result<Self, super::GlError> {
        Self::with_texels(gl, width, height, Texels::Rgba32F)
    }

    /// Two cleared textures of `texels`; [`Texels::Rgba8`] ones are also clamped at the edges
    /// and linear both ways (ISF's targets).
    pub fn with_texels(
        gl: &glow::Context,
        width: u32,
        height: u32,
        texels: Texels,
    ) -> Result<Self, super::GlError> {
        let (internal, ty, name) = match texels {
            Texels::Rgba32F | Texels::Rgba32FClamped => (glow::RGBA32F, glow::FLOAT, "RGBA32F"),
            Texels::Rgba8 | Texels::Rgba8Nearest => (glow::RGBA8, glow::UNSIGNED_BYTE, "RGBA8"),
        };
        // SAFETY: new objects on the current context; storage sized by GL.
        unsafe {
            let mut textures = Vec::new();
            let mut fbos = Vec::new();
            for _ in 0..2 {
                let t = gl
                    .create_texture()
                    .map_err(|e| super::GlError::new("a ping-pong texture", e))?;
                gl.bind_texture(glow::TEXTURE_2D, Some(t));
                gl.tex_image_2d(
                    glow::TEXTURE_2D,
                    0,
                    internal as i32,
                    width as i32,
                    height as i32,
                    0,
                    glow::RGBA,
                    ty,
                    glow::PixelUnpackData::Slice(None),
                );
                // Complete without mipmaps even where no sampler object overrides.
                let filter = if texels == Texels::Rgba8Nearest {
                    glow::NEAREST
                } else {
                    glow::LINEAR
                };
                gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MIN_FILTER, filter as i32);
                if texels != Texels::Rgba32F {
                    for p in [glow::TEXTURE_WRAP_S, glow::TEXTURE_WRAP_T] {
                        gl.tex_parameter_i32(glow::TEXTURE_2D, p, glow::CLAMP_TO_EDGE as i32);
                    }
                    gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAG_FILTER, filter as i32);
                }
                let f = gl
                    .create_framebuffer()
                    .map_err(|e| super::GlError::new("a ping-pong framebuffer", e))?;
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(f));
                gl.framebuffer_texture_2d(
                    glow::FRAMEBUFFER,
                    glow::COLOR_ATTACHMENT0,
                    glow::TEXTURE_2D,
                    Some(t),
                    0,
                );
                if gl.check_framebuffer_status(glow::FRAMEBUFFER) != glow::FRAMEBUFFER_COMPLETE {
                    return Err(super::GlError::new(
                        format!("a {width}x{height} {name} buffer"),
                        "the framebuffer is incomplete",
                    ));
                }
                gl.clear_buffer_f32_slice(glow::COLOR, 0, &[0.0; 4]);
                textures.push(t);
                fbos.push(f);
            }
            gl.bind_texture(glow::TEXTURE_2D, None);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            Ok(Self {
                textures: [textures[0], textures[1]],
                fbos: [fbos[0], fbos[1]],
                front: 0,
                width,
                height,
            })
        }
    }

    /// The half that holds the latest finished frame.
    pub fn front_texture(&self) -> glow::Texture {
        self.textures[self.front]
    }

    /// The half to draw into.
    pub fn back(&self) -> Back<'_> {
        Back(self)
    }

    /// The back half is finished: it becomes the front.
    pub fn swap(&mut self) {
        self.front = 1 - self.front;
    }

    /// Size in pixels.
    pub fn size(&self) -> [u32; 2] {
        [self.width, self.height]
    }

    /// Free both halves.
    pub fn delete(&self, gl: &glow::Context) {
        // SAFETY: ours, no longer bound.
        unsafe {
            for i in 0..2 {
                gl.delete_framebuffer(self.fbos[i]);
                gl.delete_texture(self.textures[i]);
            }
        }
    }

    /// Read the latest finished frame as floats, top row first (tests, screenshots).
    pub fn read(&self, gl: &glow::Context) -> Vec<f32> {
        super::target::read_rgba_f32(
            gl,
            self.fbos[self.front],
            glow::COLOR_ATTACHMENT0,
            self.width,
            self.height,
        )
    }
}
