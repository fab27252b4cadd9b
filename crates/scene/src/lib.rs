//! The scene model, GL-free: the camera and its serde form, presets (strict TOML, atomic
//! save), Shadertoy project folders and the import of Shadertoy's JSON, scene configs
//! (what to render, assembled into programs) and the library embedded in the binary.
//! Builds without any GL crate; its tests run on strings and temp folders.

#![warn(missing_docs)]

pub mod camera;
pub mod camera_path;
pub mod codes;
pub mod embedded;
pub(crate) mod error;
pub mod isf_export;
pub mod midi_source;
pub(crate) mod names;
pub mod preset;
pub mod scene;
pub mod shadertoy;
