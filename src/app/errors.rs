//! The window's errors, typed until they are shown: in the overlay, a console answer or
//! (opening the window) `main`'s message.

use marchlab_render::engine::BuildError;
use marchlab_scene::preset::PresetError;

/// A step of opening the window and its GL contexts failed.
#[derive(Debug, thiserror::Error)]
#[error("{step}: {cause}")]
pub struct WindowError {
    /// What marchlab was doing (`cannot create the window`, …).
    pub step: &'static str,
    /// The windowing library's reason, as it words it.
    pub cause: String,
}

impl WindowError {
    /// `step` failed because of `cause`.
    pub fn new(step: &'static str, cause: impl std::fmt::Display) -> Self {
        Self {
            step,
            cause: cause.to_string(),
        }
    }
}

/// The window could not start.
#[derive(Debug, thiserror::Error)]
pub enum StartError {
    /// The window or its contexts.
    #[error(transparent)]
    Window(#[from] WindowError),
    /// The engine's GL objects.
    #[error(transparent)]
    Engine(#[from] BuildError),
}

/// A screenshot that was not written.
#[derive(Debug, thiserror::Error)]
pub enum ScreenshotError {
    /// Encoding or writing the PNG.
    #[error("{0:#}")]
    Write(anyhow::Error),
    /// A minimised window has no pixels.
    #[error("the window is minimised; restore it first")]
    Minimised,
}

/// `save-preset` or the overlay's Save could not save.
#[derive(Debug, thiserror::Error)]
pub enum SavePresetError {
    /// A bare shader or a project has no preset to save into.
    #[error("only a preset can be saved (this is a bare shader or a project)")]
    NotAPreset,
    /// Writing the file.
    #[error(transparent)]
    Save(#[from] PresetError),
}
