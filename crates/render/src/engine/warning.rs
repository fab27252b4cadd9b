//! What a frame could not do but drew anyway: kept by the engine until the front end takes
//! them (the window's diagnostics, a headless command's stderr).

use std::path::PathBuf;

use marchlab_gpu::GlError;

/// A part of a frame that was skipped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderWarning {
    /// A project's buffers could not be made at the frame's size: its buffer passes did
    /// not run, and passes reading them see stale or empty buffers.
    #[error("{}: warning: buffer passes skipped: {cause}; the image reads stale buffers (resize the window smaller, or restart with T)", file.display())]
    Buffers {
        /// The first buffer pass's file.
        file: PathBuf,
        /// The driver's word.
        cause: String,
    },
    /// A buffer pass wrote NaN or Inf.
    #[error("{}: wrote NaN/Inf in {pixels} pixels at frame {frame}; passes that read it get undefined values (black on screen)", file.display())]
    NonFinite {
        /// The buffer pass's file.
        file: PathBuf,
        /// Pixels with a NaN or Inf channel.
        pixels: usize,
        /// The frame it was seen after.
        frame: i32,
    },
    /// The cone pre-pass target could not be made: primary rays start at the camera, as
    /// without `cone_prepass` (the image is the same, the frame slower).
    #[error("{}: warning: cone pre-pass off: {cause}; rays start at the camera", file.display())]
    ConePrepass {
        /// The scene's entry file.
        file: PathBuf,
        /// The driver's word.
        cause: String,
    },
    /// An ISF file's passes before the last could not run: the output reads stale or empty
    /// targets.
    #[error("{}: warning: ISF passes skipped: {cause}; the image reads stale or empty targets", file.display())]
    IsfPasses {
        /// The ISF file.
        file: PathBuf,
        /// What failed (a size, the driver).
        cause: String,
    },
    /// The first refinement sample could not be kept for `depth_reuse`: later samples start
    /// at the camera (the image is the same, the samples slower).
    #[error("warning: depth_reuse off: cannot keep the first sample ({cause}); rays start at the camera")]
    DepthReuse {
        /// The driver's word.
        cause: String,
    },
}

impl RenderWarning {
    /// A buffer warning for `file` from a GL failure.
    pub fn buffers(file: PathBuf, e: &GlError) -> Self {
        Self::Buffers {
            file,
            cause: e.to_string(),
        }
    }
}
