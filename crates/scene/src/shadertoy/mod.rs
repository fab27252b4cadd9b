//! Shadertoy projects: a folder of passes (Buffer A–D feeding Image, `common.glsl`
//! prepended to each) with channel bindings, and the import of Shadertoy's JSON.

pub(crate) mod assemble;
pub mod audio;
mod audio_decode;
mod channel;
pub mod cube_image;
pub mod cubemap;
pub mod date;
pub mod entry;
pub mod export;
pub mod import;
pub mod import_json;
pub mod keyboard;
pub mod playhead;
pub(crate) mod project;
mod settings;
pub mod sound;
pub mod video;
pub mod volume;
pub mod vscode;

pub use assemble::PassAssembly;
pub use project::{
    Channel, Filter, PassSpec, ProjectError, ProjectSpec, Wrap, CUBE_A, PASSES, SETTINGS,
};
