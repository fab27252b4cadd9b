//! What a moving frame looks like, for `bench-interactive`: the window's screenshots taken
//! while the camera flies (each PNG carries its camera, time and values) against a
//! full-resolution 16-sample render of the same camera and time, through the headless
//! engine; PSNR per frame.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use marchlab_capture::capture::RenderParams;
use marchlab_lab::ghosting::{GhostScore, REFERENCE_SAMPLES};
use marchlab_lab::image_diff::compare_rgba;
use marchlab_render::engine::{Engine, RenderRequest};
use marchlab_scene::scene::Project;

/// PSNR of every screenshot in `shots` against its reference.
pub fn psnr(project: &Project, shots: &[PathBuf]) -> Result<Vec<f64>> {
    let ctx = marchlab_gpu::HeadlessContext::new()?;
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

/// Frames until the pixels a moving object left look like the background again
/// ([`marchlab_lab::ghosting::score`]): `shots` are consecutive window frames of the ghost scene
/// at `shader`, each PNG carrying its camera and time; `alone` the same of the background
/// alone (the scene with NO_SPHERE).
pub fn ghosting(
    project: &Project,
    shader: &Path,
    shots: &[PathBuf],
    alone: &[PathBuf],
) -> Result<GhostScore> {
    let ctx = marchlab_gpu::HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let mut configs = Vec::new();
    for shot in shots {
        configs.push(RenderParams::from_png(shot)?.to_config()?);
    }
    let (frames, size) = pixels(shots)?;
    let (alone, _) = pixels(alone)?;
    let first = configs.first().context("no ghost frames")?;
    let mut background =
        marchlab_lab::ghosting::alone(&marchlab_scene::scene::SceneConfig::from_shader(shader));
    background.camera = first.camera;
    let (masks, bg) =
        marchlab_lab::ghosting::references(&mut engine, project, &configs, &background, size)?;
    Ok(marchlab_lab::ghosting::score(
        &frames,
        &alone,
        &masks,
        &bg,
        size.0 as usize,
    ))
}

/// RGBA8 images and their (common) size.
type Frames = (Vec<Vec<u8>>, (u32, u32));

/// The RGBA8 pixels of each PNG of `shots`, and their size.
fn pixels(shots: &[PathBuf]) -> Result<Frames> {
    let mut size = (1, 1);
    let mut frames = Vec::new();
    for shot in shots {
        let image = image::open(shot)
            .with_context(|| format!("{}: read", shot.display()))?
            .to_rgba8();
        size = image.dimensions();
        frames.push(image.into_raw());
    }
    Ok((frames, size))
}
