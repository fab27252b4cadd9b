//! The GL side of a Shadertoy project: one RGBA32F ping-pong pair per buffer at the output
//! size (cleared on resize and on restart), the channel inputs (buffers, images, the
//! keyboard texture) with a sampler object each, and one step of the buffer passes per
//! frame. A pass writes its back texture and the pair swaps at once, so a later pass reads
//! this frame's result and the pass itself or an earlier one the previous frame's.

use std::collections::HashMap;
use std::path::PathBuf;

use glow::HasContext;

use super::renderer::DrawTarget;
use crate::shadertoy::{Channel, Filter, Wrap};

/// Two textures and framebuffers; `front` holds the latest finished frame.
pub struct PingPong {
    textures: [glow::Texture; 2],
    fbos: [glow::Framebuffer; 2],
    front: usize,
    width: u32,
    height: u32,
}

/// The back half of a [`PingPong`], drawn into.
pub struct Back<'a>(&'a PingPong);

impl DrawTarget for Back<'_> {
    fn bind_target(&self, gl: &glow::Context) {
        // SAFETY: our framebuffer on the current context.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(self.0.fbos[1 - self.0.front]));
            gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
            gl.viewport(0, 0, self.0.width as i32, self.0.height as i32);
        }
    }
    fn has_stats(&self) -> bool {
        false
    }
    fn width(&self) -> u32 {
        self.0.width
    }
}

impl PingPong {
    /// Two cleared RGBA32F textures of `width` x `height`.
    pub fn new(gl: &glow::Context, width: u32, height: u32) -> Result<Self, String> {
        // SAFETY: new objects on the current context; storage sized by GL.
        unsafe {
            let mut textures = Vec::new();
            let mut fbos = Vec::new();
            for _ in 0..2 {
                let t = gl.create_texture()?;
                gl.bind_texture(glow::TEXTURE_2D, Some(t));
                gl.tex_image_2d(
                    glow::TEXTURE_2D,
                    0,
                    glow::RGBA32F as i32,
                    width as i32,
                    height as i32,
                    0,
                    glow::RGBA,
                    glow::FLOAT,
                    glow::PixelUnpackData::Slice(None),
                );
                // Complete without mipmaps even where no sampler object overrides.
                gl.tex_parameter_i32(
                    glow::TEXTURE_2D,
                    glow::TEXTURE_MIN_FILTER,
                    glow::LINEAR as i32,
                );
                let f = gl.create_framebuffer()?;
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(f));
                gl.framebuffer_texture_2d(
                    glow::FRAMEBUFFER,
                    glow::COLOR_ATTACHMENT0,
                    glow::TEXTURE_2D,
                    Some(t),
                    0,
                );
                if gl.check_framebuffer_status(glow::FRAMEBUFFER) != glow::FRAMEBUFFER_COMPLETE {
                    return Err(format!("cannot make a {width}x{height} RGBA32F buffer"));
                }
                gl.clear_buffer_f32_slice(glow::COLOR, 0, &[0.0; 4]);
                textures.push(t);
                fbos.push(f);
            }
            gl.bind_texture(glow::TEXTURE_2D, None);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            Ok(Self {
                textures: [textures[0], textures[1]],
                fbos: [fbos[0], fbos[1]],
                front: 0,
                width,
                height,
            })
        }
    }

    /// The half that holds the latest finished frame.
    pub fn front_texture(&self) -> glow::Texture {
        self.textures[self.front]
    }

    /// The half to draw into.
    pub fn back(&self) -> Back<'_> {
        Back(self)
    }

    /// The back half is finished: it becomes the front.
    pub fn swap(&mut self) {
        self.front = 1 - self.front;
    }

    /// Size in pixels.
    pub fn size(&self) -> [u32; 2] {
        [self.width, self.height]
    }

    /// Free both halves.
    pub fn delete(&self, gl: &glow::Context) {
        // SAFETY: ours, no longer bound.
        unsafe {
            for i in 0..2 {
                gl.delete_framebuffer(self.fbos[i]);
                gl.delete_texture(self.textures[i]);
            }
        }
    }

    /// Read the latest finished frame as floats, top row first (tests, screenshots).
    pub fn read(&self, gl: &glow::Context) -> Vec<f32> {
        let (w, h) = (self.width as usize, self.height as usize);
        let mut bytes = vec![0u8; w * h * 16];
        // SAFETY: buffer sized for w*h RGBA32F.
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.fbos[self.front]));
            gl.read_buffer(glow::COLOR_ATTACHMENT0);
            gl.pixel_store_i32(glow::PACK_ALIGNMENT, 4);
            gl.read_pixels(
                0,
                0,
                w as i32,
                h as i32,
                glow::RGBA,
                glow::FLOAT,
                glow::PixelPackData::Slice(Some(&mut bytes)),
            );
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        }
        let rows: Vec<f32> = bytes
            .chunks_exact(4)
            .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
            .collect();
        rows.chunks_exact(w * 4).rev().flatten().copied().collect()
    }
}

