//! The ghosting figure (`bench-interactive`'s `ghost_frames`, the `ghostcost` example): a
//! sphere crossing a still background, and how many frames the pixels it left need to look
//! like the background again, against the same pipeline's frames of the background alone.
//! GL-free scoring; the references come from the engine.

use anyhow::{Context, Result};

use marchlab_render::engine::{Engine, RenderRequest};
use marchlab_scene::scene::{Project, SceneConfig};

/// The ghosting scene: a sphere crossing a checkered ground at 2 units a second (iTime),
/// a still camera. With NO_SPHERE, the background alone.
pub const GHOST_SCENE: &str = include_str!("../../../shaders/probes/ghost.glsl");

/// The define that hides the ghost scene's sphere (out of every ray's way, time still read).
pub const NO_SPHERE: &str = "NO_SPHERE";

/// `config` (the ghost scene) with the background alone: [`NO_SPHERE`] defined.
pub fn alone(config: &SceneConfig) -> SceneConfig {
    let mut c = config.clone();
    c.defines.push((NO_SPHERE.into(), "1".into()));
    c
}

/// Samples of the references.
pub const REFERENCE_SAMPLES: u32 = 16;

/// Ages (frames since the object left a pixel) that are scored.
pub const MAX_AGE: usize = 8;

/// Pixels this close (px) to where the object is now are left out: an upscaled frame smears
/// it over its low-resolution pixel whatever the history does.
const NEAR_PX: usize = 16;

/// What [`score`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct GhostScore {
    /// The first age from which the PSNR stays within 1 dB of the same pixels' without
    /// the object up to [`MAX_AGE`] (None: not at [`MAX_AGE`]).
    pub frames: Option<usize>,
    /// PSNR of the pixels left 1..=[`MAX_AGE`] frames before, dB.
    pub by_age_db: Vec<f64>,
    /// PSNR of the same pixels in the frames without the object, dB.
    pub alone_by_age_db: Vec<f64>,
}

/// Per frame (each `configs` entry, a `w`x`h` image), where the 16-sample reference shows
/// the object; and the background's reference (`background` is the scene without it).
pub fn references(
    engine: &mut Engine,
    project: &Project,
    configs: &[SceneConfig],
    background: &SceneConfig,
    (w, h): (u32, u32),
) -> Result<(Vec<Vec<bool>>, Vec<u8>)> {
    let request = RenderRequest::new(w, h).samples(REFERENCE_SAMPLES);
    engine.load(project, background).context("the background")?;
    let bg = engine.render(background, &request)?.color;
    let mut masks = Vec::new();
    for config in configs {
        engine.load(project, config).context("the ghost scene")?;
        let with = engine.render(config, &request)?.color;
        masks.push(
            with.chunks_exact(4)
                .zip(bg.chunks_exact(4))
                .map(|(a, b)| a.iter().zip(b).take(3).any(|(x, y)| x.abs_diff(*y) > 8))
                .collect(),
        );
    }
    Ok((masks, bg))
}

/// The ghosting figures of consecutive RGBA8 `frames` (rows of `width`) against the
/// background's reference `bg`, `masks` saying where each frame's reference shows the
/// object, `alone` the same pipeline's frames of the background without the object: per
/// age j, the PSNR of the pixels it covered j frames before and not since, 16 px or more
/// from it now, in `frames` and in `alone`. A pixel it left counts as background again from
/// the first age from which it stays within 1 dB of `alone` (the same pixels, the same
/// frames): what the image would show there had the object never passed.
pub fn score(
    frames: &[Vec<u8>],
    alone: &[Vec<u8>],
    masks: &[Vec<bool>],
    bg: &[u8],
    width: usize,
) -> GhostScore {
    let near: Vec<Vec<bool>> = masks.iter().map(|m| dilate(m, width, NEAR_PX)).collect();
    let (mut by_age_db, mut alone_by_age_db) = (Vec::new(), Vec::new());
    for age in 1..=MAX_AGE {
        let pick = |k: usize, i: usize| {
            k >= age && masks[k - age][i] && !near[k][i] && (k - age + 1..k).all(|j| !masks[j][i])
        };
        by_age_db.push(psnr_over(frames, bg, &pick));
        alone_by_age_db.push(psnr_over(alone, bg, &pick));
    }
    // From the first age on which it stays within 1 dB (age 1 is hard for every pipeline:
    // a bin that is within while a later one is not does not count). An age without pixels
    // (NaN: the object moved less than 16 px since) has nothing to ghost.
    let within: Vec<bool> = by_age_db
        .iter()
        .zip(&alone_by_age_db)
        .map(|(with, without)| with.is_nan() || *with >= *without - 1.0)
        .collect();
    let frames = (0..MAX_AGE)
        .find(|&i| within[i..].iter().all(|w| *w))
        .map(|i| i + 1);
    GhostScore {
        frames,
        by_age_db,
        alone_by_age_db,
    }
}

