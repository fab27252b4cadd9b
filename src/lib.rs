//! marchlab: a live-coding playground for ray-marched GLSL scenes.
//!
//! Data flow: preset/shader → [`shader::assemble`] → [`engine::Engine`] (compile, draw into a
//! [`gpu::Target`]) → readback / window. The window and every headless command share the
//! engine; the CLI never re-implements it.

pub mod accuracy;
pub mod app;
pub mod build_queue;
pub mod camera;
pub mod capture;
pub mod embedded;
pub mod engine;
pub mod frame_pattern;
pub mod golden;
pub mod gpu;
pub mod image_diff;
pub mod live;
pub mod measure;
pub mod metric;
pub mod plot;
pub mod preset;
pub mod refine;
pub mod report;
pub mod save_patterns;
pub mod scene;
pub mod selftest;
pub mod shader;
pub mod shadertoy;
pub mod stats;
pub mod watch;
