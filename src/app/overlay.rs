//! The egui overlay, painted into a cached texture and put over every frame with it in one
//! pass. Painting egui's panels onto the window costs llvmpipe 6–10 ms a frame at 1024x700
//! (measured), about as much as the scene at the floor scale; the cache is repainted only
//! when its shapes, textures, size or scale change, and the pass that writes the frame to
//! the window composes it. The figures that change every frame (frame times, scene time) are shown from
//! a snapshot refreshed a few times a second ([`super::state::LiveFigures`]), so a moving
//! view does not repaint the overlay each frame.

use egui::epaint::ClippedShape;
use glow::HasContext;

use marchlab_gpu::ColorFormat;
use marchlab_gpu::{GlError, Target};

/// egui and its cached picture.
pub struct Overlay {
    /// egui's context, winit state and painter.
    pub egui: egui_glow::EguiGlow,
    viewport: egui::ViewportInfo,
    shapes: Vec<ClippedShape>,
    textures: egui::TexturesDelta,
    pixels_per_point: f32,
    /// What the cache holds: its shapes and points-per-pixel.
    cached: Option<(Vec<ClippedShape>, f32)>,
    cache: Option<Target>,
    compose: Option<Compose>,
    wants_repaint: bool,
}

impl Overlay {
    /// Over egui as made for the window.
    pub fn new(egui: egui_glow::EguiGlow) -> Self {
        Self {
            egui,
            viewport: egui::ViewportInfo::default(),
            shapes: Vec::new(),
            textures: egui::TexturesDelta::default(),
            pixels_per_point: 1.0,
            cached: None,
            cache: None,
            compose: None,
            wants_repaint: false,
        }
    }

    /// Whether egui asked for another pass at once (a window it just laid out).
    pub fn wants_repaint(&self) -> bool {
        self.wants_repaint
    }

    /// Run the UI (input in, shapes out); [`Self::paint`] draws them.
    pub fn run(&mut self, window: &winit::window::Window, ui: impl FnMut(&mut egui::Ui)) {
        let raw = self.egui.egui_winit.take_egui_input(window);
        let out = self.egui.egui_ctx.run_ui(raw, ui);
        // egui lays out a newly shown window (the inspector's panel) in one pass and shows
        // it in the next, which it asks for with a zero repaint delay: honour that even when
        // the scene is idle, or the panel waits for the next event.
        self.wants_repaint = out
            .viewport_output
            .values()
            .any(|v| v.repaint_delay.is_zero());
        for (_, v) in out.viewport_output {
            let mut actions = Vec::new();
            egui_winit::process_viewport_commands(
                &self.egui.egui_ctx,
                &mut self.viewport,
                v.commands,
                window,
                &mut actions,
            );
        }
        self.egui
            .egui_winit
            .handle_platform_output(window, out.platform_output);
        self.shapes = out.shapes;
        self.pixels_per_point = out.pixels_per_point;
        self.textures.append(out.textures_delta);
    }

    /// Put `image` (the frame, `size` pixels) with the overlay over it on the window's
    /// framebuffer: repaint the cache if anything in it changed, then compose.
    pub fn paint(
        &mut self,
        gl: &glow::Context,
        image: &Target,
        size: [u32; 2],
    ) -> Result<(), GlError> {
        let shapes = std::mem::take(&mut self.shapes);
        let mut textures = std::mem::take(&mut self.textures);
        let textures_changed = !textures.set.is_empty() || !textures.free.is_empty();
        for (id, deltas) in textures.set.drain() {
            for delta in deltas {
                self.egui.painter.set_texture(id, &delta);
            }
        }
        self.ensure_cache(gl, size)?;
        let same = !textures_changed
            && self
                .cached
                .as_ref()
                .is_some_and(|(s, p)| *s == shapes && *p == self.pixels_per_point);
        if !same {
            self.repaint(gl, size, &shapes)?;
        }
        for id in textures.free.drain() {
            self.egui.painter.free_texture(id);
        }
        self.compose(gl, image, size)?;
        self.cached = Some((shapes, self.pixels_per_point));
        Ok(())
    }

    /// A cache target of `size`; a new one holds nothing yet (`cached` is cleared).
    fn ensure_cache(&mut self, gl: &glow::Context, size: [u32; 2]) -> Result<(), GlError> {
        if self
            .cache
            .as_ref()
            .is_some_and(|c| [c.width, c.height] == size)
        {
            return Ok(());
        }
        if let Some(old) = self.cache.take() {
            old.delete(gl);
        }
        self.cached = None;
        let t = Target::with(gl, size[0], size[1], ColorFormat::Rgba8, false)
            .map_err(|e| GlError::new("the overlay's texture", e.to_string()))?;
        self.cache = Some(t);
        Ok(())
    }

    /// Paint `shapes` into the cache, cleared to transparent (egui blends premultiplied
    /// colour and "over" alpha, so compositing the cache equals painting directly).
    fn repaint(
        &mut self,
        gl: &glow::Context,
        size: [u32; 2],
        shapes: &[ClippedShape],
    ) -> Result<(), GlError> {
        let Some(cache) = &self.cache else {
            return Ok(());
        };
        cache.bind(gl);
        // SAFETY: our target's framebuffer on the current context.
        unsafe {
            gl.disable(glow::SCISSOR_TEST);
            gl.clear_color(0.0, 0.0, 0.0, 0.0);
            gl.clear(glow::COLOR_BUFFER_BIT);
        }
        let ppp = self.pixels_per_point;
        let primitives = self.egui.egui_ctx.tessellate(shapes.to_vec(), ppp);
        self.egui.painter.paint_primitives(size, ppp, &primitives);
        // SAFETY: back to the window's framebuffer.
        unsafe { gl.bind_framebuffer(glow::FRAMEBUFFER, None) };
        Ok(())
    }

