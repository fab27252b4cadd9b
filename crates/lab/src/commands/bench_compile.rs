//! `marchlab bench-compile`: what a program costs before its first frame, uncached. Each
//! run compiles a source the driver has never seen (a nonce define), with Mesa's on-disk
//! shader cache turned off in-process, and times assemble, compile + link and the first
//! (warm) draw separately — llvmpipe JIT-compiles at the first draw, so the GL calls alone
//! are not the cost.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use crate::report::{gl_header, num, Format, Table};
use crate::stats::Summary;
use anyhow::{Context, Result};
use marchlab_gpu::{Program, Target};
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};
use marchlab_shader::callgraph::CallGraph;
use serde_json::{Map, Value};

/// One uncached build, timed in parts.
struct Sample {
    assemble_ms: f64,
    compile_link_ms: f64,
    first_draw_ms: f64,
    source_lines: usize,
    map_call_sites: u64,
}

fn ms(since: Instant) -> f64 {
    since.elapsed().as_secs_f64() * 1e3
}

fn sample(
    engine: &Engine,
    project: &Project,
    file: &Path,
    nonce: &str,
    target: &Target,
) -> Result<Sample> {
    // A preset, or a shader file of any dialect.
    let is_preset = file.extension().is_some_and(|e| e == "toml");
    let mut config = if is_preset {
        SceneConfig::from_preset(file)?
    } else {
        SceneConfig::from_shader(file)
    };
    config
        .defines
        .push(("MARCHLAB_BENCH_NONCE".into(), nonce.to_string()));
    let t = Instant::now();
    let asm = config.assemble(project)?;
    let assemble_ms = ms(t);
    let t = Instant::now();
    let mut program = Program::build(&engine.gl, &asm.assembled, &asm.entry)?;
    engine.finish();
    let compile_link_ms = ms(t);
    let t = Instant::now();
    engine.warm(&mut program, target, &config, &asm.specs);
    let first_draw_ms = ms(t);
    program.delete(&engine.gl);
    Ok(Sample {
        assemble_ms,
        compile_link_ms,
        first_draw_ms,
        source_lines: asm.assembled.source.lines().count(),
        map_call_sites: CallGraph::of(&asm.assembled.source).copies("sceneObjects"),
    })
}

pub fn run(project: &Project, args: &BenchCompileArgs) -> Result<ExitCode> {
    // Read when the driver opens its screen: set before the context exists.
    let cache_was_on = std::env::var_os("MESA_SHADER_CACHE_DISABLE").is_none();
    std::env::set_var("MESA_SHADER_CACHE_DISABLE", "true");
    std::env::set_var("__GL_SHADER_DISK_CACHE", "0");
    let presets: Vec<String> = if !args.shader.is_empty() {
        args.presets
            .iter()
            .cloned()
            .chain(args.shader.iter().map(|s| s.display().to_string()))
            .collect()
    } else if args.presets.is_empty() {
        project.preset_files().into_iter().map(|(n, _)| n).collect()
    } else {
        args.presets.clone()
    };
    // The baseline stays unpacked while it is measured.
    let baseline = args
        .baseline
        .as_deref()
        .map(crate::baseline::Baseline::open)
        .transpose()?;
    let mut libraries: Vec<(String, Project)> = vec![("current".into(), project.clone())];
    if let Some(b) = &baseline {
        libraries.push((
            "baseline".into(),
            Project {
                shader_roots: vec![b.root().to_path_buf()],
                presets_dir: project.presets_dir.clone(),
                fallback_presets: project.fallback_presets.clone(),
            },
        ));
    }
    let ctx = marchlab_gpu::HeadlessContext::new()?;
    let engine = Engine::new(ctx.gl.clone())?;
    let runs = args.repeat as usize;
    let samples = measure(&engine, &libraries, &presets, &args.shader, runs)?;
    let mut table = Table {
        header: vec![
            gl_header(&engine.info),
            format!(
                "medians of {runs} runs; each run a unique source (nonce define), driver disk cache off in-process{}; first draw = one warm draw into 16x16 (llvmpipe JIT-compiles there); map_call_sites = copies of sceneObjects() the driver inlines",
                if cache_was_on { "" } else { " (MESA_SHADER_CACHE_DISABLE was already set)" }
            ),
        ],
        rows: Vec::new(),
    };
    tabulate(&mut table, &samples, &libraries, &presets);
    print!("{}", table.render(args.format));
    if args.format != Format::Json {
        eprintln!("{}", table.header[0]);
    }
    Ok(ExitCode::SUCCESS)
}

