//! Measuring a scene the way every benchmark here does: warm-up frames, then N frames each
//! timed on the CPU wall clock around a `glFinish` (llvmpipe's timer queries are not the
//! frame's cost), GL timer queries beside them only where real, and the mean SDF
//! evaluations and steps per pixel from the stats target.

use std::time::Instant;

use crate::stats::Summary;
use marchlab_gpu::ColorFormat;
use marchlab_gpu::{timing, Readback, Target};
use marchlab_render::engine::passes::sample_clock;
use marchlab_render::engine::BuildError;
use marchlab_render::engine::{Engine, FrameClock};
use marchlab_scene::scene::SceneConfig;

/// One scene at one size.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Measurement {
    /// CPU wall time per frame, ms.
    pub frames_ms: Vec<f64>,
    /// Summary of `frames_ms`.
    pub summary: Summary,
    /// GL timer-query medians, where the driver's are real.
    pub gpu_median_ms: Option<f64>,
    /// Mean SDF evaluations per pixel (over the pixels and the samples of a frame).
    pub evals_per_pixel: f64,
    /// Mean marching steps per pixel (over the pixels and the samples of a frame).
    pub steps_per_pixel: f64,
    /// The last frame, read back.
    #[serde(skip)]
    pub image: Option<Readback>,
}

/// Draw `warmup` untimed then `frames` timed frames of the loaded program.
pub fn measure(
    engine: &mut Engine,
    config: &SceneConfig,
    width: u32,
    height: u32,
    warmup: usize,
    frames: usize,
    tick: impl FnMut(),
) -> Result<Measurement, BuildError> {
    measure_samples(engine, config, width, height, warmup, frames, 1, tick)
}

/// Like [`measure`], each frame a whole image of `samples` jittered samples accumulated
/// as the window's refinement does (1: one plain draw).
#[allow(clippy::too_many_arguments)]
pub fn measure_samples(
    engine: &mut Engine,
    config: &SceneConfig,
    width: u32,
    height: u32,
    warmup: usize,
    frames: usize,
    samples: u32,
    mut tick: impl FnMut(),
) -> Result<Measurement, BuildError> {
    let samples = samples.max(1);
    let format = if samples == 1 {
        ColorFormat::Rgba8
    } else {
        ColorFormat::Rgba32F
    };
    let target = Target::with(&engine.gl, width, height, format, true)?;
    let real_gpu = engine.info.timer_queries_real();
    let mut frames_ms = Vec::with_capacity(frames);
    let mut gpu_ms = Vec::new();
    for i in 0..warmup + frames {
        let clock = FrameClock {
            frame: i as i32,
            ..Default::default()
        };
        let start = Instant::now();
        let query = if real_gpu {
            timing::begin(&engine.gl)
        } else {
            None
        };
        for n in 0..samples {
            let clock = sample_clock(clock, n, samples);
            engine.draw(&target, config, clock, [width, height], [0, 0]);
        }
        let gpu = query.map(|q| timing::end(&engine.gl, q));
        engine.finish();
        let ms = start.elapsed().as_secs_f64() * 1e3;
        if i >= warmup {
            frames_ms.push(ms);
            gpu_ms.extend(gpu);
            tick();
        }
    }
    let mut image = target.read(&engine.gl);
    target.delete(&engine.gl);
    if samples > 1 {
        // The target's stats are the last sample's; the work of the whole image is the mean
        // over its samples (with depth_reuse the first costs more than the rest): the last
        // frame once more, untimed, as `render` draws it.
        let clock = FrameClock {
            frame: (warmup + frames).saturating_sub(1) as i32,
            ..Default::default()
        };
        let request = marchlab_render::engine::RenderRequest::new(width, height)
            .samples(samples)
            .clock(clock);
        image = engine.render(config, &request)?;
    }
    let gpu_median_ms = (!gpu_ms.is_empty()).then(|| Summary::of(&gpu_ms).median_ms);
    Ok(Measurement {
        summary: Summary::of(&frames_ms),
        frames_ms,
        gpu_median_ms,
        evals_per_pixel: image.stat_mean(0),
        steps_per_pixel: image.stat_mean(1),
        image: Some(image),
    })
}
