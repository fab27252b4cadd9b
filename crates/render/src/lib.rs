//! The one renderer: the engine that compiles a scene config into programs and draws
//! frames (tiles, samples, Shadertoy buffer passes, the cone pre-pass), the render pass
//! lists and the refinement state. The window and every headless command share it.

#![warn(missing_docs)]

pub mod engine;
pub mod export_check;
pub mod inspect;
pub mod progressive;
pub mod refine;
pub mod scale;
pub mod temporal;