/// Shadertoy's keyboard texture: 256x3, rows down / pressed this frame / toggled.
#[derive(Clone, Debug, Default)]
pub struct Keyboard {
    down: Vec<bool>,
    pressed: Vec<bool>,
    toggled: Vec<bool>,
}

impl Keyboard {
    /// Key `code` (JavaScript keyCode, 0..255) went down or up.
    pub fn key(&mut self, code: u8, down: bool) {
        self.ensure();
        let i = usize::from(code);
        if down && !self.down[i] {
            self.pressed[i] = true;
            self.toggled[i] = !self.toggled[i];
        }
        self.down[i] = down;
    }

    fn ensure(&mut self) {
        if self.down.len() != 256 {
            *self = Self {
                down: vec![false; 256],
                pressed: vec![false; 256],
                toggled: vec![false; 256],
            };
        }
    }

    /// The texture rows, row 0 (down) first: 255 for set.
    pub fn texels(&mut self) -> Vec<u8> {
        self.ensure();
        [&self.down, &self.pressed, &self.toggled]
            .iter()
            .flat_map(|row| row.iter().map(|b| if *b { 255 } else { 0 }))
            .collect()
    }

    /// A frame has seen the presses.
    pub fn frame_done(&mut self) {
        self.ensure();
        self.pressed.iter_mut().for_each(|p| *p = false);
    }
}

/// Everything a project's passes read and write besides their programs.
pub struct Multipass {
    buffers: [Option<PingPong>; 4],
    needed: [bool; 4],
    size: [u32; 2],
    last_frame: Option<i32>,
    images: Vec<(PathBuf, bool, glow::Texture, [u32; 2])>,
    keyboard_texture: glow::Texture,
    /// Key state fed to the keyboard texture.
    pub keyboard: Keyboard,
    samplers: HashMap<(Filter, Wrap, bool), glow::Sampler>,
}

/// What one pass binds: sampler names → textures and sampler objects, and the resolutions.
pub struct Inputs {
    /// `iChannelN` → texture.
    pub textures: Vec<(String, glow::Texture)>,
    /// `iChannelN` → sampler object.
    pub samplers: Vec<(String, glow::Sampler)>,
    /// `iChannelResolution`.
    pub resolution: [[f32; 3]; 4],
}

impl Multipass {
    /// Load the images the channels name; `needed` marks the buffers the project has.
    pub fn new(
        gl: &glow::Context,
        needed: [bool; 4],
        channels: &[&[Option<Channel>; 4]],
    ) -> Result<Self, super::texture::TextureError> {
        let mut images = Vec::new();
        for c in channels.iter().flat_map(|c| c.iter().flatten()) {
            if let Channel::Texture { file, vflip, .. } = c {
                if !images.iter().any(|(f, v, _, _)| f == file && v == vflip) {
                    let (t, size) = super::texture::load_with(gl, file, *vflip)?;
                    images.push((file.clone(), *vflip, t, size));
                }
            }
        }
        // SAFETY: a new texture on the current context.
        let keyboard_texture = unsafe {
            let t = gl
                .create_texture()
                .map_err(|cause| super::texture::TextureError::Gl {
                    file: "keyboard".into(),
                    cause,
                })?;
            gl.bind_texture(glow::TEXTURE_2D, Some(t));
            gl.tex_image_2d(
                glow::TEXTURE_2D,
                0,
                glow::R8 as i32,
                256,
                3,
                0,
                glow::RED,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(&[0u8; 768])),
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
            t
        };
        Ok(Self {
            buffers: Default::default(),
            needed,
            size: [0, 0],
            last_frame: None,
            images,
            keyboard_texture,
            keyboard: Keyboard::default(),
            samplers: HashMap::new(),
        })
    }

