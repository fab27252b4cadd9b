//! Offscreen render target of textures (later passes may sample them): colour (RGBA8, or
//! float for accumulation) at location 0 and,
//! unless made colour-only, per-pixel statistics (RGBA32F: SDF evaluations, steps,
//! distance travelled, NaN/Inf flag) at location 1. Readback flips rows so row 0 is the
//! top of the image; float colour reads back converted to 8 bits by the driver.

use glow::HasContext;

/// Why a target could not be made.
#[derive(Debug, thiserror::Error)]
pub enum TargetError {
    /// Larger than the driver allows in one piece.
    #[error("size {width}x{height} exceeds this driver's limit of {max}x{max} pixels (GL_MAX_VIEWPORT_DIMS / GL_MAX_TEXTURE_SIZE); render it in tiles with --tiles CxR")]
    TooLarge {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Driver limit per side.
        max: u32,
    },
    /// The driver could not allocate it.
    #[error("cannot allocate a {width}x{height} render target ({mib} MiB of colour and statistics; the driver reports {status}); render it in tiles, e.g. --tiles 4x4")]
    NoMemory {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Bytes it needs, in MiB.
        mib: u64,
        /// What the driver said.
        status: String,
    },
    /// A GL failure.
    #[error("cannot create a {0} render target: {1}")]
    Gl(String, String),
}

/// Storage of a target's colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorFormat {
    /// 8 bits per channel: what is shown and saved.
    Rgba8,
    /// Half floats.
    Rgba16F,
    /// Floats: accumulation of samples.
    Rgba32F,
}

impl ColorFormat {
    fn gl(self) -> u32 {
        match self {
            Self::Rgba8 => glow::RGBA8,
            Self::Rgba16F => glow::RGBA16F,
            Self::Rgba32F => glow::RGBA32F,
        }
    }
}

/// A framebuffer with colour and (optionally) stats attachments.
pub struct Target {
    fbo: glow::Framebuffer,
    color: glow::Texture,
    stats: Option<glow::Texture>,
    /// Colour storage.
    pub format: ColorFormat,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// Pixels read back from a [`Target`], top row first.
#[derive(Clone)]
pub struct Readback {
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
    /// RGBA8, top row first.
    pub color: Vec<u8>,
    /// RGBA32F stats, top row first: x evaluations, y steps, z distance, w NaN/Inf flag.
    pub stats: Vec<f32>,
}

/// A texture to render into and sample: `internal` storage of `size`, bilinear, clamped
/// to its edges. Left unbound.
pub fn render_texture(
    gl: &glow::Context,
    size: [u32; 2],
    internal: u32,
) -> Result<glow::Texture, String> {
    // SAFETY: a new texture on the current context.
    unsafe {
        let t = gl.create_texture()?;
        gl.bind_texture(glow::TEXTURE_2D, Some(t));
        gl.tex_storage_2d(
            glow::TEXTURE_2D,
            1,
            internal,
            size[0].max(1) as i32,
            size[1].max(1) as i32,
        );
        for (p, v) in [
            (glow::TEXTURE_MIN_FILTER, glow::LINEAR),
            (glow::TEXTURE_MAG_FILTER, glow::LINEAR),
            (glow::TEXTURE_WRAP_S, glow::CLAMP_TO_EDGE),
            (glow::TEXTURE_WRAP_T, glow::CLAMP_TO_EDGE),
        ] {
            gl.tex_parameter_i32(glow::TEXTURE_2D, p, v as i32);
        }
        gl.bind_texture(glow::TEXTURE_2D, None);
        Ok(t)
    }
}

/// Largest side length a single target may have on this driver.
pub fn max_size(gl: &glow::Context) -> u32 {
    // SAFETY: integer queries on the current context.
    unsafe {
        let mut dims = [0i32; 2];
        gl.get_parameter_i32_slice(glow::MAX_VIEWPORT_DIMS, &mut dims);
        let tex = gl.get_parameter_i32(glow::MAX_TEXTURE_SIZE);
        dims[0].min(dims[1]).min(tex).max(1) as u32
    }
}

impl Target {
    /// Create a `width`x`height` target: RGBA8 colour and stats.
    pub fn new(gl: &glow::Context, width: u32, height: u32) -> Result<Self, TargetError> {
        Self::with(gl, width, height, ColorFormat::Rgba8, true)
    }

