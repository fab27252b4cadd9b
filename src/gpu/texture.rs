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
