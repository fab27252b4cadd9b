//! Marcher feature `depth_reuse`: the first sample of a refinement is kept (its stats, whose
//! z is where each ray ended), and the later samples drawn into the same target read it so
//! that each ray starts where the first sample's rays around its pixel ended (the start rule
//! and why it holds are in shaders/lib/main.glsl, `reuseStart`).
//!
//! A later sample is known by its weight: refinement blends sample n into the running mean
//! with weight 1 / (n + 1), so a weight below 1 is a sample of the image whose first sample
//! (weight 1) went into that target last. A draw that overwrites (a moving frame) never
//! reads it.

use marchlab_gpu::{ColorFormat, Target, TargetError};

/// What the kept sample was drawn for: the target, and its place in the image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Key {
    framebuffer: glow::Framebuffer,
    size: [u32; 2],
    resolution: [u32; 2],
    tile_offset: [u32; 2],
}

/// The first sample's stats, kept for the samples after it.
#[derive(Default)]
pub struct DepthReuse {
    kept: Option<(Key, Target)>,
}

/// What a draw is within a refinement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SampleRole {
    /// Not accumulated (a frame on its own): nothing kept, nothing read.
    Alone,
    /// The first sample (weight 1): kept after it is drawn.
    First,
    /// A later sample (weight below 1): reads the first.
    Later,
}

impl SampleRole {
    /// The role of a draw blended with weight `accumulate` (None: overwrite).
    pub fn of(accumulate: Option<f32>) -> Self {
        match accumulate {
            None => Self::Alone,
            Some(w) if w >= 1.0 => Self::First,
            Some(_) => Self::Later,
        }
    }
}

impl DepthReuse {
    /// The kept first sample's texture for a later sample drawn into `target` at
    /// `tile_offset` of a `resolution`-sized image, if it is that image's.
    pub fn texture_for(
        &self,
        target: &Target,
        resolution: [u32; 2],
        tile_offset: [u32; 2],
    ) -> Option<glow::Texture> {
        let key = key(target, resolution, tile_offset);
        self.kept
            .as_ref()
            .filter(|(k, _)| *k == key)
            .map(|(_, t)| t.color_texture())
    }

    /// Keep `target`'s stats: the first sample of an image just drawn into it.
    pub fn keep(
        &mut self,
        gl: &glow::Context,
        target: &Target,
        resolution: [u32; 2],
        tile_offset: [u32; 2],
    ) -> Result<(), TargetError> {
        if !target.has_stats() {
            return Ok(());
        }
        let key = key(target, resolution, tile_offset);
        let fits = self
            .kept
            .as_ref()
            .is_some_and(|(k, _)| k.size == key.size);
        if !fits {
            self.clear(gl);
            let copy = Target::with(gl, key.size[0], key.size[1], ColorFormat::Rgba32F, false)?;
            self.kept = Some((key, copy));
        }
        if let Some((k, copy)) = self.kept.as_mut() {
            *k = key;
            target.copy_stats_to(gl, copy);
        }
        Ok(())
    }

    /// Forget the kept sample (a new program, or the engine's end).
    pub fn clear(&mut self, gl: &glow::Context) {
        if let Some((_, t)) = self.kept.take() {
            t.delete(gl);
        }
    }
}

fn key(target: &Target, resolution: [u32; 2], tile_offset: [u32; 2]) -> Key {
    Key {
        framebuffer: target.framebuffer(),
        size: [target.width, target.height],
        resolution,
        tile_offset,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_weight_says_which_sample_a_draw_is() {
        assert_eq!(SampleRole::of(None), SampleRole::Alone);
        assert_eq!(SampleRole::of(Some(1.0)), SampleRole::First);
        // Sample n of a running mean is blended with weight 1 / (n + 1).
        for n in 1..64u32 {
            assert_eq!(SampleRole::of(Some(1.0 / (n as f32 + 1.0))), SampleRole::Later);
        }
    }
}
