//! Draw one frame of a [`Program`] into a [`Target`]: standard Shadertoy uniforms, the
//! camera, slider values and textures, then a full-screen triangle.

use glow::HasContext;

use super::program::Program;
use super::target::Target;
use marchlab_shader::{UniformType, UniformValue};

/// The camera as the shader reads it (`uCamPos`, `uCamRot`, `uCamTanHalfFov`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CameraUniforms {
    /// World-space position.
    pub position: [f32; 3],
    /// `world_from_view`, column-major.
    pub world_from_view: [f32; 9],
    /// tan(vertical field of view / 2).
    pub tan_half_fov: f32,
}

/// Everything a frame depends on besides the program.
pub struct FrameInputs<'a> {
    /// Full image size in pixels (a tile renders a part of it).
    pub resolution: [u32; 2],
    /// Pixel offset of the target within the full image (tiles).
    pub tile_offset: [u32; 2],
    /// Subpixel offset of this sample, pixels (`uJitter`).
    pub jitter: [f32; 2],
    /// Blend into the target's running mean with this weight of the new sample (1/(n+1)
    /// for sample n), instead of overwriting it.
    pub accumulate: Option<f32>,
    /// Draw only target rows `[y0, y1)` (counted from the bottom): a band of a sample.
    pub band: Option<[u32; 2]>,
    /// Cover only these rectangles (x0, y0, x1, y1 in clip space; empty: the viewport). The
    /// target is not cleared first then: pixels outside keep what they held.
    pub quads: &'a [[f32; 4]],
    /// Seconds since start.
    pub time: f32,
    /// Seconds since the last frame.
    pub time_delta: f32,
    /// Frame counter.
    pub frame: i32,
    /// Shadertoy `iMouse`.
    pub mouse: [f32; 4],
    /// The camera.
    pub camera: CameraUniforms,
    /// Slider values by name.
    pub uniforms: &'a [(String, UniformType, UniformValue)],
    /// Sampler name → texture and its GL target (`TEXTURE_2D`, `TEXTURE_3D`, …).
    pub textures: &'a [(String, glow::Texture, u32)],
    /// Sampler name → sampler object (filter and wrap of a Shadertoy channel).
    pub samplers: &'a [(String, glow::Sampler)],
    /// Shadertoy `iChannelResolution`.
    pub channel_resolution: [[f32; 3]; 4],
    /// Shadertoy `iDate`: year, month (0-based), day, seconds since midnight (UTC).
    pub date: [f32; 4],
    /// The beat and the builds' state (`uBeat`, `uCompileFailures`, …).
    pub stage: super::stage::StageUniforms,
}

/// What a frame can be drawn into.
pub trait DrawTarget {
    /// Bind for drawing, viewport over the whole target.
    fn bind_target(&self, gl: &glow::Context);
    /// Whether attachment 1 holds statistics (cleared before the draw).
    fn has_stats(&self) -> bool;
    /// Width in pixels.
    fn width(&self) -> u32;
}

impl DrawTarget for Target {
    fn bind_target(&self, gl: &glow::Context) {
        self.bind(gl);
    }
    fn has_stats(&self) -> bool {
        Target::has_stats(self)
    }
    fn width(&self) -> u32 {
        self.width
    }
}

/// Owns the vertex array the full-screen triangle needs (a GLSL 3.30 / ES 3.00 vertex stage
/// makes it from `gl_VertexID`; an ES 1.00 one reads it from the array's one buffer);
/// stateless otherwise.
pub struct Renderer {
    vao: glow::VertexArray,
    triangle: glow::Buffer,
}

