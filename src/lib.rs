//! marchlab: a live-coding playground for ray-marched GLSL scenes.
//!
//! Data flow: preset/shader → [`marchlab_shader::assemble()`] → [`marchlab_render::engine::Engine`] (compile, draw into a
//! [`marchlab_gpu::Target`]) → readback / window. The window and every headless command share the
//! engine; the CLI never re-implements it.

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
