//! The GL side of a Shadertoy project: one RGBA32F ping-pong pair per buffer at the output
//! size (cleared on resize and on restart), the channel inputs (buffers, images, the
//! keyboard texture) with a sampler object each, and one step of the buffer passes per
//! frame. A pass writes its back texture and the pair swaps at once, so a later pass reads
//! this frame's result and the pass itself or an earlier one the previous frame's. A
//! glslCanvas file's `BUFFER_N` swaps only when the next frame begins, so every program
//! reads it as the last frame left it (glslCanvas's timing); its channels bind as
//! `u_bufferN` / `u_doubleBufferN`.

use std::collections::HashMap;
use std::path::PathBuf;

use glow::HasContext;

use crate::engine::image_file::TextureError;
use marchlab_gpu::cube_pingpong::CubePingPong;
use marchlab_gpu::pingpong::PingPong;
use marchlab_scene::channels::audio::{Audio, WIDTH};
use marchlab_scene::channels::cubemap::CubeSource;
use marchlab_scene::channels::keyboard::Keyboard;
use marchlab_scene::channels::video::{Video, VideoSource};
use marchlab_scene::channels::volume::{Volume, VolumeSource};
use marchlab_scene::channels::{Channel, Filter, Wrap, CUBE_A};

/// Everything a project's passes read and write besides their programs.
pub struct Multipass {
    buffers: [Option<PingPong>; 4],
    /// Cube A's faces, when the project has the pass.
    cube: Option<CubePingPong>,
    /// Buffers A..D and Cube A ([`CUBE_A`]): which passes the project has.
    needed: [bool; 5],
    size: [u32; 2],
    last_frame: Option<i32>,
    images: Vec<(PathBuf, bool, glow::Texture, [u32; 2])>,
    volumes: Vec<(VolumeSource, glow::Texture, [u32; 3])>,
    cubes: Vec<(CubeSource, glow::Texture, u32)>,
    /// Music channels: the file, its samples, their 512x2 audio texture.
    music: Vec<(PathBuf, Audio, glow::Texture)>,
    /// Video channels: the source, its frames, its texture, whether rows are flipped.
    videos: Vec<(VideoSource, Video, glow::Texture, bool)>,
    /// The playback time the audio and video textures show.
    music_time: Option<f32>,
    /// The sound in's 512x2 texture, when a channel reads `mic`.
    mic: Option<glow::Texture>,
    keyboard_texture: glow::Texture,
    /// The VS Code Shader Toy extension's `iKeyboard` (256x4: Shadertoy's rows and released).
    key_rows_texture: glow::Texture,
    /// 1x1 (0, 0, 0, 1): what an empty or unbound channel reads (WebGL's incomplete texture).
    black_texture: glow::Texture,
    /// Key state fed to the keyboard texture.
    pub keyboard: Keyboard,
    samplers: HashMap<(Filter, Wrap, bool), glow::Sampler>,
    /// The sampler each channel slot binds (empty: `iChannelN`).
    names: [String; 4],
    /// Buffers every reader sees as the last frame left them (glslCanvas's `BUFFER_N`):
    /// drawn this frame, they swap when the next frame begins.
    late: [bool; 4],
    /// Late buffers drawn this frame, swapped when the next begins.
    pending: Vec<usize>,
}

/// What one pass binds: sampler names → textures and sampler objects, and the resolutions.
pub struct Inputs {
    /// `iChannelN` → texture and its GL target.
    pub textures: Vec<(String, glow::Texture, u32)>,
    /// `iChannelN` → sampler object.
    pub samplers: Vec<(String, glow::Sampler)>,
    /// `iChannelResolution`.
    pub resolution: [[f32; 3]; 4],
}

