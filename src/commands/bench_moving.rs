//! What a moving frame looks like, for `bench-interactive`: the window's screenshots taken
//! while the camera flies (each PNG carries its camera, time and values) against a
//! full-resolution 16-sample render of the same camera and time, through the headless
//! engine; PSNR per frame.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use marchlab::capture::RenderParams;
use marchlab::engine::{Engine, RenderRequest};
use marchlab::image_diff::compare_rgba;
use marchlab::scene::Project;

/// Samples of the reference.
pub const REFERENCE_SAMPLES: u32 = 16;

/// PSNR of every screenshot in `shots` against its reference.
pub fn psnr(project: &Project, shots: &[PathBuf]) -> Result<Vec<f64>> {
    let ctx = marchlab::gpu::HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    shots.iter().map(|p| one(project, &mut engine, p)).collect()
}

fn one(project: &Project, engine: &mut Engine, shot: &Path) -> Result<f64> {
    let params = RenderParams::from_png(shot)?;
    let config = params.to_config()?;
    engine
        .load(project, &config)
        .with_context(|| format!("{}: its scene", shot.display()))?;
    let image = image::open(shot)
        .with_context(|| format!("{}: read", shot.display()))?
        .to_rgba8();
    let (w, h) = image.dimensions();
    let reference = engine.render(
        &config,
        &RenderRequest::new(w, h).samples(REFERENCE_SAMPLES),
    )?;
    Ok(compare_rgba(image.as_raw(), &reference.color).psnr_db)
}

/// The ghosting scene: a sphere crossing a checkered ground at 2 units a second (iTime),
/// a still camera. With NO_SPHERE, the background alone.
pub const GHOST_SCENE: &str = include_str!("../../shaders/probes/ghost.glsl");

/// Frames until the pixels a moving object left look like the background again: `shots`
/// are consecutive window frames of [`GHOST_SCENE`] at `shader`; each is compared with the
/// background render where the object covered it j frames before and no longer does. The
/// answer is the first age j whose PSNR is within 1 dB of pixels it left 12 or more frames
/// before (None: not within 8 frames), and the PSNR of those, then per age.
pub fn ghosting(
    project: &Project,
    shader: &Path,
    shots: &[PathBuf],
) -> Result<(Option<usize>, Vec<f64>)> {
    let (frames, masks, bg) = ghost_frames(project, shader, shots)?;
    score(shots, &frames, &masks, &bg)
}

/// Each shot's pixels and where its reference shows the object; the background reference.
#[allow(clippy::type_complexity)]
fn ghost_frames(
    project: &Project,
    shader: &Path,
    shots: &[PathBuf],
) -> Result<(Vec<Vec<u8>>, Vec<Vec<bool>>, Vec<u8>)> {
    let ctx = marchlab::gpu::HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let mut frames = Vec::new();
    let mut masks = Vec::new();
    let mut background = None;
    for shot in shots {
        let params = RenderParams::from_png(shot)?;
        let mut config = params.to_config()?;
        let image = image::open(shot)?.to_rgba8();
        let (w, h) = image.dimensions();
        engine.load(project, &config)?;
        let with = engine.render(
            &config,
            &RenderRequest::new(w, h).samples(REFERENCE_SAMPLES),
        )?;
        if background.is_none() {
            config = marchlab::scene::SceneConfig::from_shader(shader);
            config.camera = params.to_config()?.camera;
            config.defines.push(("NO_SPHERE".into(), "1".into()));
            engine.load(project, &config)?;
            background = Some(
                engine
                    .render(
                        &config,
                        &RenderRequest::new(w, h).samples(REFERENCE_SAMPLES),
                    )?
                    .color,
            );
        }
        let bg = background.as_ref().context("background")?;
        masks.push(
            with.color
                .chunks_exact(4)
                .zip(bg.chunks_exact(4))
                .map(|(a, b)| a.iter().zip(b).take(3).any(|(x, y)| x.abs_diff(*y) > 8))
                .collect::<Vec<bool>>(),
        );
        frames.push(image.into_raw());
    }
    Ok((frames, masks, background.context("no frames")?))
}

/// The ghosting figures of [`ghosting`] from the frames, masks and background.
fn score(
    shots: &[PathBuf],
    frames: &[Vec<u8>],
    masks: &[Vec<bool>],
    bg: &[u8],
) -> Result<(Option<usize>, Vec<f64>)> {
    let psnr_over = |pick: &dyn Fn(usize, usize) -> bool| {
        let (mut sq, mut n) = (0.0f64, 0usize);
        for (k, f) in frames.iter().enumerate() {
            for (i, (a, b)) in f.chunks_exact(4).zip(bg.chunks_exact(4)).enumerate() {
                if pick(k, i) {
                    for c in 0..3 {
                        let d = (f64::from(a[c]) - f64::from(b[c])) / 255.0;
                        sq += d * d;
                    }
                    n += 3;
                }
            }
        }
        if n == 0 {
            f64::NAN
        } else {
            10.0 * (1.0 / (sq / n as f64).max(1e-12)).log10()
        }
    };
    // Pixels near the object now are blurred by it whatever the history does (an upscaled
    // frame spreads it over a low-resolution pixel): only those 16 px or more away count.
    let w = shots
        .first()
        .map(|p| image::image_dimensions(p).map(|d| d.0 as usize))
        .transpose()?
        .unwrap_or(1);
    let near: Vec<Vec<bool>> = masks.iter().map(|m| dilate(m, w, 16)).collect();
    // The baseline: the same kind of pixels (the object's path over the ground) once it is
    // long gone, 12 frames or more; the sky and the far ground it never crossed would flatter it.
    let settled = |k: usize, i: usize| {
        (0..k.saturating_sub(11)).any(|j| masks[j][i])
            && (k.saturating_sub(11)..=k).all(|j| !near[j][i])
    };
    let clean = psnr_over(&settled);
    let mut by_age = Vec::new();
    let mut answer = None;
    for age in 1..=8usize {
        let left = |k: usize, i: usize| {
            k >= age && masks[k - age][i] && !near[k][i] && (k - age + 1..k).all(|j| !masks[j][i])
        };
        let p = psnr_over(&left);
        by_age.push(p);
        if answer.is_none() && p >= clean - 1.0 {
            answer = Some(age);
        }
    }
    by_age.insert(0, clean);
    Ok((answer, by_age))
}

/// `mask` (rows of `w`) grown by `r` pixels in x and y (a square).
fn dilate(mask: &[bool], w: usize, r: usize) -> Vec<bool> {
    let h = mask.len() / w.max(1);
    let grow = |get: &dyn Fn(usize, usize) -> bool, out: &mut Vec<bool>, horizontal: bool| {
        for y in 0..h {
            for x in 0..w {
                let (c, n) = if horizontal { (x, w) } else { (y, h) };
                let (lo, hi) = (c.saturating_sub(r), (c + r).min(n - 1));
                out[y * w + x] = (lo..=hi).any(|v| if horizontal { get(v, y) } else { get(x, v) });
            }
        }
    };
    let mut rows = vec![false; mask.len()];
    grow(&|x, y| mask[y * w + x], &mut rows, true);
    let mut out = vec![false; mask.len()];
    grow(&|x, y| rows[y * w + x], &mut out, false);
    out
}
