//! Textures from pixels in memory, one upload path for every kind: RGBA8 images (mipmapped,
//! repeating), small 8-bit lookup textures and raw RGBA32F probe inputs (nearest texels).
//! Decoding image files is the caller's (the render crate): this crate speaks glow only.

use glow::HasContext;

use super::GlError;

/// Most pixels a texture may have (8192x8192: 256 MiB as RGBA8).
pub const MAX_TEXTURE_PIXELS: u64 = 8192 * 8192;

/// How a texture is sampled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Sampling {
    /// Trilinear with mipmaps, repeating: an image a scene samples.
    MipmappedRepeat,
    /// The nearest texel: data read texel for texel.
    Nearest,
}

/// Texels for one upload: GL's internal format, pixel format and type, the size, the
/// bytes (rows bottom first) and their row alignment.
struct Texels<'a> {
    internal: u32,
    format: u32,
    kind: u32,
    size: [u32; 2],
    bytes: &'a [u8],
    alignment: i32,
}

/// The one upload: a new 2D texture holding `t`, sampled as `sampling`.
fn upload(
    gl: &glow::Context,
    what: &str,
    t: &Texels,
    sampling: Sampling,
) -> Result<glow::Texture, GlError> {
    // SAFETY: a new texture on the current context; `bytes` is sized by the callers.
    unsafe {
        let tex = gl.create_texture().map_err(|e| GlError::new(what, e))?;
        gl.bind_texture(glow::TEXTURE_2D, Some(tex));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, t.alignment);
        gl.tex_image_2d(
            glow::TEXTURE_2D,
            0,
            t.internal as i32,
            t.size[0] as i32,
            t.size[1] as i32,
            0,
            t.format,
            t.kind,
            glow::PixelUnpackData::Slice(Some(t.bytes)),
        );
        match sampling {
            Sampling::Nearest => set_nearest(gl),
            Sampling::MipmappedRepeat => {
                gl.generate_mipmap(glow::TEXTURE_2D);
                let params = [
                    (glow::TEXTURE_MIN_FILTER, glow::LINEAR_MIPMAP_LINEAR),
                    (glow::TEXTURE_MAG_FILTER, glow::LINEAR),
                    (glow::TEXTURE_WRAP_S, glow::REPEAT),
                    (glow::TEXTURE_WRAP_T, glow::REPEAT),
                ];
                for (name, value) in params {
                    gl.tex_parameter_i32(glow::TEXTURE_2D, name, value as i32);
                }
            }
        }
        gl.bind_texture(glow::TEXTURE_2D, None);
        Ok(tex)
    }
}

/// The largest side the driver takes (GL_MAX_TEXTURE_SIZE).
pub fn max_side(gl: &glow::Context) -> u32 {
    // SAFETY: an integer query on the current context.
    unsafe { gl.get_parameter_i32(glow::MAX_TEXTURE_SIZE) }.max(1) as u32
}

/// An RGBA8 image (`size[0] * size[1] * 4` bytes), mipmapped and repeating; `what` names
/// it in an error.
pub fn rgba8_mipmapped(
    gl: &glow::Context,
    what: &str,
    size: [u32; 2],
    rgba: &[u8],
) -> Result<glow::Texture, GlError> {
    check_len(what, rgba.len(), size, 4)?;
    let t = Texels {
        internal: glow::RGBA8,
        format: glow::RGBA,
        kind: glow::UNSIGNED_BYTE,
        size,
        bytes: rgba,
        alignment: 1,
    };
    upload(gl, what, &t, Sampling::MipmappedRepeat)
}

/// A cubemap of six RGBA8 faces (`side` square, GL's order +X, -X, +Y, -Y, +Z, -Z, each
/// top row first), mipmapped; filtering across face edges is seamless, as in WebGL 2.
pub fn cubemap(
    gl: &glow::Context,
    what: &str,
    side: u32,
    faces: [&[u8]; 6],
) -> Result<glow::Texture, GlError> {
    for f in faces {
        check_len(what, f.len(), [side, side], 4)?;
    }
    // SAFETY: a new texture on the current context; every face sized above.
    unsafe {
        gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
        let tex = gl.create_texture().map_err(|e| GlError::new(what, e))?;
        gl.bind_texture(glow::TEXTURE_CUBE_MAP, Some(tex));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        for (i, f) in faces.iter().enumerate() {
            gl.tex_image_2d(
                glow::TEXTURE_CUBE_MAP_POSITIVE_X + i as u32,
                0,
                glow::RGBA8 as i32,
                side as i32,
                side as i32,
                0,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(f)),
            );
        }
        gl.generate_mipmap(glow::TEXTURE_CUBE_MAP);
        gl.bind_texture(glow::TEXTURE_CUBE_MAP, None);
        Ok(tex)
    }
}

