//! `marchlab bench-export`: what writing an animation adds to rendering it. Each round
//! renders the same frames once discarded and once into each format, in turn; the table
//! gives the median wall time of each and its ratio to rendering alone.

use std::process::ExitCode;
use std::time::Instant;

use anyhow::Result;
use marchlab_capture::export::AnimationWriter;
use marchlab_capture::sequence::FrameSequence;
use marchlab_lab::stats::Summary;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};

use crate::cli::BenchExportArgs;

/// The formats measured, after rendering alone (None).
const FORMATS: &[Option<&str>] = &[None, Some("gif"), Some("png"), Some("mp4")];

pub fn run(project: &Project, args: &BenchExportArgs) -> Result<ExitCode> {
    let mut config = SceneConfig::from_preset(&project.preset_path(&args.preset))?;
    let (_ctx, mut engine) = super::headless_engine(project, &mut config, &[])?;
    let dir = tempfile::tempdir()?;
    let mut wall: Vec<Vec<f64>> = vec![Vec::new(); FORMATS.len()];
    let mut missing = None;
    for _ in 0..args.rounds {
        for (i, format) in FORMATS.iter().enumerate() {
            let out = format.map(|ext| dir.path().join(format!("bench.{ext}")));
            match animate(&mut engine, &mut config, args, out.as_deref()) {
                Ok(ms) => wall[i].push(ms),
                Err(e) if *format == Some("mp4") => missing = Some(e.to_string()),
                Err(e) => return Err(e),
            }
        }
    }
    let base = Summary::of(&wall[0]).median_ms;
    println!(
        "{}: {} frames of {}x{}, 1 sample, {} rounds interleaved; GL {}\n",
        args.preset, args.frames, args.size.0, args.size.1, args.rounds, engine.info
    );
    println!("| output | median wall ms | vs rendering alone |\n|---|---|---|");
    for (format, times) in FORMATS.iter().zip(&wall) {
        if times.is_empty() {
            continue;
        }
        let m = Summary::of(times).median_ms;
        let name = format.map_or("frames discarded".to_string(), |e| format!(".{e}"));
        println!("| {name} | {m:.0} | {:+.0} % |", (m / base - 1.0) * 100.0);
    }
    if let Some(why) = missing {
        println!("\n.mp4 not measured: {why}");
    }
    Ok(ExitCode::SUCCESS)
}

/// Render `args.frames` frames (into `out` when given); the wall time in ms.
fn animate(
    engine: &mut Engine,
    config: &mut SceneConfig,
    args: &BenchExportArgs,
    out: Option<&std::path::Path>,
) -> Result<f64> {
    let fps = 30.0;
    let start = Instant::now();
    let mut writer = match out {
        Some(p) => Some(AnimationWriter::create(
            p,
            args.size,
            fps,
            args.frames,
            &[],
        )?),
        None => None,
    };
    let look = FrameSequence {
        start_time: 0.0,
        fps,
        size: args.size,
        tiles: (1, 1),
        samples: 1,
    };
    for k in 0..args.frames {
        let image = look.frame(engine, config, k)?;
        if let Some(w) = writer.as_mut() {
            w.push(&image.color)?;
        }
    }
    if let Some(w) = writer {
        w.finish()?;
    }
    Ok(start.elapsed().as_secs_f64() * 1e3)
}
