//! A `--shader` file is read for the home it was written for ([`marchlab_shader::dialects`]):
//! one marchlab runs is assembled as that home compiles it (and says so once), one it does
//! not is refused at the line that shows it.

use std::path::Path;

use marchlab_shader::dialects::{choose, Dialect, Recognised};

use crate::error::SceneError;

/// The dialect of `entry` (its unsaved text if an editor has one; `forced` by `--dialect`),
/// or why marchlab refuses it: compiled as marchlab's own, a file of another home draws a
/// NaN image.
pub(crate) fn shader_dialect(
    entry: &Path,
    text: &str,
    forced: Option<Dialect>,
) -> Result<Recognised, SceneError> {
    let found = choose(text, forced).map_err(|message| crate::error::ProjectError::Syntax {
        file: entry.to_path_buf(),
        line: 1,
        message,
    })?;
    if found.dialect.runs() {
        return Ok(found);
    }
    Err(crate::error::ProjectError::Syntax {
        file: entry.to_path_buf(),
        line: found.line,
        message: format!(
            "`{}`: a shader for {}, a dialect not run here yet (only marchlab's own scenes, Shadertoy passes, glslCanvas, GLSL Sandbox, ISF and VS Code Shader Toy shaders are): {}",
            found.marker,
            found.dialect.title(),
            found.dialect.port_hint()
        ),
    }
    .into())
}

/// The home of a preset's scene file when it is not marchlab's own (an ISF filter, a
/// glslCanvas or GLSL Sandbox file, a VS Code Shader Toy file): its `[textures]` and
/// `[uniforms]` then bind its pictures and set its inputs.
pub(crate) fn preset_dialect(text: &str) -> Option<Recognised> {
    let found = marchlab_shader::dialects::recognise(text);
    super::home_of(found.dialect)
        .reading()
        .is_some()
        .then_some(found)
}

/// The one line saying which home `entry` is read for, where that is not marchlab's own or
/// Shadertoy's (which say so themselves).
pub(crate) fn dialect_note(entry: &Path, found: &Recognised) -> Option<String> {
    let what = match super::home_of(found.dialect).reading() {
        Some(what) => what,
        // marchlab's own and Shadertoy's say so themselves unless there is a choice to name.
        None if found.also.is_none() && !found.forced => return None,
        None if found.dialect == Dialect::Shadertoy => "GLSL ES 3.00 with Shadertoy's uniforms",
        None => "marchlab's GLSL 3.30",
    };
    let how = if found.forced {
        "--dialect".to_string()
    } else {
        format!("`{}`", found.marker)
    };
    let mut note = format!(
        "{}:{}: note: read as {} ({how}): {what}",
        marchlab_shader::display_path(entry),
        found.line,
        found.dialect.title(),
    );
    if let Some(other) = &found.also {
        note.push_str(&format!(
            "; it also looks like {} (line {}: `{}`): --dialect {} reads it so",
            other.0.title(),
            other.1,
            other.2,
            other.0.name()
        ));
    }
    Some(note)
}