/// `samples[library][preset]`: every preset of every library built `runs` times, round
/// robin over runs, presets and libraries so machine drift hits all alike.
fn measure(
    engine: &Engine,
    libraries: &[(String, Project)],
    presets: &[String],
    shaders: &[PathBuf],
    runs: usize,
) -> Result<Vec<Vec<Vec<Sample>>>> {
    let target = Target::new(&engine.gl, 16, 16)?;
    let bar =
        crate::commands::progress((runs * presets.len() * libraries.len()) as u64, "compiles");
    let mut samples: Vec<Vec<Vec<Sample>>> = libraries
        .iter()
        .map(|_| presets.iter().map(|_| Vec::new()).collect())
        .collect();
    let stamp = format!(
        "{}_{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0)
    );
    for r in 0..runs {
        for (p, name) in presets.iter().enumerate() {
            for (l, (lib_name, lib)) in libraries.iter().enumerate() {
                bar.set_message(format!("{name} ({lib_name})"));
                let file: PathBuf = if shaders.iter().any(|s| s.as_os_str() == name.as_str()) {
                    PathBuf::from(name)
                } else {
                    lib.preset_path(name)
                };
                let nonce = format!("{stamp}_{r}_{p}_{l}");
                let s = sample(engine, lib, &file, &nonce, &target)
                    .with_context(|| format!("preset {name} ({lib_name} library)"))?;
                samples[l][p].push(s);
                bar.inc(1);
            }
        }
    }
    bar.finish_and_clear();
    target.delete(&engine.gl);
    Ok(samples)
}

/// One row per library and preset (medians), and each preset's ratio to the baseline.
fn tabulate(
    table: &mut Table,
    samples: &[Vec<Vec<Sample>>],
    libraries: &[(String, Project)],
    presets: &[String],
) {
    let median = |v: Vec<f64>| Summary::of(&v).median_ms;
    let mut totals: Vec<Vec<f64>> = Vec::new();
    for (l, (lib_name, _)) in libraries.iter().enumerate() {
        let mut lib_totals = Vec::new();
        for (p, name) in presets.iter().enumerate() {
            let s = &samples[l][p];
            let total = median(
                s.iter()
                    .map(|x| x.assemble_ms + x.compile_link_ms + x.first_draw_ms)
                    .collect(),
            );
            lib_totals.push(total);
            let mut row = Map::new();
            row.insert("preset".into(), Value::String(name.clone()));
            if libraries.len() > 1 {
                row.insert("library".into(), Value::String(lib_name.clone()));
            }
            let col = |f: fn(&Sample) -> f64| median(s.iter().map(f).collect());
            row.insert("assemble_ms".into(), num(col(|x| x.assemble_ms), 2));
            row.insert("compile_link_ms".into(), num(col(|x| x.compile_link_ms), 1));
            row.insert("first_draw_ms".into(), num(col(|x| x.first_draw_ms), 1));
            row.insert("total_ms".into(), num(total, 1));
            row.insert(
                "source_lines".into(),
                s.first().map_or(0, |x| x.source_lines).into(),
            );
            row.insert(
                "map_call_sites".into(),
                s.first().map_or(0, |x| x.map_call_sites).into(),
            );
            table.rows.push(row);
        }
        totals.push(lib_totals);
    }
    if libraries.len() > 1 {
        for (p, name) in presets.iter().enumerate() {
            let ratio = totals[0][p] / totals[1][p];
            if let Some(row) = table.rows.get_mut(p) {
                row.insert("ratio_to_baseline".into(), num(ratio, 3));
            }
            table
                .header
                .push(format!("{name}: total_ms current / baseline = {ratio:.3}"));
        }
    }
}

/// `marchlab bench-compile`.
#[derive(clap::Args, Debug, Clone)]
pub struct BenchCompileArgs {
    /// Comma list of presets (default: every shipped preset).
    #[arg(long, value_delimiter = ',')]
    pub presets: Vec<String>,
    /// Shader files of any dialect to measure too (with --presets) or instead; repeatable.
    #[arg(long, value_name = "FILE")]
    pub shader: Vec<PathBuf>,
    /// Runs per preset (medians are reported); each compiles a source never seen before.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub repeat: u32,
    /// Output format.
    #[arg(long, value_enum, default_value = "md")]
    pub format: crate::report::Format,
    /// A second shader library (e.g. bench/shaders-v0.tar.gz, the library before the call-site
    /// restructuring) measured in the same run, interleaved; rows for both and the ratio.
    #[arg(long)]
    pub baseline: Option<PathBuf>,
}
