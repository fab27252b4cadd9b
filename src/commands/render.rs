//! `marchlab render`: images, tiled images and frame sequences through the shared engine,
//! written as PNGs that carry their parameters.

use std::path::Path;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use anyhow::{bail, Result};
use marchlab_capture::capture::RenderParams;
use marchlab_capture::frames_out::{frames_word, FrameWriter, FramesOut};
use marchlab_capture::sequence::FrameSequence;
use marchlab_gpu::Readback;
use marchlab_render::engine::Engine;
use marchlab_scene::preset::parse_list;
use marchlab_scene::scene::{Named, View};
use marchlab_scene::scene::{Project, SceneConfig};

use crate::cli::RenderArgs;

pub fn run(project: &Project, args: &RenderArgs) -> Result<ExitCode> {
    if let Some(wav) = &args.sound {
        let Some(dir) = &args.scene.project else {
            bail!("--sound {}: a sound pass belongs to a Shadertoy project; give --project DIR (with sound.glsl)", wav.display());
        };
        super::render_sound::run(project, dir, wav, args.seconds.unwrap_or(10.0))?;
    }
    let Some(out) = &args.out else {
        return Ok(ExitCode::SUCCESS);
    };
    let (mut config, stored) = match &args.from_png {
        Some(png) => {
            let params = RenderParams::from_png(png)?;
            (params.to_config()?, Some(params))
        }
        None => (super::scene_config(project, &args.scene)?, None),
    };
    apply_overrides(&mut config, args)?;
    let seq = sequence(args, &config, stored.as_ref());
    // Refused before the compile: a name it cannot write costs nothing.
    FramesOut::of(out, seq.frames, true)?;
    let (_ctx, mut engine) = super::headless_engine(project, &mut config, &args.scene.set)?;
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
    let first = frame_params(&engine, &config, &seq, seq.first);
    let mut writer = FrameWriter::create(
        out,
        (seq.look.size, seq.look.fps, seq.frames),
        &first.text_chunks(),
        true,
    )?;
    for w in writer.warnings() {
        eprintln!("{w}");
    }
    if matches!(writer.out(), FramesOut::Animation(_)) {
        return render_animation(&mut engine, &mut config, writer, &seq);
    }
    for i in seq.first..seq.first + seq.frames {
        let image = seq.look.frame(&mut engine, &mut config, i)?;
        let params = frame_params(&engine, &config, &seq, i);
        let file = writer.push(&image.color, seq.look.size, &params.text_chunks())?;
        report_frame(&mut engine, file.as_deref().unwrap_or(out), &image, &params);
    }
    writer.finish()?;
    Ok(ExitCode::SUCCESS)
}

/// The parameters frame `i` of `seq` is stored with.
fn frame_params(engine: &Engine, config: &SceneConfig, seq: &Sequence, i: u32) -> RenderParams {
    let mut params = RenderParams::from_config(
        config,
        &engine.values(config),
        seq.look.size,
        engine.info.to_string(),
    );
    params.samples = seq.look.samples;
    params.sequence.frame = i;
    params.sequence.fps = Some(seq.look.fps);
    params
}

/// The frames to render: size, tiles, samples, and where in its sequence the first is
/// (a PNG of frame N of a sequence is re-rendered as frame N: a project's buffers step
/// through frames 0..N first, as they did when it was made). Flags given win over the
/// values the PNG stored.
fn sequence(args: &RenderArgs, config: &SceneConfig, stored: Option<&RenderParams>) -> Sequence {
    let size = args.size.or(stored.map(|p| p.size)).unwrap_or((600, 400));
    let mut samples = args.samples.or(stored.map(|p| p.samples)).unwrap_or(1);
    if samples > 1 && config.view != View::Color {
        eprintln!("note: --samples {samples} ignored for the {} view: debug views show one sample at pixel centres", config.view);
        samples = 1;
    }
    let stored_fps = stored.and_then(|p| p.sequence.fps);
    let fps = args.fps.or(stored_fps).unwrap_or(DEFAULT_FPS);
    let first = match stored {
        Some(p) if args.scene.time.is_none() => p.sequence.frame,
        _ => 0,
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

/// Frames per second when neither `--fps` nor a stored PNG gives one.
pub const DEFAULT_FPS: f64 = 30.0;

/// Which frames to render: frames `first..first + frames` of `look`.
struct Sequence {
    first: u32,
    frames: u32,
    look: FrameSequence,
}

/// Render the frames into one GIF, APNG or video (see [`marchlab_capture::export`]), with
/// frames/s and the time left on a bar.
fn render_animation(
    engine: &mut Engine,
    config: &mut SceneConfig,
    mut writer: FrameWriter,
    seq: &Sequence,
) -> Result<ExitCode> {
    let (w, h) = seq.look.size;
    let fps = seq.look.fps;
    let bar = indicatif::ProgressBar::new(u64::from(seq.frames));
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{msg} [{bar:30}] {pos}/{len} frames, {per_sec}, {eta} left",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    if let FramesOut::Animation(p) = writer.out() {
        bar.set_message(p.display().to_string());
    }
    let (mut evals, mut steps) = (0.0, 0.0);
    let (mut rendering, mut encoding) = (Duration::ZERO, Duration::ZERO);
    for i in seq.first..seq.first + seq.frames {
        let started = Instant::now();
        let image = seq.look.frame(engine, config, i)?;
        let rendered = Instant::now();
        writer.push(&image.color, seq.look.size, &[])?;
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
        "wrote {} ({} of {w}x{h} at {} fps; {}; render {:.2} s, encoding {:.2} s = {:.0} % of the render)",
        path.display(),
        frames_word(seq.frames),
        fps,
        marchlab_render::inspect::counters_line(engine, evals / n, steps / n),
        rendering.as_secs_f64(),
        encoding.as_secs_f64(),
        100.0 * encoding.as_secs_f64() / rendering.as_secs_f64().max(1e-9)
    );
    Ok(ExitCode::SUCCESS)
}

/// Say what a written frame holds (and warn about NaN pixels).
fn report_frame(engine: &mut Engine, out: &Path, image: &Readback, params: &RenderParams) {
    let (w, h) = params.size;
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
        "wrote {} ({w}x{h}; {})",
        out.display(),
        marchlab_render::inspect::counters_line(engine, image.stat_mean(0), image.stat_mean(1))
    );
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
