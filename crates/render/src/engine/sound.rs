//! A project's sound pass drawn on the GPU, as Shadertoy renders sound: blocks of 512x512
//! texels into an RGBA32F target, each texel one stereo sample (red left, green right) of
//! `mainSound`, read back in sample order.

use marchlab_gpu::{CameraUniforms, ColorFormat, FrameInputs, Program, Renderer, Target};
use marchlab_shader::{Assembled, UniformType, UniformValue};

use super::BuildError;

/// Texels a block side: 262 144 samples a draw.
const BLOCK: u32 = 512;

/// `seconds` of the sound pass `assembled` (its file `entry`) at Shadertoy's 44 100 samples
/// a second (`iSampleRate`): the stereo samples, in order.
pub fn render_sound(
    gl: &glow::Context,
    assembled: &Assembled,
    entry: &std::path::Path,
    seconds: f64,
) -> Result<Vec<[f32; 2]>, BuildError> {
    let rate = marchlab_scene::shadertoy::sound::SAMPLE_RATE;
    let mut program = Program::build(gl, assembled, entry)?;
    let renderer = Renderer::new(gl)?;
    let target = Target::with(gl, BLOCK, BLOCK, ColorFormat::Rgba32F, false)?;
    let total = (seconds * f64::from(rate)).round() as usize;
    let mut out = Vec::with_capacity(total);
    let per_block = (BLOCK * BLOCK) as usize;
    let mut offset = 0usize;
    while offset < total {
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
            date: marchlab_scene::shadertoy::date::date_now(),
        };
        renderer.draw(gl, &mut program, &target, &f);
        let texels = target.read_color_f32(gl);
        // Read back top row first; sample order is bottom row first.
        let rows: Vec<&[f32]> = texels.chunks_exact((BLOCK * 4) as usize).rev().collect();
        let take = (total - offset).min(per_block);
        out.extend(
            rows.iter()
                .flat_map(|r| r.chunks_exact(4))
                .take(take)
                .map(|t| [t[0], t[1]]),
        );
        offset += per_block;
    }
    program.delete(gl);
    renderer.delete(gl);
    target.delete(gl);
    Ok(out)
}
