//! `marchlab render --project DIR --sound out.wav [--seconds S]`: the project's sound pass
//! drawn on the GPU (`marchlab_render::engine::sound`) and written as a WAV.

use std::path::Path;

use anyhow::{Context, Result};
use marchlab_gpu::HeadlessContext;
use marchlab_scene::dialects::shadertoy::sound::{assemble_sound, SAMPLE_RATE, SOUND};
use marchlab_scene::scene::Project;

/// Render `seconds` of `dir`'s sound pass into `wav`.
pub fn run(project: &Project, dir: &Path, wav: &Path, seconds: f64) -> Result<()> {
    let ext = wav
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if ext.as_deref() != Some("wav") {
        anyhow::bail!(
            "{}: error: --sound writes a WAV (16-bit stereo PCM); give FILE.wav (convert it after, e.g. ffmpeg -i out.wav out.mp3)",
            wav.display()
        );
    }
    let assembled = assemble_sound(dir, &project.shader_roots)?.with_context(|| {
        format!(
            "{}: error: no {SOUND}; write vec2 mainSound(int samp, float time) there to render sound",
            dir.display()
        )
    })?;
    let ctx = HeadlessContext::new()?;
    let samples = marchlab_render::engine::sound::render_sound(
        &ctx.gl,
        &assembled,
        &dir.join(SOUND),
        seconds,
    )?;
    marchlab_capture::wav::write_wav(wav, SAMPLE_RATE, &samples)?;
    let peak =
        samples.iter().flatten().fold(
            0.0f32,
            |m, v| if v.is_finite() { m.max(v.abs()) } else { m },
        );
    let bad = samples.iter().flatten().filter(|v| !v.is_finite()).count();
    println!(
        "wrote {} ({seconds} s, {SAMPLE_RATE} Hz stereo, {} samples; peak {peak:.3}{})",
        wav.display(),
        samples.len(),
        if bad > 0 {
            format!("; {bad} NaN/Inf values written as 0")
        } else {
            String::new()
        }
    );
    Ok(())
}
