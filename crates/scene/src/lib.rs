//! The scene model, GL-free: the camera and its serde form, presets (strict TOML, atomic
//! save), the channels passes read, scene configs (what to render), every dialect's home
//! (`dialects/`: Shadertoy, glslCanvas, GLSL Sandbox, ISF, VS Code, marchlab's own), the
//! assembly of a scene into programs through its home, exports, and the library embedded in
//! the binary. Its modules are layers, listed in order in docs/layout.md (`tests/layers.rs`
//! fails on a loop). Builds without any GL crate; its tests run on strings and temp folders.

#![warn(missing_docs)]

pub mod assemble;
pub mod camera;
pub mod camera_path;
pub mod channels;
pub mod codes;
pub mod dialects;
pub mod embedded;
pub(crate) mod error;
pub mod export;
pub mod midi_source;
pub(crate) mod names;
pub mod preset;
pub mod project;
pub mod scene;
