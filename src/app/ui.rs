//! The egui overlay: scene menu (Esc), diagnostics with a stale marker, sliders grouped by
//! declaring file, effect toggles, view selector, timing with a frame-time graph,
//! screenshot and preset saving.

use egui::{Color32, RichText};

use super::session::Session;
use marchlab_scene::scene::{Effect, Marcher, Named, SceneConfig, View};
use marchlab_shader::{UniformType, UniformValue, Widget};

/// Draw the overlay for this frame.
pub fn overlay(ui: &mut egui::Ui, s: &mut Session) {
    let ctx = ui.ctx().clone();
    s.ui.live
        .refresh(std::time::Instant::now(), &s.stats, s.clock.time);
    s.ui.rects.clear();
    if s.ui.hidden {
        if s.builds.stale {
            diagnostics_window(&ctx, s);
        }
        return;
    }
    egui::Panel::left("marchlab_controls")
        .resizable(true)
        .default_size(300.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| controls(ui, s));
        });
    super::ui_timing::timing_window(&ctx, s);
    if !s.builds.diagnostics.is_empty() || s.builds.stale || s.sound.error.is_some() {
        diagnostics_window(&ctx, s);
    }
    if s.ui.menu_open {
        scene_menu(&ctx, s);
    }
    super::ui_inspect::inspector_window(&ctx, s);
}

fn controls(ui: &mut egui::Ui, s: &mut Session) {
    ui.heading(s.title());
    if let Some((_, p)) = s.config.preset() {
        if let Some(f) = &p.figure {
            ui.label(format!("thesis {f}"));
        }
    }
    ui.horizontal(|ui| {
        if ui.button("Scenes (Esc)").clicked() {
            s.ui.menu_open = !s.ui.menu_open;
            s.ui.menu_presets = None;
        }
        if ui.button("Screenshot (F12)").clicked() {
            s.request_screenshot(None);
        }
    });
    ui.horizontal(|ui| {
        if ui
            .button(if s.clock.paused {
                "Play (P)"
            } else {
                "Pause (P)"
            })
            .clicked()
        {
            s.clock.paused = !s.clock.paused;
        }
        if ui.button("Restart time (T)").clicked() {
            s.clock.time = 0.0;
        }
        if ui.button("Reset camera (R)").clicked() {
            s.reset_camera();
        }
    });
    ui.label(format!("time {:.2} s", s.ui.live.time));
    super::ui_path::timeline(ui, s);
    save_row(ui, s);
    if !s.ui.message.is_empty() {
        ui.label(&s.ui.message);
    }
    ui.separator();
    let mut view = s.config.view;
    egui::ComboBox::from_label("view")
        .selected_text(view.name())
        .show_ui(ui, |ui| {
            for v in View::ALL {
                ui.selectable_value(&mut view, *v, v.name());
            }
        });
    if view != s.config.view {
        s.config.view = view;
        s.request_build(false);
    }
    ui.collapsing("Effects", |ui| {
        for fx in Effect::ALL {
            let mut on = s.config.effects.contains(fx);
            if ui.checkbox(&mut on, fx.name()).changed() {
                s.set_effect(*fx, on);
                s.request_build(false);
            }
        }
    });
    ui.collapsing("Marcher", |ui| {
        for m in Marcher::ALL {
            let mut on = s.config.marcher.contains(m);
            if ui.checkbox(&mut on, m.name()).changed() {
                s.set_marcher(*m, on);
                s.request_build(false);
            }
        }
    });
    ui.collapsing("Stage", |ui| super::ui_stage::section(ui, s));
    ui.collapsing("Inspect and numerics", |ui| {
        super::ui_inspect::controls_section(ui, s)
    });
    ui.separator();
    sliders(ui, s);
}