    /// Create a target with colour in `format`, with or without the stats attachment.
    pub fn with(
        gl: &glow::Context,
        width: u32,
        height: u32,
        format: ColorFormat,
        with_stats: bool,
    ) -> Result<Self, TargetError> {
        let max = max_size(gl);
        if width > max || height > max {
            return Err(TargetError::TooLarge { width, height, max });
        }
        let size = format!("{width}x{height}");
        let (w, h) = (width.max(1) as i32, height.max(1) as i32);
        // SAFETY: objects created and bound on the current context.
        unsafe {
            let fbo = gl
                .create_framebuffer()
                .map_err(|e| TargetError::Gl(size.clone(), e))?;
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
            let tex = |format: u32, attachment: u32| -> Result<glow::Texture, TargetError> {
                let t = render_texture(gl, [w as u32, h as u32], format)
                    .map_err(|e| TargetError::Gl(size.clone(), e))?;
                gl.framebuffer_texture_2d(
                    glow::FRAMEBUFFER,
                    attachment,
                    glow::TEXTURE_2D,
                    Some(t),
                    0,
                );
                Ok(t)
            };
            let color = tex(format.gl(), glow::COLOR_ATTACHMENT0)?;
            let stats = if with_stats {
                let s = tex(glow::RGBA32F, glow::COLOR_ATTACHMENT1)?;
                gl.draw_buffers(&[glow::COLOR_ATTACHMENT0, glow::COLOR_ATTACHMENT1]);
                Some(s)
            } else {
                gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
                None
            };
            let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            let gl_error = gl.get_error();
            if status != glow::FRAMEBUFFER_COMPLETE || gl_error == glow::OUT_OF_MEMORY {
                gl.delete_framebuffer(fbo);
                gl.delete_texture(color);
                if let Some(s) = stats {
                    gl.delete_texture(s);
                }
                let per_pixel = match format {
                    ColorFormat::Rgba8 => 4,
                    ColorFormat::Rgba16F => 8,
                    ColorFormat::Rgba32F => 16,
                } + if with_stats { 16 } else { 0 };
                return Err(TargetError::NoMemory {
                    width,
                    height,
                    mib: (u64::from(width) * u64::from(height) * per_pixel) >> 20,
                    status: format!("framebuffer status 0x{status:x}, error 0x{gl_error:x}"),
                });
            }
            Ok(Self {
                fbo,
                color,
                stats,
                format,
                width,
                height,
            })
        }
    }

    /// Bind for drawing, viewport set to the whole target.
    pub fn bind(&self, gl: &glow::Context) {
        // SAFETY: our FBO on the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(self.fbo));
            gl.viewport(0, 0, self.width as i32, self.height as i32);
        }
    }

    /// The framebuffer, for blits.
    pub fn framebuffer(&self) -> glow::Framebuffer {
        self.fbo
    }

    /// The colour texture (bilinear, clamped), for passes that sample it.
    pub fn color_texture(&self) -> glow::Texture {
        self.color
    }

    /// The stats texture, when the target has one.
    pub fn stats_texture(&self) -> Option<glow::Texture> {
        self.stats
    }

    /// Whether the stats attachment exists.
    pub fn has_stats(&self) -> bool {
        self.stats.is_some()
    }

    /// Attach `extra` (a texture as large as this target) at colour location 2 for the
    /// draws that follow, beside colour and stats; `None` takes it off again.
    pub fn set_extra(&self, gl: &glow::Context, extra: Option<glow::Texture>) {
        // SAFETY: our framebuffer and a texture of the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(self.fbo));
            gl.framebuffer_texture_2d(
                glow::FRAMEBUFFER,
                glow::COLOR_ATTACHMENT2,
                glow::TEXTURE_2D,
                extra,
                0,
            );
            gl.draw_buffers(&self.draw_buffers(extra.is_some()));
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
    }

    fn draw_buffers(&self, extra: bool) -> Vec<u32> {
        let mut b = vec![glow::COLOR_ATTACHMENT0];
        if self.stats.is_some() {
            b.push(glow::COLOR_ATTACHMENT1);
            if extra {
                b.push(glow::COLOR_ATTACHMENT2);
            }
        }
        b
    }

    /// Copy this target's colour over all of `to`'s (scaling, bilinear when `linear`).
    pub fn blit_to(&self, gl: &glow::Context, to: &Target, linear: bool) {
        self.blit_to_framebuffer(gl, Some(to.fbo), to.width, to.height, linear);
    }