impl Multipass {
    /// Load the images the channels name; `needed` marks the buffers and the cube pass the
    /// project has.
    pub fn new(
        gl: &glow::Context,
        needed: [bool; 5],
        channels: &[&[Option<Channel>; 4]],
    ) -> Result<Self, TextureError> {
        let mut images = Vec::new();
        let mut volumes = Vec::new();
        let mut cubes = Vec::new();
        let mut music = Vec::new();
        let mut videos = Vec::new();
        for c in channels.iter().flat_map(|c| c.iter().flatten()) {
            match c {
                Channel::Texture { file, vflip, .. }
                    if !images.iter().any(|(f, v, _, _)| f == file && v == vflip) =>
                {
                    let (t, size) = crate::engine::image_file::load_with(gl, file, *vflip)?;
                    images.push((file.clone(), *vflip, t, size));
                }
                Channel::Cubemap { source, .. }
                    if *source != CubeSource::Pass
                        && !cubes.iter().any(|(s, _, _)| s == source) =>
                {
                    let (t, side) = crate::engine::image_file::load_cube(gl, source)?;
                    cubes.push((source.clone(), t, side));
                }
                Channel::Video { source, vflip, .. }
                    if !videos.iter().any(|(s, _, _, f)| s == source && f == vflip) =>
                {
                    let video = Video::load(source)?;
                    let what = format!("{source:?}");
                    let frame = video.frame_at(0.0);
                    let first = rows(&frame, video.size, *vflip);
                    let [w, h] = video.size;
                    let t = marchlab_gpu::texture::nearest_texture(
                        gl,
                        &what,
                        glow::RGBA,
                        (w, h),
                        &first,
                    )
                    .map_err(|e| TextureError::gl(what.as_str(), e))?;
                    videos.push((source.clone(), video, t, *vflip));
                }
                Channel::Music { file, .. } if !music.iter().any(|(f, _, _)| f == file) => {
                    let audio = Audio::read(file)?;
                    let what = file.display().to_string();
                    let t = marchlab_gpu::texture::nearest_texture(
                        gl,
                        &what,
                        glow::RED,
                        (WIDTH as u32, 2),
                        &audio.texture(0.0),
                    )
                    .map_err(|e| TextureError::gl(file.clone(), e))?;
                    music.push((file.clone(), audio, t));
                }
                Channel::Volume { source, .. } if !volumes.iter().any(|(s, _, _)| s == source) => {
                    let v = Volume::load(source)?;
                    let what = source.to_string();
                    let t = marchlab_gpu::texture::volume(gl, &what, v.size, v.channels, &v.bytes)
                        .map_err(|e| TextureError::gl(what.as_str(), e))?;
                    volumes.push((source.clone(), t, v.size));
                }
                _ => {}
            }
        }
        let texture = |what: &str, format, size, data: &[u8]| {
            marchlab_gpu::texture::nearest_texture(gl, what, format, size, data)
                .map_err(|e| TextureError::gl(what, e))
        };
        let keyboard_texture = texture("keyboard", glow::RED, (256, 3), &[0u8; 768])?;
        let key_rows_texture = texture("keyboard", glow::RED, (256, 4), &[0u8; 1024])?;
        let wants_mic = channels
            .iter()
            .flat_map(|c| c.iter().flatten())
            .any(|c| *c == Channel::Mic);
        let mic = if wants_mic {
            Some(texture(
                "mic",
                glow::RED,
                (WIDTH as u32, 2),
                &marchlab_scene::channels::audio::texture_of(&[]),
            )?)
        } else {
            None
        };
        // What an empty or unbound channel reads: (0, 0, 0, 1), WebGL's incomplete texture.
        let black_texture = texture("empty channel", glow::RGBA, (1, 1), &[0, 0, 0, 255])?;
        Ok(Self {
            buffers: Default::default(),
            cube: None,
            needed,
            size: [0, 0],
            last_frame: None,
            images,
            volumes,
            cubes,
            music,
            videos,
            music_time: None,
            mic,
            keyboard_texture,
            key_rows_texture,
            black_texture,
            keyboard: Keyboard::default(),
            samplers: HashMap::new(),
            names: Default::default(),
            late: [false; 4],
            pending: Vec::new(),
        })
    }

    /// Bind channel slot k as `names[k]` (empty: `iChannelk`); `late[k]`: every program
    /// reads buffer k as the last frame left it (glslCanvas's timing).
    pub fn with_names(mut self, names: [String; 4], late: [bool; 4]) -> Self {
        self.names = names;
        self.late = late;
        self
    }

