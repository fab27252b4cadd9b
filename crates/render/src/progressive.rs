//! The window's render passes over time: while the image changes, one sample at the scale
//! that holds the frame budget, upscaled; when it stops, jittered full-resolution samples
//! accumulated up to N, each drawn in bands when it would not fit the budget; then nothing
//! (the event loop idles until something changes). The window only says what changed.

use std::hash::{Hash, Hasher};
use std::time::Instant;

use crate::engine::passes::{sample_pass, Pass, PassKind, TargetSpec, Targets};
use crate::refine::{FramePlan, Refinement, ScaleController};
use marchlab_gpu::target::ColorFormat;
use marchlab_scene::scene::SceneConfig;

/// Default frame budget while the image changes.
pub const DEFAULT_BUDGET_MS: f64 = 33.0;
/// Default samples a still image refines to.
pub const DEFAULT_SAMPLES: u32 = 16;

/// Render-pass state of one window.
pub struct Progressive {
    /// Targets of the pass lists below.
    pub targets: Targets,
    /// Restart / continue / done.
    pub refinement: Refinement,
    /// Scale while changing.
    pub scaler: ScaleController,
    /// The last frame's plan.
    pub plan: FramePlan,
    /// Scale of the last frame drawn (1 when refining).
    pub scale: f64,
    /// The last frame's scene passes, ms (waited for).
    pub scene_ms: f64,
    /// Band of the refinement sample in progress, and how many it is split into.
    pub band: u32,
    /// Bands per sample (fixed for a sample once it started).
    pub bands: u32,
    /// Cost of a whole full-resolution sample (averaged from band frames).
    pub sample_ms: Option<f64>,
    /// Why a still image does not refine (time plays and the program reads it).
    pub blocked: Option<&'static str>,
    /// A `wait-converged` deadline.
    pub wait_converged: Option<Instant>,
    /// Temporal reprojection while the image changes (on by default; `taa off`).
    pub taa: bool,
    /// Show the history's weight instead of the image (`taa weight`).
    pub taa_weight: bool,
    /// Draw the scene for pixels new to the history (on; `taa nofill` turns it off).
    pub taa_fill: bool,
    /// How much the fill may top up the next moving frame (from the budget's spare time).
    pub top_up: crate::temporal::TopUpBudget,
    /// The last moving frame's top-ups: ms (a share of the fill's time) and units drawn.
    pub top_up_spent: Option<(f64, f64)>,
    /// Its resolve program and history, made at the first moving frame.
    pub temporal: Option<crate::temporal::Temporal>,
    /// What the history was built for (program, output size): another restarts it.
    pub temporal_key: Option<(u64, [u32; 2])>,
    /// The last frame's [`frame_key`] without time: equal again, only time moved on.
    pub still_key: Option<u64>,
}

impl Progressive {
    /// Band scheduling before a frame drawn with `plan` at output height `h`: a
    /// full-resolution sample that would not fit the budget is drawn in bands over several
    /// frames (the same pixels, weights and jitter: the converged image is the same), so no
    /// frame in flight blocks a reload or the overlay for long. Returns this frame's rows.
    pub fn begin_bands(&mut self, gl: &glow::Context, plan: FramePlan, h: u32) -> Option<[u32; 2]> {
        let mut band = None;
        if let FramePlan::Refine { .. } = plan {
            if self.band == 0 {
                let estimate = self.sample_ms.or(self.scaler.full_ms()).unwrap_or(0.0);
                self.bands = self.scaler.bands(estimate);
            }
            if self.bands > 1 {
                band = Some(crate::engine::passes::band_rows(self.band, self.bands, h));
            }
        }
        if plan == (FramePlan::Refine { index: 0 }) && self.band == 0 && self.bands > 1 {
            // Rows of the first sample not drawn yet show the image on screen, not an old
            // mean.
            if let (Some(out), Some(acc)) = (self.targets.get("output"), self.targets.get("accum"))
            {
                out.blit_to(gl, acc, false);
            }
        }
        band
    }

