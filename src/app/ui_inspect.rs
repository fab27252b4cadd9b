//! The inspector's panel: what ended the pixel's rays, the hit (point, normal, material),
//! a ray selector, d and the step length against t, the slice (the thesis's Obr. 4) with the
//! ray, each step's circle and the other rays projected onto it (scroll: zoom, drag: pan,
//! hover: the step's row), and the step table (hover a row: its circle).

use egui::{pos2, vec2, Color32, Rect, RichText, Sense, Stroke};
use glam::DVec3;

use super::inspector::Inspected;
use super::session::Session;
use marchlab_render::inspect::slice::Plane;
use marchlab_scene::codes::RayKind;

/// Draw the panel while a pixel is inspected.
pub fn inspector_window(ctx: &egui::Context, s: &mut Session) {
    if s.inspector.open.is_none() {
        return;
    }
    let mut open = true;
    let mut plane = None;
    egui::Window::new("Inspector")
        .open(&mut open)
        .default_width(500.0)
        .vscroll(true)
        .show(ctx, |ui| {
            let Some(i) = s.inspector.open.as_mut() else {
                return;
            };
            summary(ui, i);
            ui.horizontal(|ui| {
                ui.label("slice plane:");
                let now = i.plane.plane;
                if ui.radio(now == Plane::Up, "camera up").clicked() {
                    plane = Some(Plane::Up);
                }
                if ui.radio(now == Plane::Normal, "hit normal").clicked() {
                    plane = Some(Plane::Normal);
                }
            });
            slice_view(ui, i);
            ray_picker(ui, i);
            plot(ui, i);
            table(ui, i);
        });
    if let Some(p) = plane {
        s.inspector_plane(p);
    }
    if !open {
        s.inspector.open = None;
    }
}

fn summary(ui: &mut egui::Ui, i: &Inspected) {
    let f = &i.found;
    let head = match f.primary() {
        Some(p) => format!(
            "pixel {},{} of {}x{}: {} steps, {} at t = {:.5}; {} rays; {:.0} ms",
            f.pixel.0,
            f.pixel.1,
            f.size.0,
            f.size.1,
            p.steps.len(),
            p.stop.words(),
            p.end_t,
            f.rays_traced,
            i.ms
        ),
        None => "no primary ray recorded".into(),
    };
    ui.label(RichText::new(head).strong());
    if let Some(h) = f.hit() {
        let v = |a: [f64; 3]| format!("({:.4}, {:.4}, {:.4})", a[0], a[1], a[2]);
        ui.label(format!("hit {}  normal {}", v(h.origin), v(h.direction)));
        if let Some(m) = &h.material {
            ui.label(format!(
                "material colour {}, reflectivity {:.2}, refractivity {:.2}, ior {:.2}",
                v(m.color),
                m.reflectivity,
                m.refractivity,
                m.ior
            ));
        }
    }
}

fn ray_label(i: &Inspected, k: usize) -> String {
    let r = &i.found.rays[k];
    format!(
        "{k}: {} {} — {}, {} steps",
        r.kind.name(),
        r.index,
        r.stop.words(),
        r.steps.len()
    )
}

fn ray_picker(ui: &mut egui::Ui, i: &mut Inspected) {
    let mut k = i.ray.min(i.found.rays.len().saturating_sub(1));
    egui::ComboBox::from_label("ray")
        .selected_text(ray_label(i, k))
        .show_ui(ui, |ui| {
            for n in 0..i.found.rays.len() {
                ui.selectable_value(&mut k, n, ray_label(i, n));
            }
        });
    if k != i.ray {
        i.ray = k;
        i.hovered = None;
    }
}

