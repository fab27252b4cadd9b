//! GL objects and the draw call, glow only: contexts, programs, targets, textures, ping-pong
//! buffers, timing and a program cache keyed by a hash it is given. It knows shader sources
//! and their source maps, and no scene, preset or Shadertoy type. The engine (the
//! `marchlab-render` crate, the one renderer) draws through [`Renderer`] into a [`Target`]
//! for the window and every headless command; only how the GL context is made differs
//! ([`headless`] here, the window's surface in the app).

#![warn(missing_docs)]

pub mod cache;
pub mod cube_pingpong;
mod error;
mod headless;
pub mod pingpong;
mod program;
mod renderer;
pub mod semantics;
pub mod stage;
mod target;
pub mod texture;
pub mod timing;
mod upscale;

pub use error::GlError;
pub use headless::HeadlessContext;
pub use program::{
    check_es_fragment, clip_rects, draw_covering, fullscreen_program, CompileError, Program,
};
pub use renderer::{CameraUniforms, FrameInputs, Renderer};
pub use target::{max_size, render_texture, ColorFormat, Readback, Target, TargetError};
pub use upscale::Upscaler;

/// Stack of every thread that calls the driver's compiler: GLSL front ends recurse on
/// long expressions. Reserved address space, not memory.
pub const COMPILER_STACK: usize = 256 << 20;

/// GL vendor, renderer and version strings, for reports.
#[derive(Clone, Debug, serde::Serialize)]
pub struct GlInfo {
    /// `GL_VENDOR`
    pub vendor: String,
    /// `GL_RENDERER`
    pub renderer: String,
    /// `GL_VERSION`
    pub version: String,
}

impl GlInfo {
    /// Query the current context.
    pub fn query(gl: &glow::Context) -> Self {
        use glow::HasContext;
        // SAFETY: plain string queries on a current context.
        unsafe {
            Self {
                vendor: gl.get_parameter_string(glow::VENDOR),
                renderer: gl.get_parameter_string(glow::RENDERER),
                version: gl.get_parameter_string(glow::VERSION),
            }
        }
    }

    /// Whether GL timer queries measure real GPU time here (not on software rasterisers).
    pub fn timer_queries_real(&self) -> bool {
        !self.software()
    }

    /// A software rasteriser (llvmpipe, softpipe, SwiftShader): every full-screen pass
    /// costs CPU time per pixel.
    pub fn software(&self) -> bool {
        let r = self.renderer.to_ascii_lowercase();
        r.contains("llvmpipe") || r.contains("softpipe") || r.contains("swiftshader")
    }
}

impl std::fmt::Display for GlInfo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} / {} / {}", self.vendor, self.renderer, self.version)
    }
}
