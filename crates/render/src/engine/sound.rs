//! A project's sound pass drawn on the GPU, as Shadertoy renders sound: blocks of 512x512
//! texels into an RGBA32F target, each texel one stereo sample (red left, green right) of
//! `mainSound`, read back in sample order. The window draws a block at a time as playback
//! nears the end of what it has; `render --sound` draws them all.

use marchlab_gpu::{CameraUniforms, ColorFormat, FrameInputs, Program, Renderer, Target};
use marchlab_shader::{Assembled, UniformType, UniformValue};

use super::BuildError;

/// Texels a block side.
const BLOCK: u32 = 512;

/// Samples a block: 262 144, about 5.9 s.
pub const BLOCK_SAMPLES: usize = (BLOCK * BLOCK) as usize;

/// A built sound pass and its target.
pub struct SoundPass {
    program: Program,
    renderer: Renderer,
    target: Target,
}

impl SoundPass {
    /// Build the sound pass `assembled` (its file `entry`).
    pub fn new(
        gl: &glow::Context,
        assembled: &Assembled,
        entry: &std::path::Path,
    ) -> Result<Self, BuildError> {
        let program = Program::build(gl, assembled, entry)?;
        let renderer = Renderer::new(gl)?;
        let target = Target::with(gl, BLOCK, BLOCK, ColorFormat::Rgba32F, false)?;
        Ok(Self {
            program,
            renderer,
            target,
        })
    }

    /// The block of stereo samples starting at sample `offset`, in order.
    pub fn block(&mut self, gl: &glow::Context, offset: usize) -> Vec<[f32; 2]> {
        let uniforms = [(
            "uSoundOffset".to_string(),
            UniformType::Int,
            UniformValue::Int(offset as i64),
        )];
        let f = FrameInputs {
            resolution: [BLOCK, BLOCK],
            tile_offset: [0, 0],
            jitter: [0.0, 0.0],
            accumulate: None,
            band: None,
            quads: &[],
            time: 0.0,
            time_delta: 0.0,
            frame: 0,
            mouse: [0.0; 4],
            camera: CameraUniforms::default(),
            uniforms: &uniforms,
            textures: &[],
            samplers: &[],
            channel_resolution: [[0.0; 3]; 4],
            date: marchlab_scene::channels::date::date_now(),
            stage: marchlab_gpu::stage::StageUniforms::default(),
        };
        self.renderer.draw(gl, &mut self.program, &self.target, &f);
        let texels = self.target.read_color_f32(gl);
        // Read back top row first; sample order is bottom row first.
        texels
            .chunks_exact((BLOCK * 4) as usize)
            .rev()
            .flat_map(|r| r.chunks_exact(4))
            .map(|t| [t[0], t[1]])
            .collect()
    }

    /// Free its GL objects.
    pub fn delete(self, gl: &glow::Context) {
        self.program.delete(gl);
        self.renderer.delete(gl);
        self.target.delete(gl);
    }
}

/// `seconds` of the sound pass `assembled` (its file `entry`) at Shadertoy's 44 100 samples
/// a second (`iSampleRate`): the stereo samples, in order.
pub fn render_sound(
    gl: &glow::Context,
    assembled: &Assembled,
    entry: &std::path::Path,
    seconds: f64,
) -> Result<Vec<[f32; 2]>, BuildError> {
    let rate = marchlab_scene::dialects::shadertoy::sound::SAMPLE_RATE;
    let mut pass = SoundPass::new(gl, assembled, entry)?;
    let total = (seconds * f64::from(rate)).round() as usize;
    let mut out = Vec::with_capacity(total);
    while out.len() < total {
        let mut block = pass.block(gl, out.len());
        block.truncate(total - out.len());
        out.extend(block);
    }
    pass.delete(gl);
    Ok(out)
}
