//! The Timing window: frame and compile times, what the refinement is doing, the frame
//! budget and a graph of the last 5 s of frames.

use egui::Color32;

use super::session::Session;
use marchlab_render::refine::FramePlan;

pub(super) fn timing_window(ctx: &egui::Context, s: &mut Session) {
    egui::Window::new("Timing")
        .anchor(egui::Align2::RIGHT_TOP, [-8.0, 8.0])
        .resizable(false)
        .collapsible(true)
        .show(ctx, |ui| {
            let recent = s.ui.live.frame_ms.clone();
            times(ui, s, &recent);
            ui.label(refinement(s));
            let status = s.frames.status();
            if let Some(why) = status.blocked {
                ui.label(format!("no refinement: {why}"));
            }
            let mut budget = status.budget_ms;
            let slider = egui::Slider::new(&mut budget, 0.0..=200.0)
                .text("frame budget ms (0: full resolution)");
            if ui.add(slider).changed() {
                s.frames.set_budget(budget);
            }
            frame_graph(ui, &recent);
        });
}

/// FPS, CPU and GPU frame time, the last compile and the cost per pixel.
fn times(ui: &mut egui::Ui, s: &Session, recent: &[f64]) {
    let sum = marchlab_lab::stats::Summary::of(recent);
    ui.label(format!(
        "FPS {:.1}   CPU frame {:.1} ms (median {:.1})",
        1000.0 / sum.median_ms,
        recent.last().copied().unwrap_or(0.0),
        sum.median_ms
    ));
    ui.label(match s.stats.gpu_ms {
        Some(g) => format!("GPU {g:.2} ms (timer query)"),
        None => "GPU time: n/a (timer queries are not real on this driver)".into(),
    });
    let compiling = if s.live.building() {
        " — compiling…"
    } else {
        ""
    };
    ui.label(format!(
        "last compile {:.0} ms (assemble, compile, link, warm draw) + first frame {:.0} ms{compiling}",
        s.builds.compile_ms, s.builds.first_frame_ms,
    ));
    if let Some((evals, steps)) = s.stats.evals_steps {
        ui.label(marchlab_render::inspect::counters_line(
            &s.engine, evals, steps,
        ));
    }
}

/// Changing (at what scale), refining (how far) or converged.
fn refinement(s: &Session) -> String {
    let f = s.frames.status();
    match f.plan {
        FramePlan::Changing => format!("changing: scale {:.0} % per axis", f.scale * 100.0),
        FramePlan::Refine { .. } => {
            format!("refining: {} / {} samples", f.refined, f.max_samples)
        }
        FramePlan::Done => format!("converged: {} samples, idle", f.refined.max(1)),
    }
}

/// The frame times of the last 5 s as a line, scaled to the slowest.
fn frame_graph(ui: &mut egui::Ui, recent: &[f64]) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(260.0, 60.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, Color32::from_black_alpha(120));
    let max = recent.iter().copied().fold(1.0, f64::max);
    let n = recent.len().max(2);
    let pts: Vec<egui::Pos2> = recent
        .iter()
        .enumerate()
        .map(|(i, ms)| {
            egui::pos2(
                rect.left() + rect.width() * i as f32 / (n - 1) as f32,
                rect.bottom() - rect.height() * (*ms / max) as f32,
            )
        })
        .collect();
    painter.add(egui::Shape::line(
        pts,
        egui::Stroke::new(1.0, Color32::LIGHT_GREEN),
    ));
    painter.text(
        rect.left_top(),
        egui::Align2::LEFT_TOP,
        format!("{max:.0} ms, last 5 s"),
        egui::FontId::monospace(10.0),
        Color32::WHITE,
    );
}
