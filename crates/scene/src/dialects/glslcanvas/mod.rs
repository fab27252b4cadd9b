//! glslCanvas, glslViewer and The Book of Shaders: `u_time`, `u_resolution`, `u_mouse`
//! (pixels), `u_delta`, `u_date` set as glslCanvas sets them (by the engine), GLSL ES 1.00;
//! the pictures its sampler comments name, and its `BUFFER_N` / `DOUBLE_BUFFER_N` buffers
//! ([`passes`]).

pub(crate) mod passes;
mod words;

use std::path::Path;

use marchlab_shader::dialects::Dialect;
use marchlab_shader::{AssembleOptions, Reads};

use super::{HomeFile, Inputs, Slots};
use crate::error::SceneError;

/// glslCanvas's home.
pub(crate) struct GlslCanvas;

impl super::Home for GlslCanvas {
    fn dialect(&self) -> Dialect {
        Dialect::GlslCanvas
    }

    fn reading(&self) -> Option<&'static str> {
        Some("GLSL ES 1.00 as WebGL 1 compiles it, u_resolution, u_time, u_delta, u_mouse (pixels) and u_date set as glslCanvas sets them, v_texcoord across the image")
    }

    fn inputs(
        &self,
        file: &HomeFile,
        inputs: &mut Inputs,
        reads: &mut Reads,
    ) -> Result<(), SceneError> {
        inputs.glslcanvas_textures = true;
        glslcanvas_textures(file.entry, file.text, &mut inputs.textures, reads)
    }

    fn passes(
        &self,
        file: &HomeFile,
        opts: &AssembleOptions,
        reads: &mut Reads,
    ) -> Result<Slots, SceneError> {
        Ok(passes::canvas_passes(file.entry, file.text, opts, reads)?.unwrap_or_default())
    }

    fn hover(&self, text: &str, word: &str) -> Option<String> {
        super::table_hover(self.dialect(), words::WORDS, word)
            .or_else(|| words::canvas_buffer(text, word))
    }
}

/// A glslCanvas `entry`'s own textures, named in the comment after the sampler as glslCanvas
/// reads them (`uniform sampler2D u_tex0; // tex.png`, before `main`), beside the file; a
/// `--image` of the same name takes their place, and a missing one is an error at its line.
fn glslcanvas_textures(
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
            return Err(crate::error::ProjectError::Syntax {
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
