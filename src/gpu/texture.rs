//! Image textures for samplers a preset names: RGBA8, mipmapped, repeating.

use std::path::Path;

use glow::HasContext;

/// Load `path` and upload it; errors name the file.
pub fn load(gl: &glow::Context, path: &Path) -> Result<glow::Texture, String> {
    let img = image::open(path)
        .map_err(|e| {
            format!(
                "{}: error: cannot load texture: {e}; use a PNG file",
                path.display()
            )
        })?
        .to_rgba8();
    let (w, h) = img.dimensions();
    // SAFETY: a new texture on the current context, data sized w*h*4.
    unsafe {
        let tex = gl.create_texture()?;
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
) -> Result<glow::Texture, String> {
    if data.len() != (width * height * 4) as usize {
        return Err(format!(
            "probe input has {} floats, expected {}",
            data.len(),
            width * height * 4
        ));
    }
    let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_ne_bytes()).collect();
    // SAFETY: a new texture on the current context, data sized w*h*16 bytes.
    unsafe {
        let tex = gl.create_texture()?;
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
        gl.bind_texture(glow::TEXTURE_2D, None);
        Ok(tex)
    }
}
