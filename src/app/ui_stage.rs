//! The Stage panel: tempo (with a tap button), the OSC listener's counts, and the sound in's
//! level meter and `@audio` bands.

use super::session::Session;

/// The panel's body.
pub fn section(ui: &mut egui::Ui, s: &mut Session) {
    let b = s.stage.tempo.beat_at(s.clock.time);
    ui.horizontal(|ui| {
        ui.label(format!(
            "{:.1} BPM  beat {:.0}  bar {}",
            b.bpm,
            b.beats.floor(),
            b.bar
        ));
        if ui.button("Tap (B)").clicked() {
            s.tap(std::time::Instant::now());
        }
    });
    // The beat's phase as a bar that fills once a beat.
    ui.add(egui::ProgressBar::new(b.phase as f32).desired_height(4.0));
    match &s.stage.osc {
        Some(osc) => ui.label(format!(
            "OSC udp {}: {} applied, {} refused",
            osc.addr, s.stage.applied, s.stage.refused
        )),
        None => ui.label("OSC off (--osc PORT)"),
    };
    if s.stage.compile_failures > 0 {
        ui.label(format!(
            "{} failed save(s); playing the last good build",
            s.stage.compile_failures
        ));
    }
    let Some(capture) = &s.audio.capture else {
        ui.label("Sound in off (an @audio uniform or --audio-in starts it)");
        return;
    };
    let level = s.audio.last.as_ref().map_or(0.0, |a| a.level);
    ui.label(format!("Sound in: {}", capture.device));
    // Full scale is an RMS of about 0.7; the meter reads in dB from -60.
    let db = 20.0 * level.max(1e-6).log10();
    ui.add(
        egui::ProgressBar::new(((db + 60.0) / 60.0).clamp(0.0, 1.0) as f32)
            .text(format!("level {db:.0} dB")),
    );
    for (name, v) in &s.audio.values {
        ui.add(egui::ProgressBar::new(v.clamp(0.0, 1.0) as f32).text(format!("{name} {v:.3}")));
    }
}