impl Renderer {
    /// Create on the current context.
    pub fn new(gl: &glow::Context) -> Result<Self, super::GlError> {
        let err = |e| super::GlError::new("the vertex array", e);
        // SAFETY: a vertex array and its buffer on the current context.
        unsafe {
            let vao = gl.create_vertex_array().map_err(err)?;
            let triangle = gl.create_buffer().map_err(err)?;
            gl.bind_vertex_array(Some(vao));
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(triangle));
            let corners: [f32; 6] = [-1.0, -1.0, 3.0, -1.0, -1.0, 3.0];
            let bytes: Vec<u8> = corners.iter().flat_map(|v| v.to_ne_bytes()).collect();
            gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
            point_at(gl, triangle);
            gl.enable_vertex_attrib_array(super::program::POSITION_ATTRIBUTE);
            gl.bind_vertex_array(None);
            gl.bind_buffer(glow::ARRAY_BUFFER, None);
            Ok(Self { vao, triangle })
        }
    }

    /// Draw one frame into `target` (does not wait for the GPU).
    pub fn draw(
        &self,
        gl: &glow::Context,
        program: &mut Program,
        target: &dyn DrawTarget,
        f: &FrameInputs,
    ) {
        target.bind_target(gl);
        set_state(gl, target, f);
        // SAFETY: program, VAO and target belong to the current context.
        unsafe {
            gl.use_program(Some(program.raw));
            set_shadertoy_uniforms(gl, program, f);
            f.stage.set(gl, program);
            set_user_uniforms(gl, program, f.uniforms);
            bind_textures(gl, program, f);
            // A draw over some rectangles leaves the rest as it was: clearing a whole
            // target costs llvmpipe ~1 ms at 512x350, more than a few tiles of the scene.
            let whole = f.quads.is_empty();
            if f.accumulate.is_none() && whole {
                gl.clear_buffer_f32_slice(glow::COLOR, 0, &[0.0, 0.0, 0.0, 1.0]);
            }
            if target.has_stats() && whole {
                gl.clear_buffer_f32_slice(glow::COLOR, 1, &[0.0; 4]);
            }
            // gl_FragColor goes to every draw buffer: keep an ES 1.00 program's off the stats.
            let colour_only = program.es1 && target.has_stats();
            if colour_only {
                gl.draw_buffers(&[glow::COLOR_ATTACHMENT0, glow::NONE]);
            }
            gl.bind_vertex_array(Some(self.vao));
            if let Some(corners) = program.corners.filter(|_| whole) {
                point_at(gl, corners);
                gl.draw_arrays(glow::TRIANGLES, 0, 6);
                point_at(gl, self.triangle);
            } else {
                let locations = [
                    program.location(gl, "uQuads"),
                    program.location(gl, "uQuadRects"),
                ];
                super::program::draw_covering(gl, locations, f.quads);
            }
            if colour_only {
                gl.draw_buffers(&[glow::COLOR_ATTACHMENT0, glow::COLOR_ATTACHMENT1]);
            }
            gl.bind_vertex_array(None);
            gl.disable(glow::BLEND);
            gl.disable(glow::SCISSOR_TEST);
            for unit in 0..f.textures.len() {
                gl.bind_sampler(unit as u32, None);
            }
            gl.active_texture(glow::TEXTURE0);
        }
    }

    /// Free the vertex array.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: ours, unbound.
        unsafe {
            gl.delete_vertex_array(self.vao);
            gl.delete_buffer(self.triangle);
        }
    }
}

/// The bound vertex array's position attribute reads (x, y) pairs from `buffer`.
///
/// # Safety
/// A vertex array is bound on the current context, and `buffer` is of it (or shared with it).
unsafe fn point_at(gl: &glow::Context, buffer: glow::Buffer) {
    // SAFETY: as the caller promised.
    unsafe {
        gl.bind_buffer(glow::ARRAY_BUFFER, Some(buffer));
        let at = super::program::POSITION_ATTRIBUTE;
        gl.vertex_attrib_pointer_f32(at, 2, glow::FLOAT, false, 0, 0);
        gl.bind_buffer(glow::ARRAY_BUFFER, None);
    }
}

/// Blend, scissor and the rest of the fixed-function state a frame is drawn with: reset what
/// another pass (egui) may have left on.
fn set_state(gl: &glow::Context, target: &dyn DrawTarget, f: &FrameInputs) {
    // SAFETY: state of the current context.
    unsafe {
        gl.disable(glow::SCISSOR_TEST);
        gl.disable(glow::BLEND);
        if let Some(w) = f.accumulate {
            // mean' = w * sample + (1 - w) * mean, colour only; stats are overwritten.
            gl.enable_draw_buffer(glow::BLEND, 0);
            gl.blend_color(0.0, 0.0, 0.0, w);
            gl.blend_func(glow::CONSTANT_ALPHA, glow::ONE_MINUS_CONSTANT_ALPHA);
            gl.blend_equation(glow::FUNC_ADD);
        }
        gl.disable(glow::DEPTH_TEST);
        gl.disable(glow::CULL_FACE);
        gl.disable(glow::FRAMEBUFFER_SRGB);
        gl.color_mask(true, true, true, true);
        if let Some([y0, y1]) = f.band {
            gl.enable(glow::SCISSOR_TEST);
            gl.scissor(
                0,
                y0 as i32,
                target.width() as i32,
                y1.saturating_sub(y0) as i32,
            );
        }
    }
}

/// Set a float uniform of 1–4 components or a 3x3 matrix, when the program has it.
fn set_f(gl: &glow::Context, p: &mut Program, name: &str, v: &[f32]) {
    if let Some(loc) = p.location(gl, name) {
        // SAFETY: the program is in use on the current context.
        unsafe {
            match v.len() {
                1 => gl.uniform_1_f32(Some(&loc), v[0]),
                2 => gl.uniform_2_f32(Some(&loc), v[0], v[1]),
                3 => gl.uniform_3_f32(Some(&loc), v[0], v[1], v[2]),
                4 => gl.uniform_4_f32(Some(&loc), v[0], v[1], v[2], v[3]),
                9 => gl.uniform_matrix_3_f32_slice(Some(&loc), false, v),
                _ => {}
            }
        }
    }
}

