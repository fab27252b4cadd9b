//! marchlab: a live-coding playground for ray-marched GLSL scenes.
//!
//! Data flow: preset/shader → [`marchlab_shader::assemble()`] → [`marchlab_render::engine::Engine`] (compile, draw into a
//! [`marchlab_gpu::Target`]) → readback / window. The window and every headless command share the
//! engine; the CLI never re-implements it.

pub mod app;
pub mod error_chain;
pub mod export_write;