    /// Buffers at `size`, cleared when it changed; `frame` 0 after a later frame (a
    /// restart) clears them too. Returns whether the passes must run for `frame`.
    pub fn begin(
        &mut self,
        gl: &glow::Context,
        size: [u32; 2],
        frame: i32,
        time: f32,
    ) -> Result<bool, marchlab_gpu::GlError> {
        let restart = self.last_frame.is_some_and(|l| frame < l);
        if size != self.size || restart {
            for b in self.buffers.iter_mut() {
                if let Some(b) = b.take() {
                    b.delete(gl);
                }
            }
            if let Some(c) = self.cube.take() {
                c.delete(gl);
            }
            self.pending.clear();
            for i in 0..4 {
                if self.needed[i] {
                    self.buffers[i] = Some(PingPong::new(gl, size[0].max(1), size[1].max(1))?);
                }
            }
            if self.needed[CUBE_A] {
                self.cube = Some(CubePingPong::new(gl, cube_side(size))?);
            }
            self.size = size;
            self.last_frame = None;
        }
        if self.music_time != Some(time) {
            self.music_time = Some(time);
            for (_, video, t, vflip) in &self.videos {
                let [w, h] = video.size;
                let frame = video.frame_at(f64::from(time));
                let texels = rows(&frame, video.size, *vflip);
                // SAFETY: our texture; data sized w*h RGBA8.
                unsafe {
                    gl.bind_texture(glow::TEXTURE_2D, Some(*t));
                    gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
                    gl.tex_sub_image_2d(
                        glow::TEXTURE_2D,
                        0,
                        0,
                        0,
                        w as i32,
                        h as i32,
                        glow::RGBA,
                        glow::UNSIGNED_BYTE,
                        glow::PixelUnpackData::Slice(Some(&texels)),
                    );
                }
            }
            for (_, audio, t) in &self.music {
                upload_audio(gl, *t, &audio.texture(f64::from(time)));
            }
        }
        if self.last_frame == Some(frame) {
            return Ok(false);
        }
        self.last_frame = Some(frame);
        for i in std::mem::take(&mut self.pending) {
            self.swap(i);
        }
        let texels = self.keyboard.texels_with_released();
        for (t, rows) in [(self.keyboard_texture, 3), (self.key_rows_texture, 4)] {
            // SAFETY: our texture; data sized 256 x rows R8 (the first rows of `texels`).
            unsafe {
                gl.bind_texture(glow::TEXTURE_2D, Some(t));
                gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
                gl.tex_sub_image_2d(
                    glow::TEXTURE_2D,
                    0,
                    0,
                    0,
                    256,
                    rows,
                    glow::RED,
                    glow::UNSIGNED_BYTE,
                    glow::PixelUnpackData::Slice(Some(&texels[..256 * rows as usize])),
                );
                gl.bind_texture(glow::TEXTURE_2D, None);
            }
        }
        Ok(true)
    }

    /// The passes of this frame ran: presses are consumed.
    pub fn end(&mut self) {
        self.keyboard.frame_done();
    }

    /// Cube A's faces, when the project has the pass.
    pub fn cube(&self) -> Option<&CubePingPong> {
        self.cube.as_ref()
    }