/// d (orange) and the step length (blue) against t for the selected ray.
fn plot(ui: &mut egui::Ui, i: &Inspected) {
    let Some(ray) = i.found.rays.get(i.ray) else {
        return;
    };
    let (rect, _) = ui.allocate_exact_size(vec2(ui.available_width(), 110.0), Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, Color32::from_gray(24));
    if ray.steps.is_empty() {
        return;
    }
    let t1 = ray.steps.iter().map(|s| s.t).fold(f64::MIN, f64::max);
    let t0 = ray.steps.iter().map(|s| s.t).fold(f64::MAX, f64::min);
    let top = ray
        .steps
        .iter()
        .map(|s| s.d.abs().max(s.step.abs()))
        .fold(1e-9, f64::max);
    let at = |t: f64, v: f64| {
        let x = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.5 };
        pos2(
            rect.left() + 4.0 + x as f32 * (rect.width() - 8.0),
            rect.center().y - (v / top) as f32 * (rect.height() / 2.0 - 4.0),
        )
    };
    painter.line_segment(
        [at(t0, 0.0), at(t1, 0.0)],
        Stroke::new(1.0, Color32::from_gray(90)),
    );
    let d: Vec<_> = ray.steps.iter().map(|s| at(s.t, s.d)).collect();
    let step: Vec<_> = ray.steps.iter().map(|s| at(s.t, s.step)).collect();
    painter.line(d, Stroke::new(1.5, Color32::from_rgb(240, 160, 60)));
    painter.line(step, Stroke::new(1.0, Color32::from_rgb(90, 160, 250)));
    if let Some(s) = i.hovered.and_then(|k| ray.steps.get(k)) {
        let x = at(s.t, 0.0).x;
        painter.line_segment(
            [pos2(x, rect.top()), pos2(x, rect.bottom())],
            Stroke::new(1.0, Color32::WHITE),
        );
    }
    ui.label(format!(
        "d (orange) and step (blue) against t from {t0:.4} to {t1:.4}; scale ±{top:.4}"
    ));
}

/// The slice with its overlay; scroll zooms about the pointer, a drag pans.
fn slice_view(ui: &mut egui::Ui, i: &mut Inspected) {
    let Some(image) = &i.image else {
        ui.label("drawing the slice…");
        return;
    };
    let (w, h) = (image.size.0 as usize, image.size.1 as usize);
    let texture = i.texture.get_or_insert_with(|| {
        ui.ctx().load_texture(
            "inspector-slice",
            egui::ColorImage::from_rgba_unmultiplied([w, h], &image.rgba),
            egui::TextureOptions::LINEAR,
        )
    });
    let (rect, response) =
        ui.allocate_exact_size(vec2(w as f32, h as f32), Sense::click_and_drag());
    let painter = ui.painter_at(rect);
    painter.image(
        texture.id(),
        rect,
        Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0)),
        Color32::WHITE,
    );
    if let Some(k) = overlay(&painter, rect, i, response.hover_pos()) {
        i.hovered = Some(k);
    }
    zoom_and_pan(ui, &response, rect, i);
    ui.label("scroll: zoom, drag: pan; hover a step");
}

/// Scroll zooms about the pointer, a drag pans; either draws the slice again.
fn zoom_and_pan(ui: &egui::Ui, response: &egui::Response, rect: Rect, i: &mut Inspected) {
    let scroll = ui.input(|inp| inp.smooth_scroll_delta.y);
    if let (Some(p), true) = (response.hover_pos(), scroll != 0.0) {
        let f = (
            (p.x - rect.left()) / rect.width(),
            (p.y - rect.top()) / rect.height(),
        );
        i.plane.zoom(
            (f64::from(scroll) / 200.0).exp(),
            (f64::from(f.0), f64::from(f.1)),
        );
        i.image = None;
    }
    if response.dragged() {
        let dv = response.drag_delta();
        i.plane.pan((
            f64::from(dv.x / rect.width()),
            f64::from(dv.y / rect.height()),
        ));
        i.image = None;
    }
}

