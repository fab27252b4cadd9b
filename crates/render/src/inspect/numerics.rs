//! The numerics check of any scene (`marchlab check --numerics`, and the window's
//! diagnostics after a reload): every pixel's primary ray and its shadow rays are marched by
//! the scene's own program with `NUMERICS_PASS` (common.glsl), which keeps the largest
//! secant slope |Δd| / |Δt| between consecutive samples (above 1 the field overstates the
//! distance there), whether a step of at most d landed at d < 0 (a proven overshoot),
//! NaN/Inf in the field and rays that ran out of steps.

use glam::DVec3;

use super::InspectError;
use crate::engine::{Engine, FrameClock};
use marchlab_gpu::ColorFormat;
use marchlab_gpu::Target;
use marchlab_scene::scene::SceneConfig;

/// Above 1 by more than this, a slope proves the field is not 1-Lipschitz (f32 noise aside).
pub const SLOPE_TOLERANCE: f64 = 1e-3;

/// One scene's figures.
#[derive(Clone, Debug)]
pub struct Figures {
    /// The largest secant slope of any ray.
    pub max_slope: f64,
    /// Pixels whose rays had a slope above 1 + [`SLOPE_TOLERANCE`].
    pub over_one: usize,
    /// Pixels checked.
    pub pixels: usize,
    /// Pixels with a proven overshoot.
    pub overshoot_pixels: usize,
    /// Pixels whose field read NaN or Inf.
    pub bad_pixels: usize,
    /// Pixels whose primary ray ran out of steps.
    pub exhausted: usize,
    /// The (up to) three worst pixels above 1: (x, y) from the top-left, their slope and,
    /// when it was on the primary ray, the world point.
    pub worst: Vec<(u32, u32, f64, Option<DVec3>)>,
}

impl Figures {
    /// The factor that makes the field safe: 1 / the largest slope (1 when it is safe; NaN
    /// when the field read NaN: no factor makes it safe).
    pub fn safe_factor(&self) -> f64 {
        if self.max_slope.is_nan() || self.bad_pixels > 0 {
            f64::NAN
        } else if self.max_slope > 1.0 + SLOPE_TOLERANCE {
            1.0 / self.max_slope
        } else {
            1.0
        }
    }

    /// Whether the field is unsafe to sphere-trace: a proven overshoot, or NaN / Inf in it.
    pub fn unsafe_field(&self) -> bool {
        self.overshoot_pixels > 0 || self.bad_pixels > 0 || self.max_slope.is_nan()
    }

    /// The figures on one line (the window's diagnostics).
    pub fn summary(&self) -> String {
        format!(
            "numerics: max slope {:.3}, {:.2} % of rays above 1, safe factor {:.3}, {} overshoot pixels, {} NaN/Inf pixels, {} at the step limit",
            self.max_slope,
            100.0 * self.over_one as f64 / self.pixels.max(1) as f64,
            self.safe_factor(),
            self.overshoot_pixels,
            self.bad_pixels,
            self.exhausted
        )
    }
}

/// The scene config `config` checked: its own program with the numerics pass, colour view.
pub fn numerics_config(config: &SceneConfig) -> Result<SceneConfig, InspectError> {
    super::pass_config(config, "NUMERICS_PASS")
}

/// Check a `w`x`h` image with the loaded numerics program (built from [`numerics_config`]).
pub fn measure(
    engine: &mut Engine,
    config: &SceneConfig,
    (w, h): (u32, u32),
) -> Result<Figures, InspectError> {
    super::require_marcher(engine)?;
    let target = Target::with(&engine.gl, w, h, ColorFormat::Rgba32F, true)?;
    engine.draw(&target, config, FrameClock::default(), [w, h], [0, 0]);
    let color = target.read_color_f32(&engine.gl);
    let stats = target.read(&engine.gl).stats;
    target.delete(&engine.gl);
    let cam = config.render_camera();
    let mut f = Figures {
        max_slope: 0.0,
        over_one: 0,
        pixels: (w * h) as usize,
        overshoot_pixels: 0,
        bad_pixels: 0,
        exhausted: 0,
        worst: Vec::new(),
    };
    let mut all = Vec::new();
    let mut measured = 0usize;
    for (i, (c, s)) in color.chunks_exact(4).zip(stats.chunks_exact(4)).enumerate() {
        let slope = f64::from(s[0]);
        let bad = s[2] > 0.5;
        // A pixel whose field read NaN / Inf has no slope (GLSL's max drops NaN, so its
        // figure would read as a safe 0); NaN here wins over any slope.
        if slope.is_nan() {
            f.max_slope = f64::NAN;
        } else if !bad && !f.max_slope.is_nan() {
            f.max_slope = f.max_slope.max(slope);
            measured += 1;
        }
        f.over_one += usize::from(slope > 1.0 + SLOPE_TOLERANCE);
        f.overshoot_pixels += usize::from(s[1] > 0.5);
        f.bad_pixels += usize::from(s[2] > 0.5);
        f.exhausted += usize::from(c[2] > 0.5);
        all.push((slope, i, f64::from(c[0])));
    }
    if measured == 0 {
        // No pixel had a usable field: there is no slope to report.
        f.max_slope = f64::NAN;
    }
    all.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (slope, i, t) in all
        .into_iter()
        .take(3)
        .filter(|a| a.0 > 1.0 + SLOPE_TOLERANCE)
    {
        // Readback rows are top first.
        let (x, y) = ((i as u32) % w, (i as u32) / w);
        let rd = cam.pixel_ray((x, y), (w, h));
        let at = (t >= 0.0).then(|| cam.position + rd * t);
        f.worst.push((x, y, slope, at));
    }
    Ok(f)
}
