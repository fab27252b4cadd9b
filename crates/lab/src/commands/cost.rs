//! `marchlab cost`: each effect's share of the frame (compiled out in turn) and the marcher
//! variants from the thesis's plain sphere tracer to the improved ones, against a
//! high-accuracy reference. Images are compared resolved at N jittered samples (the same
//! sequence for all), next to the aliasing floor and per-ray agreement (`metric`); frames
//! are timed round-robin over all rows so machine drift hits every row alike.

use marchlab_scene::scene::Marcher;
use std::process::ExitCode;

use crate::accuracy::MARCHER_REFERENCE;
use crate::image_diff::compare_rgba;
use crate::measure::{measure_samples, Measurement};
use crate::metric::{
    aliasing_floor, later_sample_rays, rays, rays_at, resolved, RayAgreement, RayMap,
};
use crate::report::{gl_header, num, Table};
use crate::stats::Summary;
use anyhow::{Context, Result};
use marchlab_gpu::Readback;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};
use serde_json::{Map, Value};

/// The marcher variants, cumulative, the thesis's plain marcher first; `auto_relax`
/// replaces the fixed-omega over-relaxation by the automatic one.
pub const VARIANTS: &[(&str, &[Marcher])] = &[
    ("plain", &[]),
    ("relative_eps", &[Marcher::RelativeEps]),
    ("overrelax", &[Marcher::RelativeEps, Marcher::Overrelax]),
    (
        "bounding",
        &[Marcher::RelativeEps, Marcher::Overrelax, Marcher::Bounding],
    ),
    (
        "analytic_planes",
        &[
            Marcher::RelativeEps,
            Marcher::Overrelax,
            Marcher::Bounding,
            Marcher::AnalyticPlanes,
        ],
    ),
    (
        "shadow_exit",
        &[
            Marcher::RelativeEps,
            Marcher::Overrelax,
            Marcher::Bounding,
            Marcher::AnalyticPlanes,
            Marcher::ShadowExit,
        ],
    ),
    (
        "ao_exit",
        &[
            Marcher::RelativeEps,
            Marcher::Overrelax,
            Marcher::Bounding,
            Marcher::AnalyticPlanes,
            Marcher::ShadowExit,
            Marcher::AoExit,
        ],
    ),
    (
        "auto_relax",
        &[
            Marcher::RelativeEps,
            Marcher::AutoRelax,
            Marcher::Bounding,
            Marcher::AnalyticPlanes,
            Marcher::ShadowExit,
            Marcher::AoExit,
        ],
    ),
    (
        "cone_prepass",
        &[
            Marcher::RelativeEps,
            Marcher::AutoRelax,
            Marcher::Bounding,
            Marcher::AnalyticPlanes,
            Marcher::ShadowExit,
            Marcher::AoExit,
            Marcher::ConePrepass,
        ],
    ),
    (
        "depth_reuse",
        &[
            Marcher::RelativeEps,
            Marcher::AutoRelax,
            Marcher::Bounding,
            Marcher::AnalyticPlanes,
            Marcher::ShadowExit,
            Marcher::AoExit,
            Marcher::ConePrepass,
            Marcher::DepthReuse,
        ],
    ),
    (
        "forward_normals",
        &[
            Marcher::RelativeEps,
            Marcher::AutoRelax,
            Marcher::Bounding,
            Marcher::AnalyticPlanes,
            Marcher::ShadowExit,
            Marcher::AoExit,
            Marcher::ConePrepass,
            Marcher::DepthReuse,
            Marcher::ForwardNormals,
        ],
    ),
];

/// The reference's rays at pixel centres and at [`later_jitter`].
struct RefRays {
    centre: RayMap,
    later: RayMap,
}

/// The jitter whose rays a `depth_reuse` row is compared at: the window's second sample
/// (the first, at pixel centres, marches from the camera in every row).
fn later_jitter() -> [f32; 2] {
    marchlab_render::refine::jitter(1)
}

struct Row {
    kind: &'static str,
    name: String,
    config: SceneConfig,
    frames_ms: Vec<f64>,
}

/// What one row measured: its last frame (evaluations, the image) and its rays' agreement
/// with the reference.
struct Measured {
    last: Measurement,
    agreement: RayAgreement,
}

