//! What the window keeps of camera paths and recording: the keys being edited, a pending
//! `record` and the one in progress (what they do is in `motion.rs`).

use std::path::PathBuf;

use super::console::RecordSpec;
use marchlab_capture::frames_out::FrameWriter;
use marchlab_scene::camera::Camera;
use marchlab_scene::camera_path::{CameraKey, Easing};
use marchlab_scene::scene::SceneConfig;

/// The camera's path and an animation being recorded.
pub struct Motion {
    /// The camera the scene opened with (R returns to it).
    pub preset_camera: Camera,
    /// The path's keys as edited (a path needs two).
    pub keys: Vec<CameraKey>,
    /// How time runs along the path.
    pub easing: Easing,
    /// A `record` the next frame starts.
    pub pending: Option<RecordSpec>,
    /// The animation being recorded.
    pub recording: Option<Recording>,
    /// Keys and mouse: the fly camera and `iMouse`.
    pub input: super::state::Input,
}

impl Motion {
    /// The motion of a freshly opened scene.
    pub fn of(config: &SceneConfig) -> Self {
        Self {
            preset_camera: config.camera,
            keys: config
                .path
                .as_ref()
                .map(|p| p.keys().to_vec())
                .unwrap_or_default(),
            easing: config.path.as_ref().map(|p| p.easing()).unwrap_or_default(),
            pending: None,
            recording: None,
            input: super::state::Input::default(),
        }
    }
}

/// `record` in progress: a snapshot of the scene, the next frame, the file.
pub struct Recording {
    pub(super) spec: RecordSpec,
    pub(super) look: marchlab_capture::sequence::FrameSequence,
    pub(super) config: SceneConfig,
    pub(super) next: u32,
    pub(super) writer: FrameWriter,
}

impl Recording {
    /// Frames written and in all.
    pub fn progress(&self) -> (u32, u32) {
        (self.next, self.spec.frames())
    }

    /// The file.
    pub fn file(&self) -> &PathBuf {
        &self.spec.file
    }
}
