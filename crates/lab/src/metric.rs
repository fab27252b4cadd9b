//! Accuracy that holds on sub-pixel detail. A variant and the reference are both resolved
//! at N jittered samples per pixel with the same jitter sequence and compared by PSNR; the
//! **aliasing floor** is the PSNR between two reference renders with *different* sequences
//! (a variant within 0.5 dB of it is as good as N samples can show). Per-ray agreement
//! compares identical rays (pixel centres): the share of hit/miss disagreements, |t - t_ref|
//! in pixel footprints at t, and the normal's angle error.

use crate::image_diff::compare_rgba;
use marchlab_gpu::{ColorFormat, Readback, Target};
use marchlab_render::engine::BuildError;
use marchlab_render::engine::{Engine, FrameClock};
use marchlab_scene::scene::{Project, SceneConfig};

/// What one ray found: distance (negative: missed) and unit normal, per pixel.
#[derive(Clone, Debug)]
pub struct RayMap {
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
    /// Hit distance per pixel, negative for a miss (top row first).
    pub t: Vec<f32>,
    /// Normal per pixel (meaningful where hit).
    pub normal: Vec<[f32; 3]>,
    /// Pixel footprint per unit distance: 2 tan(fov / 2) / height.
    pub footprint_per_t: f64,
}

/// How far a variant's rays are from the reference's.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RayAgreement {
    /// Percentage of pixels that hit in one and miss in the other.
    pub hit_miss_pct: f64,
    /// Median |t - t_ref| in pixel footprints at t_ref (pixels hit in both).
    pub depth_err_px_p50: f64,
    /// 99th percentile of the same.
    pub depth_err_px_p99: f64,
    /// 99th percentile of the normal's angle error, degrees.
    pub normal_err_deg_p99: f64,
}

fn percentile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let i = ((v.len() - 1) as f64 * q).round() as usize;
    v[i.min(v.len() - 1)]
}

/// Compare two ray maps of one size (GL-free).
pub fn agreement(a: &RayMap, reference: &RayMap) -> RayAgreement {
    let n = a.t.len().min(reference.t.len()).max(1);
    let mut disagree = 0usize;
    let mut depth = Vec::new();
    let mut angle = Vec::new();
    for i in 0..a.t.len().min(reference.t.len()) {
        let (t, tr) = (a.t[i], reference.t[i]);
        if (t >= 0.0) != (tr >= 0.0) {
            disagree += 1;
            continue;
        }
        if tr < 0.0 {
            continue;
        }
        let footprint = (f64::from(tr) * reference.footprint_per_t).max(1e-12);
        depth.push((f64::from(t) - f64::from(tr)).abs() / footprint);
        let dot: f64 = (0..3)
            .map(|c| f64::from(a.normal[i][c]) * f64::from(reference.normal[i][c]))
            .sum();
        angle.push(dot.clamp(-1.0, 1.0).acos().to_degrees());
    }
    RayAgreement {
        hit_miss_pct: 100.0 * disagree as f64 / n as f64,
        depth_err_px_p50: percentile(&mut depth.clone(), 0.5),
        depth_err_px_p99: percentile(&mut depth, 0.99),
        normal_err_deg_p99: percentile(&mut angle, 0.99),
    }
}

/// `config` resolved at `samples` jittered samples per pixel along jitter `sequence`.
pub fn resolved(
    engine: &mut Engine,
    config: &SceneConfig,
    size: (u32, u32),
    samples: u32,
    sequence: u32,
) -> Result<Readback, BuildError> {
    let clock = FrameClock {
        sequence,
        ..FrameClock::default()
    };
    engine.render(
        config,
        &marchlab_render::engine::RenderRequest::new(size.0, size.1)
            .samples(samples)
            .clock(clock),
    )
}

/// PSNR between two resolves of `reference` along different jitter sequences: the best a
/// comparison at `samples` samples can show. Infinite at one sample (pixel centres).
pub fn aliasing_floor(
    engine: &mut Engine,
    reference: &SceneConfig,
    size: (u32, u32),
    samples: u32,
) -> Result<f64, BuildError> {
    let a = resolved(engine, reference, size, samples, 0)?;
    let b = resolved(engine, reference, size, samples, 1)?;
    Ok(compare_rgba(&a.color, &b.color).psnr_db)
}

/// The rays of `config` at pixel centres: its normals view drawn once into a float target
/// (the program in use is replaced by that view's).
pub fn rays(
    engine: &mut Engine,
    project: &Project,
    config: &SceneConfig,
    size: (u32, u32),
) -> Result<RayMap, BuildError> {
    rays_at(engine, project, config, size, [0.0, 0.0])
}

