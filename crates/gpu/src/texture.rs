//! Image textures for samplers a preset names: RGBA8, mipmapped, repeating.
//!
//! The size is read from the header first, so a huge image is refused with its size and
//! the limit before anything is decoded.

use std::path::{Path, PathBuf};

use glow::HasContext;

/// Most pixels a texture may have (8192x8192: 256 MiB as RGBA8).
pub const MAX_TEXTURE_PIXELS: u64 = 8192 * 8192;

/// Why a texture could not be loaded; each names the file.
#[derive(Debug, thiserror::Error)]
pub enum TextureError {
    /// Not readable or not an image this build decodes.
    #[error("{}: error: cannot load texture: {cause}; save it again as a PNG or JPEG file", file.display())]
    Decode {
        /// The image file.
        file: PathBuf,
        /// The decoder's message.
        cause: String,
    },
    /// Larger than the driver or marchlab allows.
    #[error("{}: error: texture is {width}x{height}; the limit is {max_side} pixels per side and {} megapixels; scale it down", file.display(), MAX_TEXTURE_PIXELS / 1_000_000)]
    TooLarge {
        /// The image file.
        file: PathBuf,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// GL_MAX_TEXTURE_SIZE.
        max_side: u32,
    },
    /// The driver refused.
    #[error("{}: error: cannot upload texture: {cause}", file.display())]
    Gl {
        /// The image file.
        file: PathBuf,
        /// The driver's message.
        cause: String,
    },
}

impl marchlab_shader::Located for TextureError {
    fn is_located(&self) -> bool {
        true
    }
}

/// Load `path` and upload it (mipmapped, repeating); errors name the file.
pub fn load(gl: &glow::Context, path: &Path) -> Result<glow::Texture, TextureError> {
    load_with(gl, path, false).map(|(t, _)| t)
}

/// Like [`load`]; `vflip` puts the image's top row at v = 1 (Shadertoy's `vflip`). Also
/// returns the size.
pub fn load_with(
    gl: &glow::Context,
    path: &Path,
    vflip: bool,
) -> Result<(glow::Texture, [u32; 2]), TextureError> {
    let decode = |cause: String| TextureError::Decode {
        file: path.to_path_buf(),
        cause,
    };
    let reader = image::ImageReader::open(path)
        .and_then(|r| r.with_guessed_format())
        .map_err(|e| decode(e.to_string()))?;
    let (w, h) = reader
        .into_dimensions()
        .map_err(|e| decode(e.to_string()))?;
    // SAFETY: an integer query on the current context.
    let max_side = unsafe { gl.get_parameter_i32(glow::MAX_TEXTURE_SIZE) }.max(1) as u32;
    if w > max_side || h > max_side || u64::from(w) * u64::from(h) > MAX_TEXTURE_PIXELS {
        return Err(TextureError::TooLarge {
            file: path.to_path_buf(),
            width: w,
            height: h,
            max_side,
        });
    }
    let mut reader = image::ImageReader::open(path)
        .and_then(|r| r.with_guessed_format())
        .map_err(|e| decode(e.to_string()))?;
    reader.no_limits();
    let mut img = reader
        .decode()
        .map_err(|e| decode(e.to_string()))?
        .to_rgba8();
    if vflip {
        image::imageops::flip_vertical_in_place(&mut img);
    }
    // SAFETY: a new texture on the current context, data sized w*h*4.
    unsafe {
        let tex = gl.create_texture().map_err(|cause| TextureError::Gl {
            file: path.to_path_buf(),
            cause,
        })?;
        gl.bind_texture(glow::TEXTURE_2D, Some(tex));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        gl.tex_image_2d(
            glow::TEXTURE_2D,
            0,
            glow::RGBA8 as i32,
            w as i32,
            h as i32,
            0,
            glow::RGBA,
            glow::UNSIGNED_BYTE,
            glow::PixelUnpackData::Slice(Some(img.as_raw())),
        );
        gl.generate_mipmap(glow::TEXTURE_2D);
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MIN_FILTER,
            glow::LINEAR_MIPMAP_LINEAR as i32,
        );
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MAG_FILTER,
            glow::LINEAR as i32,
        );
        gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_S, glow::REPEAT as i32);
        gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_T, glow::REPEAT as i32);
        gl.bind_texture(glow::TEXTURE_2D, None);
        Ok((tex, [w, h]))
    }
}

/// Upload raw RGBA32F data (`width * height * 4` floats, row 0 at the bottom) as a
/// nearest-filtered texture: probe inputs read with `texelFetch`.
pub fn upload_f32(
    gl: &glow::Context,
    width: u32,
    height: u32,
    data: &[f32],
) -> Result<glow::Texture, super::GlError> {
    if data.len() != (width * height * 4) as usize {
        return Err(super::GlError::new(
            "a float texture",
            format!(
                "{} floats given, {} expected",
                data.len(),
                width * height * 4
            ),
        ));
    }
    let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_ne_bytes()).collect();
    // SAFETY: a new texture on the current context, data sized w*h*16 bytes.
    unsafe {
        let tex = gl
            .create_texture()
            .map_err(|e| super::GlError::new("a float texture", e))?;
        gl.bind_texture(glow::TEXTURE_2D, Some(tex));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 4);
        gl.tex_image_2d(
            glow::TEXTURE_2D,
            0,
            glow::RGBA32F as i32,
            width as i32,
            height as i32,
            0,
            glow::RGBA,
            glow::FLOAT,
            glow::PixelUnpackData::Slice(Some(&bytes)),
        );
        set_nearest(gl);
        gl.bind_texture(glow::TEXTURE_2D, None);
        Ok(tex)
    }
}

/// A small 8-bit texture of `data` (`format`: `glow::RED` or `glow::RGBA`), read texel for
/// texel (nearest filtering); `what` names it in an error.
pub fn nearest_texture(
    gl: &glow::Context,
    what: &str,
    format: u32,
    (w, h): (u32, u32),
    data: &[u8],
) -> Result<glow::Texture, TextureError> {
    let internal = if format == glow::RED {
        glow::R8
    } else {
        glow::RGBA8
    };
    // SAFETY: a new texture on the current context, `data` sized by the caller.
    unsafe {
        let t = gl.create_texture().map_err(|cause| TextureError::Gl {
            file: what.into(),
            cause,
        })?;
        gl.bind_texture(glow::TEXTURE_2D, Some(t));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        gl.tex_image_2d(
            glow::TEXTURE_2D,
            0,
            internal as i32,
            w as i32,
            h as i32,
            0,
            format,
            glow::UNSIGNED_BYTE,
            glow::PixelUnpackData::Slice(Some(data)),
        );
        set_nearest(gl);
        gl.bind_texture(glow::TEXTURE_2D, None);
        Ok(t)
    }
}

/// Nearest-texel filtering for the bound 2D texture (raw data read texel for texel).
///
/// # Safety
/// A texture must be bound to `TEXTURE_2D` on the current context.
pub unsafe fn set_nearest(gl: &glow::Context) {
    // SAFETY: the caller's: a texture is bound on the current context.
    unsafe {
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MIN_FILTER,
            glow::NEAREST as i32,
        );
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MAG_FILTER,
            glow::NEAREST as i32,
        );
    }
}