    /// After a frame drawn (or not) with `plan`: the next band, or the next sample once all
    /// bands of this one are drawn.
    pub fn end_bands(&mut self, plan: FramePlan, drew: bool, now: Instant) {
        if let FramePlan::Refine { .. } = plan {
            if drew {
                let whole = self.scene_ms * f64::from(self.bands);
                let avg = self.sample_ms.map_or(whole, |a| a + 0.3 * (whole - a));
                self.sample_ms = Some(avg);
                self.band += 1;
                if self.band >= self.bands {
                    self.band = 0;
                    self.refinement.drew_sample(now);
                }
            }
        } else {
            self.band = 0;
        }
    }

    /// With a frame budget (0: always full resolution) and samples to refine to.
    pub fn new(budget_ms: f64, samples: u32) -> Self {
        Self {
            targets: Targets::default(),
            refinement: Refinement::new(samples),
            scaler: ScaleController::new(budget_ms),
            plan: FramePlan::Changing,
            scale: 1.0,
            scene_ms: 0.0,
            band: 0,
            bands: 1,
            sample_ms: None,
            blocked: None,
            wait_converged: None,
            taa: true,
            taa_weight: false,
            taa_fill: true,
            top_up: Default::default(),
            top_up_spent: None,
            temporal: None,
            temporal_key: None,
            still_key: None,
        }
    }

    /// Nothing left to draw: the window may stop requesting frames.
    pub fn idle(&self) -> bool {
        self.plan == FramePlan::Done
    }

    /// Samples in the image on screen.
    pub fn samples(&self) -> u32 {
        match self.plan {
            FramePlan::Changing => 1,
            _ => self.refinement.samples().max(1),
        }
    }
}

/// The targets the window's passes use at `scale`.
pub fn specs(scale: f64) -> [TargetSpec; 3] {
    [
        TargetSpec {
            name: "scene",
            scale,
            format: ColorFormat::Rgba8,
            stats: true,
            history: false,
        },
        TargetSpec {
            name: "accum",
            scale: 1.0,
            format: ColorFormat::Rgba32F,
            stats: true,
            history: false,
        },
        TargetSpec {
            name: "output",
            scale: 1.0,
            format: ColorFormat::Rgba8,
            stats: false,
            history: false,
        },
    ]
}

/// The pass list of a plan: what ends up in `output` and which target holds the stats.
/// `band`: the rows of the refinement sample this frame draws (None: all of it).
pub fn pass_list(
    plan: FramePlan,
    scale: f64,
    band: Option<[u32; 2]>,
) -> (Vec<Pass>, Option<&'static str>) {
    match plan {
        FramePlan::Changing => (
            vec![
                Pass {
                    target: "scene",
                    kind: PassKind::Scene {
                        jitter: [0.0, 0.0],
                        accumulate: None,
                        band: None,
                    },
                },
                Pass {
                    target: "output",
                    kind: PassKind::Copy {
                        from: "scene",
                        linear: scale < 1.0,
                    },
                },
            ],
            Some("scene"),
        ),
        FramePlan::Refine { index } => (
            vec![
                {
                    let mut p = sample_pass("accum", index);
                    if let PassKind::Scene { band: b, .. } = &mut p.kind {
                        *b = band;
                    }
                    p
                },
                Pass {
                    target: "output",
                    kind: PassKind::Copy {
                        from: "accum",
                        linear: false,
                    },
                },
            ],
            Some("accum"),
        ),
        FramePlan::Done => (Vec::new(), None),
    }
}

/// What a frame planned as `plan` does while a build compiles: it gets the CPU, so no
/// refinement samples are drawn (the new program's first frame would wait behind a slow
/// one, and it restarts refinement anyway) and a frame whose only change is time
/// (`only_time`: the scene reads iTime, nothing else moved) is held; a camera that moves is
/// still drawn. The image on screen stays as it is.
pub fn while_building(plan: FramePlan, only_time: bool) -> FramePlan {
    match plan {
        FramePlan::Refine { index } if index > 0 => FramePlan::Done,
        FramePlan::Changing if only_time => FramePlan::Done,
        other => other,
    }
}

