//! A pair of RGBA32F cubemaps with a framebuffer per face: one is drawn face by face while
//! the other is read (Shadertoy's Cube A pass, which may read its own previous frame).

use glow::HasContext;

use super::renderer::DrawTarget;
use super::GlError;

/// Two cube textures and their faces' framebuffers; `front` holds the latest finished frame.
pub struct CubePingPong {
    textures: [glow::Texture; 2],
    /// Per half, the framebuffers of faces +X, -X, +Y, -Y, +Z, -Z.
    fbos: [[glow::Framebuffer; 6]; 2],
    front: usize,
    side: u32,
}

/// One face of the back half, drawn into.
pub struct CubeBack<'a> {
    cube: &'a CubePingPong,
    face: usize,
}

impl DrawTarget for CubeBack<'_> {
    fn bind_target(&self, gl: &glow::Context) {
        let fbo = self.cube.fbos[1 - self.cube.front][self.face];
        // SAFETY: our framebuffer on the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
            gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
            gl.viewport(0, 0, self.cube.side as i32, self.cube.side as i32);
        }
    }
    fn has_stats(&self) -> bool {
        false
    }
    fn width(&self) -> u32 {
        self.cube.side
    }
}

impl CubePingPong {
    /// Two cleared RGBA32F cubemaps with `side`-texel faces.
    pub fn new(gl: &glow::Context, side: u32) -> Result<Self, GlError> {
        let what = format!("a {side}x{side} RGBA32F cubemap");
        let mut textures = Vec::new();
        let mut fbos = Vec::new();
        // SAFETY: new objects on the current context; storage sized by GL.
        unsafe {
            gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
            for _ in 0..2 {
                let t = gl.create_texture().map_err(|e| GlError::new(&what, e))?;
                gl.bind_texture(glow::TEXTURE_CUBE_MAP, Some(t));
                for face in 0..6 {
                    gl.tex_image_2d(
                        glow::TEXTURE_CUBE_MAP_POSITIVE_X + face,
                        0,
                        glow::RGBA32F as i32,
                        side as i32,
                        side as i32,
                        0,
                        glow::RGBA,
                        glow::FLOAT,
                        glow::PixelUnpackData::Slice(None),
                    );
                }
                // Complete without mipmaps even where no sampler object overrides.
                gl.tex_parameter_i32(
                    glow::TEXTURE_CUBE_MAP,
                    glow::TEXTURE_MIN_FILTER,
                    glow::LINEAR as i32,
                );
                let mut faces = Vec::new();
                for face in 0..6 {
                    let f = gl
                        .create_framebuffer()
                        .map_err(|e| GlError::new(&what, e))?;
                    gl.bind_framebuffer(glow::FRAMEBUFFER, Some(f));
                    gl.framebuffer_texture_2d(
                        glow::FRAMEBUFFER,
                        glow::COLOR_ATTACHMENT0,
                        glow::TEXTURE_CUBE_MAP_POSITIVE_X + face,
                        Some(t),
                        0,
                    );
                    if gl.check_framebuffer_status(glow::FRAMEBUFFER) != glow::FRAMEBUFFER_COMPLETE
                    {
                        return Err(GlError::new(&what, "a face's framebuffer is incomplete"));
                    }
                    gl.clear_buffer_f32_slice(glow::COLOR, 0, &[0.0; 4]);
                    faces.push(f);
                }
                textures.push(t);
                let faces: [glow::Framebuffer; 6] = faces
                    .try_into()
                    .map_err(|_| GlError::new(&what, "not six faces"))?;
                fbos.push(faces);
            }
            gl.bind_texture(glow::TEXTURE_CUBE_MAP, None);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
        Ok(Self {
            textures: [textures[0], textures[1]],
            fbos: [fbos[0], fbos[1]],
            front: 0,
            side,
        })
    }

    /// The half that holds the latest finished frame.
    pub fn front_texture(&self) -> glow::Texture {
        self.textures[self.front]
    }

    /// Face `face` (GL's order) of the half to draw into.
    pub fn back(&self, face: usize) -> CubeBack<'_> {
        CubeBack {
            cube: self,
            face: face.min(5),
        }
    }

    /// Every face of the back half is finished: it becomes the front.
    pub fn swap(&mut self) {
        self.front = 1 - self.front;
    }

    /// Texels a face side.
    pub fn side(&self) -> u32 {
        self.side
    }

    /// Face `face` of the latest finished frame as floats, rows in the face's memory order
    /// reversed (the last row first), as [`crate::target::read_rgba_f32`] reads.
    pub fn read_face(&self, gl: &glow::Context, face: usize) -> Vec<f32> {
        super::target::read_rgba_f32(
            gl,
            self.fbos[self.front][face.min(5)],
            glow::COLOR_ATTACHMENT0,
            self.side,
            self.side,
        )
    }

    /// Free both halves.
    pub fn delete(&self, gl: &glow::Context) {
        // SAFETY: ours, no longer bound.
        unsafe {
            for half in 0..2 {
                for f in self.fbos[half] {
                    gl.delete_framebuffer(f);
                }
                gl.delete_texture(self.textures[half]);
            }
        }
    }
}