fn save_row(ui: &mut egui::Ui, s: &mut Session) {
    if ui
        .button("Export to Shadertoy")
        .on_hover_text("the scene as shown (camera, sliders, time) as one Shadertoy pass")
        .clicked()
    {
        let file = crate::export_write::fresh_name(&s.scene_stem());
        s.ui.message = match s.export_shadertoy(&file, false) {
            Ok(done) => format!("exported {done}"),
            Err(e) => format!("{e:#}"),
        };
    }
    let Some((file, _)) = s.config.preset() else {
        return;
    };
    let file = file.to_path_buf();
    ui.horizontal(|ui| {
        if ui.button("Save preset").clicked() {
            let r = s.save_preset(&file);
            s.ui.message = match r {
                Ok(()) => format!("saved {}", file.display()),
                Err(e) => e.to_string(),
            };
        }
        ui.add(
            egui::TextEdit::singleline(&mut s.ui.save_as)
                .hint_text("name")
                .desired_width(90.0),
        );
        if ui.button("Save as").clicked() {
            let name = s.ui.save_as.trim().to_string();
            s.ui.message = if name.is_empty() || name.contains(['/', '\\']) {
                "type a plain name first".into()
            } else {
                let target = save_as_folder(s).join(format!("{name}.toml"));
                match s.save_preset(&target) {
                    Ok(()) => format!("saved {}", target.display()),
                    Err(e) => e.to_string(),
                }
            };
        }
    });
}

fn sliders(ui: &mut egui::Ui, s: &mut Session) {
    ui.horizontal(|ui| {
        ui.strong("Uniforms");
        if ui.button("reset all").clicked() {
            s.config.values.clear();
        }
    });
    for n in &s.ui.notes {
        ui.label(RichText::new(n).color(Color32::YELLOW));
    }
    let mut files: Vec<std::path::PathBuf> =
        s.builds.specs.iter().map(|u| u.file.clone()).collect();
    files.dedup();
    for file in files {
        let name = file
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_default();
        egui::CollapsingHeader::new(name)
            .default_open(!file.to_string_lossy().contains("/lib/"))
            .show(ui, |ui| {
                let specs: Vec<_> = s
                    .builds
                    .specs
                    .iter()
                    // The sound in moves these: shown as meters in the Stage panel.
                    .filter(|u| u.file == file && !matches!(u.widget, Widget::Audio(_)))
                    .cloned()
                    .collect();
                for spec in specs {
                    let current = s
                        .config
                        .values
                        .get(&spec.name)
                        .filter(|v| v.fits(spec.ty))
                        .cloned()
                        .unwrap_or_else(|| spec.default.clone());
                    ui.horizontal(|ui| {
                        if let Some(v) = widget(ui, &spec.name, spec.ty, &spec.widget, &current) {
                            s.config.values.insert(spec.name.clone(), v);
                        }
                        if ui.small_button("reset").clicked() {
                            s.config.values.remove(&spec.name);
                        }
                        super::ui_stage::learn_button(ui, s, &spec.name);
                    });
                }
            });
    }
}

/// One uniform's widget; returns the new value when changed.
fn widget(
    ui: &mut egui::Ui,
    name: &str,
    ty: UniformType,
    w: &Widget,
    v: &UniformValue,
) -> Option<UniformValue> {
    let comps = v.as_f32s();
    match (ty, w) {
        // True for the one frame after the press (the session sets it back).
        (UniformType::Bool, Widget::Event) => ui
            .button(name)
            .clicked()
            .then_some(UniformValue::Bool(true)),
        (UniformType::Bool, _) => {
            let mut b = comps[0] != 0.0;
            ui.checkbox(&mut b, name)
                .changed()
                .then_some(UniformValue::Bool(b))
        }
        (UniformType::Int, Widget::Slider { min, max, log }) => {
            let mut i = comps[0] as i64;
            ui.add(
                egui::Slider::new(&mut i, *min as i64..=*max as i64)
                    .logarithmic(*log)
                    .text(name),
            )
            .changed()
            .then_some(UniformValue::Int(i))
        }
        (UniformType::Int, _) => {
            let mut i = comps[0] as i64;
            ui.add(egui::DragValue::new(&mut i).prefix(format!("{name} ")))
                .changed()
                .then_some(UniformValue::Int(i))
        }
        (UniformType::Float, Widget::Slider { min, max, log }) => {
            let mut f = f64::from(comps[0]);
            ui.add(
                egui::Slider::new(&mut f, *min..=*max)
                    .logarithmic(*log)
                    .text(name),
            )
            .changed()
            .then_some(UniformValue::Float(f))
        }
        (UniformType::Float, _) => {
            let mut f = f64::from(comps[0]);
            ui.add(
                egui::DragValue::new(&mut f)
                    .speed(0.01)
                    .prefix(format!("{name} ")),
            )
            .changed()
            .then_some(UniformValue::Float(f))
        }
        _ => vector_widget(ui, name, w, &comps),
    }
}

