//! Why a scene did not build, and why a value could not be set.

use crate::preset::PresetError;
use marchlab_shader::AssembleError;
use marchlab_shader::Diagnostic;

/// Why a scene could not be assembled (GL-free); each names the file and line. The render
/// layer's `SceneError` adds what only a GL driver can say.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// Preset file problem.
    #[error(transparent)]
    Preset(#[from] PresetError),
    /// Include/assembly problem.
    #[error(transparent)]
    Assemble(#[from] AssembleError),
    /// Malformed slider annotations.
    #[error("{}", .0.iter().map(|d| d.to_string()).collect::<Vec<_>>().join("\n"))]
    Annotations(Vec<Diagnostic>),
    /// A Shadertoy project folder or its settings.
    #[error(transparent)]
    Project(#[from] ProjectError),
    /// A setting a Shadertoy project cannot take (its passes are the whole program).
    #[error("{}: error: {what}", dir.display())]
    ProjectOption {
        /// The project folder.
        dir: std::path::PathBuf,
        /// The setting and what to do.
        what: String,
    },
    /// Several passes of a Shadertoy project failed; each error in its own right.
    #[error("{}", .0.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("\n"))]
    Many(Vec<SceneError>),
}

impl marchlab_shader::Located for SceneError {
    fn is_located(&self) -> bool {
        match self {
            Self::Many(all) => all.iter().all(|e| e.is_located()),
            _ => true,
        }
    }
}

impl marchlab_shader::Located for PresetError {}
impl marchlab_shader::Located for ProjectError {}

/// Why a project folder is unusable; each names the file (and line where there is one).
#[derive(Debug, thiserror::Error)]
pub enum ProjectError {
    /// Not a folder, or no `image.glsl`.
    #[error("{}: error: {what}", dir.display())]
    Folder {
        /// The folder.
        dir: std::path::PathBuf,
        /// What is missing and what to do.
        what: String,
    },
    /// `shadertoy.toml` does not parse.
    #[error("{}:{line}: error: {message}", file.display())]
    Syntax {
        /// The settings file.
        file: std::path::PathBuf,
        /// 1-based line.
        line: usize,
        /// toml's message.
        message: String,
    },
    /// A pass or channel that cannot be set up.
    #[error("{}:{line}: error: [{pass}] {channel}: {message}", file.display())]
    Channel {
        /// The settings file.
        file: std::path::PathBuf,
        /// Line of the key (0 when unknown).
        line: usize,
        /// The section.
        pass: String,
        /// The key.
        channel: String,
        /// What is wrong and what to do.
        message: String,
    },
}

impl SceneError {
    /// The diagnostics, one per message, for panels and `reload failed:` lines.
    pub fn diagnostics(&self) -> Vec<String> {
        match self {
            Self::Annotations(d) => d.iter().map(|d| d.to_string()).collect(),
            Self::Many(all) => all.iter().flat_map(Self::diagnostics).collect(),
            other => other.to_string().lines().map(str::to_string).collect(),
        }
    }
}

/// Why `--set` or the console's `set` cannot apply a value.
#[derive(Debug, thiserror::Error)]
pub enum SetError {
    /// The program has no such annotated uniform.
    #[error("no annotated uniform `{name}`; known: {known}")]
    Unknown {
        /// The name given.
        name: String,
        /// The names it has, joined.
        known: String,
    },
    /// The value does not parse as the uniform's type.
    #[error("{name}: {cause}")]
    Value {
        /// The uniform.
        name: String,
        /// What is wrong with the text.
        cause: marchlab_shader::ValueError,
    },
}

/// A value applied with a caveat the user should hear.
#[derive(Clone, Debug, PartialEq)]
pub enum SetNote {
    /// Applied as given.
    Applied,
    /// Applied, though outside the slider's range.
    OutsideRange {
        /// Slider minimum.
        min: f64,
        /// Slider maximum.
        max: f64,
    },
}

impl SetNote {
    /// The warning to print, if any.
    pub fn warning(&self, name: &str, text: &str) -> Option<String> {
        match self {
            Self::Applied => None,
            Self::OutsideRange { min, max } => Some(format!(
                "{name}={text} lies outside its slider's range {min}..{max}; applied anyway"
            )),
        }
    }
}
