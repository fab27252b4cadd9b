//! Texture-backed framebuffers of the temporal resolve: the low-resolution analysis (the
//! colour box, motion and depth of each scene pixel) and the full-resolution history
//! (half-float colour with its sample count in alpha, and the fill's marks). The scene's
//! and the output's targets are textures already (`Target`).

use glow::HasContext;

use marchlab_gpu::GlError;

/// What a [`TexTarget`] holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Attachments {
    /// RGBA32F box minimum + motion x, RGBA32F box maximum + motion y, R32F depth.
    Analysis,
    /// RGBA16F colour with the sample count in alpha, R8 the disocclusion fill's marks
    /// (attachment 2: what is shown, bound per frame by [`TexTarget::attach_shown`]).
    History,
}

impl Attachments {
    /// The internal format of each attachment.
    fn formats(self) -> &'static [u32] {
        match self {
            Attachments::Analysis => &[glow::RGBA32F, glow::RGBA32F, glow::R32F],
            Attachments::History => &[glow::RGBA16F, glow::R8],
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

impl TexTarget {
    /// Textures of `size` with `kind`'s attachments, cleared to zero (a depth of 0 is no
    /// surface; a sample count of 0 no history).
    pub fn new(gl: &glow::Context, size: [u32; 2], kind: Attachments) -> Result<Self, GlError> {
        let mut textures = Vec::new();
        for &internal in kind.formats() {
            match marchlab_gpu::render_texture(gl, size, internal)
                .map_err(|e| GlError::new("a temporal texture", e))
            {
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

    /// Attach `shown` (a texture of this size) as colour attachment 2: the resolve writes
    /// what the window shows there.
    pub fn attach_shown(&self, gl: &glow::Context, shown: glow::Texture) {
        // SAFETY: our framebuffer and a texture of the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(self.fbo));
            gl.framebuffer_texture_2d(
                glow::FRAMEBUFFER,
                glow::COLOR_ATTACHMENT2,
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
