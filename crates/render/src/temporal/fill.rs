//! The fill of pixels new to the history. A history pixel whose surface the history has not
//! seen (uncovered by an object that moved, disoccluded by the camera, entering at the
//! screen's edge) would show the upsampled low-resolution frame until its own samples came,
//! one every (1 / scale)^2 frames. Instead the resolve marks it; the marks are read back,
//! the scene is drawn up to [`FILL_SAMPLES`] times at the history's resolution over the
//! [`FILL_TILE`] tiles holding marks only ([`regions`]; instanced quads, one draw a
//! sample), and a merge pass writes the mean into the marked pixels as their history.
//!
//! Why not a stencil: llvmpipe compiles a shader variant per stencil and blend state (about
//! as long as the scene's own compile: 600 ms of hitch on the first fill after each build
//! of Demo 1), and a full-screen draw the stencil rejects still costs ~0.5 ms. The fill's
//! targets have the scene target's formats and draw without blending, so they reuse the
//! variant the scene's frame compiled; a draw over a few tiles costs what they cover.

use glow::HasContext;

use super::textures::TexTarget;
use crate::gpu::target::ColorFormat;
use crate::gpu::{GlError, Target};

/// Scene samples a filled pixel gets at once: about what a pixel that kept its history
/// holds after a few dozen frames at 1/8 scale (one own sample per 16 frames), so a pixel an
/// object left looks like the background around it (`examples/ghostcost.rs`).
pub const FILL_SAMPLES: usize = 4;

/// The side of the square tiles the fill draws, history pixels.
pub const FILL_TILE: u32 = 4;

/// The fill shades at most this many pixels (tiles times samples) for each pixel of the
/// frame's own scene draw: a large disocclusion (a cut, a fast turn) is left to the pixels'
/// own samples rather than doubling the frame.
pub const FILL_BUDGET: f64 = 0.5;

/// One of the fill's draws: into `target`, over `rects` only ([x0, y0, x1, y1] each, its
/// pixels), the sample `jitter` in its pixels; false when nothing was drawn.
pub type FillDraw<'a> = &'a mut dyn FnMut(&Target, &[[u32; 4]], [f32; 2]) -> bool;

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

/// The scissor regions ([x0, y0, x1, y1], pixels) covering every set byte of `marks` (rows of
/// `size[0]`, bottom first): the [`FILL_TILE`] tiles holding one, as runs along each tile row,
/// runs of the same columns in consecutive rows merged.
pub fn regions(marks: &[u8], size: [u32; 2]) -> Vec<[u32; 4]> {
    let [w, h] = size;
    let (tw, th) = (w.div_ceil(FILL_TILE), h.div_ceil(FILL_TILE));
    let mut tiles = vec![false; (tw * th) as usize];
    for (i, m) in marks.iter().enumerate().take((w * h) as usize) {
        if *m != 0 {
            let (x, y) = (i as u32 % w, i as u32 / w);
            tiles[((y / FILL_TILE) * tw + x / FILL_TILE) as usize] = true;
        }
    }
    let mut out: Vec<[u32; 4]> = Vec::new();
    for ty in 0..th {
        let mut tx = 0;
        while tx < tw {
            if !tiles[(ty * tw + tx) as usize] {
                tx += 1;
                continue;
            }
            let start = tx;
            while tx < tw && tiles[(ty * tw + tx) as usize] {
                tx += 1;
            }
            let (x0, x1) = (start * FILL_TILE, (tx * FILL_TILE).min(w));
            let (y0, y1) = (ty * FILL_TILE, ((ty + 1) * FILL_TILE).min(h));
            match out
                .iter_mut()
                .find(|r| r[0] == x0 && r[2] == x1 && r[3] == y0)
            {
                Some(r) => r[3] = y1,
                None => out.push([x0, y0, x1, y1]),
            }
        }
    }
    out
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
    /// by `draw` ([`fill_samples`] within [`FILL_BUDGET`]), their mean merged in as their
    /// history. Nothing changes when nothing is marked, the budget allows no sample, or
    /// `draw` draws nothing.
    pub(super) fn fill_marked(
        &self,
        gl: &glow::Context,
        (back, full): (&TexTarget, bool),
        low: [u32; 2],
        draw: FillDraw,
    ) -> Result<(), GlError> {
        let Some(fill) = self.fill.as_ref() else {
            return Ok(());
        };
        let size = fill.size();
        let found = regions(&read_marks(gl, back, size)?, size);
        let area: u64 = found
            .iter()
            .map(|r| u64::from(r[2] - r[0]) * u64::from(r[3] - r[1]))
            .sum();
        let samples = fill_samples(area, u64::from(low[0]) * u64::from(low[1]));
        if samples == 0 {
            return Ok(());
        }
        for (s, target) in fill.targets.iter().take(samples).enumerate() {
            let index = self.frame.wrapping_mul(FILL_SAMPLES as u32) + s as u32 + 1;
            if !draw(target, &found, crate::refine::jitter(index)) {
                return Ok(());
            }
        }
        let buffers = if full { 3 } else { 2 };
        let merge = super::Mode::Merge;
        self.pass_over(gl, (back.fbo, buffers), size, &found, merge, |t| {
            t.bind("uMarks", 1, back.texture(1));
            for s in 0..FILL_SAMPLES {
                let drawn = &fill.targets[s.min(samples - 1)];
                t.bind(&format!("uFill{s}"), 3 + s as u32, drawn.color_texture());
            }
            t.f("uFillSamples", &[samples as f32]);
        });
        Ok(())
    }
}

/// How many samples the fill draws over `area` pixels for a frame of `low` pixels: the
/// most of [`FILL_SAMPLES`], 2 and 1 within [`FILL_BUDGET`], else none.
pub fn fill_samples(area: u64, low: u64) -> usize {
    let budget = FILL_BUDGET * low as f64;
    [FILL_SAMPLES, 2, 1]
        .into_iter()
        .find(|s| area > 0 && (area * *s as u64) as f64 <= budget)
        .unwrap_or(0)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_cover_the_tiles_with_marks_and_nothing_else() {
        // 4 x 3 tiles, the last column and row one pixel.
        let t = FILL_TILE;
        let (w, h) = (3 * t + 1, 2 * t + 1);
        let mut marks = vec![0u8; (w * h) as usize];
        let mut set = |x: u32, y: u32| marks[(y * w + x) as usize] = 255;
        set(1, 1); // tile (0, 0)
        set(t + 1, 1); // tile (1, 0): one run with (0, 0)
        set(t + 1, t + 1); // tile (1, 1)
        set(t + 2, 2 * t); // tile (1, 2): merged with (1, 1)
        set(3 * t, 2 * t); // tile (3, 2)
        assert_eq!(
            regions(&marks, [w, h]),
            vec![[0, 0, 2 * t, t], [t, t, 2 * t, h], [3 * t, 2 * t, w, h]]
        );
        assert!(regions(&vec![0; (w * h) as usize], [w, h]).is_empty());
    }

    #[test]
    fn the_fill_draws_the_most_samples_its_budget_allows() {
        let low = 1000;
        for (area, want) in [
            (0, 0),
            (100, 4),
            (125, 4),
            (126, 2),
            (250, 2),
            (251, 1),
            (500, 1),
            (501, 0),
        ] {
            assert_eq!(fill_samples(area, low), want, "{area} px");
        }
    }
}