    /// Buffers at `size`, cleared when it changed; `frame` 0 after a later frame (a
    /// restart) clears them too. Returns whether the passes must run for `frame`.
    pub fn begin(
        &mut self,
        gl: &glow::Context,
        size: [u32; 2],
        frame: i32,
    ) -> Result<bool, String> {
        let restart = self.last_frame.is_some_and(|l| frame < l);
        if size != self.size || restart {
            for b in self.buffers.iter_mut() {
                if let Some(b) = b.take() {
                    b.delete(gl);
                }
            }
            for i in 0..4 {
                if self.needed[i] {
                    self.buffers[i] = Some(PingPong::new(gl, size[0].max(1), size[1].max(1))?);
                }
            }
            self.size = size;
            self.last_frame = None;
        }
        if self.last_frame == Some(frame) {
            return Ok(false);
        }
        self.last_frame = Some(frame);
        let texels = self.keyboard.texels();
        // SAFETY: our texture; data sized 256x3 R8.
        unsafe {
            gl.bind_texture(glow::TEXTURE_2D, Some(self.keyboard_texture));
            gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
            gl.tex_sub_image_2d(
                glow::TEXTURE_2D,
                0,
                0,
                0,
                256,
                3,
                glow::RED,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(&texels)),
            );
            gl.bind_texture(glow::TEXTURE_2D, None);
        }
        Ok(true)
    }

    /// The passes of this frame ran: presses are consumed.
    pub fn end(&mut self) {
        self.keyboard.frame_done();
    }

    /// The back half of buffer `i`, to draw into.
    pub fn back(&self, i: usize) -> Option<Back<'_>> {
        self.buffers[i].as_ref().map(Back)
    }

    /// Buffer `i` finished this frame: its result becomes what readers see.
    pub fn swap(&mut self, i: usize) {
        if let Some(b) = self.buffers[i].as_mut() {
            b.front = 1 - b.front;
        }
    }

    /// Buffer `i`'s latest frame as floats, top row first.
    pub fn read_buffer(&self, gl: &glow::Context, i: usize) -> Option<Vec<f32>> {
        self.buffers.get(i)?.as_ref().map(|b| b.read(gl))
    }

    /// What a pass with these channels binds.
    pub fn inputs(&mut self, gl: &glow::Context, channels: &[Option<Channel>; 4]) -> Inputs {
        let mut out = Inputs {
            textures: Vec::new(),
            samplers: Vec::new(),
            resolution: [[0.0; 3]; 4],
        };
        for (n, c) in channels.iter().enumerate() {
            let name = format!("iChannel{n}");
            let (tex, size, filter, wrap, mips) = match c {
                None => continue,
                Some(Channel::Buffer {
                    index,
                    filter,
                    wrap,
                }) => {
                    let Some(b) = self.buffers[*index].as_ref() else {
                        continue;
                    };
                    (
                        b.textures[b.front],
                        [b.width, b.height],
                        *filter,
                        *wrap,
                        false,
                    )
                }
                Some(Channel::Texture {
                    file,
                    filter,
                    wrap,
                    vflip,
                }) => {
                    let Some((_, _, t, size)) = self
                        .images
                        .iter()
                        .find(|(f, v, _, _)| f == file && v == vflip)
                    else {
                        continue;
                    };
                    (*t, *size, *filter, *wrap, true)
                }
                Some(Channel::Keyboard) => (
                    self.keyboard_texture,
                    [256, 3],
                    Filter::Nearest,
                    Wrap::Clamp,
                    false,
                ),
            };
            out.resolution[n] = [size[0] as f32, size[1] as f32, 1.0];
            if let Some(s) = self.sampler(gl, filter, wrap, mips) {
                out.samplers.push((name.clone(), s));
            }
            out.textures.push((name, tex));
        }
        out
    }

    fn sampler(
        &mut self,
        gl: &glow::Context,
        filter: Filter,
        wrap: Wrap,
        mips: bool,
    ) -> Option<glow::Sampler> {
        let key = (filter, wrap, mips);
        if let Some(s) = self.samplers.get(&key) {
            return Some(*s);
        }
        let (min, mag) = match filter {
            Filter::Nearest => (glow::NEAREST, glow::NEAREST),
            Filter::Mipmap if mips => (glow::LINEAR_MIPMAP_LINEAR, glow::LINEAR),
            _ => (glow::LINEAR, glow::LINEAR),
        };
        let wrap = match wrap {
            Wrap::Clamp => glow::CLAMP_TO_EDGE,
            Wrap::Repeat => glow::REPEAT,
        };
        // SAFETY: a new sampler object on the current context.
        let s = unsafe {
            let s = gl.create_sampler().ok()?;
            gl.sampler_parameter_i32(s, glow::TEXTURE_MIN_FILTER, min as i32);
            gl.sampler_parameter_i32(s, glow::TEXTURE_MAG_FILTER, mag as i32);
            gl.sampler_parameter_i32(s, glow::TEXTURE_WRAP_S, wrap as i32);
            gl.sampler_parameter_i32(s, glow::TEXTURE_WRAP_T, wrap as i32);
            s
        };
        self.samplers.insert(key, s);
        Some(s)
    }

    /// Free every GL object.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: ours, no longer bound.
        unsafe {
            for b in self.buffers.iter().flatten() {
                b.delete(gl);
            }
            for (_, _, t, _) in &self.images {
                gl.delete_texture(*t);
            }
            gl.delete_texture(self.keyboard_texture);
            for s in self.samplers.values() {
                gl.delete_sampler(*s);
            }
        }
    }
}

