//! The sweep plot: image error (PSNR) against median frame time per swept parameter, with
//! the Pareto front (nothing both faster and more accurate) marked. SVG via plotters.

use std::path::Path;

use plotters::prelude::*;

/// One plotted point.
#[derive(Clone, Debug)]
pub struct Point {
    /// Series (the swept parameter).
    pub series: String,
    /// The cost on the x axis: median frame time in ms, or SDF evaluations per pixel.
    pub time_ms: f64,
    /// PSNR in dB (infinite values are drawn at the top).
    pub psnr_db: f64,
    /// The parameter value, for the label.
    pub label: String,
}

/// Indices of the points on the Pareto front (min time, max PSNR).
pub fn pareto(points: &[Point]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..points.len()).collect();
    idx.sort_by(|&a, &b| points[a].time_ms.total_cmp(&points[b].time_ms));
    let mut best = f64::NEG_INFINITY;
    let mut out = Vec::new();
    for i in idx {
        if points[i].psnr_db > best {
            best = points[i].psnr_db;
            out.push(i);
        }
    }
    out
}

/// The axes' ranges: x from the cheapest to the dearest point, y with room above the best
/// finite PSNR, where identical (infinite) points are drawn.
struct Axes {
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
}

impl Axes {
    fn of(points: &[Point]) -> Self {
        let finite_max = points
            .iter()
            .map(|p| p.psnr_db)
            .filter(|v| v.is_finite())
            .fold(20.0f64, f64::max);
        let top = finite_max + 10.0;
        let tmax = points
            .iter()
            .map(|p| p.time_ms)
            .fold(f64::MIN_POSITIVE, f64::max)
            * 1.1;
        let tmin = points
            .iter()
            .map(|p| p.time_ms)
            .fold(f64::INFINITY, f64::min)
            .min(tmax / 1.1)
            * 0.9;
        let mut axes = Self {
            x: tmin..tmax,
            y: 0.0..top,
        };
        let ymin = points
            .iter()
            .map(|p| axes.y_of(p.psnr_db))
            .fold(top, f64::min)
            .min(10.0)
            - 2.0;
        axes.y.start = ymin;
        axes
    }

    /// Where a PSNR is drawn: an infinite one just under the top.
    fn y_of(&self, psnr_db: f64) -> f64 {
        if psnr_db.is_finite() {
            psnr_db
        } else {
            self.y.end - 2.0
        }
    }
}

type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Write the SVG plot (whole or not at all); `x_label` names the cost axis.
pub fn write_svg(path: &Path, title: &str, x_label: &str, points: &[Point]) -> anyhow::Result<()> {
    let mut svg = String::new();
    draw_svg(&mut svg, title, x_label, points)?;
    marchlab_output::write(path, svg.as_bytes())?;
    Ok(())
}

/// Draw the SVG plot into `svg`.
fn draw_svg(svg: &mut String, title: &str, x_label: &str, points: &[Point]) -> anyhow::Result<()> {
    let axes = Axes::of(points);
    let root = SVGBackend::with_string(svg, (900, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(axes.x.clone(), axes.y.clone())?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc("PSNR vs reference (dB; top line = identical)")
        .draw()?;
    let mut names: Vec<String> = points.iter().map(|p| p.series.clone()).collect();
    names.dedup();
    for (i, name) in names.iter().enumerate() {
        draw_series(
            &mut chart,
            &axes,
            points,
            name,
            Palette99::pick(i).to_rgba(),
        )?;
    }
    draw_front(&mut chart, &axes, points)?;
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;
    root.present()?;
    Ok(())
}

/// One swept parameter: its line, its points and their value labels.
fn draw_series(
    chart: &mut Chart,
    axes: &Axes,
    points: &[Point],
    name: &str,
    color: RGBAColor,
) -> anyhow::Result<()> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.series == name)
        .map(|p| (p.time_ms, axes.y_of(p.psnr_db)))
        .collect();
    chart
        .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))?
        .label(name.to_string())
        .legend(move |(x, yy)| {
            PathElement::new(vec![(x, yy), (x + 16, yy)], color.stroke_width(2))
        });
    chart.draw_series(
        pts.iter()
            .map(|&(x, yy)| Circle::new((x, yy), 4, color.filled())),
    )?;
    for p in points.iter().filter(|p| p.series == name) {
        chart.draw_series(std::iter::once(Text::new(
            p.label.clone(),
            (p.time_ms, axes.y_of(p.psnr_db)),
            ("sans-serif", 11).into_font().color(&BLACK),
        )))?;
    }
    Ok(())
}

/// The Pareto front, ringed.
fn draw_front(chart: &mut Chart, axes: &Axes, points: &[Point]) -> anyhow::Result<()> {
    let front: Vec<(f64, f64)> = pareto(points)
        .into_iter()
        .map(|i| (points[i].time_ms, axes.y_of(points[i].psnr_db)))
        .collect();
    chart
        .draw_series(LineSeries::new(front.clone(), BLACK.stroke_width(1)))?
        .label("Pareto front")
        .legend(|(x, yy)| PathElement::new(vec![(x, yy), (x + 16, yy)], BLACK.stroke_width(1)));
    chart.draw_series(
        front
            .iter()
            .map(|&(x, yy)| Circle::new((x, yy), 7, BLACK.stroke_width(1))),
    )?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pareto_keeps_only_undominated_points() {
        let p = |t: f64, q: f64| Point {
            series: "s".into(),
            time_ms: t,
            psnr_db: q,
            label: String::new(),
        };
        let pts = vec![
            p(1.0, 20.0),
            p(2.0, 18.0),
            p(3.0, 30.0),
            p(4.0, f64::INFINITY),
            p(5.0, 25.0),
        ];
        assert_eq!(pareto(&pts), vec![0, 2, 3]);
    }
}
