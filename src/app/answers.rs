//! The console side of a session: queueing command lines, answering each with exactly one
//! `ok` / `error:` line on stdout, and holding answers back while a screenshot, a reload or a
//! `wait-reload` is pending.

use std::time::Instant;

use super::console::{self, Command};
use super::session::Session;
use crate::preset::KNOWN_EFFECTS;
use crate::scene::SceneConfig;

impl Session {
    pub(super) fn reply(&mut self, line: &str) {
        use std::io::Write;
        let mut out = std::io::stdout().lock();
        let _ = writeln!(out, "{line}");
        let _ = out.flush();
        self.reloads_answered = self.reloads_done;
    }

    fn blocked(&self) -> bool {
        self.waiting_reload.is_some()
            || self.screenshots.iter().any(|(_, console)| *console)
            || !self.window_shots.is_empty()
            || self.inflight.as_ref().is_some_and(|f| f.answer)
            || self.presenting.as_ref().is_some_and(|p| p.answer)
    }

    /// A console line arrived.
    pub fn console(&mut self, line: String) {
        self.queue.push_back(line);
        self.pump();
    }

    pub(super) fn pump(&mut self) {
        while !self.blocked() {
            let Some(line) = self.queue.pop_front() else {
                break;
            };
            self.handle(&line);
        }
    }

    fn handle(&mut self, line: &str) {
        let cmd = match console::parse(line) {
            Ok(c) => c,
            Err(e) => return self.reply(&format!("error: {e}")),
        };
        match cmd {
            Command::Screenshot(path) => self.request_screenshot(Some(path)),
            Command::ScreenshotWindow(path) => self.window_shots.push(path),
            Command::Set(name, value) => match self.config.set_value(&self.specs, &name, &value) {
                Ok(()) => self.reply("ok"),
                Err(e) => self.reply(&format!("error: {e}")),
            },
            Command::Preset(name) => {
                let file = self.project.preset_path(&name);
                match SceneConfig::from_preset(&file) {
                    Ok(c) => {
                        self.load_config(c);
                        self.rebuild(Vec::new(), None, true);
                    }
                    Err(e) => self.reply(&format!("error: {e}")),
                }
            }
            Command::Effect(name, on) => {
                if !KNOWN_EFFECTS.contains(&name.as_str()) {
                    return self.reply(&format!(
                        "error: unknown effect `{name}`; known: {}",
                        KNOWN_EFFECTS.join(", ")
                    ));
                }
                self.set_effect(&name, on);
                self.rebuild(Vec::new(), None, true);
            }
            Command::Camera(pos, yaw, pitch) => {
                self.config.camera.position = glam::DVec3::from_array(pos);
                self.config.camera.yaw = yaw;
                self.config.camera.pitch = pitch;
                self.reply("ok");
            }
            Command::SavePreset(path) => match self.save_preset(&path) {
                Ok(()) => self.reply(&format!("ok {}", path.display())),
                Err(e) => self.reply(&format!("error: {e}")),
            },
            Command::Resize(w, h) => {
                self.resize = Some((w, h));
                self.reply("ok");
            }
            Command::Time(t) => {
                self.time = t;
                self.reply("ok");
            }
            Command::Pause => {
                self.paused = true;
                self.reply("ok");
            }
            Command::Play => {
                self.paused = false;
                self.reply("ok");
            }
            Command::WaitReload(secs) => {
                if self.reloads_done > self.reloads_answered {
                    self.reply(&format!("ok {}", self.last_outcome));
                } else {
                    self.waiting_reload =
                        Some(Instant::now() + std::time::Duration::from_secs_f64(secs.max(0.0)));
                }
            }
            Command::Fps => {
                let line = self.fps_line();
                self.max_compile_frame_ms = 0.0;
                self.reply(&line);
            }
            Command::Quit => {
                self.reply("ok");
                self.quit = true;
            }
        }
    }

    /// Median and latest frame figures as one `ok` line.
    pub fn fps_line(&self) -> String {
        let recent: Vec<f64> = self.frame_ms.iter().map(|(_, ms)| *ms).collect();
        let s = crate::stats::Summary::of(&recent);
        let span = match (self.frame_ms.front(), self.frame_ms.back()) {
            (Some(a), Some(b)) if self.frame_ms.len() > 1 => {
                (b.0 - a.0).as_secs_f64() / (self.frame_ms.len() - 1) as f64
            }
            _ => f64::NAN,
        };
        let gpu = self
            .gpu_ms
            .map(|g| format!("{g:.2}"))
            .unwrap_or_else(|| "n/a".into());
        let (evals, steps) = self.evals_steps.unwrap_or((f64::NAN, f64::NAN));
        format!(
            "ok fps={:.1} frame_ms={:.2} median_ms={:.2} max_ms={:.2} max_compile_frame_ms={:.2} gpu_ms={gpu} compile_ms={:.0} evals_per_pixel={evals:.1} steps_per_pixel={steps:.1} frames={}",
            1.0 / span,
            recent.last().copied().unwrap_or(f64::NAN),
            s.median_ms,
            s.max_ms,
            self.max_compile_frame_ms,
            self.compile_ms,
            self.frame
        )
    }
}
