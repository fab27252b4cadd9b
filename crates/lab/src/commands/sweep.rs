//! `marchlab sweep`: accuracy against time. A reference at the highest accuracy, then each
//! swept value's median frame time, SDF evaluations and steps per pixel and image error.

use std::path::PathBuf;
use std::process::ExitCode;

use crate::accuracy::REFERENCE;
use crate::measure::{measure_samples, Measurement};
use crate::metric::{agreement, aliasing_floor, rays};
use crate::report::{gl_header, Table};
use anyhow::{bail, Context, Result};
use marchlab_capture::capture::write_png;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};
use marchlab_shader::{UniformSpec, UniformType};

use super::sweep_report::{tabulate, write_images, write_reports, Reference, SweepRow};

const WARMUP: usize = 2;

pub fn run(project: &Project, args: &SweepArgs) -> Result<ExitCode> {
    let mut base = SceneConfig::from_preset(&project.preset_path(&args.preset))?;
    if let Some(m) = &args.marcher {
        base.marcher = marchlab_scene::preset::parse_list("--marcher", m)?;
    }
    let ctx = marchlab_gpu::HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let specs = engine.load(project, &base)?.assembly.specs.clone();
    check_params(&mut engine, &specs, args)?;
    let mut reference = base.clone();
    reference.marcher = crate::accuracy::reference_marcher(&base.marcher);
    let mut applied = crate::commands::apply_settings(
        &mut reference,
        &specs,
        &reference_settings(&specs, args)?,
    )?;
    applied.push(format!(
        "marcher=[{}]",
        marchlab_scene::scene::join(&reference.marcher, ",")
    ));
    eprintln!("reference: {}", applied.join(" "));
    let out_dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("sweep-out").join(&args.preset));
    std::fs::create_dir_all(&out_dir)
        .with_context(|| format!("{}: cannot create the output folder", out_dir.display()))?;
    let (w, h) = args.size;
    let total = args.params.iter().map(|p| p.count).sum::<usize>() + 2;
    let mut sweep = Sweep {
        project,
        args,
        engine: &mut engine,
        bar: crate::commands::progress(total as u64, "sweep"),
    };
    // Measuring: the reference, its aliasing floor and rays, then every swept value.
    let ref_m = sweep.measure(&reference)?;
    let ref_img = ref_m.image.clone().context("reference image")?;
    let floor = aliasing_floor(sweep.engine, &reference, (w, h), args.samples)?;
    let ref_rays = rays(sweep.engine, project, &reference, (w, h))?;
    // The reference row: the reference settings rendered again (deterministic: infinite PSNR).
    let mut rows = vec![SweepRow {
        param: "reference".into(),
        value: "-".into(),
        measurement: sweep.measure(&reference)?,
        agreement: agreement(&ref_rays, &ref_rays),
    }];
    rows.extend(sweep.values(&base, &specs, &ref_rays)?);
    sweep.bar.finish_and_clear();
    let measured = Measured {
        rows,
        reference: ref_img,
        floor,
        applied,
    };
    report(args, &engine.info, &base, &out_dir, &measured)?;
    Ok(ExitCode::SUCCESS)
}

/// What the sweep measured: the rows (reference first), the reference image, its aliasing
/// floor, and the reference's settings as applied.
struct Measured {
    rows: Vec<SweepRow>,
    reference: marchlab_gpu::Readback,
    floor: f64,
    applied: Vec<String>,
}

/// Write the reference, the table (csv, json, md), the plots and the images into `out_dir`;
/// print the markdown table.
fn report(
    args: &SweepArgs,
    info: &marchlab_gpu::GlInfo,
    base: &SceneConfig,
    out_dir: &std::path::Path,
    m: &Measured,
) -> Result<()> {
    let (w, h) = args.size;
    let floor = m.floor;
    write_png(
        &out_dir.join("reference.png"),
        w,
        h,
        &m.reference.color,
        &[],
    )?;
    let ref_json = serde_json::json!({ "preset": args.preset, "size": [w, h], "renderer": info.to_string(), "settings": m.applied });
    marchlab_output::write(
        &out_dir.join("reference.json"),
        serde_json::to_string_pretty(&ref_json)?.as_bytes(),
    )?;
    let mut table = Table {
        header: vec![
            gl_header(info),
            format!(
                "preset {}, marcher [{}], size {w}x{h}, median of {} frames after {WARMUP} warm-up",
                args.preset,
                marchlab_scene::scene::join(&base.marcher, ", "),
                args.frames
            ),
            format!("reference: {}", m.applied.join(" ")),
            format!("{} samples per pixel for every image (the same jitter sequence); aliasing floor {floor:.2} dB (the reference against itself along another sequence: within 0.5 dB of it is as good as {} samples can show); per-ray columns compare pixel-centre rays with the reference's, depth error in pixel footprints at t", args.samples, args.samples),
        ],
        rows: Vec::new(),
    };
    let reference_cmp = Reference {
        image: &m.reference,
        samples: args.samples,
        floor,
    };
    let points = tabulate(&mut table, &m.rows, &reference_cmp);
    write_images(out_dir, &m.rows)?;
    let names: Vec<&str> = args.params.iter().map(|p| p.name.as_str()).collect();
    let title = format!("{}: {}", args.preset, names.join(", "));
    let md = write_reports(out_dir, &table, &title, points)?;
    print!("{md}");
    eprintln!(
        "wrote {}/{{sweep.csv, sweep.json, sweep.md, sweep.svg, sweep-evals.svg, reference.png, reference.json, images}}",
        out_dir.display()
    );
    Ok(())
}

