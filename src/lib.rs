//! marchlab: a live-coding playground for ray-marched GLSL scenes.
//!
//! Data flow: preset/shader → [`shader::assemble`] → [`engine::Engine`] (compile, draw into a
//! [`gpu::Target`]) → readback / window. The window and every headless command share the
//! engine; the CLI never re-implements it.

// The layers below, re-exported under their module names: each is its own crate, so no
// layer can reach one above it.
pub use marchlab_gpu as gpu;
pub use marchlab_live::{build_queue, live, save_patterns, watch};
pub use marchlab_render::{engine, inspect, progressive, refine, temporal};
pub use marchlab_scene::{camera, camera_path, embedded, names, preset, scene, shadertoy};
pub use marchlab_shader as shader;

pub mod accuracy;
pub mod app;
pub mod baseline;
pub mod capture;
pub mod export;
pub mod frame_pattern;
pub mod frames_out;
pub mod ghosting;
pub mod golden;
pub mod image_diff;
pub mod library;
pub mod located;
pub mod measure;
pub mod metric;
pub mod plot;
pub mod report;
pub mod selftest;
pub mod sequence;
pub mod stats;