/// Shadertoy's inputs (`iResolution`, `iTime`, …), the tile, the jitter and the camera.
/// What glslCanvas (The Book of Shaders) and GLSL Sandbox set, in their units, for a GLSL
/// ES 1.00 program (only there: `time` or `mouse` may be a marchlab slider's name).
fn set_es1_uniforms(gl: &glow::Context, program: &mut Program, f: &FrameInputs) {
    let [w, h] = f.resolution.map(|v| v as f32);
    set_f(gl, program, "u_resolution", &[w, h]);
    set_f(gl, program, "u_time", &[f.time]);
    set_f(gl, program, "u_delta", &[f.time_delta]);
    set_f(gl, program, "u_mouse", &f.mouse[..2]);
    set_f(gl, program, "u_date", &f.date);
    let aspect = w / h.max(1.0);
    set_f(gl, program, "resolution", &[w, h]);
    set_f(gl, program, "time", &[f.time]);
    // The sandbox's mouse starts in the middle: (0.5, 0.5) until it moves.
    let mouse = if f.mouse == [0.0; 4] {
        [0.5, 0.5]
    } else {
        [f.mouse[0] / w.max(1.0), f.mouse[1] / h.max(1.0)]
    };
    set_f(gl, program, "mouse", &mouse);
    set_f(gl, program, "surfaceSize", &[aspect, 1.0]);
    set_f(gl, program, "marchlab_Aspect", &[aspect]);
    // ISF's, as its reference renderer sets them (one pass: PASSINDEX 0).
    set_f(gl, program, "RENDERSIZE", &[w, h]);
    set_f(gl, program, "TIME", &[f.time]);
    set_f(gl, program, "TIMEDELTA", &[f.time_delta]);
    set_f(gl, program, "DATE", &f.date);
    set_i(gl, program, "FRAMEINDEX", f.frame);
    set_i(gl, program, "PASSINDEX", 0);
}

/// Set an int uniform, when the program has it.
fn set_i(gl: &glow::Context, p: &mut Program, name: &str, v: i32) {
    if let Some(loc) = p.location(gl, name) {
        // SAFETY: the program is in use on the current context.
        unsafe { gl.uniform_1_i32(Some(&loc), v) };
    }
}

fn set_shadertoy_uniforms(gl: &glow::Context, program: &mut Program, f: &FrameInputs) {
    let [w, h] = f.resolution.map(|v| v as f32);
    set_f(gl, program, "iResolution", &[w, h, 1.0]);
    set_f(gl, program, "iTime", &[f.time]);
    set_f(gl, program, "iTimeDelta", &[f.time_delta]);
    set_f(gl, program, "iMouse", &f.mouse);
    set_f(gl, program, "uTileOffset", &f.tile_offset.map(|v| v as f32));
    set_f(gl, program, "uJitter", &f.jitter);
    set_f(gl, program, "iDate", &f.date);
    set_f(gl, program, "iSampleRate", &[44100.0]);
    let frame_rate = if f.time_delta > 0.0 {
        1.0 / f.time_delta
    } else {
        60.0
    };
    set_f(gl, program, "iFrameRate", &[frame_rate]);
    if program.es1 {
        set_es1_uniforms(gl, program, f);
    }
    // SAFETY: the program is in use on the current context.
    unsafe {
        if let Some(loc) = program.location(gl, "iChannelTime") {
            gl.uniform_1_f32_slice(Some(&loc), &[f.time; 4]);
        }
        if let Some(loc) = program.location(gl, "iChannelResolution") {
            gl.uniform_3_f32_slice(Some(&loc), f.channel_resolution.as_flattened());
        }
        if let Some(loc) = program.location(gl, "iFrame") {
            gl.uniform_1_i32(Some(&loc), f.frame);
        }
    }
    let cam = f.camera;
    set_f(gl, program, "uCamPos", &cam.position);
    set_f(gl, program, "uCamRot", &cam.world_from_view);
    set_f(gl, program, "uCamTanHalfFov", &[cam.tan_half_fov]);
}

/// The sliders' values; ints and bools as the shader declares them.
fn set_user_uniforms(
    gl: &glow::Context,
    program: &mut Program,
    uniforms: &[(String, UniformType, UniformValue)],
) {
    for (name, ty, value) in uniforms {
        let Some(loc) = program.location(gl, name) else {
            continue;
        };
        let values = value.as_f32s();
        // SAFETY: the program is in use on the current context.
        unsafe {
            match (ty, values.first()) {
                (UniformType::Int, Some(v)) => gl.uniform_1_i32(Some(&loc), v.round() as i32),
                (UniformType::Bool, Some(v)) => gl.uniform_1_i32(Some(&loc), i32::from(*v != 0.0)),
                _ => set_f(gl, program, name, &values),
            }
        }
    }
}

/// Each texture on its own unit, with its channel's sampler object when it has one.
fn bind_textures(gl: &glow::Context, program: &mut Program, f: &FrameInputs) {
    for (unit, (name, tex, target)) in f.textures.iter().enumerate() {
        // SAFETY: textures and samplers belong to the current context.
        unsafe {
            gl.active_texture(glow::TEXTURE0 + unit as u32);
            gl.bind_texture(*target, Some(*tex));
            let sampler = f.samplers.iter().find(|(n, _)| n == name).map(|(_, s)| *s);
            gl.bind_sampler(unit as u32, sampler);
            if let Some(loc) = program.location(gl, name) {
                gl.uniform_1_i32(Some(&loc), unit as i32);
            }
        }
    }
}
