//! Texture-backed framebuffers for the temporal resolve: the scene's targets are
//! renderbuffers, so each frame's low-resolution colour and stats are blitted into textures
//! it can sample, and the history is a colour + depth pair of float textures.

use glow::HasContext;

use crate::gpu::{GlError, Target};

/// What a [`TexTarget`] holds besides its colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Attachments {
    /// Colour only (RGBA32F: a refined mean).
    Color,
    /// RGBA8 colour and RGBA32F stats (a scene frame).
    ColorAndStats,
    /// Two RGBA32F: the history's colour and its depth + sample count, or the
    /// neighbourhood's box and depth range.
    TwoFloat,
}

/// A framebuffer of one or two textures.
pub struct TexTarget {
    /// Its framebuffer (both attachments).
    pub fbo: glow::Framebuffer,
    /// Attachment 0.
    pub color: glow::Texture,
    /// Attachment 1 (the colour texture again for [`Attachments::Color`]).
    pub second: glow::Texture,
    /// Width, height.
    pub size: [u32; 2],
    /// Made this frame (its content is not a history yet).
    pub fresh: bool,
    two: bool,
}

/// (GL calls on the current context.)
fn texture(
    gl: &glow::Context,
    size: [u32; 2],
    internal: u32,
    ty: u32,
) -> Result<glow::Texture, GlError> {
    // SAFETY: the program or texture is ours, on the current context.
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
    /// Textures of `size` with `kind`'s attachments, cleared.
    pub fn new(gl: &glow::Context, size: [u32; 2], kind: Attachments) -> Result<Self, GlError> {
        // SAFETY: new objects on the current context.
        unsafe {
            let (c, s) = match kind {
                Attachments::Color => ((glow::RGBA32F, glow::FLOAT), None),
                Attachments::ColorAndStats => {
                    ((glow::RGBA8, glow::UNSIGNED_BYTE), Some(glow::RGBA32F))
                }
                Attachments::TwoFloat => ((glow::RGBA32F, glow::FLOAT), Some(glow::RGBA32F)),
            };
            let color = texture(gl, size, c.0, c.1)?;
            let second = match s {
                Some(f) => texture(gl, size, f, glow::FLOAT)?,
                None => color,
            };
            let fbo = gl
                .create_framebuffer()
                .map_err(|e| GlError::new("a temporal framebuffer", e))?;
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
            gl.framebuffer_texture_2d(
                glow::FRAMEBUFFER,
                glow::COLOR_ATTACHMENT0,
                glow::TEXTURE_2D,
                Some(color),
                0,
            );
            if s.is_some() {
                gl.framebuffer_texture_2d(
                    glow::FRAMEBUFFER,
                    glow::COLOR_ATTACHMENT1,
                    glow::TEXTURE_2D,
                    Some(second),
                    0,
                );
            }
            let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
            if s.is_some() {
                gl.draw_buffers(&[glow::COLOR_ATTACHMENT0, glow::COLOR_ATTACHMENT1]);
                gl.clear_buffer_f32_slice(glow::COLOR, 1, &[-1.0, 0.0, 0.0, 0.0]);
            } else {
                gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
            }
            gl.clear_buffer_f32_slice(glow::COLOR, 0, &[0.0, 0.0, 0.0, 1.0]);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            if status != glow::FRAMEBUFFER_COMPLETE {
                return Err(GlError::new(
                    format!("a {}x{} temporal target", size[0], size[1]),
                    "the framebuffer is incomplete",
                ));
            }
            Ok(Self {
                fbo,
                color,
                second,
                size,
                fresh: true,
                two: s.is_some(),
            })
        }
    }

    /// Copy `from`'s colour (and its stats, when both have them) in, same size.
    pub fn copy_from(&self, gl: &glow::Context, from: &Target) {
        let [w, h] = [self.size[0] as i32, self.size[1] as i32];
        // SAFETY: framebuffers of the current context, sizes equal.
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(from.framebuffer()));
            gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(self.fbo));
            let mut copies = vec![(
                glow::COLOR_ATTACHMENT0,
                [glow::COLOR_ATTACHMENT0, glow::NONE],
            )];
            if self.two && from.has_stats() {
                copies.push((
                    glow::COLOR_ATTACHMENT1,
                    [glow::NONE, glow::COLOR_ATTACHMENT1],
                ));
            }
            for (read, draw) in copies {
                gl.read_buffer(read);
                gl.draw_buffers(if self.two { &draw[..] } else { &draw[..1] });
                gl.blit_framebuffer(
                    0,
                    0,
                    w,
                    h,
                    0,
                    0,
                    w,
                    h,
                    glow::COLOR_BUFFER_BIT,
                    glow::NEAREST,
                );
            }
            gl.read_buffer(glow::COLOR_ATTACHMENT0);
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
            gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, None);
        }
    }

    /// Copy the colour out into `to`, scaled bilinearly to its size.
    pub fn blit_color_to(&self, gl: &glow::Context, to: &Target) {
        let [w, h] = [self.size[0] as i32, self.size[1] as i32];
        let [tw, th] = [to.width as i32, to.height as i32];
        let filter = if [w, h] == [tw, th] {
            glow::NEAREST
        } else {
            glow::LINEAR
        };
        // SAFETY: framebuffers of the current context.
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.fbo));
            gl.read_buffer(glow::COLOR_ATTACHMENT0);
            gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(to.framebuffer()));
            gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
            gl.blit_framebuffer(0, 0, w, h, 0, 0, tw, th, glow::COLOR_BUFFER_BIT, filter);
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
            gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, None);
        }
    }

    /// Free the objects.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: ours, unbound.
        unsafe {
            gl.delete_framebuffer(self.fbo);
            gl.delete_texture(self.color);
            if self.two {
                gl.delete_texture(self.second);
            }
        }
    }
}
