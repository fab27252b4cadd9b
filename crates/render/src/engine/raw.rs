//! Draws with uniforms outside a scene's annotated set (the selftest probes' selectors and
//! the inspector's pixel and slice plane), and draws over some rectangles of the image only
//! (the temporal fill).

use super::{Engine, FrameClock};
use marchlab_gpu::Target;
use marchlab_scene::scene::SceneConfig;

/// A uniform value set by [`Engine::draw_uniforms`].
#[derive(Clone, Copy, Debug)]
pub enum RawUniform {
    /// `int`.
    Int(i32),
    /// `vec3`.
    Vec3([f32; 3]),
    /// `vec4`.
    Vec4([f32; 4]),
}

impl Engine {
    /// Draw like [`Self::draw`] and also set plain int uniforms (probe selectors without an
    /// initializer, so not in the annotated set).
    pub fn draw_raw(
        &mut self,
        target: &Target,
        config: &SceneConfig,
        clock: FrameClock,
        resolution: [u32; 2],
        ints: &[(&str, i32)],
    ) {
        let raw: Vec<(&str, RawUniform)> = ints
            .iter()
            .map(|(n, v)| (*n, RawUniform::Int(*v)))
            .collect();
        self.draw_uniforms(target, config, clock, resolution, &raw);
    }

    /// Draw like [`Self::draw`] (a whole `target`-sized image) over only `rects` of it
    /// (pixels: x0, y0, x1, y1): the temporal fill's tiles.
    pub fn draw_rects(
        &mut self,
        target: &Target,
        config: &SceneConfig,
        clock: FrameClock,
        rects: &[[u32; 4]],
    ) -> bool {
        let size = [target.width, target.height];
        let quads = marchlab_gpu::clip_rects(rects, size);
        self.draw_covering(target, config, clock, [size, [0, 0]], &quads)
    }

    /// Draw like [`Self::draw`] with extra uniforms outside the annotated set (the
    /// inspector's pixel and slice plane); names the program lacks are skipped.
    pub fn draw_uniforms(
        &mut self,
        target: &Target,
        config: &SceneConfig,
        clock: FrameClock,
        resolution: [u32; 2],
        raw: &[(&str, RawUniform)],
    ) {
        use glow::HasContext;
        let gl = self.gl.clone();
        if let Some(l) = self.loaded.as_mut() {
            // SAFETY: the program belongs to the current context.
            unsafe { gl.use_program(Some(l.program.raw)) };
            for (name, v) in raw {
                let Some(loc) = l.program.location(&gl, name) else {
                    continue;
                };
                // SAFETY: as above; location from this program.
                unsafe {
                    match *v {
                        RawUniform::Int(i) => gl.uniform_1_i32(Some(&loc), i),
                        RawUniform::Vec3(a) => gl.uniform_3_f32(Some(&loc), a[0], a[1], a[2]),
                        RawUniform::Vec4(a) => gl.uniform_4_f32(Some(&loc), a[0], a[1], a[2], a[3]),
                    }
                }
            }
        }
        self.draw(target, config, clock, resolution, [0, 0]);
    }
}