pub fn run(project: &Project, args: &CostArgs) -> Result<ExitCode> {
    let base = SceneConfig::from_preset(&project.preset_path(&args.preset))?;
    let ctx = marchlab_gpu::HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let (size, n) = (args.size, args.samples);
    // Reference: the plain marcher with an exact ground plane at the most accurate settings.
    let mut reference = base.clone();
    reference.marcher = crate::accuracy::reference_marcher(&[]);
    let specs = engine.load(project, &reference)?.assembly.specs.clone();
    let settings: Vec<(String, String)> = MARCHER_REFERENCE
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    let applied = crate::commands::apply_settings(&mut reference, &specs, &settings)?;
    let ref_img = resolved(&mut engine, &reference, size, n, 0)?;
    let floor = aliasing_floor(&mut engine, &reference, size, n)?;
    let ref_rays = RefRays {
        centre: rays(&mut engine, project, &reference, size)?,
        later: rays_at(&mut engine, project, &reference, size, later_jitter())?,
    };
    let mut rows = row_list(&base);
    let bar = crate::commands::progress((rows.len() * (args.frames + 3)) as u64, "cost");
    let measured = measure(&mut engine, project, args, &mut rows, &ref_rays, &bar)?;
    bar.finish_and_clear();
    let mut table = Table {
        header: vec![
            gl_header(&engine.info),
            format!(
                "preset {}, size {}x{}, {n} samples per pixel (same jitter sequence for every image); median of {} frames timed round-robin over all rows; PSNR against the marcher [{}] at {}",
                args.preset, size.0, size.1, args.frames, marchlab_scene::scene::join(&reference.marcher, ", "), applied.join(" ")
            ),
            format!("aliasing floor: {floor:.2} dB (the reference against itself along another jitter sequence; within 0.5 dB of it is as good as {n} samples can show)"),
            "effect rows: the preset as it is, then with one effect compiled out (share = time it saves); variant rows: the preset's effects with each marcher, cumulative; per-ray columns compare pixel-centre rays with the reference's (depth error in pixel footprints at t); a depth_reuse row's are a later sample's rays (the window's second jitter, started from the first sample at pixel centres) against the reference's at that jitter".into(),
            "time_ratio: median over rounds of (row frame / plain frame in the same round), with min and max".into(),
        ],
        rows: Vec::new(),
    };
    tabulate(&mut table, &rows, &measured, &ref_img, floor, n);
    print!("{}", table.render(args.format));
    Ok(ExitCode::SUCCESS)
}

/// The preset as it is, without each of its effects, then with each marcher variant.
fn row_list(base: &SceneConfig) -> Vec<Row> {
    let row = |kind, name: String, config| Row {
        kind,
        name,
        config,
        frames_ms: vec![],
    };
    let mut rows = vec![row("effect", "(all)".into(), base.clone())];
    for fx in &base.effects {
        let mut c = base.clone();
        c.effects.retain(|e| e != fx);
        rows.push(row("effect", fx.to_string(), c));
    }
    for (name, features) in VARIANTS {
        let mut c = base.clone();
        c.marcher = features.to_vec();
        rows.push(row("variant", name.to_string(), c));
    }
    rows
}

/// Time every row round-robin (one frame of each per round; round 0 is warm-up), then
/// each row's rays against the reference's.
fn measure(
    engine: &mut Engine,
    project: &Project,
    args: &CostArgs,
    rows: &mut [Row],
    ref_rays: &RefRays,
    bar: &indicatif::ProgressBar,
) -> Result<Vec<Measured>> {
    let (size, n) = (args.size, args.samples);
    let mut last: Vec<Option<Measurement>> = vec![None; rows.len()];
    for round in 0..=args.frames {
        for (i, row) in rows.iter_mut().enumerate() {
            engine.load(project, &row.config)?;
            let m = measure_samples(engine, &row.config, size.0, size.1, 0, 1, n, || {})?;
            if round > 0 {
                row.frames_ms.extend(&m.frames_ms);
            }
            last[i] = Some(m);
            bar.inc(1);
        }
    }
    let mut out = Vec::new();
    for (row, m) in rows.iter().zip(last) {
        let m = m.context("a row was not measured")?;
        let agreement = if row.config.marcher.contains(&Marcher::DepthReuse) {
            let c = &row.config;
            let later = later_sample_rays(engine, project, [c, c], size, later_jitter())?;
            crate::metric::agreement(&later, &ref_rays.later)
        } else {
            crate::metric::agreement(&rays(engine, project, &row.config, size)?, &ref_rays.centre)
        };
        out.push(Measured { last: m, agreement });
        bar.inc(2);
    }
    Ok(out)
}

