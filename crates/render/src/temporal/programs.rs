//! The resolve's programs: `resolve.glsl` compiled once per pass with its `MODE_*` define.

use marchlab_gpu::GlError;

/// The passes of `resolve.glsl`, each its own program (one uber-shader with a mode uniform
/// ran twice as slow on llvmpipe: it pays for the branches it skips).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Mode {
    /// At low resolution: each sample's colour box, motion and depth.
    Analysis,
    /// The history update, at the history's resolution.
    Resolve,
    /// Refinement's mean over the history.
    Blend,
    /// The history's weight as a colour.
    Weight,
    /// The fill's samples into the history.
    Merge,
}

impl Mode {
    pub(super) const ALL: [Mode; 5] = [
        Mode::Analysis,
        Mode::Resolve,
        Mode::Blend,
        Mode::Weight,
        Mode::Merge,
    ];

    fn define(self) -> &'static str {
        match self {
            Mode::Analysis => "MODE_ANALYSIS",
            Mode::Resolve => "MODE_RESOLVE",
            Mode::Blend => "MODE_BLEND",
            Mode::Weight => "MODE_WEIGHT",
            Mode::Merge => "MODE_MERGE",
        }
    }
}

/// One of the resolve's programs.
pub(super) fn program(gl: &glow::Context, mode: Mode) -> Result<glow::Program, GlError> {
    let source = format!(
        "#version 330 core\n#define {}\n#define FILL_SAMPLES {}\n{}",
        mode.define(),
        super::FILL_SAMPLES,
        include_str!("resolve.glsl")
    );
    marchlab_gpu::fullscreen_program(gl, &source, "the temporal resolve")
}