/// The part of the clock that enters [`frame_key`]: nothing when the program reads no time;
/// the time alone while paused (a `time` command then restarts refinement; the frame
/// counter that runs on does not); time and frame while playing.
pub fn time_key(reads_time: bool, paused: bool, time: f64, frame: i32) -> Option<(f64, i32)> {
    reads_time.then_some((time, if paused { 0 } else { frame }))
}

/// Everything that changes the image: when it changes, refinement restarts. `time` counts
/// only when the program reads iTime (or iTimeDelta / iFrame).
pub fn frame_key(
    config: &SceneConfig,
    program_key: Option<u64>,
    size: [u32; 2],
    time: Option<(f64, i32)>,
) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    let cam = config.camera_now();
    for v in [
        cam.position.x,
        cam.position.y,
        cam.position.z,
        cam.yaw,
        cam.pitch,
        cam.fov,
    ] {
        v.to_bits().hash(&mut h);
    }
    for (name, value) in &config.values {
        name.hash(&mut h);
        value.to_string().hash(&mut h);
    }
    config.effects.hash(&mut h);
    config.marcher.hash(&mut h);
    config.defines.hash(&mut h);
    config.view.hash(&mut h);
    program_key.hash(&mut h);
    size.hash(&mut h);
    if let Some((t, frame)) = time {
        t.to_bits().hash(&mut h);
        frame.hash(&mut h);
    }
    h.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_build_holds_refinement_and_time_only_frames_but_not_a_moving_camera() {
        use FramePlan::{Changing, Done, Refine};
        let cases = [
            (Changing, true, Done),
            (Changing, false, Changing),
            (Refine { index: 0 }, true, Refine { index: 0 }),
            (Refine { index: 3 }, false, Done),
            (Done, true, Done),
        ];
        for (plan, only_time, want) in cases {
            assert_eq!(
                while_building(plan, only_time),
                want,
                "{plan:?}, only time {only_time}"
            );
        }
    }

    #[test]
    fn a_new_time_restarts_refinement_paused_or_not() {
        let c = SceneConfig::from_shader(std::path::Path::new("x.glsl"));
        let key = |reads, paused, t, frame| {
            frame_key(&c, Some(1), [8, 8], time_key(reads, paused, t, frame))
        };
        assert_ne!(
            key(true, true, 1.0, 5),
            key(true, true, 7.0, 5),
            "paused, time 7"
        );
        assert_eq!(
            key(true, true, 1.0, 5),
            key(true, true, 1.0, 6),
            "paused, frames run on"
        );
        assert_ne!(
            key(true, false, 1.0, 5),
            key(true, false, 1.0, 6),
            "playing"
        );
        assert_eq!(
            key(false, true, 1.0, 5),
            key(false, false, 7.0, 9),
            "reads no time"
        );
    }

    #[test]
    fn the_key_changes_with_what_changes_the_image_only() {
        let c = SceneConfig::from_shader(std::path::Path::new("x.glsl"));
        let base = frame_key(&c, Some(1), [64, 48], None);
        assert_eq!(base, frame_key(&c, Some(1), [64, 48], None));
        let mut moved = c.clone();
        moved.camera.yaw += 1.0;
        for other in [
            frame_key(&moved, Some(1), [64, 48], None),
            frame_key(&c, Some(2), [64, 48], None),
            frame_key(&c, Some(1), [65, 48], None),
            frame_key(&c, Some(1), [64, 48], Some((0.5, 3))),
        ] {
            assert_ne!(base, other);
        }
        let (changing, stats) = pass_list(FramePlan::Changing, 0.5, None);
        assert_eq!(stats, Some("scene"));
        assert!(matches!(
            changing[1].kind,
            PassKind::Copy { linear: true, .. }
        ));
        assert!(pass_list(FramePlan::Done, 1.0, None).0.is_empty());
        let (refine, _) = pass_list(FramePlan::Refine { index: 2 }, 1.0, Some([0, 10]));
        assert!(matches!(
            refine[0].kind,
            PassKind::Scene {
                band: Some([0, 10]),
                ..
            }
        ));
    }
}