/// PSNR of `frames` against `bg` over the pixels (frame k, pixel i) `pick` chooses.
fn psnr_over(frames: &[Vec<u8>], bg: &[u8], pick: &dyn Fn(usize, usize) -> bool) -> f64 {
    let (mut sq, mut n) = (0.0f64, 0usize);
    for (k, f) in frames.iter().enumerate() {
        for (i, (a, b)) in f.chunks_exact(4).zip(bg.chunks_exact(4)).enumerate() {
            if pick(k, i) {
                for c in 0..3 {
                    let d = (f64::from(a[c]) - f64::from(b[c])) / 255.0;
                    sq += d * d;
                }
                n += 3;
            }
        }
    }
    if n == 0 {
        f64::NAN
    } else {
        10.0 * (1.0 / (sq / n as f64).max(1e-12)).log10()
    }
}

/// `mask` (rows of `w`) grown by `r` pixels in x and y (a square).
pub fn dilate(mask: &[bool], w: usize, r: usize) -> Vec<bool> {
    let w = w.max(1);
    let h = mask.len() / w;
    if h == 0 {
        return mask.to_vec();
    }
    let grow = |get: &dyn Fn(usize, usize) -> bool, out: &mut Vec<bool>, horizontal: bool| {
        for y in 0..h {
            for x in 0..w {
                let (c, n) = if horizontal { (x, w) } else { (y, h) };
                let (lo, hi) = (c.saturating_sub(r), (c + r).min(n - 1));
                out[y * w + x] = (lo..=hi).any(|v| if horizontal { get(v, y) } else { get(x, v) });
            }
        }
    };
    let mut rows = vec![false; mask.len()];
    grow(&|x, y| mask[y * w + x], &mut rows, true);
    let mut out = vec![false; mask.len()];
    grow(&|x, y| rows[y * w + x], &mut out, false);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dilate_grows_a_pixel_into_a_square_clipped_at_the_edges() {
        let mut mask = vec![false; 5 * 4];
        mask[5 + 1] = true;
        let grown = dilate(&mask, 5, 1);
        let set: Vec<usize> = (0..20).filter(|i| grown[*i]).collect();
        assert_eq!(set, vec![0, 1, 2, 5, 6, 7, 10, 11, 12]);
    }

    const STRIP: usize = 1300;

    /// A 1-pixel-high strip: an object one pixel wide moving right 20 pixels a frame over a
    /// grey background; the last `trail` places it left keep its colour. With it, the frames
    /// without the object.
    #[allow(clippy::type_complexity)]
    fn strip(trail: usize) -> (Vec<Vec<u8>>, Vec<Vec<u8>>, Vec<Vec<bool>>, Vec<u8>) {
        let bg = vec![128u8; STRIP * 4];
        // A little noise everywhere so the PSNRs are finite.
        let noisy = |mut f: Vec<u8>| {
            f.iter_mut()
                .step_by(7)
                .for_each(|v| *v = v.saturating_add(2));
            f
        };
        let (mut frames, mut masks) = (Vec::new(), Vec::new());
        for k in 0..60 {
            masks.push((0..STRIP).map(|x| x == 20 * k).collect());
            let mut f = bg.clone();
            for x in (k.saturating_sub(trail)..=k).map(|j| 20 * j) {
                f[x * 4..x * 4 + 3].copy_from_slice(&[255, 0, 0]);
            }
            frames.push(noisy(f));
        }
        let alone = vec![noisy(bg.clone()); 60];
        (frames, alone, masks, bg)
    }

    #[test]
    fn a_trail_of_n_frames_scores_n_plus_one() {
        for (trail, want) in [(0, Some(1)), (3, Some(4)), (7, Some(8)), (10, None)] {
            let (frames, alone, masks, bg) = strip(trail);
            let s = score(&frames, &alone, &masks, &bg, STRIP);
            assert_eq!(s.frames, want, "trail {trail}: {s:?}");
            assert_eq!(s.by_age_db.len(), MAX_AGE);
        }
    }

    #[test]
    fn an_age_within_before_one_that_is_not_does_not_count() {
        // Age 2 only shows the object's colour: ages 1 and 3.. are clean.
        let (mut frames, alone, masks, bg) = strip(0);
        for (k, f) in frames.iter_mut().enumerate().skip(2) {
            let x = 20 * (k - 2);
            f[x * 4..x * 4 + 3].copy_from_slice(&[255, 0, 0]);
        }
        assert_eq!(score(&frames, &alone, &masks, &bg, STRIP).frames, Some(3));
    }
}
