//! The CLI's commands: thin edges over the library, errors with context here.

mod bench_export;
mod bench_interactive;
mod bench_latency;
mod bench_moving;
mod bench_reload;
mod check;
mod devices;
mod export_isf;
pub mod export_shadertoy;
mod golden;
mod init;
mod inspect;
mod inspect_slice;
mod numerics;
mod render;
mod render_sound;
mod selftest;
mod soak_reload;

use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use marchlab_gpu::HeadlessContext;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};

use crate::cli::{Cli, Command, SceneArgs};

/// Run the parsed command line.
pub fn dispatch(cli: Cli) -> Result<ExitCode> {
    for dir in &cli.shaders {
        if !dir.is_dir() {
            bail!(
                "--shaders {}: not a folder; give a folder of GLSL files (an extra shader root)",
                dir.display()
            );
        }
    }
    let (project, library, note) = Project::discover(&cli.shaders)?;
    if let Some(note) = note {
        eprintln!("warning: {note}");
    }
    if matches!(cli.command, None | Some(Command::Run(_))) {
        eprintln!("marchlab: using {library}");
    }
    match cli.command {
        None => run_window(
            &project,
            &crate::cli::RunArgs {
                scene: SceneArgs {
                    preset: None,
                    shader: None,
                    project: None,
                    set: vec![],
                    image: vec![],
                    time: None,
                    dialect: None,
                },
                size: (960, 640),
                budget_ms: marchlab_render::progressive::DEFAULT_BUDGET_MS,
                samples: None,
                stage: crate::cli::StageArgs::default(),
            },
        ),
        Some(Command::Run(args)) => run_window(&project, &args),
        Some(Command::Render(args)) => render::run(&project, &args),
        Some(Command::Check {
            items,
            project: dirs,
            numerics: true,
            size,
            format,
            ..
        }) => numerics::run(&project, &items, &dirs, size, format),
        Some(Command::Check {
            items,
            project: dirs,
            image,
            ..
        }) => check::run(&project, &items, &dirs, &image),
        Some(Command::ImportShadertoy { file, out, noise }) => {
            let done = marchlab_scene::dialects::shadertoy::import::import(&file, &out, noise)?;
            for s in &done.substituted {
                eprintln!("note: substituted {s}");
            }
            for w in &done.warnings {
                eprintln!("warning: {w}");
            }
            println!(
                "wrote {} ({}); run it: marchlab run --project {}",
                out.display(),
                done.files.join(", "),
                out.display()
            );
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Assemble { preset, shader }) => {
            let config = scene_config(
                &project,
                &SceneArgs {
                    preset,
                    shader,
                    project: None,
                    set: vec![],
                    image: vec![],
                    time: None,
                    dialect: None,
                },
            )?;
            let asm = config.assemble(&project)?;
            print!("{}", asm.assembled.source);
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Bench(args)) => marchlab_lab::commands::bench::run(&project, &args),
        Some(Command::BenchReload(args)) => bench_reload::run(&project, &args),
        Some(Command::BenchCompile(args)) => {
            marchlab_lab::commands::bench_compile::run(&project, &args)
        }
        Some(Command::BenchLsp(args)) => marchlab_lsp::bench::run(&project, &args),
        Some(Command::BenchExport(args)) => bench_export::run(&project, &args),
        Some(Command::Inspect(args)) => inspect::run(&project, &args),
        Some(Command::BenchInteractive(args)) => bench_interactive::run(&project, &args),
        Some(Command::SoakReload(args)) => soak_reload::run(&args),
        Some(Command::Sweep(args)) => marchlab_lab::commands::sweep::run(&project, &args),
        Some(Command::Cost(args)) => marchlab_lab::commands::cost::run(&project, &args),
        Some(Command::Selftest { guards: true, .. }) => selftest::guards(&project),
        Some(Command::Selftest {
            mutants: Some(list),
            ..
        }) => selftest::run_mutants(&project, &list),
        Some(Command::Selftest { case, format, .. }) => {
            selftest::run(&project, case.as_deref(), format)
        }
        Some(Command::Diff { a, b, out }) => diff(&a, &b, out.as_deref()),
        Some(Command::Golden { update }) => golden::run(&project, update),
        Some(Command::Init { dir, name }) => init::run(&dir, &name),
        Some(Command::Library { format }) => library_table(format),
        Some(Command::ExportShadertoy(args)) => export_shadertoy::run(&project, &args),
        Some(Command::ExportIsf(args)) => export_isf::run(&project, &args),
        Some(Command::Lsp) => marchlab_lsp::serve().map(|()| ExitCode::SUCCESS),
        Some(Command::BenchLatency(args)) => bench_latency::run(&args),
        Some(Command::Devices) => {
            devices::print();
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Presets) => {
            for (name, file) in project.preset_files() {
                match marchlab_scene::preset::Preset::load(&file) {
                    Ok(p) => println!(
                        "{name:<18} {}{}",
                        p.title,
                        p.figure.map(|f| format!("  [{f}]")).unwrap_or_default()
                    ),
                    Err(e) => println!("{name:<18} (broken: {e})"),
                }
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// The scene the arguments name (default preset when none).
pub fn scene_config(project: &Project, args: &SceneArgs) -> Result<SceneConfig> {
    let mut config = match (&args.preset, &args.shader) {
        _ if args.project.is_some() => {
            let dir = args.project.clone().unwrap_or_default();
            if !dir.is_dir() {
                bail!(
                    "{}: error: not a folder; give a Shadertoy project folder (image.glsl, optional buffer_a..d.glsl, common.glsl, shadertoy.toml)",
                    dir.display()
                );
            }
            SceneConfig::from_project(&dir)
        }
        (_, Some(shader)) => {
            if !shader.is_file() {
                bail!(
                    "{}: error: shader file not found; check the path",
                    shader.display()
                );
            }
            SceneConfig::from_shader(shader)
        }
        (Some(p), None) => SceneConfig::from_preset(&project.preset_path(p))?,
        (None, None) => SceneConfig::from_preset(&project.preset_path(DEFAULT_PRESET))?,
    };
    if let Some(t) = args.time {
        config.time = t;
    }
    if args.dialect.is_some() && args.shader.is_none() {
        bail!("--dialect: reads a --shader file as that dialect; a preset or project has its own");
    }
    config.dialect = args.dialect;
    config.images = args.image.clone();
    Ok(config)
}

/// The preset `marchlab` opens with.
pub const DEFAULT_PRESET: &str = "demo1";

/// A headless engine with `config` compiled and `--set` values applied.
pub fn headless_engine(
    project: &Project,
    config: &mut SceneConfig,
    sets: &[String],
) -> Result<(HeadlessContext, Engine)> {
    let ctx = HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let loaded = engine.load(project, config)?;
    let assembly = loaded.assembly.clone();
    for w in &assembly.warnings {
        eprintln!("{w}");
    }
    apply_sets(config, &assembly, sets)?;
    Ok((ctx, engine))
}

/// Apply `--set NAME=VALUE` arguments; warns on stderr about values outside a slider's
/// range and uniforms the enabled effects compile out (those are not applied).
pub fn apply_sets(
    config: &mut SceneConfig,
    assembly: &marchlab_scene::scene::Assembly,
    sets: &[String],
) -> Result<()> {
    for s in sets {
        let (name, value) = s
            .split_once('=')
            .with_context(|| format!("--set {s}: write NAME=VALUE"))?;
        let name = name.trim();
        if assembly.compiled_out.iter().any(|n| n == name) {
            eprintln!(
                "warning: --set {s}: `{name}` is compiled out by the enabled effects and features; ignored (enable its effect with --effects)"
            );
            continue;
        }
        let note = config
            .set_value(&assembly.specs, name, value)
            .with_context(|| format!("--set {s}"))?;
        if let Some(w) = note.warning(name, value) {
            eprintln!("warning: --set {w}");
        }
    }
    Ok(())
}

fn diff(
    a: &std::path::Path,
    b: &std::path::Path,
    out: Option<&std::path::Path>,
) -> Result<ExitCode> {
    let open = |p: &std::path::Path| {
        image::open(p)
            .map(|i| i.to_rgba8())
            .with_context(|| format!("{}: cannot read the PNG", p.display()))
    };
    let (x, y) = (open(a)?, open(b)?);
    if x.dimensions() != y.dimensions() {
        bail!(
            "{} is {:?} but {} is {:?}; compare images of one size",
            a.display(),
            x.dimensions(),
            b.display(),
            y.dimensions()
        );
    }
    let e = marchlab_lab::image_diff::compare_rgba(x.as_raw(), y.as_raw());
    println!(
        "psnr_db {:.2} rmse {:.5} frac_off {:.4}",
        e.psnr_db, e.rmse, e.frac_off
    );
    if let Some(out) = out {
        let d: Vec<u8> = x
            .as_raw()
            .chunks_exact(4)
            .zip(y.as_raw().chunks_exact(4))
            .flat_map(|(p, q)| {
                let m = (0..3)
                    .map(|c| p[c].abs_diff(q[c]))
                    .max()
                    .unwrap_or(0)
                    .saturating_mul(8);
                [m, m, m, 255]
            })
            .collect();
        marchlab_capture::capture::write_png(out, x.width(), x.height(), &d, &[])?;
    }
    Ok(ExitCode::SUCCESS)
}

fn run_window(project: &Project, args: &crate::cli::RunArgs) -> Result<ExitCode> {
    let mut config = scene_config(project, &args.scene)?;
    if !args.scene.set.is_empty() {
        let asm = config.assemble(project)?;
        apply_sets(&mut config, &asm, &args.scene.set)?;
    }
    let preset_samples = config.preset().and_then(|(_, p)| p.samples);
    marchlab::app::run(marchlab::app::RunOptions {
        project: project.clone(),
        config,
        size: args.size,
        budget_ms: args.budget_ms,
        samples: args
            .samples
            .or(preset_samples)
            .unwrap_or(marchlab_render::progressive::DEFAULT_SAMPLES),
        stage: marchlab::app::StageOptions {
            bpm: args.stage.bpm.unwrap_or(marchlab_gpu::stage::DEFAULT_BPM),
            osc: args.stage.osc,
            audio_in: args.stage.audio_in.clone(),
            midi: args
                .stage
                .midi
                .clone()
                .map(|p| Some(p).filter(|p| !p.is_empty())),
            output_window: args
                .stage
                .output_window
                .clone()
                .map(|m| Some(m).filter(|m| !m.is_empty())),
        },
    })?;
    Ok(ExitCode::SUCCESS)
}

/// Copy a folder tree (a private copy of the shaders a benchmark may edit).
pub(crate) fn copy_dir(from: &std::path::Path, to: &std::path::Path) -> Result<()> {
    marchlab_lab::selftest::mutants::copy_dir(from, to)
        .with_context(|| format!("copy {} to {}", from.display(), to.display()))
}

/// `marchlab library`.
fn library_table(format: marchlab_lab::report::Format) -> Result<ExitCode> {
    let rows = marchlab_lab::sdf_table::table();
    match format {
        marchlab_lab::report::Format::Json => {
            println!(
                "{}",
                serde_json::to_string_pretty(&marchlab_lab::sdf_table::json(&rows))?
            )
        }
        marchlab_lab::report::Format::Md => print!("{}", marchlab_lab::sdf_table::markdown(&rows)),
        marchlab_lab::report::Format::Csv => {
            bail!("--format csv: the library table comes as md or json")
        }
    }
    Ok(ExitCode::SUCCESS)
}