    /// The back half of buffer `i`, to draw into.
    pub fn back(&self, i: usize) -> Option<marchlab_gpu::pingpong::Back<'_>> {
        self.buffers.get(i)?.as_ref().map(PingPong::back)
    }

    /// Pass `i` (a buffer, or Cube A) finished this frame: its result becomes what readers
    /// see.
    pub fn swap(&mut self, i: usize) {
        if i == CUBE_A {
            if let Some(c) = self.cube.as_mut() {
                c.swap();
            }
        } else if let Some(b) = self.buffers.get_mut(i).and_then(Option::as_mut) {
            b.swap();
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
            let name = match self.names[n].as_str() {
                "" => format!("iChannel{n}"),
                named => named.to_string(),
            };
            let (tex, size, filter, wrap, mips, target) = match c {
                // Bound to black, so the sampler does not read whatever unit 0 holds.
                None | Some(Channel::Empty { .. }) => {
                    out.textures
                        .push((name, self.black_texture, glow::TEXTURE_2D));
                    continue;
                }
                Some(Channel::Buffer {
                    index,
                    filter,
                    wrap,
                }) => {
                    let Some(b) = self.buffers[*index].as_ref() else {
                        continue;
                    };
                    let [w, h] = b.size();
                    (
                        b.front_texture(),
                        [w, h, 1],
                        *filter,
                        *wrap,
                        false,
                        glow::TEXTURE_2D,
                    )
                }
                Some(Channel::Texture {
                    file,
                    filter,
                    wrap,
                    vflip,
                    ..
                }) => {
                    let Some((_, _, t, size)) = self
                        .images
                        .iter()
                        .find(|(f, v, _, _)| f == file && v == vflip)
                    else {
                        continue;
                    };
                    let [w, h] = *size;
                    (*t, [w, h, 1], *filter, *wrap, true, glow::TEXTURE_2D)
                }
                Some(Channel::Cubemap { source, filter, .. }) => {
                    let pass = self.cube.as_ref().filter(|_| *source == CubeSource::Pass);
                    let found = pass.map(|c| (c.front_texture(), c.side())).or_else(|| {
                        let (_, t, side) = self.cubes.iter().find(|(s, _, _)| s == source)?;
                        Some((*t, *side))
                    });
                    let Some((t, side)) = found else {
                        continue;
                    };
                    let face = [side, side, 1];
                    // Shadertoy's cubemaps clamp (a direction never leaves the cube); a pass's
                    // faces have no mipmaps.
                    let mips = *source != CubeSource::Pass;
                    (t, face, *filter, Wrap::Clamp, mips, glow::TEXTURE_CUBE_MAP)
                }
                Some(Channel::Volume {
                    source,
                    filter,
                    wrap,
                }) => {
                    let Some((_, t, size)) = self.volumes.iter().find(|(s, _, _)| s == source)
                    else {
                        continue;
                    };
                    (*t, *size, *filter, *wrap, true, glow::TEXTURE_3D)
                }
                Some(Channel::Video {
                    source,
                    filter,
                    wrap,
                    vflip,
                    ..
                }) => {
                    let found = self
                        .videos
                        .iter()
                        .find(|(s, _, _, f)| s == source && f == vflip);
                    let Some((_, video, t, _)) = found else {
                        continue;
                    };
                    let [w, h] = video.size;
                    (*t, [w, h, 1], *filter, *wrap, false, glow::TEXTURE_2D)
                }
                Some(Channel::Music { file, .. }) => {
                    let Some((_, _, t)) = self.music.iter().find(|(f, _, _)| f == file) else {
                        continue;
                    };
                    let size = [WIDTH as u32, 2, 1];
                    (
                        *t,
                        size,
                        Filter::Linear,
                        Wrap::Clamp,
                        false,
                        glow::TEXTURE_2D,
                    )
                }
                Some(Channel::Mic) => {
                    let Some(t) = self.mic else { continue };
                    (
                        t,
                        [WIDTH as u32, 2, 1],
                        Filter::Linear,
                        Wrap::Clamp,
                        false,
                        glow::TEXTURE_2D,
                    )
                }
                Some(Channel::Keyboard) => (
                    self.keyboard_texture,
                    [256, 3, 1],
                    Filter::Nearest,
                    Wrap::Clamp,
                    false,
                    glow::TEXTURE_2D,
                ),
            };
            out.resolution[n] = size.map(|v| v as f32);
            if let Some(s) = self.sampler(gl, filter, wrap, mips) {
                out.samplers.push((name.clone(), s));
            }
            out.textures.push((name, tex, target));
        }
        // What a VS Code Shader Toy file's `#iKeyboard` functions read (unused elsewhere).
        out.textures
            .push(("iKeyboard".into(), self.key_rows_texture, glow::TEXTURE_2D));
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
            gl.sampler_parameter_i32(s, glow::TEXTURE_WRAP_R, wrap as i32);
            s
        };
        self.samplers.insert(key, s);
        Some(s)
    }

    /// Whether a channel reads the sound in.
    pub fn wants_mic(&self) -> bool {
        self.mic.is_some()
    }

    /// The sound in's texture for the next frames: 512 bytes of spectrum, 512 of waveform.
    pub fn set_mic(&mut self, gl: &glow::Context, texels: &[u8]) {
        if let Some(t) = self.mic {
            upload_audio(gl, t, texels);
        }
    }

    /// Free every GL object.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: ours, no longer bound.
        unsafe {
            for b in self.buffers.iter().flatten() {
                b.delete(gl);
            }
            if let Some(c) = &self.cube {
                c.delete(gl);
            }
            for (_, _, t, _) in &self.images {
                gl.delete_texture(*t);
            }
            for (_, _, t) in &self.music {
                gl.delete_texture(*t);
            }
            for (_, _, t, _) in &self.videos {
                gl.delete_texture(*t);
            }
            let volumes = self.volumes.iter().map(|(_, t, _)| t);
            for t in volumes.chain(self.cubes.iter().map(|(_, t, _)| t)) {
                gl.delete_texture(*t);
            }
            gl.delete_texture(self.keyboard_texture);
            gl.delete_texture(self.key_rows_texture);
            if let Some(t) = self.mic {
                gl.delete_texture(t);
            }
            gl.delete_texture(self.black_texture);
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
    renderer: &marchlab_gpu::Renderer,
    loaded: &mut crate::engine::Loaded,
    base: &marchlab_gpu::FrameInputs,
) -> Result<(), super::RenderWarning> {
    let Some(mp) = loaded.multipass.as_mut() else {
        return Ok(());
    };
    match mp.begin(gl, base.resolution, base.frame, base.time) {
        Ok(true) => {}
        Ok(false) => return Ok(()),
        Err(e) => {
            let file = loaded
                .assembly
                .passes
                .first()
                .map(|p| p.file.clone())
                .unwrap_or_else(|| loaded.assembly.entry.clone());
            return Err(super::RenderWarning::buffers(file, &e));
        }
    }
    for (i, pass) in loaded.assembly.passes.iter().enumerate() {
        let mut inputs = mp.inputs(gl, &pass.channels);
        // A glslCanvas file's own pictures (`u_tex0`) are bound in its buffer passes too.
        inputs.textures.extend(
            loaded
                .textures
                .iter()
                .map(|(n, t)| (n.clone(), *t, glow::TEXTURE_2D)),
        );
        let Some(program) = loaded.program.passes.get_mut(i) else {
            continue;
        };
        if pass.buffer == CUBE_A {
            draw_cube_faces(gl, renderer, program, mp, &inputs, base);
            mp.swap(CUBE_A);
            continue;
        }
        let Some(back) = mp.back(pass.buffer) else {
            continue;
        };
        let f = marchlab_gpu::FrameInputs {
            tile_offset: [0, 0],
            jitter: [0.0, 0.0],
            accumulate: None,
            band: None,
            quads: &[],
            textures: &inputs.textures,
            samplers: &inputs.samplers,
            channel_resolution: inputs.resolution,
            ..*base
        };
        renderer.draw(gl, program, &back, &f);
        if mp.late.get(pass.buffer).copied().unwrap_or(false) {
            mp.pending.push(pass.buffer);
        } else {
            mp.swap(pass.buffer);
        }
    }
    mp.end();
    Ok(())
}

