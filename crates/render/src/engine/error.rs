//! Why a scene did not build into programs: what the scene model says, and what only the
//! GL driver can (compile errors, textures, targets, the context itself).

use marchlab_scene::scene::SceneError;
use marchlab_shader::AssembleError;

/// Any reason a scene did not build; each names the file and line where there is one.
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    /// The scene could not be assembled (preset, includes, annotations, project).
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// Driver compile/link errors (every pass's, for a project).
    #[error(transparent)]
    Compile(#[from] marchlab_gpu::CompileError),
    /// A texture could not be loaded.
    #[error(transparent)]
    Texture(#[from] crate::engine::image_file::TextureError),
    /// A render target could not be made.
    #[error(transparent)]
    Target(#[from] marchlab_gpu::TargetError),
    /// The GL context cannot do what marchlab needs (no worker context, no vertex array).
    #[error("{0}; restart marchlab (or check the GL driver with `marchlab selftest`)")]
    Gl(#[from] marchlab_gpu::GlError),
}

impl From<AssembleError> for BuildError {
    fn from(e: AssembleError) -> Self {
        Self::Scene(e.into())
    }
}

impl From<marchlab_scene::scene::ProjectError> for BuildError {
    fn from(e: marchlab_scene::scene::ProjectError) -> Self {
        Self::Scene(e.into())
    }
}

impl marchlab_shader::Located for BuildError {
    fn is_located(&self) -> bool {
        match self {
            Self::Scene(e) => e.is_located(),
            Self::Compile(_) | Self::Texture(_) => true,
            Self::Target(_) | Self::Gl(_) => false,
        }
    }
}

impl BuildError {
    /// The driver's raw log of a failed compile (for `MARCHLAB_DRIVER_LOG=1`).
    pub fn driver_log(&self) -> Option<&str> {
        match self {
            Self::Compile(c) => Some(&c.driver_log),
            _ => None,
        }
    }

    /// The diagnostics, one per message, for panels and `reload failed:` lines.
    pub fn diagnostics(&self) -> Vec<String> {
        match self {
            Self::Scene(e) => e.diagnostics(),
            Self::Compile(c) => c.diagnostics.iter().map(|d| d.to_string()).collect(),
            other => other.to_string().lines().map(str::to_string).collect(),
        }
    }
}
