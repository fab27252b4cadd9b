//! Shadertoy: a pass (`mainImage`) wrapped as Shadertoy compiles it (by the assembler), a
//! project folder of passes (Buffer A–D feeding Image, `common.glsl` prepended to each) with
//! channel bindings, the sound pass, the import of Shadertoy's JSON and the export of a
//! marchlab scene as a pass.

pub(crate) mod assemble;
pub mod entry;
pub mod export;
pub(crate) mod folder;
pub mod import;
pub mod import_json;
pub(crate) mod project;
mod settings;
pub mod sound;

pub use project::{PassSpec, ProjectSpec, SETTINGS};

/// Shadertoy's home: a pass needs nothing beyond the assembler's wrap; a folder is built by
/// [`folder`].
pub(crate) struct Shadertoy;

impl super::Home for Shadertoy {
    fn dialect(&self) -> marchlab_shader::dialects::Dialect {
        marchlab_shader::dialects::Dialect::Shadertoy
    }
}
