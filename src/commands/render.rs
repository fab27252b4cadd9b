//! `marchlab render`: images, tiled images and frame sequences through the shared engine,
//! written as PNGs that carry their parameters.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{bail, Result};
use marchlab::capture::{write_png, RenderParams};
use marchlab::engine::{Engine, RenderRequest};
use marchlab::frame_pattern::FramePattern;
use marchlab::gpu::target::Readback;
use marchlab::preset::parse_list;
use marchlab::scene::{Named, View};
use marchlab::scene::{Project, SceneConfig};

use crate::cli::RenderArgs;

pub fn run(project: &Project, args: &RenderArgs) -> Result<ExitCode> {
    let (mut config, stored) = match &args.from_png {
        Some(png) => {
            let params = RenderParams::from_png(png)?;
            (params.to_config()?, Some(params))
        }
        None => (super::scene_config(project, &args.scene)?, None),
    };
    apply_overrides(&mut config, args)?;
    let (_ctx, mut engine) = super::headless_engine(project, &mut config, &args.scene.set)?;
    let (w, h) = args
        .size
        .or(stored.as_ref().map(|p| p.size))
        .unwrap_or((600, 400));
    let tiles = args.tiles.unwrap_or((1, 1));
    let mut samples = args
        .samples
        .or(stored.as_ref().map(|p| p.samples))
        .unwrap_or(1);
    if samples > 1 && config.view != View::Color {
        eprintln!("note: --samples {samples} ignored for the {} view: debug views show one sample at pixel centres", config.view);
        samples = 1;
    }
    let frames = args.frames.unwrap_or(1);
    let pattern = output_pattern(args, frames)?;
    // A PNG of frame N of a sequence is re-rendered as frame N: a project's buffers step
    // through frames 0..N first, as they did when it was made.
    let (first, fps) = match &stored {
        Some(p) if args.scene.time.is_none() => {
            (p.sequence.frame, p.sequence.fps.unwrap_or(args.fps))
        }
        _ => (0, args.fps),
    };
    let start_time = config.time - f64::from(first) / fps;
    if engine.is_multipass() {
        for i in 0..first {
            config.time = start_time + f64::from(i) / fps;
            engine.render(
                &config,
                &RenderRequest::new(w, h).tiles(tiles).clock(clock(i, fps)),
            )?;
        }
    }
    for i in first..first + frames {
        config.time = start_time + f64::from(i) / fps;
        let request = RenderRequest::new(w, h)
            .tiles(tiles)
            .samples(samples)
            .clock(clock(i, fps));
        let image = engine.render(&config, &request)?;
        let out = match &pattern {
            Some(p) => p.path(i - first),
            None => args.out.clone(),
        };
        let mut params = RenderParams::from_config(
            &config,
            &engine.values(&config),
            (w, h),
            engine.info.to_string(),
        );
        params.samples = samples;
        params.sequence.frame = i;
        params.sequence.fps = Some(fps);
        write_frame(&mut engine, &out, &image, &params)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The frame pattern `--out` names, when it is one (or must be: `--frames N`).
fn output_pattern(args: &RenderArgs, frames: u32) -> Result<Option<FramePattern>> {
    if frames <= 1 && !args.out.to_string_lossy().contains('%') {
        return Ok(None);
    }
    let pattern = FramePattern::parse(&args.out).map_err(|e| {
        let why = if frames > 1 {
            format!(" (--frames {frames}: --out must be a pattern)")
        } else {
            String::new()
        };
        anyhow::anyhow!("{e}{why}")
    })?;
    Ok(Some(pattern))
}

/// Write one rendered frame as a PNG that carries `params`, then say what it holds.
fn write_frame(
    engine: &mut Engine,
    out: &Path,
    image: &Readback,
    params: &RenderParams,
) -> Result<()> {
    let (w, h) = params.size;
    write_png(out, w, h, &image.color, &params.text_chunks())?;
    if image.nan_pixels() > 0 {
        let hint = if engine.is_multipass() {
            " in the image pass"
        } else {
            " (see --view nan)"
        };
        eprintln!("warning: {} pixels are NaN/Inf{hint}", image.nan_pixels());
    }
    for w in engine.nonfinite_buffers(params.sequence.frame as i32) {
        eprintln!("warning: {w}");
    }
    for w in engine.take_warnings() {
        eprintln!("{w}");
    }
    eprintln!(
        "wrote {} ({w}x{h}; {:.1} SDF evaluations, {:.1} steps per pixel)",
        out.display(),
        image.stat_mean(0),
        image.stat_mean(1)
    );
    Ok(())
}

fn clock(frame: u32, fps: f64) -> marchlab::engine::FrameClock {
    marchlab::engine::FrameClock {
        frame: frame as i32,
        delta: (1.0 / fps) as f32,
        ..Default::default()
    }
}

fn apply_overrides(config: &mut SceneConfig, args: &RenderArgs) -> Result<()> {
    if let Some(v) = &args.view {
        let Some(view) = View::from_name(v) else {
            bail!("--view {v}: unknown view; use one of {}", View::known());
        };
        config.view = view;
    }
    if let Some(m) = &args.marcher {
        config.marcher = parse_list("--marcher", m)?;
    }
    if let Some(e) = &args.effects {
        config.effects = parse_list("--effects", e)?;
    }
    if let Some(t) = args.scene.time {
        config.time = t;
    }
    Ok(())
}