    /// Draw `image` with the cache over it into the window's framebuffer, one pass (the
    /// window's framebuffer is the slow one to write: a blit and a blend into it cost
    /// 3 + 6 ms at 1024x700 here, this pass about one of them).
    fn compose(
        &mut self,
        gl: &glow::Context,
        image: &Target,
        size: [u32; 2],
    ) -> Result<(), GlError> {
        if self.compose.is_none() {
            self.compose = Some(Compose::new(gl)?);
        }
        if let (Some(pass), Some(cache)) = (&self.compose, &self.cache) {
            pass.draw(gl, image, cache, size);
        }
        Ok(())
    }

    /// Free the painter and the cache.
    pub fn destroy(&mut self, gl: &glow::Context) {
        if let Some(c) = self.cache.take() {
            c.delete(gl);
        }
        if let Some(p) = self.compose.take() {
            p.delete(gl);
        }
        self.egui.destroy();
    }
}

// The overlay is premultiplied: over = o + (1 - o.a) * image. The image fills `uRect`
// (window pixels: x, y, width, height), scaled by nearest texel; black around it. At the
// window's own size the rect is the window and each pixel reads its own texel.
const COMPOSE_FRAGMENT: &str = "#version 330 core\nuniform sampler2D uImage;\nuniform sampler2D uOverlay;\nuniform vec4 uRect;\nout vec4 oColor;\nvoid main() { ivec2 p = ivec2(gl_FragCoord.xy); vec4 o = texelFetch(uOverlay, p, 0); vec2 size = vec2(textureSize(uImage, 0)); vec2 at = (gl_FragCoord.xy - uRect.xy) * size / uRect.zw; vec3 image = (any(lessThan(at, vec2(0.0))) || any(greaterThanEqual(at, size))) ? vec3(0.0) : texelFetch(uImage, ivec2(at), 0).rgb; oColor = vec4(o.rgb + (1.0 - o.a) * image, 1.0); }\n";

/// Where an image of `image` pixels shows in a window of `window` pixels: as large as fits,
/// its aspect kept, centred (x, y, width, height from the bottom-left).
pub fn fit_rect(image: [u32; 2], window: [u32; 2]) -> [f32; 4] {
    if image == window {
        return [0.0, 0.0, window[0] as f32, window[1] as f32];
    }
    let scale =
        (window[0] as f32 / image[0].max(1) as f32).min(window[1] as f32 / image[1].max(1) as f32);
    let (w, h) = (image[0] as f32 * scale, image[1] as f32 * scale);
    [
        ((window[0] as f32 - w) / 2.0).round(),
        ((window[1] as f32 - h) / 2.0).round(),
        w.round(),
        h.round(),
    ]
}

/// The pass that puts the frame and the overlay on the window.
struct Compose {
    program: glow::Program,
    vao: glow::VertexArray,
}

impl Compose {
    fn new(gl: &glow::Context) -> Result<Self, GlError> {
        let program = marchlab_gpu::fullscreen_program(gl, COMPOSE_FRAGMENT, "the overlay's pass")?;
        // SAFETY: our program; a vertex array on the current context.
        unsafe {
            let vao = gl.create_vertex_array().map_err(|e| {
                gl.delete_program(program);
                GlError::new("a vertex array", e)
            })?;
            Ok(Self { program, vao })
        }
    }

    fn draw(&self, gl: &glow::Context, image: &Target, overlay: &Target, size: [u32; 2]) {
        // SAFETY: our program and VAO, the targets' textures, the window's framebuffer.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            gl.viewport(0, 0, size[0] as i32, size[1] as i32);
            gl.disable(glow::BLEND);
            gl.disable(glow::SCISSOR_TEST);
            gl.use_program(Some(self.program));
            for (unit, name, t) in [(0, "uImage", image), (1, "uOverlay", overlay)] {
                gl.active_texture(glow::TEXTURE0 + unit);
                gl.bind_texture(glow::TEXTURE_2D, Some(t.color_texture()));
                let loc = gl.get_uniform_location(self.program, name);
                gl.uniform_1_i32(loc.as_ref(), unit as i32);
            }
            let [x, y, w, h] = fit_rect([image.width, image.height], size);
            let loc = gl.get_uniform_location(self.program, "uRect");
            gl.uniform_4_f32(loc.as_ref(), x, y, w, h);
            gl.bind_vertex_array(Some(self.vao));
            gl.draw_arrays(glow::TRIANGLES, 0, 3);
            gl.bind_vertex_array(None);
            gl.bind_texture(glow::TEXTURE_2D, None);
            gl.active_texture(glow::TEXTURE0);
            gl.bind_texture(glow::TEXTURE_2D, None);
            gl.use_program(None);
        }
    }

    fn delete(self, gl: &glow::Context) {
        // SAFETY: ours, unbound.
        unsafe {
            gl.delete_program(self.program);
            gl.delete_vertex_array(self.vao);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::fit_rect;

    #[test]
    fn an_image_fits_the_window_with_its_aspect() {
        let cases = [
            ([64, 48], [64, 48], [0.0, 0.0, 64.0, 48.0]),
            ([1920, 1080], [320, 240], [0.0, 30.0, 320.0, 180.0]),
            ([1920, 1080], [200, 400], [0.0, 144.0, 200.0, 113.0]),
            ([100, 100], [300, 100], [100.0, 0.0, 100.0, 100.0]),
        ];
        for (image, window, want) in cases {
            assert_eq!(fit_rect(image, window), want, "{image:?} in {window:?}");
        }
    }
}
