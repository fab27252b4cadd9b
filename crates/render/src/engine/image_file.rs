//! Image files as textures: a preset's samplers and a Shadertoy project's image channels.
//! The size is read from the header first, so a huge image is refused with its size and
//! the limit before anything is decoded; the pixels go up through `marchlab_gpu::texture`.

use std::path::{Path, PathBuf};

use marchlab_gpu::texture::{max_side, rgba8_mipmapped, MAX_TEXTURE_PIXELS};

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
    /// Six cubemap faces that do not make a cube.
    #[error("{}: error: cubemap face {what}; give six square faces of one size", file.display())]
    Cube {
        /// The face.
        file: PathBuf,
        /// What is wrong with it.
        what: String,
    },
    /// One cubemap image that is neither a panorama nor a cross.
    #[error("{}: error: cubemap image {what}; give a 2:1 equirectangular panorama, a 4:3 or 3:4 cross, or six face images", file.display())]
    CubeImage {
        /// The image.
        file: PathBuf,
        /// What is wrong with it.
        what: String,
    },
    /// A video that cannot be decoded.
    #[error(transparent)]
    Video(#[from] marchlab_scene::channels::video::VideoError),
    /// A music file that cannot be read.
    #[error(transparent)]
    Audio(#[from] marchlab_scene::channels::audio::AudioError),
    /// A volume file that cannot be read.
    #[error(transparent)]
    Volume(#[from] marchlab_scene::channels::volume::VolumeError),
    /// The driver refused.
    #[error("{}: error: cannot upload texture: {cause}", file.display())]
    Gl {
        /// The image file (or what the texture is).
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

impl TextureError {
    /// The driver refused the texture `what`.
    pub fn gl(what: impl Into<PathBuf>, e: marchlab_gpu::GlError) -> Self {
        Self::Gl {
            file: what.into(),
            cause: e.cause,
        }
    }
}

/// `path` decoded to RGBA8, its size checked from the header before anything is decoded.
fn decode(gl: &glow::Context, path: &Path) -> Result<image::RgbaImage, TextureError> {
    let decode = |cause: String| TextureError::Decode {
        file: path.to_path_buf(),
        cause,
    };
    let open = || {
        image::ImageReader::open(path)
            .and_then(|r| r.with_guessed_format())
            .map_err(|e| decode(e.to_string()))
    };
    let (w, h) = open()?
        .into_dimensions()
        .map_err(|e| decode(e.to_string()))?;
    let max_side = max_side(gl);
    if w > max_side || h > max_side || u64::from(w) * u64::from(h) > MAX_TEXTURE_PIXELS {
        return Err(TextureError::TooLarge {
            file: path.to_path_buf(),
            width: w,
            height: h,
            max_side,
        });
    }
    let mut reader = open()?;
    reader.no_limits();
    Ok(reader
        .decode()
        .map_err(|e| decode(e.to_string()))?
        .to_rgba8())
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
    let mut img = decode(gl, path)?;
    let (w, h) = img.dimensions();
    if vflip {
        image::imageops::flip_vertical_in_place(&mut img);
    }
    let what = path.display().to_string();
    let tex =
        rgba8_mipmapped(gl, &what, [w, h], img.as_raw()).map_err(|e| TextureError::gl(path, e))?;
    Ok((tex, [w, h]))
}

/// An ISF image input's picture as its reference renderer uploads it: the top row up
/// (`UNPACK_FLIP_Y_WEBGL`), clamped at the edges, linear, no mipmaps.
/// Also returns the size.
pub fn load_isf(
    gl: &glow::Context,
    path: &Path,
) -> Result<(glow::Texture, [u32; 2]), TextureError> {
    let (tex, size) = load_with(gl, path, true)?;
    isf_sampling(gl, tex);
    Ok((tex, size))
}

/// An ISF sound input's texture: one row of `width` RGBA8 texels, silent (the waveform's
/// middle, the spectrum's floor), sampled as ISF's images are.
pub fn isf_audio(
    gl: &glow::Context,
    width: usize,
    fft: bool,
) -> Result<glow::Texture, TextureError> {
    let silent = if fft { 0 } else { 128 };
    let texels: Vec<u8> = (0..width)
        .flat_map(|_| [silent, silent, silent, 255])
        .collect();
    let what = "an ISF sound input";
    let tex = rgba8_mipmapped(gl, what, [width as u32, 1], &texels)
        .map_err(|e| TextureError::gl(what, e))?;
    isf_sampling(gl, tex);
    Ok(tex)
}

/// A glslCanvas texture as glslCanvas 0.2.6 uploads it: the top row up, linear, no
/// mipmaps, repeating when both sides are powers of two and clamped otherwise (WebGL 1's
/// rule). Also returns the size (`NAMEResolution`).
pub fn load_glslcanvas(
    gl: &glow::Context,
    path: &Path,
) -> Result<(glow::Texture, [u32; 2]), TextureError> {
    let (tex, size) = load_with(gl, path, true)?;
    let repeat = size.iter().all(|s| s.is_power_of_two());
    sampling(
        gl,
        tex,
        if repeat {
            glow::REPEAT
        } else {
            glow::CLAMP_TO_EDGE
        },
    );
    Ok((tex, size))
}

/// Clamped at the edges, linear, no mipmaps: ISF's reference renderer's textures.
fn isf_sampling(gl: &glow::Context, tex: glow::Texture) {
    sampling(gl, tex, glow::CLAMP_TO_EDGE);
}

/// Linear without mipmaps, wrapping `wrap`.
fn sampling(gl: &glow::Context, tex: glow::Texture, wrap: u32) {
    // SAFETY: our texture on the current context.
    unsafe {
        use glow::HasContext;
        gl.bind_texture(glow::TEXTURE_2D, Some(tex));
        for (p, v) in [
            (glow::TEXTURE_WRAP_S, wrap),
            (glow::TEXTURE_WRAP_T, wrap),
            (glow::TEXTURE_MIN_FILTER, glow::LINEAR),
            (glow::TEXTURE_MAG_FILTER, glow::LINEAR),
        ] {
            gl.tex_parameter_i32(glow::TEXTURE_2D, p, v as i32);
        }
        gl.bind_texture(glow::TEXTURE_2D, None);
    }
}

/// A cubemap channel's faces as a texture, and the side of a face.
pub fn load_cube(
    gl: &glow::Context,
    source: &marchlab_scene::channels::cubemap::CubeSource,
) -> Result<(glow::Texture, u32), TextureError> {
    use marchlab_scene::channels::cubemap::{sky_faces, CubeSource, FACES, SKY_SIDE};
    let (side, faces, what) = match source {
        // Drawn by the project's own pass (Multipass keeps its faces), never loaded.
        CubeSource::Pass => {
            return Err(TextureError::Cube {
                file: PathBuf::from("cube_a.glsl"),
                what: "the Cube A pass draws its faces; there is no image to load".into(),
            })
        }
        CubeSource::Sky => (
            SKY_SIDE,
            sky_faces(SKY_SIDE),
            PathBuf::from("the generated sky"),
        ),
        CubeSource::Faces(files) => {
            let mut faces: [Vec<u8>; 6] = Default::default();
            let mut side = None;
            for (i, file) in files.iter().enumerate() {
                let img = decode(gl, file)?;
                let (w, h) = img.dimensions();
                let cube = |what: String| TextureError::Cube {
                    file: file.clone(),
                    what: format!("{} ({what})", FACES[i]),
                };
                if w != h {
                    return Err(cube(format!("{w}x{h} is not square")));
                }
                match side {
                    Some(s) if s != w => {
                        return Err(cube(format!(
                            "{w}x{h}, where {} is {s}x{s}",
                            files[0].display()
                        )))
                    }
                    _ => side = Some(w),
                }
                faces[i] = img.into_raw();
            }
            (side.unwrap_or(1), faces, files[0].clone())
        }
        CubeSource::Image(file) => {
            let img = decode(gl, file)?;
            let (w, h) = img.dimensions();
            let (side, faces) = marchlab_scene::channels::cube_image::faces(img.as_raw(), w, h)
                .map_err(|what| TextureError::CubeImage {
                    file: file.clone(),
                    what,
                })?;
            (side, faces, file.clone())
        }
    };
    let refs: [&[u8]; 6] = std::array::from_fn(|i| faces[i].as_slice());
    let name = what.display().to_string();
    let tex = marchlab_gpu::texture::cubemap(gl, &name, side, refs)
        .map_err(|e| TextureError::gl(what, e))?;
    Ok((tex, side))
}
