//! The fill of pixels new to the history. A history pixel whose surface the history has not
//! seen (uncovered by an object that moved, disoccluded by the camera, entering at the
//! screen's edge) would show the upsampled low-resolution frame until its own samples came,
//! one every (1 / scale)^2 frames. Instead the resolve marks it; the marks are read back,
//! the scene is drawn up to [`FILL_SAMPLES`] times at the history's resolution over the
//! [`FILL_TILE`] tiles holding marks only (`tiles.rs`; instanced quads, one draw a
//! sample), and a merge pass writes the mean into the marked pixels as their history. A
//! pixel the fill drew stays marked (as topping up) while its history holds fewer than
//! [`FILL_TARGET`] samples and is drawn again within [`super::Temporal::top_up`] (the time
//! the window's budget leaves, `top_up.rs`): two or four samples at once are less noisy than
//! its own samples would be for dozens of frames, but worse than the converged background
//! around it (the ghost figure measures that).
//!
//! Why not a stencil: llvmpipe compiles a shader variant per stencil and blend state (about
//! as long as the scene's own compile: 600 ms of hitch on the first fill after each build
//! of Demo 1), and a full-screen draw the stencil rejects still costs ~0.5 ms. The fill's
//! targets have the scene target's formats and draw without blending, so they reuse the
//! variant the scene's frame compiled; a draw over a few tiles costs what they cover.

use glow::HasContext;

use super::textures::TexTarget;
use super::tiles::{choose, runs, tile_area, tiles, Tile};
use marchlab_gpu::ColorFormat;
use marchlab_gpu::{GlError, Target};

/// Scene samples a filled pixel gets at once: about what a pixel that kept its history
/// holds after a few dozen frames at 1/8 scale (one own sample per 16 frames), so a pixel an
/// object left looks like the background around it (`examples/ghostcost.rs`).
pub const FILL_SAMPLES: usize = 4;

/// A pixel the fill drew is topped up while its history holds fewer samples than this: the
/// background around it, converged while still, holds up to [`super::MAX_SAMPLES`].
pub const FILL_TARGET: f32 = 8.0;

/// The side of the square tiles the fill draws, history pixels.
pub const FILL_TILE: u32 = 4;

/// The fill shades at most this many pixels (tiles times samples) for each pixel of the
/// frame's own scene draw: a large disocclusion (a cut, a fast turn) is left to the pixels'
/// own samples rather than doubling the frame.
pub const FILL_BUDGET: f64 = 0.5;

/// One of the fill's draws: into `target`, over `rects` only ([x0, y0, x1, y1] each, its
/// pixels), the sample `jitter` in its pixels; false when nothing was drawn.
pub type FillDraw<'a> = &'a mut dyn FnMut(&Target, &[[u32; 4]], [f32; 2]) -> bool;

/// What the last frame's fill drew, in its low-resolution pixels (tiles times samples
/// over the frame's pixels), and how long it took when it topped up.
#[derive(Clone, Copy, Debug)]
pub struct FillSpent {
    /// From the marks' readback to the merge's end (waited for only when topping up: the
    /// window times top-ups; else 0).
    pub ms: f64,
    /// For pixels new to the history.
    pub new_units: f64,
    /// For pixels topping up.
    pub top_up_units: f64,
}

impl FillSpent {
    /// What topping up took: its share of [`Self::ms`] and its units; None when it drew none.
    pub fn top_up(&self) -> Option<(f64, f64)> {
        (self.top_up_units > 0.0).then(|| {
            let share = self.top_up_units / (self.top_up_units + self.new_units);
            (self.ms * share, self.top_up_units)
        })
    }
}

/// One target per fill sample, the scene target's formats, the history's size.
pub(super) struct Fill {
    targets: Vec<Target>,
}

impl Fill {
    /// The fill's targets for histories of `size`.
    pub(super) fn new(gl: &glow::Context, size: [u32; 2]) -> Result<Self, GlError> {
        let mut targets = Vec::new();
        for _ in 0..FILL_SAMPLES {
            match Target::with(gl, size[0], size[1], ColorFormat::Rgba8, true) {
                Ok(t) => targets.push(t),
                Err(e) => {
                    targets.into_iter().for_each(|t| t.delete(gl));
                    return Err(GlError::new("the temporal fill", e.to_string()));
                }
            }
        }
        Ok(Self { targets })
    }

    /// Width, height.
    pub(super) fn size(&self) -> [u32; 2] {
        self.targets.first().map_or([0, 0], |t| [t.width, t.height])
    }

    /// Free the targets.
    pub(super) fn delete(self, gl: &glow::Context) {
        self.targets.into_iter().for_each(|t| t.delete(gl));
    }
}

