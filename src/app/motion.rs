//! Camera paths and recording in the window: keys added at the current camera and time,
//! the camera following the path while it plays, and `record`, which renders an animation
//! offscreen through the engine, one frame per window frame, while the window keeps
//! running — the same requests `render --frames` makes, so the same frames.

use super::console::{ConsoleError, RecordSpec};
use super::motion_state::Recording;
use super::session::Session;
use crate::camera_path::{CameraKey, CameraPath};
use crate::export::AnimationWriter;

impl Session {
    /// `path-key`: a key at the current camera and time (replacing one at that time);
    /// the number of keys.
    pub(super) fn path_key(&mut self) -> usize {
        let cam = self.config.camera_now();
        let key = CameraKey {
            time: self.clock.time,
            position: cam.position.to_array(),
            yaw: cam.yaw,
            pitch: cam.pitch,
            fov: self
                .motion
                .keys
                .first()
                .and_then(|k| k.fov.map(|_| cam.fov)),
        };
        let keys = &mut self.motion.keys;
        keys.retain(|k| k.time != key.time);
        let at = keys.partition_point(|k| k.time < key.time);
        keys.insert(at, key);
        self.rebuild_path();
        self.motion.keys.len()
    }

    /// Remove key `i` (the overlay's timeline).
    pub(super) fn path_remove(&mut self, i: usize) {
        if i < self.motion.keys.len() {
            self.config.camera = self.config.camera_now();
            self.motion.keys.remove(i);
            self.rebuild_path();
        }
    }

    /// `path-clear`: no path; the camera stays where it is.
    pub(super) fn path_clear(&mut self) {
        self.config.camera = self.config.camera_now();
        self.motion.keys.clear();
        self.rebuild_path();
    }

    /// `path-play on|off`: follow the path as time runs (or stop where it is).
    pub(super) fn path_play(&mut self, on: bool) -> Result<(), ConsoleError> {
        if on && self.config.path.is_none() {
            return Err(ConsoleError(format!(
                "path-play: a camera path needs two keys (it has {}); add them with path-key",
                self.motion.keys.len()
            )));
        }
        if !on {
            self.config.camera = self.config.camera_now();
        }
        self.config.follow_path = on;
        Ok(())
    }

    fn rebuild_path(&mut self) {
        self.config.path = CameraPath::new(self.motion.keys.clone(), self.motion.easing).ok();
        if self.config.path.is_none() {
            self.config.follow_path = false;
        }
    }

    /// `record`: start rendering `spec` offscreen (frames follow the path when there is
    /// one, as `render --frames` does); the answer comes when the file is written.
    fn start_recording(
        &mut self,
        spec: RecordSpec,
        window: (u32, u32),
    ) -> Result<(), ConsoleError> {
        if self.motion.recording.is_some() {
            return Err("record: a recording is running; wait for its answer".into());
        }
        if self.engine.is_multipass() {
            return Err("record: a Shadertoy project's buffers run in the window; record it with marchlab render --project DIR --frames N".into());
        }
        if self.engine.loaded().is_none() {
            return Err("record: no program yet; fix the build first (diagnostics)".into());
        }
        let frames = spec.frames();
        let size = spec.size.unwrap_or(window);
        if size.0 == 0 || size.1 == 0 {
            return Err("record: the window is minimised; restore it or give WxH".into());
        }
        let writer = AnimationWriter::create(&spec.file, size, spec.fps, frames)
            .map_err(|e| ConsoleError(format!("record: {e}")))?;
        let mut config = self.config.clone();
        config.follow_path = config.path.is_some();
        let look = crate::sequence::FrameSequence {
            start_time: spec.start,
            fps: spec.fps,
            size,
            tiles: (1, 1),
            samples: spec.samples,
        };
        self.motion.recording = Some(Recording {
            spec,
            look,
            config,
            next: 0,
            writer,
        });
        Ok(())
    }

    /// Start a pending `record` (at the window's `size` unless it gives one), then render
    /// the next frame of the recording (one a window frame); answer when done.
    pub(super) fn record_step(&mut self, size: (u32, u32)) {
        if let Some(spec) = self.motion.pending.take() {
            if let Err(e) = self.start_recording(spec, size) {
                self.reply(&format!("error: {e}"));
                self.pump();
                return;
            }
        }
        let Some(rec) = self.motion.recording.as_mut() else {
            return;
        };
        let pushed = rec
            .look
            .frame(&mut self.engine, &mut rec.config, rec.next)
            .map_err(|e| e.to_string())
            .and_then(|image| rec.writer.push(&image.color).map_err(|e| e.to_string()));
        rec.next += 1;
        let done = rec.next >= rec.spec.frames();
        let answer = match pushed {
            Err(e) => Some(format!("error: record: {e}")),
            Ok(()) if done => self.motion.recording.take().map(|rec| {
                let frames = rec.spec.frames();
                match rec.writer.finish() {
                    Ok(path) => format!("ok {} frames={frames}", path.display()),
                    Err(e) => format!("error: record: {e}"),
                }
            }),
            Ok(()) => None,
        };
        if let Some(answer) = answer {
            self.motion.recording = None;
            super::log::line(format_args!("record: {answer}"));
            self.ui.message = answer.clone();
            self.reply(&answer);
            self.pump();
        }
    }
}
