//! ISF, the Interactive Shader Format: the JSON header's inputs as controls, `IMPORTED`
//! pictures beside the file, `PASSES` as targets, a `.vs` beside the `.fs`, GLSL ES 1.00 as
//! its reference renderer compiles it; and marchlab scenes written out as ISF ([`export`]).

pub mod export;
mod words;

use std::path::Path;

use marchlab_shader::dialects::Dialect;
use marchlab_shader::Reads;

use super::{HomeFile, Inputs};
use crate::error::SceneError;

/// The reference renderer's two triangles, in its order (ISFGLProgram's `bindVertices`):
/// a `.vs` computing per vertex, or a hash of `isf_FragNormCoord`'s last bit, sees them.
const QUAD: [f32; 12] = [
    -1.0, -1.0, 1.0, -1.0, -1.0, 1.0, 1.0, -1.0, -1.0, 1.0, 1.0, 1.0,
];

/// ISF's home.
pub(crate) struct Isf;

impl super::Home for Isf {
    fn dialect(&self) -> Dialect {
        Dialect::Isf
    }

    fn reading(&self) -> Option<&'static str> {
        Some("GLSL ES 1.00 as ISF's reference renderer compiles it, RENDERSIZE, TIME, TIMEDELTA, FRAMEINDEX, DATE and PASSINDEX set as it sets them, isf_FragNormCoord across the image, each input a control")
    }

    fn inputs(
        &self,
        file: &HomeFile,
        inputs: &mut Inputs,
        reads: &mut Reads,
    ) -> Result<(), SceneError> {
        let isf = isf_header(file.entry, file.text)?;
        isf_imported(file.entry, &isf, &mut inputs.textures, reads)?;
        isf_images_bound(file.entry, &isf, &inputs.textures)?;
        inputs.isf_textures = true;
        inputs.date_style = crate::channels::date::DateStyle::MonthFromOneWholeSeconds;
        inputs.audio = isf.audio_inputs();
        inputs.preamble = Some(isf.preamble.clone());
        inputs.vertex = isf_vertex(file.entry, &isf, file.unsaved, reads);
        inputs.targets = isf.passes;
        inputs.corners = Some(QUAD);
        Ok(())
    }

    fn hover(&self, text: &str, word: &str) -> Option<String> {
        super::table_hover(self.dialect(), words::WORDS, word)
            .or_else(|| words::isf_input(text, word))
    }
}

/// `entry`'s ISF header read, or its error at its line.
fn isf_header(entry: &Path, text: &str) -> Result<marchlab_shader::dialects::isf::Isf, SceneError> {
    marchlab_shader::dialects::isf::parse(text).map_err(|e| {
        crate::error::ProjectError::Syntax {
            file: entry.to_path_buf(),
            line: e.line,
            message: e.message,
        }
        .into()
    })
}

/// An ISF `entry`'s `IMPORTED` images, beside it, bound by name (a `--image` of the same
/// name takes their place); a missing file is an error at the header's line.
fn isf_imported(
    entry: &Path,
    isf: &marchlab_shader::dialects::isf::Isf,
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
            return Err(crate::error::ProjectError::Syntax {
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
fn isf_vertex(
    entry: &Path,
    isf: &marchlab_shader::dialects::isf::Isf,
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
    // A `.vs` with version 1's names makes the file version 1, as the reference renderer
    // infers it (VIDVOX's own Rotate pairs a version 2 `.fs` with such a `.vs`).
    let v1 = isf.version == 1 || marchlab_shader::dialects::isf::uses_v1_names(&text);
    Some(marchlab_shader::dialects::isf_vertex::vertex_source(
        &isf.preamble,
        &text,
        &vs,
        v1,
    ))
}

/// Every image input of an ISF `entry` has a picture (`--image NAME=FILE`): unbound, its
/// sampler would read whatever texture unit 0 holds.
fn isf_images_bound(
    entry: &Path,
    isf: &marchlab_shader::dialects::isf::Isf,
    textures: &[(String, std::path::PathBuf)],
) -> Result<(), SceneError> {
    let missing = isf.inputs.iter().find(|i| {
        matches!(i.kind, marchlab_shader::dialects::isf::Kind::Image)
            && !textures.iter().any(|(n, _)| *n == i.name)
    });
    match missing {
        Some(i) => Err(crate::error::ProjectError::Syntax {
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