impl super::Temporal {
    /// The fill's targets for histories of `size`.
    pub(super) fn ensure_fill(
        &mut self,
        gl: &glow::Context,
        size: [u32; 2],
    ) -> Result<(), GlError> {
        if self.fill.as_ref().is_some_and(|f| f.size() == size) {
            return Ok(());
        }
        if let Some(old) = self.fill.take() {
            old.delete(gl);
        }
        self.fill = Some(Fill::new(gl, size)?);
        Ok(())
    }

    /// After the resolve wrote history `back` (and, when `full`, what is shown) for a frame
    /// of `low` pixels: the pixels it marked get up to [`FILL_SAMPLES`] scene samples drawn
    /// by `draw` (new pixels: `tiles::fill_samples` within [`FILL_BUDGET`]; pixels topping up:
    /// within [`super::Temporal::top_up`]), their mean merged into their history. None when
    /// nothing is marked, the budget allows no sample, or `draw` draws nothing.
    pub(super) fn fill_marked(
        &self,
        gl: &glow::Context,
        (back, full): (&TexTarget, bool),
        low: [u32; 2],
        draw: FillDraw,
    ) -> Result<Option<FillSpent>, GlError> {
        let Some(fill) = self.fill.as_ref() else {
            return Ok(None);
        };
        let size = fill.size();
        let (tiles, tw) = tiles(&read_marks(gl, back, size)?, size);
        let marks_read = std::time::Instant::now();
        let start = (self.frame as usize).wrapping_mul(7919) % tiles.len().max(1);
        let low = u64::from(low[0]) * u64::from(low[1]);
        let top_up = (self.settings.top_up.max(0.0) * low as f64) as u64;
        let (chosen, samples) = choose((&tiles, tw), size, (low, top_up), start);
        let found = runs(&chosen, tw, size);
        if samples == 0 || found.is_empty() {
            return Ok(None);
        }
        for (s, target) in fill.targets.iter().take(samples).enumerate() {
            let index = self.frame.wrapping_mul(FILL_SAMPLES as u32) + s as u32 + 1;
            if !draw(target, &found, crate::refine::jitter(index)) {
                return Ok(None);
            }
        }
        let buffers = if full { 3 } else { 2 };
        let merge = super::Mode::Merge;
        self.pass_over(gl, (back.fbo, buffers), size, &found, merge, |t| {
            t.bind("uMarks", 1, back.texture(1));
            t.bind("uHistColor", 2, back.texture(0));
            t.f("uMaxSamples", &[super::MAX_SAMPLES]);
            for s in 0..FILL_SAMPLES {
                let drawn = &fill.targets[s.min(samples - 1)];
                t.bind(&format!("uFill{s}"), 3 + s as u32, drawn.color_texture());
            }
            t.f("uFillSamples", &[samples as f32]);
        });
        let units = |pick: Tile| -> f64 {
            let area: u64 = (0..tiles.len())
                .filter(|i| chosen[*i] && tiles[*i] == pick)
                .map(|i| tile_area(i, tw, size))
                .sum();
            (area * samples as u64) as f64 / low.max(1) as f64
        };
        let top_up_units = units(Tile::TopUp);
        let ms = if top_up_units > 0.0 {
            // SAFETY: the current context.
            unsafe { gl.finish() };
            marks_read.elapsed().as_secs_f64() * 1e3
        } else {
            0.0
        };
        Ok(Some(FillSpent {
            ms,
            new_units: units(Tile::New),
            top_up_units,
        }))
    }
}

/// History `back`'s marks (attachment 1, R8), `size`, bottom row first.
fn read_marks(gl: &glow::Context, back: &TexTarget, size: [u32; 2]) -> Result<Vec<u8>, GlError> {
    let mut marks = vec![0u8; (size[0] * size[1]) as usize];
    // SAFETY: our framebuffer; the buffer holds size[0] * size[1] bytes at alignment 1.
    unsafe {
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(back.fbo));
        gl.read_buffer(glow::COLOR_ATTACHMENT1);
        gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
        gl.read_pixels(
            0,
            0,
            size[0] as i32,
            size[1] as i32,
            glow::RED,
            glow::UNSIGNED_BYTE,
            glow::PixelPackData::Slice(Some(&mut marks)),
        );
        gl.pixel_store_i32(glow::PACK_ALIGNMENT, 4);
        gl.read_buffer(glow::COLOR_ATTACHMENT0);
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        match gl.get_error() {
            glow::NO_ERROR => Ok(marks),
            e => Err(GlError::new(
                "the fill's marks",
                format!("GL error 0x{e:x}"),
            )),
        }
    }
}