    /// Copy colour onto a framebuffer (`None`: the window's) of the given size.
    pub fn blit_to_framebuffer(
        &self,
        gl: &glow::Context,
        to: Option<glow::Framebuffer>,
        width: u32,
        height: u32,
        linear: bool,
    ) {
        // SAFETY: both framebuffers belong to the current context.
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.fbo));
            gl.read_buffer(glow::COLOR_ATTACHMENT0);
            gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, to);
            gl.blit_framebuffer(
                0,
                0,
                self.width as i32,
                self.height as i32,
                0,
                0,
                width as i32,
                height as i32,
                glow::COLOR_BUFFER_BIT,
                if linear { glow::LINEAR } else { glow::NEAREST },
            );
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
    }

    /// Read colour and stats back (waits for the GPU).
    pub fn read(&self, gl: &glow::Context) -> Readback {
        let (w, h) = (self.width as usize, self.height as usize);
        let mut color = vec![0u8; w * h * 4];
        // SAFETY: buffer sized for w*h RGBA8; pack alignment 1.
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.fbo));
            gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
            gl.read_buffer(glow::COLOR_ATTACHMENT0);
            gl.read_pixels(
                0,
                0,
                w as i32,
                h as i32,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelPackData::Slice(Some(&mut color)),
            );
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        }
        let stats = if self.stats.is_some() {
            read_rgba_f32(
                gl,
                self.fbo,
                glow::COLOR_ATTACHMENT1,
                self.width,
                self.height,
            )
        } else {
            vec![0.0; w * h * 4]
        };
        Readback {
            width: self.width,
            height: self.height,
            color: flip_rows(&color, w * 4),
            stats,
        }
    }

    /// Read the stats back (RGBA floats, top row first; zeros without stats).
    pub fn read_stats(&self, gl: &glow::Context) -> Vec<f32> {
        if self.stats.is_none() {
            return vec![0.0; self.width as usize * self.height as usize * 4];
        }
        read_rgba_f32(
            gl,
            self.fbo,
            glow::COLOR_ATTACHMENT1,
            self.width,
            self.height,
        )
    }

    /// Read colour back as floats, RGBA, top row first (exact for float targets).
    pub fn read_color_f32(&self, gl: &glow::Context) -> Vec<f32> {
        read_rgba_f32(
            gl,
            self.fbo,
            glow::COLOR_ATTACHMENT0,
            self.width,
            self.height,
        )
    }

    /// Free GL objects.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: our objects, no longer bound.
        unsafe {
            gl.delete_framebuffer(self.fbo);
            gl.delete_texture(self.color);
            if let Some(s) = self.stats {
                gl.delete_texture(s);
            }
        }
    }
}

/// One attachment of `fbo` read back as RGBA floats, top row first.
pub fn read_rgba_f32(
    gl: &glow::Context,
    fbo: glow::Framebuffer,
    attachment: u32,
    width: u32,
    height: u32,
) -> Vec<f32> {
    let (w, h) = (width as usize, height as usize);
    let mut bytes = vec![0u8; w * h * 16];
    // SAFETY: buffer sized for w*h RGBA32F; the framebuffer belongs to the current context.
    unsafe {
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(fbo));
        gl.pixel_store_i32(glow::PACK_ALIGNMENT, 4);
        gl.read_buffer(attachment);
        gl.read_pixels(
            0,
            0,
            w as i32,
            h as i32,
            glow::RGBA,
            glow::FLOAT,
            glow::PixelPackData::Slice(Some(&mut bytes)),
        );
        gl.read_buffer(glow::COLOR_ATTACHMENT0);
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
    }
    let floats: Vec<f32> = bytes
        .chunks_exact(4)
        .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    flip_rows(&floats, w * 4)
}

fn flip_rows<T: Copy>(data: &[T], row: usize) -> Vec<T> {
    data.chunks_exact(row.max(1))
        .rev()
        .flatten()
        .copied()
        .collect()
}

impl std::fmt::Debug for Readback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Readback({}x{})", self.width, self.height)
    }
}

impl Readback {
    /// Mean of a stats channel (0 evals, 1 steps, 2 distance, 3 NaN flag) over all pixels.
    pub fn stat_mean(&self, channel: usize) -> f64 {
        let n = (self.width as usize * self.height as usize).max(1);
        self.stats
            .chunks_exact(4)
            .map(|p| f64::from(p[channel]))
            .sum::<f64>()
            / n as f64
    }

    /// Pixels whose NaN/Inf flag is set.
    pub fn nan_pixels(&self) -> usize {
        self.stats
            .chunks_exact(4)
            .filter(|p| p[3] > 0.5 || p.iter().any(|v| !v.is_finite()))
            .count()
    }
}
