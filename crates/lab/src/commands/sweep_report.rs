//! How `marchlab sweep` reports what it measured: one table (CSV, JSON, Markdown), two
//! plots (error against time and against SDF evaluations) and the images.

use std::path::Path;

use crate::image_diff::compare;
use crate::measure::Measurement;
use crate::metric::RayAgreement;
use crate::plot::{write_svg, Point};
use crate::report::{num, Format, Table};
use anyhow::Result;
use marchlab_capture::capture::write_png;
use marchlab_gpu::Readback;
use serde_json::{Map, Value};

/// One measured setting: the reference again, or one swept value.
pub struct SweepRow {
    /// The uniform swept (`reference` for the reference row).
    pub param: String,
    /// Its value as printed.
    pub value: String,
    /// Frame times, evaluations and the image.
    pub measurement: Measurement,
    /// Per-ray agreement with the reference.
    pub agreement: RayAgreement,
}

/// What every row is compared with.
pub struct Reference<'a> {
    /// The reference image.
    pub image: &'a Readback,
    /// Samples per pixel of every image.
    pub samples: u32,
    /// The aliasing floor in dB.
    pub floor: f64,
}

/// The table's rows and the plots' points.
pub fn tabulate(table: &mut Table, rows: &[SweepRow], r: &Reference) -> (Vec<Point>, Vec<Point>) {
    let mut time_points = Vec::new();
    let mut eval_points = Vec::new();
    for row in rows {
        let m = &row.measurement;
        let a = &row.agreement;
        let e = compare(m.image.as_ref().unwrap_or(r.image), r.image);
        let mut cells = Map::new();
        cells.insert("param".into(), Value::String(row.param.clone()));
        cells.insert("value".into(), Value::String(row.value.clone()));
        cells.insert("median_ms".into(), num(m.summary.median_ms, 2));
        cells.insert("evals_per_pixel".into(), num(m.evals_per_pixel, 1));
        cells.insert("steps_per_pixel".into(), num(m.steps_per_pixel, 1));
        cells.insert("psnr_db".into(), num(e.psnr_db, 2));
        cells.insert("rmse".into(), num(e.rmse, 5));
        cells.insert("frac_off".into(), num(e.frac_off, 4));
        cells.insert("hit_miss_pixels".into(), e.hit_miss.into());
        cells.insert("samples".into(), r.samples.into());
        cells.insert("floor_db".into(), num(r.floor, 2));
        cells.insert("hit_miss_pct".into(), num(a.hit_miss_pct, 3));
        cells.insert("depth_err_px_p50".into(), num(a.depth_err_px_p50, 4));
        cells.insert("depth_err_px_p99".into(), num(a.depth_err_px_p99, 4));
        cells.insert("normal_err_deg_p99".into(), num(a.normal_err_deg_p99, 3));
        table.rows.push(cells);
        if row.param != "reference" {
            let point = |x: f64| Point {
                series: row.param.clone(),
                time_ms: x,
                psnr_db: e.psnr_db,
                label: row.value.clone(),
            };
            eval_points.push(point(m.evals_per_pixel));
            time_points.push(point(m.summary.median_ms));
        }
    }
    (time_points, eval_points)
}

/// Write each swept value's image as `NAME_VALUE.png`.
pub fn write_images(out_dir: &Path, rows: &[SweepRow]) -> Result<()> {
    for row in rows.iter().filter(|r| r.param != "reference") {
        if let Some(img) = &row.measurement.image {
            let file = out_dir.join(format!("{}_{}.png", row.param, row.value));
            write_png(&file, img.width, img.height, &img.color, &[])?;
        }
    }
    Ok(())
}

/// `sweep.csv`, `sweep.json`, `sweep.md` and the two plots; returns the Markdown.
pub fn write_reports(
    out_dir: &Path,
    table: &Table,
    title: &str,
    (time_points, eval_points): (Vec<Point>, Vec<Point>),
) -> Result<String> {
    let write =
        |name: &str, text: &str| marchlab_output::write(&out_dir.join(name), text.as_bytes());
    write("sweep.csv", &table.render(Format::Csv))?;
    write("sweep.json", &table.to_json_document())?;
    let md = table.render(Format::Md);
    write("sweep.md", &md)?;
    write_svg(
        &out_dir.join("sweep.svg"),
        &format!("{title} — error against time"),
        "median frame time (ms)",
        &time_points,
    )?;
    write_svg(
        &out_dir.join("sweep-evals.svg"),
        &format!("{title} — error against SDF evaluations (machine-independent)"),
        "SDF evaluations per pixel",
        &eval_points,
    )?;
    Ok(md)
}
