//! Marcher feature `depth_reuse`: the first sample of a refinement writes, per pixel, how
//! far four cones around its ray are proven empty (a third colour output, attached for that
//! draw only), and the later samples drawn into the same target read them and start their
//! rays there (the proof is in shaders/lib/marcher.glsl, `freeCone`; the start in
//! main.glsl). They read the first sample's cone pre-pass again too (`cone_draws`).
//!
//! A later sample is known by its weight: refinement blends sample n into the running mean
//! with weight 1 / (n + 1), so a weight below 1 is a sample of the image whose first sample
//! (weight 1) went into that target last. The kept distances are bound when the target and
//! its place in the image are those they were drawn for, with the camera and time they were
//! drawn at; the shader starts from them only when those are its own (a later sample of a
//! refinement always matches; a frame whose camera moved or whose time ran on does not). A
//! draw that overwrites (a frame on its own) never reads them.

use marchlab_gpu::{ColorFormat, Target, TargetError};
use marchlab_shader::{UniformType, UniformValue};

/// Where the kept distances were drawn, and with what camera and time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReuseKey {
    /// The target's framebuffer.
    pub framebuffer: glow::Framebuffer,
    /// The target's size.
    pub size: [u32; 2],
    /// The whole image's size.
    pub resolution: [u32; 2],
    /// The target's place in it.
    pub tile_offset: [u32; 2],
    /// The camera as the shader sees it.
    pub camera: marchlab_gpu::CameraUniforms,
    /// Scene time.
    pub time: f32,
}

/// The first sample's free distances, kept for the samples after it.
#[derive(Default)]
pub struct DepthReuse {
    kept: Option<(ReuseKey, Target)>,
    /// The pre-pass draw count (`Loaded::cone_draws`) once the first sample's was drawn.
    cone_draws: Option<u64>,
}

/// What a draw is within a refinement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SampleRole {
    /// Not accumulated (a frame on its own): nothing kept, nothing read.
    Alone,
    /// The first sample (weight 1): writes the distances.
    First,
    /// A later sample (weight below 1): reads them.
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
    /// The kept distances, if they were drawn into `key`'s target at its place, and the
    /// key (camera, time) they were drawn with.
    pub fn texture_for(&self, key: &ReuseKey) -> Option<(glow::Texture, ReuseKey)> {
        self.kept
            .as_ref()
            .filter(|(k, _)| {
                (k.framebuffer, k.size, k.resolution, k.tile_offset)
                    == (key.framebuffer, key.size, key.resolution, key.tile_offset)
            })
            .map(|(k, t)| (t.color_texture(), *k))
    }

    /// The texture a first sample drawn for `key` writes its distances into (made or
    /// re-made to its size); from now on they are `key`'s.
    pub fn first_sample(
        &mut self,
        gl: &glow::Context,
        key: ReuseKey,
    ) -> Result<glow::Texture, TargetError> {
        let fits = self.kept.as_ref().is_some_and(|(k, _)| k.size == key.size);
        if !fits {
            self.clear(gl);
            let t = Target::with(gl, key.size[0], key.size[1], ColorFormat::Rgba32F, false)?;
            self.kept = Some((key, t));
        }
        match self.kept.as_mut() {
            Some((k, t)) => {
                *k = key;
                Ok(t.color_texture())
            }
            None => Err(TargetError::Gl("depth_reuse".into(), "no texture".into())),
        }
    }

    /// The first sample's cone pre-pass is the `draws`-th drawn.
    pub fn set_cone_draws(&mut self, draws: u64) {
        self.cone_draws = Some(draws);
    }

    /// The pre-pass draw count when the kept distances' first sample was drawn.
    pub fn cone_draws(&self) -> Option<u64> {
        self.cone_draws.filter(|_| self.kept.is_some())
    }

    /// Forget the kept distances (a new program, or the engine's end).
    pub fn clear(&mut self, gl: &glow::Context) {
        self.cone_draws = None;
        if let Some((_, t)) = self.kept.take() {
            t.delete(gl);
        }
    }
}

impl ReuseKey {
    /// The camera and time it was drawn with, as the shader's `uReuse*` uniforms.
    pub fn uniforms(&self) -> Vec<(String, UniformType, UniformValue)> {
        let c = &self.camera;
        let v = |x: &[f32]| UniformValue::Vec(x.iter().map(|v| f64::from(*v)).collect());
        vec![
            ("uReuseCamPos".into(), UniformType::Vec3, v(&c.position)),
            (
                "uReuseCamUp".into(),
                UniformType::Vec3,
                v(&c.world_from_view[3..6]),
            ),
            (
                "uReuseCamBack".into(),
                UniformType::Vec3,
                v(&c.world_from_view[6..9]),
            ),
            (
                "uReuseTime".into(),
                UniformType::Float,
                UniformValue::Float(f64::from(self.time)),
            ),
        ]
    }
}

