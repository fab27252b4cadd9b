//! A `--shader` file is read for the home it was written for ([`marchlab_shader::dialect`]):
//! one marchlab runs is assembled as that home compiles it (and says so once), one it does
//! not is refused at the line that shows it.

use std::path::Path;

use marchlab_shader::dialect::{recognise, Dialect, Recognised};

use super::SceneError;

/// The dialect of `entry` (its unsaved text if an editor has one), or why marchlab refuses
/// it: compiled as marchlab's own, a file of another home draws a NaN image.
pub(super) fn shader_dialect(
    entry: &Path,
    unsaved: &marchlab_shader::Unsaved,
) -> Result<Recognised, SceneError> {
    let text = unsaved
        .read(entry)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    let found = recognise(&text);
    if found.dialect.runs() {
        return Ok(found);
    }
    Err(crate::shadertoy::ProjectError::Syntax {
        file: entry.to_path_buf(),
        line: found.line,
        message: format!(
            "`{}`: a shader for {}, a dialect not run here yet (only marchlab's own scenes, Shadertoy passes and glslCanvas shaders are): {}",
            found.marker,
            found.dialect.title(),
            found.dialect.port_hint()
        ),
    }
    .into())
}

/// The one line saying which home `entry` is read for, where that is not marchlab's own or
/// Shadertoy's (which say so themselves).
pub(super) fn dialect_note(entry: &Path, found: &Recognised) -> Option<String> {
    (found.dialect == Dialect::GlslCanvas).then(|| {
        format!(
            "{}:{}: note: read as {} (`{}`): GLSL ES 1.00 as WebGL 1 compiles it, u_resolution, u_time, u_delta, u_mouse (pixels) and u_date set as glslCanvas sets them, v_texcoord across the image",
            marchlab_shader::display_path(entry),
            found.line,
            found.dialect.title(),
            found.marker
        )
    })
}
