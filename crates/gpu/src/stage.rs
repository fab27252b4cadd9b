//! What a performance adds to a frame's inputs: the beat and the state of the builds, set
//! on every program that declares them (a marchlab scene or a Shadertoy pass alike).

use glow::HasContext;

use super::program::Program;

/// The tempo every frame is drawn with when nothing else sets one (`--bpm`'s default).
pub const DEFAULT_BPM: f64 = 120.0;

/// Stage uniforms: `uBeat`, `uBeatPhase`, `uBar`, `uBpm`, `uCompileFailures`,
/// `uSinceGoodBuild`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StageUniforms {
    /// Beats since start.
    pub beat: f32,
    /// The fraction of the current beat, 0..1.
    pub beat_phase: f32,
    /// Whole bars (4 beats) since start.
    pub bar: f32,
    /// Beats per minute.
    pub bpm: f32,
    /// Saves that failed to build since the last good one.
    pub compile_failures: i32,
    /// Seconds since the program on screen was built.
    pub since_good_build: f32,
}

impl StageUniforms {
    /// At scene time `time` and [`DEFAULT_BPM`], nothing failed: what headless renders draw.
    pub fn at_time(time: f64) -> Self {
        let beats = (time * DEFAULT_BPM / 60.0).max(0.0);
        Self {
            beat: beats as f32,
            beat_phase: beats.fract() as f32,
            bar: (beats / 4.0).floor() as f32,
            bpm: DEFAULT_BPM as f32,
            compile_failures: 0,
            since_good_build: time.max(0.0) as f32,
        }
    }

    /// Set the ones `program` declares.
    pub(crate) fn set(&self, gl: &glow::Context, program: &mut Program) {
        let floats = [
            ("uBeat", self.beat),
            ("uBeatPhase", self.beat_phase),
            ("uBar", self.bar),
            ("uBpm", self.bpm),
            ("uSinceGoodBuild", self.since_good_build),
        ];
        for (name, v) in floats {
            if let Some(loc) = program.location(gl, name) {
                // SAFETY: the program is in use on the current context.
                unsafe { gl.uniform_1_f32(Some(&loc), v) };
            }
        }
        if let Some(loc) = program.location(gl, "uCompileFailures") {
            // SAFETY: as above.
            unsafe { gl.uniform_1_i32(Some(&loc), self.compile_failures) };
        }
    }
}

impl Default for StageUniforms {
    fn default() -> Self {
        Self::at_time(0.0)
    }
}