/// The side of Cube A's faces for output `size`: Shadertoy's 1024, or the output's longer
/// side when smaller (faces scale with the project, as buffers do).
pub fn cube_side(size: [u32; 2]) -> u32 {
    size[0].max(size[1]).clamp(1, 1024)
}

/// Draw Cube A's six faces into its back half, each with `uCubeFace` set.
fn draw_cube_faces(
    gl: &glow::Context,
    renderer: &marchlab_gpu::Renderer,
    program: &mut marchlab_gpu::Program,
    mp: &Multipass,
    inputs: &Inputs,
    base: &marchlab_gpu::FrameInputs,
) {
    use marchlab_shader::{UniformType, UniformValue};
    let Some(cube) = mp.cube() else {
        return;
    };
    for face in 0..6 {
        let uniforms = [(
            "uCubeFace".to_string(),
            UniformType::Int,
            UniformValue::Int(face as i64),
        )];
        let f = marchlab_gpu::FrameInputs {
            resolution: [cube.side(), cube.side()],
            tile_offset: [0, 0],
            jitter: [0.0, 0.0],
            accumulate: None,
            band: None,
            quads: &[],
            uniforms: &uniforms,
            textures: &inputs.textures,
            samplers: &inputs.samplers,
            channel_resolution: inputs.resolution,
            ..*base
        };
        renderer.draw(gl, program, &cube.back(face), &f);
    }
}

/// A frame (top row first) as uploaded: rows reversed when `vflip` puts its top at v = 1.
fn rows(frame: &[u8], [w, _]: [u32; 2], vflip: bool) -> std::borrow::Cow<'_, [u8]> {
    if !vflip {
        return frame.into();
    }
    let flipped: Vec<u8> = frame
        .chunks_exact((w * 4) as usize)
        .rev()
        .flatten()
        .copied()
        .collect();
    flipped.into()
}

/// Put a 512x2 audio texture's texels (spectrum, then waveform) into `t`.
fn upload_audio(gl: &glow::Context, t: glow::Texture, texels: &[u8]) {
    if texels.len() != 2 * WIDTH {
        return;
    }
    // SAFETY: our texture; data sized 512x2 R8.
    unsafe {
        gl.bind_texture(glow::TEXTURE_2D, Some(t));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        gl.tex_sub_image_2d(
            glow::TEXTURE_2D,
            0,
            0,
            0,
            WIDTH as i32,
            2,
            glow::RED,
            glow::UNSIGNED_BYTE,
            glow::PixelUnpackData::Slice(Some(texels)),
        );
    }
}