/// [`rays`] with every ray offset by `jitter` pixels (one sample of the window's sequence).
pub fn rays_at(
    engine: &mut Engine,
    project: &Project,
    config: &SceneConfig,
    size: (u32, u32),
    jitter: [f32; 2],
) -> Result<RayMap, BuildError> {
    let mut view = config.clone();
    view.view = marchlab_scene::scene::View::Normals;
    engine.load(project, &view)?;
    let target = Target::with(&engine.gl, size.0, size.1, ColorFormat::Rgba32F, true)?;
    let clock = FrameClock {
        jitter,
        ..FrameClock::default()
    };
    engine.draw(&target, &view, clock, [size.0, size.1], [0, 0]);
    let color = target.read_color_f32(&engine.gl);
    let stats = target.read_stats(&engine.gl);
    target.delete(&engine.gl);
    Ok(ray_map(config, size, &stats, &color))
}

/// The rays of a later refinement sample at `jitter` (as [`rays_at`]), drawn into the
/// target that `first`'s first sample (pixel centres) went into just before: what
/// `depth_reuse` starts from. `later` is that sample's config (another time, to show a
/// surface appearing between two samples); both are drawn with `later`'s program, in the
/// normals view.
pub fn later_sample_rays(
    engine: &mut Engine,
    project: &Project,
    [first, later]: [&SceneConfig; 2],
    size: (u32, u32),
    jitter: [f32; 2],
) -> Result<RayMap, BuildError> {
    let view = |c: &SceneConfig| {
        let mut c = c.clone();
        c.view = marchlab_scene::scene::View::Normals;
        c
    };
    let (first, later) = (view(first), view(later));
    engine.load(project, &later)?;
    let target = Target::with(&engine.gl, size.0, size.1, ColorFormat::Rgba32F, true)?;
    let draw = |engine: &mut Engine, config: &SceneConfig, jitter, weight| {
        let clock = FrameClock {
            jitter,
            accumulate: Some(weight),
            ..FrameClock::default()
        };
        engine.draw(&target, config, clock, [size.0, size.1], [0, 0]);
    };
    draw(engine, &first, [0.0, 0.0], 1.0);
    let first_color = target.read_color_f32(&engine.gl);
    draw(engine, &later, jitter, 0.5);
    // Stats are the last draw's own; colour is the mean of the two, so the later one's is
    // twice the mean less the first (exact enough in floats).
    let stats = target.read_stats(&engine.gl);
    let mean = target.read_color_f32(&engine.gl);
    target.delete(&engine.gl);
    let color: Vec<f32> = mean
        .iter()
        .zip(&first_color)
        .map(|(m, f)| 2.0 * m - f)
        .collect();
    Ok(ray_map(&later, size, &stats, &color))
}

/// A ray map from a normals view's stats and float colour (top row first).
pub fn ray_map(config: &SceneConfig, size: (u32, u32), stats: &[f32], color: &[f32]) -> RayMap {
    RayMap {
        width: size.0,
        height: size.1,
        t: stats.chunks_exact(4).map(|s| s[2]).collect(),
        normal: color
            .chunks_exact(4)
            .map(|c| {
                let n = [c[0] * 2.0 - 1.0, c[1] * 2.0 - 1.0, c[2] * 2.0 - 1.0];
                let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-12);
                [n[0] / l, n[1] / l, n[2] / l]
            })
            .collect(),
        footprint_per_t: 2.0 * (config.camera.fov.to_radians() * 0.5).tan() / f64::from(size.1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(t: Vec<f32>, normal: Vec<[f32; 3]>) -> RayMap {
        RayMap {
            width: t.len() as u32,
            height: 1,
            t,
            normal,
            footprint_per_t: 0.01,
        }
    }

    #[test]
    fn identical_rays_agree_and_errors_are_in_footprints() {
        let up = [0.0, 1.0, 0.0];
        let r = map(vec![1.0, 2.0, -1.0, 4.0], vec![up; 4]);
        let same = agreement(&r, &r);
        assert_eq!(
            (
                same.hit_miss_pct,
                same.depth_err_px_p99,
                same.normal_err_deg_p99
            ),
            (0.0, 0.0, 0.0)
        );
        let tilt = [0.0, 0.5f32.sqrt(), 0.5f32.sqrt()];
        let v = map(vec![1.01, 2.0, 3.0, 4.0], vec![tilt, up, up, up]);
        let a = agreement(&v, &r);
        assert_eq!(a.hit_miss_pct, 25.0);
        // 0.01 off at t = 1 with footprint 0.01 per unit: one pixel footprint.
        assert!((a.depth_err_px_p99 - 1.0).abs() < 1e-4, "{a:?}");
        assert!((a.normal_err_deg_p99 - 45.0).abs() < 1e-3, "{a:?}");
    }
}
