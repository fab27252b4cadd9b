//! Camera paths and recording in the window: keys added at the current camera and time,
//! the camera following the path while it plays, and `record`, which renders an animation
//! offscreen through the engine, one frame per window frame, while the window keeps
//! running — the same requests `render --frames` makes, so the same frames.

use super::console::{ConsoleError, RecordSpec};
use super::motion_state::Recording;
use super::session::Session;
use marchlab_capture::capture::RenderParams;
use marchlab_capture::frames_out::{frames_word, FrameWriter};
use marchlab_scene::camera_path::{CameraKey, CameraPath};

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
    /// one, as `render --frames` does); the answer comes when the file is written, and the
    /// console keeps answering other commands meanwhile.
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
        let mut config = self.config.clone();
        config.follow_path = config.path.is_some();
        let text = self.record_params(&config, size, spec.samples, spec.fps, 0);
        let writer = FrameWriter::create(
            &spec.file,
            (size, spec.fps, frames),
            &text.text_chunks(),
            false,
        )
        .map_err(|e| ConsoleError(format!("record: {e:#}")))?;
        for w in writer.warnings() {
            super::log::line(format_args!("record: {w}"));
        }
        let look = marchlab_capture::sequence::FrameSequence {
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
            let started = self.start_recording(spec, size);
            if let Err(e) = &started {
                self.reply(&format!("error: {e}"));
            }
            // Lines queued behind the start are answered now, while it records.
            self.pump();
            if started.is_err() {
                return;
            }
        }
        let Some(rec) = self.motion.recording.as_mut() else {
            return;
        };
        let image = rec.look.frame(&mut self.engine, &mut rec.config, rec.next);
        let pushed = match image {
            Err(e) => Err(e.to_string()),
            Ok(image) => {
                let (k, look) = (rec.next, rec.look);
                let config = rec.config.clone();
                let params = self.record_params(&config, look.size, look.samples, look.fps, k);
                self.motion
                    .recording
                    .as_mut()
                    .map_or(Ok(None), |rec| {
                        rec.writer
                            .push(&image.color, look.size, &params.text_chunks())
                    })
                    .map_err(|e| format!("{e:#}"))
            }
        };
        let Some(rec) = self.motion.recording.as_mut() else {
            return;
        };
        rec.next += 1;
        let done = rec.next >= rec.spec.frames();
        let answer = match pushed {
            Err(e) => Some(format!("error: record: {e}")),
            Ok(_) if done => self.motion.recording.take().map(|rec| {
                let frames = rec.spec.frames();
                let warnings: Vec<String> = rec.writer.warnings().to_vec();
                match rec.writer.finish() {
                    Ok(path) if warnings.is_empty() => {
                        format!("ok {} frames={frames}", path.display())
                    }
                    Ok(path) => format!(
                        "ok {} frames={frames} {}",
                        path.display(),
                        warnings.join("; ")
                    ),
                    Err(e) => format!("error: record: {e:#}"),
                }
            }),
            Ok(_) => None,
        };
        if let Some(answer) = answer {
            self.end_recording(&answer);
        }
    }

    /// `record-cancel` (or `quit` during a recording): stop it; its part file goes with it
    /// (frames of a %d pattern already written stay, each whole). Whether one was running.
    pub(super) fn cancel_recording(&mut self, why: &str) -> bool {
        match self.motion.recording.take() {
            Some(rec) => {
                let (done, all) = rec.progress();
                drop(rec);
                self.end_recording(&format!(
                    "error: record: {why} after {done} of {}",
                    frames_word(all)
                ));
                true
            }
            None => false,
        }
    }

    /// A recording ended with `answer`: log it, show it, and answer its `record` line.
    fn end_recording(&mut self, answer: &str) {
        self.motion.recording = None;
        super::log::line(format_args!("record: {answer}"));
        self.ui.message = answer.to_string();
        self.reply(answer);
        self.pump();
    }

    /// The parameters frame `k` of a recording is stored with.
    fn record_params(
        &self,
        config: &marchlab_scene::scene::SceneConfig,
        size: (u32, u32),
        samples: u32,
        fps: f64,
        k: u32,
    ) -> RenderParams {
        let mut params = RenderParams::from_config(
            config,
            &self.engine.values(config),
            size,
            self.engine.info.to_string(),
        );
        params.samples = samples;
        params.sequence.frame = k;
        params.sequence.fps = Some(fps);
        params
    }
}
