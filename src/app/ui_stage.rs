//! The Stage panel: tempo (with a tap button), the OSC listener's counts, MIDI (its input,
//! bindings and learn), and the sound in's level meter and `@audio` bands; and each
//! control's MIDI learn button.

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
    midi_section(ui, s);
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

fn midi_section(ui: &mut egui::Ui, s: &mut Session) {
    let Some(input) = &s.midi.input else {
        ui.label("MIDI off (--midi, a preset's [midi], or a control's MIDI button)");
        return;
    };
    let st = input.status();
    let line = match (&st.port, st.connected.is_empty()) {
        (None, _) => format!(
            "MIDI: {}",
            st.problem.as_deref().unwrap_or("no JACK server")
        ),
        (Some(_), true) => "MIDI: waiting for a source".to_string(),
        (Some(_), false) => format!("MIDI: {}", st.connected.join(", ")),
    };
    ui.label(line);
    if let Some(last) = &s.midi.last {
        ui.label(format!("last: {last}"));
    }
    if let Some(name) = s.midi.mapper.learn.clone() {
        ui.horizontal(|ui| {
            ui.label(format!("learning {name}: move a knob or press a key"));
            if ui.small_button("cancel").clicked() {
                let _ = s.midi_learn(None);
            }
        });
    }
}

/// A control's MIDI button: shows its binding; a click arms learning for it (a second click
/// cancels).
pub fn learn_button(ui: &mut egui::Ui, s: &mut Session, name: &str) {
    let learning = s.midi.mapper.learn.as_deref() == Some(name);
    let text = match (learning, s.midi.mapper.bindings.get(name)) {
        (true, _) => "learning…".to_string(),
        (false, Some(source)) => source.to_string(),
        (false, None) => "MIDI".to_string(),
    };
    let button = ui
        .small_button(text)
        .on_hover_text("MIDI learn: click, then move a knob or press a key");
    s.ui.rects.record(
        format!("midi:{name}"),
        button.rect,
        ui.clip_rect(),
        ui.ctx().pixels_per_point(),
    );
    if button.clicked() {
        let target = (!learning).then(|| name.to_string());
        if let Err(e) = s.midi_learn(target) {
            super::log::line(format_args!("midi: {e}"));
        }
    }
}
