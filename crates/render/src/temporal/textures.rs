//! Texture-backed framebuffers of the temporal resolve: the low-resolution analysis (the
//! colour box, motion and depth of each scene pixel) and the full-resolution history
//! (half-float colour with its sample count in alpha). The scene's and the output's
//! targets are textures already (`Target`).

use glow::HasContext;

use crate::gpu::GlError;

/// What a [`TexTarget`] holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Attachments {
    /// RGBA32F box minimum + motion x, RGBA32F box maximum + motion y, R32F depth.
    Analysis,
    /// RGBA16F colour with the sample count in alpha (attachment 1: what is shown, bound
    /// per frame by [`TexTarget::attach_shown`]).
    History,
}

impl Attachments {
    /// (internal format, upload type) per attachment.
    fn formats(self) -> &'static [(u32, u32)] {
        match self {
            Attachments::Analysis => &[
                (glow::RGBA32F, glow::FLOAT),
                (glow::RGBA32F, glow::FLOAT),
                (glow::R32F, glow::FLOAT),
            ],
            Attachments::History => &[(glow::RGBA16F, glow::HALF_FLOAT)],
        }
    }
}

/// A framebuffer of textures.
pub struct TexTarget {
    /// Its framebuffer.
    pub fbo: glow::Framebuffer,
    /// Its textures, attachment 0 first.
    pub textures: Vec<glow::Texture>,
    /// Width, height.
    pub size: [u32; 2],
    /// Made this frame (its content is not a history yet).
    pub fresh: bool,
}

/// (GL calls on the current context.)
fn texture(
    gl: &glow::Context,
    size: [u32; 2],
    internal: u32,
    ty: u32,
) -> Result<glow::Texture, GlError> {
    // SAFETY: the texture is ours, on the current context.
    unsafe {
        let t = gl
            .create_texture()
            .map_err(|e| GlError::new("a temporal texture", e))?;
        gl.bind_texture(glow::TEXTURE_2D, Some(t));
        gl.tex_image_2d(
            glow::TEXTURE_2D,
            0,
            internal as i32,
            size[0] as i32,
            size[1] as i32,
            0,
            glow::RGBA,
            ty,
            glow::PixelUnpackData::Slice(None),
        );
        for (p, v) in [
            (glow::TEXTURE_MIN_FILTER, glow::LINEAR),
            (glow::TEXTURE_MAG_FILTER, glow::LINEAR),
            (glow::TEXTURE_WRAP_S, glow::CLAMP_TO_EDGE),
            (glow::TEXTURE_WRAP_T, glow::CLAMP_TO_EDGE),
        ] {
            gl.tex_parameter_i32(glow::TEXTURE_2D, p, v as i32);
        }
        Ok(t)
    }
}

impl TexTarget {
    /// Textures of `size` with `kind`'s attachments, cleared to zero (a depth of 0 is no
    /// surface; a sample count of 0 no history).
    pub fn new(gl: &glow::Context, size: [u32; 2], kind: Attachments) -> Result<Self, GlError> {
        let mut textures = Vec::new();
        for &(internal, ty) in kind.formats() {
            match texture(gl, size, internal, ty) {
                Ok(t) => textures.push(t),
                Err(e) => {
                    // SAFETY: ours, unbound.
                    textures
                        .into_iter()
                        .for_each(|t| unsafe { gl.delete_texture(t) });
                    return Err(e);
                }
            }
        }
        // SAFETY: new objects on the current context.
        unsafe {
            let fbo = gl
                .create_framebuffer()
                .map_err(|e| GlError::new("a temporal framebuffer", e))?;
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
            let mut buffers = Vec::new();
            for (i, t) in textures.iter().enumerate() {
                let attachment = glow::COLOR_ATTACHMENT0 + i as u32;
                gl.framebuffer_texture_2d(
                    glow::FRAMEBUFFER,
                    attachment,
                    glow::TEXTURE_2D,
                    Some(*t),
                    0,
                );
                buffers.push(attachment);
            }
            let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
            gl.draw_buffers(&buffers);
            for i in 0..buffers.len() {
                gl.clear_buffer_f32_slice(glow::COLOR, i as u32, &[0.0; 4]);
            }
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            let target = Self {
                fbo,
                textures,
                size,
                fresh: true,
            };
            if status != glow::FRAMEBUFFER_COMPLETE {
                target.delete(gl);
                return Err(GlError::new(
                    format!("a {}x{} temporal target", size[0], size[1]),
                    "the framebuffer is incomplete",
                ));
            }
            Ok(target)
        }
    }

    /// Attachment `i`'s texture.
    pub fn texture(&self, i: usize) -> glow::Texture {
        self.textures[i]
    }

    /// Attach `shown` (a texture of this size) as colour attachment 1: the resolve writes
    /// what the window shows there.
    pub fn attach_shown(&self, gl: &glow::Context, shown: glow::Texture) {
        // SAFETY: our framebuffer and a texture of the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(self.fbo));
            gl.framebuffer_texture_2d(
                glow::FRAMEBUFFER,
                glow::COLOR_ATTACHMENT1,
                glow::TEXTURE_2D,
                Some(shown),
                0,
            );
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
    }

    /// Free the objects.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: ours, unbound.
        unsafe {
            gl.delete_framebuffer(self.fbo);
            for t in self.textures {
                gl.delete_texture(t);
            }
        }
    }
}