/// The rays, the selected ray's circles and its hit over the slice in `rect`; returns the
/// step under `pointer`.
fn overlay(
    painter: &egui::Painter,
    rect: Rect,
    i: &Inspected,
    pointer: Option<egui::Pos2>,
) -> Option<usize> {
    let size = (f64::from(rect.width()), f64::from(rect.height()));
    let plane = i.plane;
    let to_screen = |p: DVec3| {
        let (x, y) = plane.pixel(plane.uv(p), size);
        pos2(rect.left() + x as f32, rect.top() + y as f32)
    };
    let px_per_unit = (1.0 / plane.scale(size.0)) as f32;
    for r in &i.found.rays {
        if !(r.kind.is_marched() || r.kind == RayKind::Shadow) {
            continue;
        }
        let (o, d) = (DVec3::from_array(r.origin), DVec3::from_array(r.direction));
        let end = r.drawn_end();
        let colour = match r.kind {
            RayKind::Primary => Color32::BLACK,
            RayKind::Shadow => Color32::from_rgb(200, 130, 0),
            _ => Color32::from_rgb(0, 100, 200),
        };
        painter.line_segment(
            [to_screen(o + d * r.start_t), to_screen(o + d * end)],
            Stroke::new(1.0, colour),
        );
    }
    let mut hovered = None;
    if let Some(ray) = i.found.rays.get(i.ray).filter(|r| r.kind.is_marched()) {
        let (o, d) = (
            DVec3::from_array(ray.origin),
            DVec3::from_array(ray.direction),
        );
        for s in &ray.steps {
            let c = to_screen(o + d * s.t);
            let on = i.hovered == Some(s.k as usize);
            let stroke = if on {
                Stroke::new(2.0, Color32::WHITE)
            } else {
                Stroke::new(1.0, Color32::from_gray(30))
            };
            painter.circle_stroke(c, s.d.abs() as f32 * px_per_unit, stroke);
            painter.circle_filled(c, 2.0, Color32::from_gray(20));
            if pointer.is_some_and(|p| p.distance(c) < 5.0) {
                hovered = Some(s.k as usize);
            }
        }
        if ray.stop.is_hit() {
            painter.circle_filled(to_screen(o + d * ray.end_t), 4.0, Color32::RED);
        }
    }
    hovered
}

fn table(ui: &mut egui::Ui, i: &mut Inspected) {
    let Some(ray) = i.found.rays.get(i.ray) else {
        return;
    };
    let mut hovered = None;
    egui::ScrollArea::vertical()
        .max_height(220.0)
        .show(ui, |ui| {
            egui::Grid::new("inspector-steps")
                .striped(true)
                .show(ui, |ui| {
                    for h in ["k", "t", "d", "step", "omega / extra", "evals"] {
                        ui.label(RichText::new(h).strong());
                    }
                    ui.end_row();
                    for s in &ray.steps {
                        let on = i.hovered == Some(s.k as usize);
                        let cell = |ui: &mut egui::Ui, text: String| {
                            let t = RichText::new(text).monospace();
                            ui.label(if on {
                                t.color(Color32::WHITE).strong()
                            } else {
                                t
                            })
                        };
                        let mut row_hovered = cell(ui, s.k.to_string()).hovered();
                        for v in [s.t, s.d, s.step, s.omega] {
                            row_hovered |= cell(ui, format!("{v:.6}")).hovered();
                        }
                        row_hovered |= cell(ui, s.evals.to_string()).hovered();
                        if row_hovered {
                            hovered = Some(s.k as usize);
                        }
                        ui.end_row();
                    }
                });
        });
    if hovered.is_some() {
        i.hovered = hovered;
    }
}

/// The controls panel's inspector section: inspect mode and the numerics check.
pub fn controls_section(ui: &mut egui::Ui, s: &mut Session) {
    ui.horizontal(|ui| {
        ui.toggle_value(&mut s.inspector.mode, "Inspect a pixel (I)");
        if ui.button("Check numerics").clicked() {
            let result = s.check_numerics().map_err(|e| e.to_string());
            s.inspector.numerics = Some(result);
        }
    });
    if s.inspector.mode {
        ui.label("click the image to inspect that pixel's rays");
    }
    ui.checkbox(
        &mut s.inspector.numerics_after_reload,
        "check numerics after each reload (when still)",
    );
    match &s.inspector.numerics {
        Some(Ok(f)) => {
            let colour = if f.overshoot_pixels > 0 {
                Color32::from_rgb(255, 120, 120)
            } else if f.safe_factor() < 1.0 {
                Color32::YELLOW
            } else {
                Color32::LIGHT_GREEN
            };
            ui.label(RichText::new(f.summary()).color(colour));
        }
        Some(Err(e)) => {
            ui.label(
                RichText::new(format!("numerics: {e}")).color(Color32::from_rgb(255, 120, 120)),
            );
        }
        None => {}
    }
}
