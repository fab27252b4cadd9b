//! A `--shader` file is read for the home it was written for ([`marchlab_shader::dialect`]):
//! one marchlab runs is assembled as that home compiles it (and says so once), one it does
//! not is refused at the line that shows it.

use std::path::Path;

use marchlab_shader::dialect::{choose, Dialect, Recognised};

use super::SceneError;

/// The dialect of `entry` (its unsaved text if an editor has one; `forced` by `--dialect`),
/// or why marchlab refuses it: compiled as marchlab's own, a file of another home draws a
/// NaN image.
pub(super) fn shader_dialect(
    entry: &Path,
    text: &str,
    forced: Option<Dialect>,
) -> Result<Recognised, SceneError> {
    let found = choose(text, forced).map_err(|message| crate::shadertoy::ProjectError::Syntax {
        file: entry.to_path_buf(),
        line: 1,
        message,
    })?;
    if found.dialect.runs() {
        return Ok(found);
    }
    Err(crate::shadertoy::ProjectError::Syntax {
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
pub(super) fn preset_dialect(text: &str) -> Option<Recognised> {
    let found = marchlab_shader::dialect::recognise(text);
    matches!(
        found.dialect,
        Dialect::Isf | Dialect::GlslCanvas | Dialect::GlslSandbox | Dialect::VsCodeShaderToy
    )
    .then_some(found)
}

/// `entry`'s ISF header read, or its error at its line.
pub(super) fn isf_header(
    entry: &Path,
    text: &str,
) -> Result<marchlab_shader::isf::Isf, SceneError> {
    marchlab_shader::isf::parse(text).map_err(|e| {
        crate::shadertoy::ProjectError::Syntax {
            file: entry.to_path_buf(),
            line: e.line,
            message: e.message,
        }
        .into()
    })
}

/// An ISF `entry`'s `IMPORTED` images, beside it, bound by name (a `--image` of the same
/// name takes their place); a missing file is an error at the header's line.
pub(super) fn isf_imported(
    entry: &Path,
    isf: &marchlab_shader::isf::Isf,
    textures: &mut Vec<(String, std::path::PathBuf)>,
    reads: &mut marchlab_shader::Reads,
) -> Result<(), SceneError> {
    let dir = entry.parent().unwrap_or(Path::new("."));
    for (name, path) in &isf.imported {
        if textures.iter().any(|(n, _)| n == name) {
            continue;
        }
        let file = dir.join(path);
        if !file.is_file() {
            // Watched: putting it there rebuilds.
            reads.missing(&file);
            return Err(crate::shadertoy::ProjectError::Syntax {
                file: entry.to_path_buf(),
                line: isf.line,
                message: format!(
                    "IMPORTED `{name}`: {} is not there; put the image beside the shader, or give one with --image {name}=FILE",
                    marchlab_shader::display_path(&file)
                ),
            }
            .into());
        }
        textures.push((name.clone(), file));
    }
    Ok(())
}

/// The vertex stage of an ISF `entry`: the `.vs` beside it (same name), wrapped as the
/// reference renderer wraps it; looked for, found or not, so adding one rebuilds.
pub(super) fn isf_vertex(
    entry: &Path,
    isf: &marchlab_shader::isf::Isf,
    unsaved: &marchlab_shader::Unsaved,
    reads: &mut marchlab_shader::Reads,
) -> Option<(String, marchlab_shader::SourceMap)> {
    let vs = entry.with_extension("vs");
    let Ok(bytes) = unsaved.read(&vs) else {
        reads.missing(&vs);
        return None;
    };
    let vs = vs.canonicalize().unwrap_or(vs);
    reads.read(&vs, &bytes);
    let text = String::from_utf8_lossy(&bytes);
    Some(marchlab_shader::isf_vertex::vertex_source(
        &isf.preamble,
        &text,
        &vs,
        isf.version == 1,
    ))
}

/// Every image input of an ISF `entry` has a picture (`--image NAME=FILE`): unbound, its
/// sampler would read whatever texture unit 0 holds.
pub(super) fn isf_images_bound(
    entry: &Path,
    isf: &marchlab_shader::isf::Isf,
    textures: &[(String, std::path::PathBuf)],
) -> Result<(), SceneError> {
    let missing = isf.inputs.iter().find(|i| {
        matches!(i.kind, marchlab_shader::isf::Kind::Image)
            && !textures.iter().any(|(n, _)| *n == i.name)
    });
    match missing {
        Some(i) => Err(crate::shadertoy::ProjectError::Syntax {
            file: entry.to_path_buf(),
            line: isf.line,
            message: format!(
                "input `{0}` is an image and none is given; give one with --image {0}=FILE (PNG or JPEG)",
                i.name
            ),
        }
        .into()),
        None => Ok(()),
    }
}

/// A glslCanvas `entry`'s own textures, named in the comment after the sampler as glslCanvas
/// reads them (`uniform sampler2D u_tex0; // tex.png`, before `main`), beside the file; a
/// `--image` of the same name takes their place, and a missing one is an error at its line.
pub(super) fn glslcanvas_textures(
    entry: &Path,
    text: &str,
    textures: &mut Vec<(String, std::path::PathBuf)>,
    reads: &mut marchlab_shader::Reads,
) -> Result<(), SceneError> {
    let dir = entry.parent().unwrap_or(Path::new("."));
    for (i, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("void main") {
            break;
        }
        let Some((name, file)) = glslcanvas_texture_line(line) else {
            continue;
        };
        if textures.iter().any(|(n, _)| *n == name) {
            continue;
        }
        let path = dir.join(&file);
        if !path.is_file() {
            reads.missing(&path);
            return Err(crate::shadertoy::ProjectError::Syntax {
                file: entry.to_path_buf(),
                line: i + 1,
                message: format!(
                    "`{name}` reads {}, which is not there; put the picture beside the shader, or give one with --image {name}=FILE",
                    marchlab_shader::display_path(&path)
                ),
            }
            .into());
        }
        textures.push((name, path));
    }
    Ok(())
}

/// `uniform sampler2D NAME; // FILE` with a picture's or video's extension: (NAME, FILE).
fn glslcanvas_texture_line(line: &str) -> Option<(String, String)> {
    let rest = line.trim_start().strip_prefix("uniform")?;
    let rest = rest.trim_start().strip_prefix("sampler2D")?;
    let (name, comment) = rest.split_once(';')?;
    let file = comment.trim_start().strip_prefix("//")?.trim();
    let ext = file.rsplit('.').next()?.to_ascii_lowercase();
    let name = name.trim();
    // glslCanvas's own list: its pictures and its videos.
    (["png", "jpg", "jpeg", "ogv", "webm", "mp4"].contains(&ext.as_str())
        && !name.is_empty()
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'))
    .then(|| (name.to_string(), file.to_string()))
}

/// Whether a GLSL Sandbox `entry` declares `uniform sampler2D backbuffer;` (the last frame).
pub(super) fn declares_backbuffer(text: &str) -> bool {
    marchlab_shader::strip_comments(text).lines().any(|l| {
        let words: Vec<&str> = l
            .split(|c: char| !c.is_alphanumeric() && c != '_')
            .collect();
        words.contains(&"uniform") && words.contains(&"sampler2D") && words.contains(&"backbuffer")
    })
}

/// The one line saying which home `entry` is read for, where that is not marchlab's own or
/// Shadertoy's (which say so themselves).
pub(super) fn dialect_note(entry: &Path, found: &Recognised) -> Option<String> {
    let what = match found.dialect {
        Dialect::GlslCanvas => "GLSL ES 1.00 as WebGL 1 compiles it, u_resolution, u_time, u_delta, u_mouse (pixels) and u_date set as glslCanvas sets them, v_texcoord across the image",
        Dialect::GlslSandbox => "GLSL ES 1.00 as WebGL 1 compiles it, resolution (pixels), time, mouse (0..1) and surfaceSize set as the sandbox sets them, surfacePosition across the surface",
        Dialect::Isf => "GLSL ES 1.00 as ISF's reference renderer compiles it, RENDERSIZE, TIME, TIMEDELTA, FRAMEINDEX, DATE and PASSINDEX set as it sets them, isf_FragNormCoord across the image, each input a control",
        Dialect::VsCodeShaderToy => "Shadertoy's passes with the extension's directives: each #iChannel a channel (a .glsl file a buffer pass, \"self\" the last frame), #iUniform a control, #iKeyboard its key functions",
        // marchlab's own and Shadertoy's say so themselves unless there is a choice to name.
        _ if found.also.is_none() && !found.forced => return None,
        Dialect::Shadertoy => "GLSL ES 3.00 with Shadertoy's uniforms",
        _ => "marchlab's GLSL 3.30",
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