/// A volume (`size` texels of `channels` bytes, 1 or 4, x fastest) as a mipmapped 3D
/// texture; a channel's sampler object sets its filter and wrap.
pub fn volume(
    gl: &glow::Context,
    what: &str,
    size: [u32; 3],
    channels: u8,
    bytes: &[u8],
) -> Result<glow::Texture, GlError> {
    let [w, h, d] = size;
    let want = u64::from(w) * u64::from(h) * u64::from(d) * u64::from(channels);
    if bytes.len() as u64 != want || !matches!(channels, 1 | 4) {
        return Err(GlError::new(
            what,
            format!(
                "{} bytes given, {want} expected ({channels} channels)",
                bytes.len()
            ),
        ));
    }
    // SAFETY: a query on the current context.
    let limit = unsafe { gl.get_parameter_i32(glow::MAX_3D_TEXTURE_SIZE) }.max(0) as u32;
    if let Some(side) = size.iter().find(|s| **s > limit || **s == 0) {
        return Err(GlError::new(
            what,
            format!("a side of {side} texels ({w}x{h}x{d}); this driver's 3D textures take sides of 1 to {limit} texels (GL_MAX_3D_TEXTURE_SIZE): make every side at most {limit}"),
        ));
    }
    let (internal, format) = if channels == 1 {
        (glow::R8, glow::RED)
    } else {
        (glow::RGBA8, glow::RGBA)
    };
    // SAFETY: a new texture on the current context; `bytes` sized above.
    unsafe {
        let tex = gl.create_texture().map_err(|e| GlError::new(what, e))?;
        gl.bind_texture(glow::TEXTURE_3D, Some(tex));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        gl.tex_image_3d(
            glow::TEXTURE_3D,
            0,
            internal as i32,
            w as i32,
            h as i32,
            d as i32,
            0,
            format,
            glow::UNSIGNED_BYTE,
            glow::PixelUnpackData::Slice(Some(bytes)),
        );
        gl.generate_mipmap(glow::TEXTURE_3D);
        gl.bind_texture(glow::TEXTURE_3D, None);
        Ok(tex)
    }
}

/// Upload raw RGBA32F data (`width * height * 4` floats, row 0 at the bottom) as a
/// nearest-filtered texture: probe inputs read with `texelFetch`.
pub fn upload_f32(
    gl: &glow::Context,
    width: u32,
    height: u32,
    data: &[f32],
) -> Result<glow::Texture, GlError> {
    let what = "a float texture";
    if data.len() != (width * height * 4) as usize {
        return Err(GlError::new(
            what,
            format!(
                "{} floats given, {} expected",
                data.len(),
                width * height * 4
            ),
        ));
    }
    let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_ne_bytes()).collect();
    let t = Texels {
        internal: glow::RGBA32F,
        format: glow::RGBA,
        kind: glow::FLOAT,
        size: [width, height],
        bytes: &bytes,
        alignment: 4,
    };
    upload(gl, what, &t, Sampling::Nearest)
}

/// A small 8-bit texture of `data` (`format`: `glow::RED` or `glow::RGBA`), read texel for
/// texel (nearest filtering); `what` names it in an error.
pub fn nearest_texture(
    gl: &glow::Context,
    what: &str,
    format: u32,
    (w, h): (u32, u32),
    data: &[u8],
) -> Result<glow::Texture, GlError> {
    let (internal, channels) = if format == glow::RED {
        (glow::R8, 1)
    } else {
        (glow::RGBA8, 4)
    };
    check_len(what, data.len(), [w, h], channels)?;
    let t = Texels {
        internal,
        format,
        kind: glow::UNSIGNED_BYTE,
        size: [w, h],
        bytes: data,
        alignment: 1,
    };
    upload(gl, what, &t, Sampling::Nearest)
}

fn check_len(what: &str, len: usize, [w, h]: [u32; 2], channels: u64) -> Result<(), GlError> {
    let want = u64::from(w) * u64::from(h) * channels;
    if len as u64 != want {
        return Err(GlError::new(
            what,
            format!("{len} bytes given, {want} expected"),
        ));
    }
    Ok(())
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