/// The camera and sample offset a moving frame was drawn with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MovingView {
    /// The camera as the shader saw it.
    pub camera: marchlab_gpu::CameraUniforms,
    /// Its samples' offset, low-resolution pixels.
    pub jitter: [f32; 2],
    /// Scene time.
    pub time: f32,
}

/// A frame's field: the values its uniforms had (last frame's proofs hold for the same).
type FieldValues = Vec<(String, UniformValue)>;

/// Moving frames' proofs (`uReuseOn` 2): each moving frame's scene draw writes, per pixel,
/// how far its pixel's cone is proven empty (the same `fragReuse` a refinement's first
/// sample writes), and the next moving frame's rays start from them (main.glsl,
/// `movingStart`). Two textures in turn: one read (last frame's), one written.
#[derive(Default)]
pub struct MovingReuse {
    kept: [Option<Target>; 2],
    /// Which of `kept` holds last frame's proofs, and what it was drawn with.
    last: Option<(usize, MovingView, FieldValues)>,
    /// The frame being drawn: its view and the values its field reads.
    frame: Option<(MovingView, FieldValues)>,
}

impl MovingReuse {
    /// A moving frame begins: `view` and the scene's `values` (last frame's proofs hold only
    /// for the same field).
    pub fn begin(&mut self, view: MovingView, values: FieldValues) {
        self.frame = Some((view, values));
    }

    /// Last frame's proofs for this frame, with the view they were drawn with and their size.
    pub fn read(&self) -> Option<(glow::Texture, MovingView, [u32; 2])> {
        let (frame_values, (i, view, values)) = (&self.frame.as_ref()?.1, self.last.as_ref()?);
        let t = self.kept[*i].as_ref()?;
        (values == frame_values).then(|| (t.color_texture(), *view, [t.width, t.height]))
    }

    /// The texture this frame's scene draw of `size` writes its proofs into.
    pub fn write(
        &mut self,
        gl: &glow::Context,
        size: [u32; 2],
    ) -> Result<glow::Texture, TargetError> {
        let i = self.last.as_ref().map_or(0, |(i, _, _)| 1 - i);
        let fits = self.kept[i]
            .as_ref()
            .is_some_and(|t| [t.width, t.height] == size);
        if !fits {
            if let Some(t) = self.kept[i].take() {
                t.delete(gl);
            }
            self.kept[i] = Some(Target::with(
                gl,
                size[0],
                size[1],
                ColorFormat::Rgba32F,
                false,
            )?);
        }
        self.kept[i]
            .as_ref()
            .map(Target::color_texture)
            .ok_or_else(|| TargetError::Gl("depth_reuse".into(), "no texture".into()))
    }

    /// The frame is drawn: what it wrote is next frame's to read (`wrote`: it did).
    pub fn end(&mut self, wrote: bool) {
        let frame = self.frame.take();
        self.last = match (frame, wrote) {
            (Some((view, values)), true) => {
                let i = self.last.as_ref().map_or(0, |(i, _, _)| 1 - i);
                Some((i, view, values))
            }
            _ => None,
        };
    }

    /// Whether a moving frame is being drawn.
    pub fn in_frame(&self) -> bool {
        self.frame.is_some()
    }

    /// Forget everything (a new program, or the engine's end).
    pub fn clear(&mut self, gl: &glow::Context) {
        for t in self.kept.iter_mut().filter_map(Option::take) {
            t.delete(gl);
        }
        self.last = None;
        self.frame = None;
    }
}

impl MovingView {
    /// The shader's `uReusePrev*` uniforms for proofs of `size`.
    pub fn uniforms(&self, size: [u32; 2]) -> Vec<(String, UniformType, UniformValue)> {
        let c = &self.camera;
        let v = |x: &[f32]| UniformValue::Vec(x.iter().map(|v| f64::from(*v)).collect());
        let f = |x: f32| UniformValue::Float(f64::from(x));
        vec![
            ("uReusePrevPos".into(), UniformType::Vec3, v(&c.position)),
            (
                "uReusePrevRotX".into(),
                UniformType::Vec3,
                v(&c.world_from_view[0..3]),
            ),
            (
                "uReusePrevRotY".into(),
                UniformType::Vec3,
                v(&c.world_from_view[3..6]),
            ),
            (
                "uReusePrevRotZ".into(),
                UniformType::Vec3,
                v(&c.world_from_view[6..9]),
            ),
            (
                "uReusePrevTan".into(),
                UniformType::Float,
                f(c.tan_half_fov),
            ),
            (
                "uReusePrevLow".into(),
                UniformType::Vec2,
                v(&[size[0] as f32, size[1] as f32]),
            ),
            (
                "uReusePrevJitter".into(),
                UniformType::Vec2,
                v(&self.jitter),
            ),
            ("uReusePrevTime".into(), UniformType::Float, f(self.time)),
        ]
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
            assert_eq!(
                SampleRole::of(Some(1.0 / (n as f32 + 1.0))),
                SampleRole::Later
            );
        }
    }
}
