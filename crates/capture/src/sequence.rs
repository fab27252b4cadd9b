//! Frame k of a sequence: the scene at `start + k / fps`, drawn with `FrameClock`'s frame k.
//! `render --frames`, the window's `record` and `bench-export` all render their frames here,
//! so they give the same images.

use marchlab_gpu::Readback;
use marchlab_render::engine::{BuildError, Engine, FrameClock, RenderRequest};
use marchlab_scene::scene::SceneConfig;

/// How every frame of a sequence is rendered.
#[derive(Clone, Copy, Debug)]
pub struct FrameSequence {
    /// Scene time of frame 0.
    pub start_time: f64,
    /// Frames per second.
    pub fps: f64,
    /// Image size.
    pub size: (u32, u32),
    /// Tiles per image (each a separate draw).
    pub tiles: (u32, u32),
    /// Jittered samples per pixel.
    pub samples: u32,
}

impl FrameSequence {
    /// Frame `k`: `config.time` set to its time, rendered through `engine`.
    pub fn frame(
        &self,
        engine: &mut Engine,
        config: &mut SceneConfig,
        k: u32,
    ) -> Result<Readback, BuildError> {
        config.time = self.start_time + f64::from(k) / self.fps;
        let request = RenderRequest::new(self.size.0, self.size.1)
            .tiles(self.tiles)
            .samples(self.samples)
            .clock(FrameClock::of_sequence(k, self.fps));
        engine.render(config, &request)
    }
}
