//! Each dialect's text rules, GL-free: the one rule that recognises a file's home
//! ([`recognise`]) and what the assembler applies while it keeps every line mapped — the
//! Shadertoy wrap, GLSL ES 1.00's zero-initialisation and renames, ISF's header and passes,
//! the VS Code directives, glslCanvas's buffers. What a home binds and draws is
//! `marchlab_scene::dialects`.

pub mod canvas_buffers;
pub(crate) mod es1_globals;
pub mod es1_names;
pub mod isf;
pub mod isf_passes;
pub mod isf_vertex;
pub mod recognise;
pub(crate) mod shadertoy_wrap;
pub mod vscode;
mod vscode_keys;
pub mod zero_init;

pub use recognise::{choose, recognise, Dialect, Recognised};