/// Every `--param` names an annotated uniform; one the program does not use is a warning.
fn check_params(engine: &mut Engine, specs: &[UniformSpec], args: &SweepArgs) -> Result<()> {
    for p in &args.params {
        if !specs.iter().any(|s| s.name == p.name) {
            let knobs: Vec<&str> = specs.iter().map(|s| s.name.as_str()).collect();
            bail!(
                "--param {}: preset {} has no such uniform; it has: {}",
                p.name,
                args.preset,
                knobs.join(", ")
            );
        }
    }
    for p in &args.params {
        if !engine.uniform_active(&p.name) {
            eprintln!("warning: {} has no effect in preset {} as compiled (e.g. uHitEps is unused with marcher relative_eps, which uses uRelEps); its rows will not change", p.name, args.preset);
        }
    }
    Ok(())
}

/// The built-in most-accurate settings, overridden by `--reference NAME=VALUE`.
fn reference_settings(specs: &[UniformSpec], args: &SweepArgs) -> Result<Vec<(String, String)>> {
    let mut settings: Vec<(String, String)> = REFERENCE
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    for r in &args.reference {
        let (k, v) = r
            .split_once('=')
            .with_context(|| format!("--reference {r}: write NAME=VALUE"))?;
        if !specs.iter().any(|s| s.name == k.trim()) {
            eprintln!(
                "warning: --reference {r}: preset {} has no annotated uniform `{}`; ignored",
                args.preset,
                k.trim()
            );
        }
        settings.retain(|(name, _)| name != k.trim());
        settings.push((k.trim().to_string(), v.trim().to_string()));
    }
    Ok(settings)
}

/// The measuring half of a sweep: one engine, one progress bar.
struct Sweep<'a> {
    project: &'a Project,
    args: &'a SweepArgs,
    engine: &'a mut Engine,
    bar: indicatif::ProgressBar,
}

impl Sweep<'_> {
    /// Frame times, evaluations and the image of `config`. Only the marcher changes what is
    /// compiled (the reference adds features); swept values are uniforms, so rows reuse
    /// the program (and the engine's cache makes a reload of a built program cheap).
    fn measure(&mut self, config: &SceneConfig) -> Result<Measurement> {
        self.engine.load(self.project, config)?;
        let (w, h) = self.args.size;
        let m = measure_samples(
            self.engine,
            config,
            w,
            h,
            WARMUP,
            self.args.frames,
            self.args.samples,
            || {},
        )?;
        self.bar.inc(1);
        Ok(m)
    }

    /// Every value of every `--param`, measured and compared ray by ray with the reference.
    fn values(
        &mut self,
        base: &SceneConfig,
        specs: &[UniformSpec],
        ref_rays: &crate::metric::RayMap,
    ) -> Result<Vec<SweepRow>> {
        let mut rows = Vec::new();
        for p in &self.args.params {
            let integer = specs
                .iter()
                .any(|s| s.name == p.name && matches!(s.ty, UniformType::Int));
            for v in p.values(integer) {
                let text = if integer {
                    format!("{}", v as i64)
                } else {
                    format!("{v:.3e}")
                };
                self.bar.set_message(format!("{}={text}", p.name));
                let mut config = base.clone();
                config.set_value(specs, &p.name, &v.to_string())?;
                let measurement = self.measure(&config)?;
                let these = rays(self.engine, self.project, &config, self.args.size)?;
                rows.push(SweepRow {
                    param: p.name.clone(),
                    value: text,
                    measurement,
                    agreement: agreement(&these, ref_rays),
                });
            }
        }
        Ok(rows)
    }
}

/// `marchlab sweep`.
#[derive(clap::Args, Debug, Clone)]
pub struct SweepArgs {
    /// Preset name or path.
    #[arg(long)]
    pub preset: String,
    /// NAME=FROM..TO[:log][:COUNT]; repeatable (each swept on its own).
    #[arg(long = "param", required = true)]
    pub params: Vec<crate::accuracy::SweepParam>,
    /// Reference settings NAME=VALUE beyond the built-in most-accurate values; repeatable.
    #[arg(long = "reference")]
    pub reference: Vec<String>,
    /// Marcher features for the sweep (comma list; default: the preset's).
    #[arg(long, help = crate::args::marcher_help())]
    pub marcher: Option<String>,
    /// Image size.
    #[arg(long, default_value = "320x240", value_parser = crate::args::parse_size)]
    pub size: (u32, u32),
    /// Timed frames per value.
    #[arg(long, default_value_t = 5, value_parser = crate::args::frame_count)]
    pub frames: usize,
    /// Jittered samples per pixel for every image compared (the same sequence for all).
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: u32,
    /// Output folder (default sweep-out/PRESET).
    #[arg(long)]
    pub out: Option<PathBuf>,
}
