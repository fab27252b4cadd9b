//! A `--shader` file of a dialect marchlab does not run is refused at its line.

use std::path::Path;

use marchlab_shader::AssembleOptions;

use super::SceneError;

/// A `--shader` file written for a home marchlab does not run (glslCanvas, GLSL Sandbox,
/// ISF, VS Code Shader Toy directives: [`marchlab_shader::dialect`]) is refused at the line
/// that shows it, with how to port it: compiled as marchlab's own it draws a NaN image.
pub(super) fn refuse_foreign_dialect(
    entry: &Path,
    opts: &AssembleOptions,
) -> Result<(), SceneError> {
    let text = opts
        .unsaved
        .read(entry)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    let found = marchlab_shader::dialect::recognise(&text);
    if found.dialect.runs() {
        return Ok(());
    }
    Err(crate::shadertoy::ProjectError::Syntax {
        file: entry.to_path_buf(),
        line: found.line,
        message: format!(
            "`{}`: a shader for {}; marchlab runs its own scenes and Shadertoy passes, not that dialect yet: {}",
            found.marker,
            found.dialect.title(),
            found.dialect.port_hint()
        ),
    }
    .into())
}
