//! `marchlab bench`: the thesis's Tables 2 and 3 from one command.

use std::process::ExitCode;

use crate::measure::{measure_samples, Measurement};
use crate::report::{gl_header, num, Format, Table};
use anyhow::Result;
use marchlab_scene::scene::{Project, SceneConfig};
use serde_json::{Map, Value};

const WARMUP: usize = 3;

/// What to measure: the given projects and shader files, else the given presets, else the
/// thesis's three.
fn scenes(args: &BenchArgs) -> Vec<String> {
    if !args.project.is_empty() || !args.shader.is_empty() {
        args.project
            .iter()
            .chain(&args.shader)
            .map(|d| d.display().to_string())
            .collect()
    } else if args.presets.is_empty() {
        vec!["fractal".to_string(), "demo1".into(), "demo2".into()]
    } else {
        args.presets.clone()
    }
}

/// One table row: a scene at one size.
fn row(
    name: &str,
    (w, h): (u32, u32),
    args: &BenchArgs,
    m: &Measurement,
    renderer: &str,
    counted: bool,
) -> Map<String, Value> {
    let s = &m.summary;
    let mut row = Map::new();
    row.insert("preset".into(), Value::String(name.to_string()));
    row.insert("width".into(), w.into());
    row.insert("height".into(), h.into());
    row.insert("frames".into(), args.frames.into());
    row.insert("samples".into(), args.samples.into());
    row.insert("min_ms".into(), num(s.min_ms, 2));
    row.insert("median_ms".into(), num(s.median_ms, 2));
    row.insert("mean_ms".into(), num(s.mean_ms, 2));
    row.insert("p95_ms".into(), num(s.p95_ms, 2));
    row.insert("fps_median".into(), num(s.fps_median(), 2));
    row.insert("fps_low".into(), num(s.fps_low(), 2));
    // A program without marchlab's marcher counts nothing: its zeros are no figure.
    let counter = |v: f64| if counted { num(v, 1) } else { Value::Null };
    row.insert("evals_per_pixel".into(), counter(m.evals_per_pixel));
    row.insert("steps_per_pixel".into(), counter(m.steps_per_pixel));
    row.insert(
        "gpu_median_ms".into(),
        m.gpu_median_ms.map(|g| num(g, 3)).unwrap_or(Value::Null),
    );
    row.insert("renderer".into(), Value::String(renderer.to_string()));
    row
}

pub fn run(project: &Project, args: &BenchArgs) -> Result<ExitCode> {
    let presets = scenes(args);
    let ctx = marchlab_gpu::HeadlessContext::new()?;
    let mut engine = marchlab_render::engine::Engine::new(ctx.gl.clone())?;
    let sizes: Vec<String> = args.sizes.iter().map(|(w, h)| format!("{w}x{h}")).collect();
    let mut table = Table {
        header: vec![
            gl_header(&engine.info),
            format!("sizes: {}; {} timed frames after {WARMUP} warm-up frames; CPU wall clock around glFinish", sizes.join(", "), args.frames),
            "fps_low: FPS at the 95th-percentile frame time, the thesis's lowest FPS excluding anomalies (slowest 5 % excluded)".into(),
            "evals_per_pixel, steps_per_pixel: `-` for a program without marchlab's marcher (it counts nothing)".into(),
        ],
        rows: Vec::new(),
    };
    if args.format != Format::Json {
        eprintln!("{}", table.header[0]);
    }
    let bar = crate::commands::progress(
        (presets.len() * args.sizes.len() * args.frames) as u64,
        "bench",
    );
    for name in &presets {
        let path = std::path::Path::new(name);
        let mut config = if args.project.iter().any(|p| p == path) {
            SceneConfig::from_project(path)
        } else if args.shader.iter().any(|p| p == path) {
            SceneConfig::from_shader(path)
        } else {
            SceneConfig::from_preset(&project.preset_path(name))?
        };
        config.images.extend(args.image.iter().cloned());
        engine.load(project, &config)?;
        for &(w, h) in &args.sizes {
            bar.set_message(format!("{name} {w}x{h}"));
            let m = measure_samples(
                &mut engine,
                &config,
                w,
                h,
                WARMUP,
                args.frames,
                args.samples,
                || bar.inc(1),
            )?;
            let counted = marchlab_render::inspect::require_marcher(&engine).is_ok();
            let row = row(name, (w, h), args, &m, &engine.info.renderer, counted);
            table.rows.push(row);
        }
    }
    bar.finish_and_clear();
    let text = table.render(args.format);
    match &args.out {
        Some(path) => {
            marchlab_output::write(path, text.as_bytes())?;
            eprintln!("wrote {}", path.display());
        }
        None => print!("{text}"),
    }
    Ok(ExitCode::SUCCESS)
}

/// `marchlab bench`.
#[derive(clap::Args, Debug, Clone)]
pub struct BenchArgs {
    /// Comma list of presets (default: the thesis's fractal, demo1, demo2).
    #[arg(long, value_delimiter = ',')]
    pub presets: Vec<String>,
    /// Shadertoy project folders to bench (instead of presets); repeatable.
    #[arg(long, value_name = "DIR")]
    pub project: Vec<std::path::PathBuf>,
    /// Shader files of any dialect to bench (instead of presets); repeatable.
    #[arg(long, value_name = "FILE")]
    pub shader: Vec<std::path::PathBuf>,
    /// Bind a sampler by name to a picture (an ISF image input, a preset's texture); repeatable.
    #[arg(long = "image", value_name = "NAME=FILE", value_parser = crate::args::parse_image)]
    pub image: Vec<(String, std::path::PathBuf)>,
    /// Comma list of sizes WxH.
    #[arg(long, value_delimiter = ',', value_parser = crate::args::parse_size, default_value = "600x400,1680x1050")]
    pub sizes: Vec<(u32, u32)>,
    /// Timed frames per row (after 3 warm-up frames).
    #[arg(long, default_value_t = 30, value_parser = crate::args::frame_count)]
    pub frames: usize,
    /// Jittered samples per frame, accumulated as the window refines (1: one plain draw).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: u32,
    /// Output format.
    #[arg(long, value_enum, default_value = "md")]
    pub format: crate::report::Format,
    /// Write the report to a file instead of stdout.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
}
