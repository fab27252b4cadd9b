//! `marchlab render`: images, tiled images and frame sequences through the shared engine,
//! written as PNGs that carry their parameters.

use std::path::Path;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use anyhow::{bail, Result};
use marchlab::capture::{write_png, RenderParams};
use marchlab::engine::Engine;
use marchlab::export::{AnimationWriter, Container};
use marchlab::frame_pattern::FramePattern;
use marchlab::gpu::target::Readback;
use marchlab::preset::parse_list;
use marchlab::scene::{Named, View};
use marchlab::scene::{Project, SceneConfig};
use marchlab::sequence::FrameSequence;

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
    let seq = sequence(args, &config, stored.as_ref());
    check_output(args, seq.frames)?;
    let animated =
        !args.out.to_string_lossy().contains('%') && Container::of(&args.out, seq.frames).is_some();
    let pattern = if animated {
        None
    } else {
        output_pattern(args, seq.frames)?
    };
    let (w, h) = seq.look.size;
    if engine.is_multipass() {
        // The buffers step through the frames before the first, one sample each.
        let steps = FrameSequence {
            samples: 1,
            ..seq.look
        };
        for i in 0..seq.first {
            steps.frame(&mut engine, &mut config, i)?;
        }
    }
    if animated {
        return render_animation(&mut engine, &mut config, &args.out, &seq);
    }
    for i in seq.first..seq.first + seq.frames {
        let image = seq.look.frame(&mut engine, &mut config, i)?;
        let out = match &pattern {
            Some(p) => p.path(i - seq.first),
            None => args.out.clone(),
        };
        let mut params = RenderParams::from_config(
            &config,
            &engine.values(&config),
            (w, h),
            engine.info.to_string(),
        );
        params.samples = seq.look.samples;
        params.sequence.frame = i;
        params.sequence.fps = Some(seq.look.fps);
        write_frame(&mut engine, &out, &image, &params)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The frames to render: size, tiles, samples, and where in its sequence the first is
/// (a PNG of frame N of a sequence is re-rendered as frame N: a project's buffers step
/// through frames 0..N first, as they did when it was made).
fn sequence(args: &RenderArgs, config: &SceneConfig, stored: Option<&RenderParams>) -> Sequence {
    let size = args.size.or(stored.map(|p| p.size)).unwrap_or((600, 400));
    let mut samples = args.samples.or(stored.map(|p| p.samples)).unwrap_or(1);
    if samples > 1 && config.view != View::Color {
        eprintln!("note: --samples {samples} ignored for the {} view: debug views show one sample at pixel centres", config.view);
        samples = 1;
    }
    let (first, fps) = match stored {
        Some(p) if args.scene.time.is_none() => {
            (p.sequence.frame, p.sequence.fps.unwrap_or(args.fps))
        }
        _ => (0, args.fps),
    };
    Sequence {
        first,
        frames: args.frames.unwrap_or(1),
        look: FrameSequence {
            start_time: config.time - f64::from(first) / fps,
            fps,
            size,
            tiles: args.tiles.unwrap_or((1, 1)),
            samples,
        },
    }
}

/// `--out` is a file it can write: not a folder; for more than one frame an animation
/// format or a frame pattern.
fn check_output(args: &RenderArgs, frames: u32) -> Result<()> {
    let out = &args.out;
    let text = out.to_string_lossy();
    if out.is_dir() || text.ends_with('/') {
        bail!(
            "--out {text}: is a folder; give a file in it, e.g. {}/out.png",
            text.trim_end_matches('/')
        );
    }
    if frames > 1 && !text.contains('%') && Container::of(out, frames).is_none() {
        bail!("--out {text}: not an animation format for --frames {frames}; write .gif, .png (APNG), .mp4, .webm, .mkv or a pattern like out/frame_%04d.png");
    }
    Ok(())
}

/// Which frames to render: frames `first..first + frames` of `look`.
struct Sequence {
    first: u32,
    frames: u32,
    look: FrameSequence,
}

/// Render the frames into one GIF, APNG or video (see [`marchlab::export`]), with
/// frames/s and the time left on a bar.
fn render_animation(
    engine: &mut Engine,
    config: &mut SceneConfig,
    out: &Path,
    seq: &Sequence,
) -> Result<ExitCode> {
    let (w, h) = seq.look.size;
    let fps = seq.look.fps;
    let mut writer = AnimationWriter::create(out, seq.look.size, fps, seq.frames)?;
    let bar = indicatif::ProgressBar::new(u64::from(seq.frames));
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{msg} [{bar:30}] {pos}/{len} frames, {per_sec}, {eta} left",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(out.display().to_string());
    let (mut evals, mut steps) = (0.0, 0.0);
    let (mut rendering, mut encoding) = (Duration::ZERO, Duration::ZERO);
    for i in seq.first..seq.first + seq.frames {
        let started = Instant::now();
        let image = seq.look.frame(engine, config, i)?;
        let rendered = Instant::now();
        writer.push(&image.color)?;
        rendering += rendered - started;
        encoding += rendered.elapsed();
        evals += image.stat_mean(0);
        steps += image.stat_mean(1);
        for w in engine.nonfinite_buffers(i as i32) {
            bar.suspend(|| eprintln!("warning: {w}"));
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    for w in engine.take_warnings() {
        eprintln!("{w}");
    }
    let finishing = Instant::now();
    let path = writer.finish()?;
    encoding += finishing.elapsed();
    let n = f64::from(seq.frames);
    eprintln!(
        "wrote {} ({} frames of {w}x{h} at {} fps; {:.1} SDF evaluations, {:.1} steps per pixel; render {:.2} s, encoding {:.2} s = {:.0} % of the render)",
        path.display(),
        seq.frames,
        fps,
        evals / n,
        steps / n,
        rendering.as_secs_f64(),
        encoding.as_secs_f64(),
        100.0 * encoding.as_secs_f64() / rendering.as_secs_f64().max(1e-9)
    );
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
