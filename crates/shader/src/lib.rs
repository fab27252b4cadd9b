//! GL-free shader front end: assembling modular GLSL files into one program,
//! parsing slider annotations and mapping driver logs back to file:line.
//!
//! Nothing here touches OpenGL, so all of it is unit-tested on strings and temp dirs.

#![warn(missing_docs)]

mod assemble;
mod assemble_error;
pub mod callgraph;
mod diagnostics;
pub mod dialects;
pub(crate) mod extensions;
pub mod glsl_scan;
mod located;
pub mod macros;
pub mod preprocess;
mod reads;
mod source_map;
mod uniforms;
mod unsaved;

pub use assemble::{assemble, assemble_traced, AssembleError, AssembleOptions, Assembled};
pub use diagnostics::{display_path, map_location, parse_log, Diagnostic, Severity};
pub use dialects::shadertoy_wrap::ChannelSampler;
pub use located::Located;
pub use reads::{content_hash, Reads, Seen};
pub use source_map::{SourceMap, LINE_STRIDE, MAX_FILE_BYTES};
pub use uniforms::{
    compiled_out, parse_uniforms, settle_events, strip_comments, AudioBinding, AudioFeature,
    UniformSpec, UniformType, UniformValue, ValueError, Widget,
};
pub use unsaved::Unsaved;