/// A vec2..vec4's widget: a colour picker for a colour, else one slider or drag value a
/// component.
fn vector_widget(ui: &mut egui::Ui, name: &str, w: &Widget, comps: &[f32]) -> Option<UniformValue> {
    let as_value = |c: &[f32]| UniformValue::Vec(c.iter().map(|x| f64::from(*x)).collect());
    match (comps, w) {
        ([r, g, b], Widget::Color) => {
            let mut c = [*r, *g, *b];
            let changed = ui.color_edit_button_rgb(&mut c).changed();
            ui.label(name);
            changed.then(|| as_value(&c))
        }
        ([r, g, b, a], Widget::Color) => {
            let mut c = [*r, *g, *b, *a];
            let changed = ui.color_edit_button_rgba_unmultiplied(&mut c).changed();
            ui.label(name);
            changed.then(|| as_value(&c))
        }
        _ => {
            let mut vals: Vec<f64> = comps.iter().map(|x| f64::from(*x)).collect();
            let mut changed = false;
            ui.vertical(|ui| {
                ui.label(name);
                for x in vals.iter_mut() {
                    changed |= match w {
                        Widget::Slider { min, max, log } => ui
                            .add(egui::Slider::new(x, *min..=*max).logarithmic(*log))
                            .changed(),
                        _ => ui.add(egui::DragValue::new(x).speed(0.01)).changed(),
                    };
                }
            });
            changed.then_some(UniformValue::Vec(vals))
        }
    }
}

fn diagnostics_window(ctx: &egui::Context, s: &Session) {
    egui::Window::new("Diagnostics")
        .anchor(egui::Align2::CENTER_BOTTOM, [0.0, -8.0])
        .default_width(640.0)
        .show(ctx, |ui| {
            if s.builds.stale {
                ui.label(
                    RichText::new(
                        "STALE IMAGE — the newest build failed; showing the last good program",
                    )
                    .color(Color32::from_rgb(255, 90, 90))
                    .strong(),
                );
            }
            for d in s.builds.diagnostics.iter().chain(&s.sound.error) {
                let color = if d.contains(": warning: ") {
                    Color32::YELLOW
                } else {
                    Color32::from_rgb(255, 140, 140)
                };
                ui.label(RichText::new(d).monospace().color(color));
            }
        });
}

fn scene_menu(ctx: &egui::Context, s: &mut Session) {
    let mut chosen = None;
    let presets = s.ui.menu_presets.get_or_insert_with(|| {
        s.project
            .preset_files()
            .into_iter()
            .filter_map(|(name, file)| {
                marchlab_scene::preset::Preset::load(&file)
                    .ok()
                    .map(|p| (name, file, p))
            })
            .collect()
    });
    egui::Window::new("Scenes")
        .anchor(egui::Align2::CENTER_CENTER, [0.0, 0.0])
        .default_width(520.0)
        .show(ctx, |ui| {
            for (name, file, p) in presets.iter() {
                ui.group(|ui| {
                    ui.horizontal(|ui| {
                        if ui.button(RichText::new(&p.title).strong()).clicked() {
                            chosen = Some(file.clone());
                        }
                        if let Some(f) = &p.figure {
                            ui.label(format!("thesis {f}"));
                        }
                        ui.label(RichText::new(name).weak());
                    });
                    ui.label(&p.description);
                });
            }
        });
    if let Some(file) = chosen {
        match SceneConfig::from_preset(&file) {
            Ok(c) => {
                s.load_config(c);
                s.request_build(false);
                s.ui.menu_open = false;
                s.ui.menu_presets = None;
            }
            Err(e) => s.ui.message = e.to_string(),
        }
    }
}

/// Where "Save as" writes: next to the open preset (or shader), except inside the embedded
/// library's folder, which is never written: then the working directory.
fn save_as_folder(s: &Session) -> std::path::PathBuf {
    let open = match &s.config.source {
        marchlab_scene::scene::Source::Preset { file, .. }
        | marchlab_scene::scene::Source::Shader { file } => {
            file.canonicalize().unwrap_or_else(|_| file.clone())
        }
        marchlab_scene::scene::Source::Project { dir } => dir.join("preset.toml"),
    };
    let folder = open
        .parent()
        .map(std::path::Path::to_path_buf)
        .unwrap_or_default();
    let embedded = marchlab_scene::embedded::installed_path();
    if embedded.is_some_and(|lib| folder.starts_with(lib)) || folder.as_os_str().is_empty() {
        std::path::PathBuf::from(".")
    } else {
        folder
    }
}