/// One table row per measured row: time (and its ratio to the plain marcher in the same
/// rounds), evaluations, error against the reference, the effect's share.
fn tabulate(
    table: &mut Table,
    rows: &[Row],
    measured: &[Measured],
    ref_img: &Readback,
    floor: f64,
    n: u32,
) {
    let plain = rows
        .iter()
        .position(|r| r.kind == "variant" && r.name == "plain")
        .unwrap_or(0);
    let all_ms = Summary::of(&rows[0].frames_ms).median_ms;
    let plain_evals = measured
        .get(plain)
        .map_or(1.0, |m| m.last.evals_per_pixel)
        .max(1e-9);
    for (i, (row, done)) in rows.iter().zip(measured).enumerate() {
        let (m, a) = (&done.last, &done.agreement);
        let img = m.image.as_ref().unwrap_or(ref_img);
        let e = compare_rgba(&img.color, &ref_img.color);
        let s = Summary::of(&row.frames_ms);
        let mut ratios: Vec<f64> = row
            .frames_ms
            .iter()
            .zip(&rows[plain].frames_ms)
            .map(|(x, p)| x / p.max(1e-9))
            .collect();
        ratios.sort_by(f64::total_cmp);
        let ratio = Summary::of(&ratios).median_ms;
        let mut r = Map::new();
        r.insert(row.kind.into(), Value::String(row.name.clone()));
        r.insert("median_ms".into(), num(s.median_ms, 2));
        r.insert("evals_per_pixel".into(), num(m.evals_per_pixel, 1));
        r.insert("steps_per_pixel".into(), num(m.steps_per_pixel, 1));
        r.insert("psnr_db".into(), num(e.psnr_db, 2));
        let share =
            (row.kind == "effect" && i > 0).then(|| 100.0 * (all_ms - s.median_ms) / all_ms);
        r.insert(
            "share_pct".into(),
            share.map(|s| num(s, 1)).unwrap_or(Value::Null),
        );
        r.insert("samples".into(), n.into());
        r.insert("floor_db".into(), num(floor, 2));
        r.insert("within_floor".into(), Value::Bool(e.psnr_db >= floor - 0.5));
        r.insert("hit_miss_pct".into(), num(a.hit_miss_pct, 3));
        r.insert("depth_err_px_p50".into(), num(a.depth_err_px_p50, 4));
        r.insert("depth_err_px_p99".into(), num(a.depth_err_px_p99, 4));
        r.insert("normal_err_deg_p99".into(), num(a.normal_err_deg_p99, 3));
        r.insert(
            "evals_ratio".into(),
            num(m.evals_per_pixel / plain_evals, 3),
        );
        r.insert("time_ratio".into(), num(ratio, 3));
        r.insert(
            "time_ratio_min".into(),
            num(ratios.first().copied().unwrap_or(f64::NAN), 3),
        );
        r.insert(
            "time_ratio_max".into(),
            num(ratios.last().copied().unwrap_or(f64::NAN), 3),
        );
        table.rows.push(r);
    }
}

/// `marchlab cost`.
#[derive(clap::Args, Debug, Clone)]
pub struct CostArgs {
    /// Preset name or path.
    #[arg(long)]
    pub preset: String,
    /// Image size.
    #[arg(long, default_value = "320x240", value_parser = crate::args::parse_size)]
    pub size: (u32, u32),
    /// Timed frames per row.
    #[arg(long, default_value_t = 5, value_parser = crate::args::frame_count)]
    pub frames: usize,
    /// Jittered samples per pixel for every image compared (the same sequence for all).
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: u32,
    /// Output format.
    #[arg(long, value_enum, default_value = "md")]
    pub format: crate::report::Format,
}
