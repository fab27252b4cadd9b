//! `marchlab sweep`: accuracy against time. A reference at the highest accuracy, then each
//! swept value's median frame time, SDF evaluations and steps per pixel and image error.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use marchlab::accuracy::REFERENCE;
use marchlab::capture::write_png;
use marchlab::engine::Engine;
use marchlab::image_diff::compare;
use marchlab::measure::{measure_samples, Measurement};
use marchlab::metric::{agreement, aliasing_floor, rays, RayAgreement};
use marchlab::plot::{write_svg, Point};
use marchlab::report::{gl_header, num, Format, Table};
use marchlab::scene::{Project, SceneConfig};
use marchlab::shader::UniformType;
use serde_json::{Map, Value};

use crate::cli::SweepArgs;

const WARMUP: usize = 2;

pub fn run(project: &Project, args: &SweepArgs) -> Result<ExitCode> {
    let mut base = SceneConfig::from_preset(&project.preset_path(&args.preset))?;
    if let Some(m) = &args.marcher {
        base.marcher = marchlab::preset::parse_list("--marcher", m)?;
    }
    let ctx = marchlab::gpu::HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let specs = engine.load(project, &base)?.assembly.specs.clone();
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
    let mut reference = base.clone();
    reference.marcher = marchlab::accuracy::reference_marcher(&base.marcher);
    let mut applied = super::apply_settings(&mut reference, &specs, &settings)?;
    applied.push(format!(
        "marcher=[{}]",
        marchlab::names::join(&reference.marcher, ",")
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
    let bar = super::progress(total as u64, "sweep");
    // Only the marcher changes what is compiled (the reference adds features); the swept
    // values are uniforms, so rows reuse the program.
    // (The engine's program cache makes a reload of a program already built cheap.)
    let run_one = |engine: &mut Engine, config: &SceneConfig| -> Result<Measurement> {
        engine.load(project, config)?;
        let m = measure_samples(
            engine,
            config,
            w,
            h,
            WARMUP,
            args.frames,
            args.samples,
            || {},
        )?;
        bar.inc(1);
        Ok(m)
    };
    let ref_m = run_one(&mut engine, &reference)?;
    let ref_img = ref_m.image.clone().context("reference image")?;
    let floor = aliasing_floor(&mut engine, &reference, (w, h), args.samples)?;
    let ref_rays = rays(&mut engine, project, &reference, (w, h))?;
    write_png(&out_dir.join("reference.png"), w, h, &ref_img.color, &[])?;
    let ref_json = serde_json::json!({ "preset": args.preset, "size": [w, h], "renderer": engine.info.to_string(), "settings": applied });
    std::fs::write(
        out_dir.join("reference.json"),
        serde_json::to_string_pretty(&ref_json)?,
    )?;

    let mut table = Table {
        header: vec![
            gl_header(&engine.info),
            format!(
                "preset {}, marcher [{}], size {w}x{h}, median of {} frames after {WARMUP} warm-up",
                args.preset,
                marchlab::names::join(&base.marcher, ", "),
                args.frames
            ),
            format!("reference: {}", applied.join(" ")),
            format!("{} samples per pixel for every image (the same jitter sequence); aliasing floor {floor:.2} dB (the reference against itself along another sequence: within 0.5 dB of it is as good as {} samples can show); per-ray columns compare pixel-centre rays with the reference's, depth error in pixel footprints at t", args.samples, args.samples),
        ],
        rows: Vec::new(),
    };
    let mut points = Vec::new();
    let mut eval_points = Vec::new();
    let mut push =
        |table: &mut Table, param: &str, value: String, m: &Measurement, a: RayAgreement| {
            let e = compare(m.image.as_ref().unwrap_or(&ref_img), &ref_img);
            let mut row = Map::new();
            row.insert("param".into(), Value::String(param.into()));
            row.insert("value".into(), Value::String(value.clone()));
            row.insert("median_ms".into(), num(m.summary.median_ms, 2));
            row.insert("evals_per_pixel".into(), num(m.evals_per_pixel, 1));
            row.insert("steps_per_pixel".into(), num(m.steps_per_pixel, 1));
            row.insert("psnr_db".into(), num(e.psnr_db, 2));
            row.insert("rmse".into(), num(e.rmse, 5));
            row.insert("frac_off".into(), num(e.frac_off, 4));
            row.insert("hit_miss_pixels".into(), e.hit_miss.into());
            row.insert("samples".into(), args.samples.into());
            row.insert("floor_db".into(), num(floor, 2));
            row.insert("hit_miss_pct".into(), num(a.hit_miss_pct, 3));
            row.insert("depth_err_px_p50".into(), num(a.depth_err_px_p50, 4));
            row.insert("depth_err_px_p99".into(), num(a.depth_err_px_p99, 4));
            row.insert("normal_err_deg_p99".into(), num(a.normal_err_deg_p99, 3));
            table.rows.push(row);
            if param != "reference" {
                eval_points.push(Point {
                    series: param.into(),
                    time_ms: m.evals_per_pixel,
                    psnr_db: e.psnr_db,
                    label: value.clone(),
                });
                points.push(Point {
                    series: param.into(),
                    time_ms: m.summary.median_ms,
                    psnr_db: e.psnr_db,
                    label: value,
                });
            }
        };
    // The reference row: the reference settings rendered again (deterministic: infinite PSNR).
    let again = run_one(&mut engine, &reference)?;
    push(
        &mut table,
        "reference",
        "-".into(),
        &again,
        agreement(&ref_rays, &ref_rays),
    );
    for p in &args.params {
        let integer = specs
            .iter()
            .any(|s| s.name == p.name && matches!(s.ty, UniformType::Int));
        for v in p.values(integer) {
            let text = if integer {
                format!("{}", v as i64)
            } else {
                format!("{v:.3e}")
            };
            bar.set_message(format!("{}={text}", p.name));
            let mut config = base.clone();
            config.set_value(&specs, &p.name, &v.to_string())?;
            let m = run_one(&mut engine, &config)?;
            let a = agreement(&rays(&mut engine, project, &config, (w, h))?, &ref_rays);
            if let Some(img) = &m.image {
                write_png(
                    &out_dir.join(format!("{}_{text}.png", p.name)),
                    w,
                    h,
                    &img.color,
                    &[],
                )?;
            }
            push(&mut table, &p.name, text, &m, a);
        }
    }
    bar.finish_and_clear();
    std::fs::write(out_dir.join("sweep.csv"), table.render(Format::Csv))?;
    std::fs::write(out_dir.join("sweep.json"), table.to_json_document())?;
    let md = table.render(Format::Md);
    std::fs::write(out_dir.join("sweep.md"), &md)?;
    let names: Vec<&str> = args.params.iter().map(|p| p.name.as_str()).collect();
    write_svg(
        &out_dir.join("sweep.svg"),
        &format!("{}: {} — error against time", args.preset, names.join(", ")),
        "median frame time (ms)",
        &points,
    )?;
    write_svg(
        &out_dir.join("sweep-evals.svg"),
        &format!(
            "{}: {} — error against SDF evaluations (machine-independent)",
            args.preset,
            names.join(", ")
        ),
        "SDF evaluations per pixel",
        &eval_points,
    )?;
    print!("{md}");
    eprintln!(
        "wrote {}/{{sweep.csv, sweep.json, sweep.md, sweep.svg, sweep-evals.svg, reference.png, reference.json, images}}",
        out_dir.display()
    );
    Ok(ExitCode::SUCCESS)
}