/// Run the buffer passes of `loaded` once for `base`'s frame (a second draw of the same
/// frame, another sample or tile, reuses them).
pub fn run_buffer_passes(
    gl: &glow::Context,
    renderer: &super::Renderer,
    loaded: &mut crate::engine::Loaded,
    base: &super::FrameInputs,
) {
    let Some(mp) = loaded.multipass.as_mut() else {
        return;
    };
    match mp.begin(gl, base.resolution, base.frame) {
        Ok(true) => {}
        Ok(false) => return,
        Err(e) => {
            eprintln!("warning: {e}");
            return;
        }
    }
    for (i, pass) in loaded.assembly.passes.iter().enumerate() {
        let inputs = mp.inputs(gl, &pass.channels);
        let Some(program) = loaded.program.passes.get_mut(i) else {
            continue;
        };
        let Some(back) = mp.back(pass.buffer) else {
            continue;
        };
        let f = super::FrameInputs {
            tile_offset: [0, 0],
            jitter: [0.0, 0.0],
            accumulate: None,
            band: None,
            textures: &inputs.textures,
            samplers: &inputs.samplers,
            channel_resolution: inputs.resolution,
            ..*base
        };
        renderer.draw(gl, program, &back, &f);
        mp.swap(pass.buffer);
    }
    mp.end();
}

/// Shadertoy's `iDate` now (UTC): year, month (0-based), day, seconds since midnight.
pub fn date_now() -> [f32; 4] {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0);
    let days = (secs / 86_400.0).floor() as i64;
    let (y, m, d) = civil_from_days(days);
    [
        y as f32,
        (m - 1) as f32,
        d as f32,
        (secs - days as f64 * 86_400.0) as f32,
    ]
}

/// Days since 1970-01-01 → (year, month 1..12, day 1..31) (Howard Hinnant's algorithm).
fn civil_from_days(z: i64) -> (i64, i64, i64) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn civil_dates() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(20_436), (2025, 12, 14));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
    }

    #[test]
    fn keyboard_rows() {
        let mut k = Keyboard::default();
        k.key(65, true);
        let t = k.texels();
        assert_eq!((t[65], t[256 + 65], t[512 + 65]), (255, 255, 255));
        k.frame_done();
        k.key(65, false);
        let t = k.texels();
        assert_eq!((t[65], t[256 + 65], t[512 + 65]), (0, 0, 255));
        k.key(65, true);
        assert_eq!(k.texels()[512 + 65], 0, "a second press toggles back");
    }
}
