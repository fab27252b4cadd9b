//! `marchlab cost`: each effect's share of the frame (compiled out in turn) and the marcher
//! variants from the thesis's plain sphere tracer to the improved ones, against a
//! high-accuracy reference.

use std::process::ExitCode;

use anyhow::Result;
use marchlab::accuracy::MARCHER_REFERENCE;
use marchlab::engine::Engine;
use marchlab::image_diff::compare;
use marchlab::measure::{measure, Measurement};
use marchlab::report::{gl_header, num, Table};
use marchlab::scene::{Project, SceneConfig};
use serde_json::{Map, Value};

use crate::cli::CostArgs;

/// The marcher variants, cumulative, the thesis's plain marcher first.
pub const VARIANTS: &[(&str, &[&str])] = &[
    ("plain", &[]),
    ("relative_eps", &["relative_eps"]),
    ("overrelax", &["relative_eps", "overrelax"]),
    ("bounding", &["relative_eps", "overrelax", "bounding"]),
    (
        "analytic_planes",
        &["relative_eps", "overrelax", "bounding", "analytic_planes"],
    ),
];

pub fn run(project: &Project, args: &CostArgs) -> Result<ExitCode> {
    let base = SceneConfig::from_preset(&project.preset_path(&args.preset))?;
    let ctx = marchlab::gpu::HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let (w, h) = args.size;
    let bar = super::progress((2 + base.effects.len() + VARIANTS.len()) as u64, "cost");
    let run = |engine: &mut Engine, config: &SceneConfig| -> Result<Measurement> {
        engine.load(project, config)?;
        let m = measure(engine, config, w, h, 2, args.frames, || {})?;
        bar.inc(1);
        Ok(m)
    };
    // Reference: the plain marcher with an exact ground plane at the most accurate settings.
    let mut reference = base.clone();
    reference.marcher = marchlab::accuracy::reference_marcher(&[]);
    let specs = engine.load(project, &reference)?.assembly.specs.clone();
    let settings: Vec<(String, String)> = MARCHER_REFERENCE
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    let applied = super::apply_settings(&mut reference, &specs, &settings)?;
    let ref_img = run(&mut engine, &reference)?
        .image
        .ok_or_else(|| anyhow::anyhow!("no reference image"))?;

    let mut table = Table {
        header: vec![
            gl_header(&engine.info),
            format!("preset {}, size {w}x{h}, median of {} frames; PSNR against the marcher [{}] at {}", args.preset, args.frames, reference.marcher.join(", "), applied.join(" ")),
            "effect rows: the preset as it is, then with one effect compiled out (share = time it saves); variant rows: the preset's effects with each marcher".into(),
        ],
        rows: Vec::new(),
    };
    let row = |kind: &str, name: &str, m: &Measurement, share: Option<f64>| {
        let e = compare(m.image.as_ref().unwrap_or(&ref_img), &ref_img);
        let mut r = Map::new();
        r.insert(kind.into(), Value::String(name.into()));
        r.insert("median_ms".into(), num(m.summary.median_ms, 2));
        r.insert("evals_per_pixel".into(), num(m.evals_per_pixel, 1));
        r.insert("steps_per_pixel".into(), num(m.steps_per_pixel, 1));
        r.insert("psnr_db".into(), num(e.psnr_db, 2));
        r.insert(
            "share_pct".into(),
            share.map(|s| num(s, 1)).unwrap_or(Value::Null),
        );
        r
    };
    let all = run(&mut engine, &base)?;
    table.rows.push(row("effect", "(all)", &all, None));
    for fx in &base.effects {
        let mut c = base.clone();
        c.effects.retain(|e| e != fx);
        let m = run(&mut engine, &c)?;
        let share = 100.0 * (all.summary.median_ms - m.summary.median_ms) / all.summary.median_ms;
        table.rows.push(row("effect", fx, &m, Some(share)));
    }
    for (name, features) in VARIANTS {
        let mut c = base.clone();
        c.marcher = features.iter().map(|s| s.to_string()).collect();
        let m = run(&mut engine, &c)?;
        table.rows.push(row("variant", name, &m, None));
    }
    bar.finish_and_clear();
    // Only the variant/effect key differs per row; keep both columns in md by name.
    print!("{}", table.render(args.format));
    Ok(ExitCode::SUCCESS)
}
