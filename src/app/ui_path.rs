//! The overlay's timeline: the camera path's keys (add at the current camera and time,
//! remove one, clear), playing along the path, scrubbing its time, and a recording's progress. The
//! preset's Save writes the keys.

use super::session::Session;

pub(super) fn timeline(ui: &mut egui::Ui, s: &mut Session) {
    ui.collapsing(
        format!("Camera path ({} keys)", s.motion.keys.len()),
        |ui| {
            ui.horizontal(|ui| {
                if ui.button("Add key here").clicked() {
                    s.path_key();
                }
                if ui.button("Clear").clicked() {
                    s.path_clear();
                }
                let mut play = s.config.follow_path;
                let enabled = s.config.path.is_some();
                if ui
                    .add_enabled(enabled, egui::Checkbox::new(&mut play, "Play along"))
                    .changed()
                {
                    let _ = s.path_play(play);
                }
            });
            if let Some(path) = &s.config.path {
                let (t0, t1) = path.span();
                let mut t = s.clock.time;
                if ui
                    .add(egui::Slider::new(&mut t, t0..=t1).text("path time s"))
                    .changed()
                {
                    s.clock.time = t;
                    s.clock.paused = true;
                }
            } else {
                ui.label("two keys make a path");
            }
            let mut remove = None;
            for (i, k) in s.motion.keys.iter().enumerate() {
                ui.horizontal(|ui| {
                    if ui.small_button("remove").clicked() {
                        remove = Some(i);
                    }
                    ui.label(format!(
                        "t {:.2}: ({:.2}, {:.2}, {:.2}) yaw {:.0} pitch {:.0}",
                        k.time, k.position[0], k.position[1], k.position[2], k.yaw, k.pitch
                    ));
                });
            }
            if let Some(i) = remove {
                s.path_remove(i);
            }
        },
    );
    if let Some(rec) = &s.motion.recording {
        let (done, all) = rec.progress();
        ui.add(
            egui::ProgressBar::new(done as f32 / all.max(1) as f32)
                .text(format!("recording {}: {done}/{all}", rec.file().display())),
        );
    }
}
