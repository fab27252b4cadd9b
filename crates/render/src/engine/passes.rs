//! Render passes: named offscreen targets (a size relative to the output, a colour format,
//! stats or not, and a previous-frame copy when a pass reads its own history) and the
//! passes that draw into them — one sample of the scene (at pixel centres or jittered,
//! overwriting or blended into a running mean), or a copy of another target (bilinear
//! when it scales). The window and the headless commands run their frames through these
//! lists; a headless render at one sample is the one-pass case.

use crate::engine::{Engine, FrameClock};
use crate::refine::jitter;
use marchlab_gpu::{ColorFormat, Target, TargetError};
use marchlab_scene::scene::SceneConfig;

/// A target a pass draws into.
#[derive(Clone, Debug, PartialEq)]
pub struct TargetSpec {
    /// Name passes refer to.
    pub name: &'static str,
    /// Size per axis relative to the output (at least one pixel).
    pub scale: f64,
    /// Colour storage.
    pub format: ColorFormat,
    /// With the per-pixel stats attachment.
    pub stats: bool,
    /// Keep the previous frame's content as a second target ([`Targets::previous`]).
    pub history: bool,
}

impl TargetSpec {
    /// Pixel size for an output of `out`.
    pub fn size(&self, out: [u32; 2]) -> [u32; 2] {
        out.map(|v| ((f64::from(v) * self.scale).ceil() as u32).clamp(1, v.max(1)))
    }
}

/// What a pass does.
#[derive(Clone, Debug, PartialEq)]
pub enum PassKind {
    /// One sample of the scene program.
    Scene {
        /// Subpixel offset.
        jitter: [f32; 2],
        /// Blend into the running mean with this weight (None: overwrite).
        accumulate: Option<f32>,
        /// Only rows `[y0, y1)` of the target (None: all).
        band: Option<[u32; 2]>,
    },
    /// Copy another target's colour, scaled to fit.
    Copy {
        /// Source target.
        from: &'static str,
        /// Bilinear (else nearest).
        linear: bool,
    },
}

/// One pass: what it draws, into which target.
#[derive(Clone, Debug, PartialEq)]
pub struct Pass {
    /// Target name.
    pub target: &'static str,
    /// The work.
    pub kind: PassKind,
}

/// Sample `index` of a progressive image, accumulated into `target` (sample 0 overwrites).
pub fn sample_pass(target: &'static str, index: u32) -> Pass {
    Pass {
        target,
        kind: PassKind::Scene {
            jitter: jitter(index),
            accumulate: Some(1.0 / (index as f32 + 1.0)),
            band: None,
        },
    }
}

/// `clock` for sample `index` of `samples` accumulated into one target: the jitter and
/// weight of [`sample_pass`]; with one sample, the plain clock (pixel centres, overwrite).
pub fn sample_clock(clock: FrameClock, index: u32, samples: u32) -> FrameClock {
    if samples <= 1 {
        return clock;
    }
    match sample_pass("", index).kind {
        PassKind::Scene {
            jitter, accumulate, ..
        } => FrameClock {
            // Another sequence: the same R2 points shifted far along it.
            jitter: if clock.sequence == 0 {
                jitter
            } else {
                crate::refine::jitter(index + clock.sequence.wrapping_mul(1_000_003))
            },
            accumulate,
            ..clock
        },
        PassKind::Copy { .. } => clock,
    }
}

/// Rows `[y0, y1)` of band `band` of `bands` over a target `height` rows high.
pub fn band_rows(band: u32, bands: u32, height: u32) -> [u32; 2] {
    let bands = bands.max(1);
    let row = |b: u32| (u64::from(height) * u64::from(b) / u64::from(bands)) as u32;
    [row(band.min(bands)), row((band + 1).min(bands))]
}

struct Entry {
    spec: TargetSpec,
    current: Target,
    previous: Option<Target>,
}

/// The targets of a pass list, sized for one output size.
#[derive(Default)]
pub struct Targets {
    entries: Vec<Entry>,
}

impl Targets {
    /// Make sure every spec has a target of the right size and format for `out`
    /// (re-created when either changed; history restarts then).
    pub fn ensure(
        &mut self,
        gl: &glow::Context,
        specs: &[TargetSpec],
        out: [u32; 2],
    ) -> Result<(), TargetError> {
        for spec in specs {
            let [w, h] = spec.size(out);
            let fits = self.entries.iter().any(|e| {
                e.spec.name == spec.name
                    && e.spec.format == spec.format
                    && e.spec.stats == spec.stats
                    && e.spec.history == spec.history
                    && e.current.width == w
                    && e.current.height == h
            });
            if fits {
                continue;
            }
            if let Some(i) = self.entries.iter().position(|e| e.spec.name == spec.name) {
                let old = self.entries.remove(i);
                old.current.delete(gl);
                if let Some(p) = old.previous {
                    p.delete(gl);
                }
            }
            let current = Target::with(gl, w, h, spec.format, spec.stats)?;
            let previous = if spec.history {
                Some(Target::with(gl, w, h, spec.format, spec.stats)?)
            } else {
                None
            };
            self.entries.push(Entry {
                spec: spec.clone(),
                current,
                previous,
            });
        }
        Ok(())
    }

    /// The target named `name`.
    pub fn get(&self, name: &str) -> Option<&Target> {
        self.entries
            .iter()
            .find(|e| e.spec.name == name)
            .map(|e| &e.current)
    }

    /// The previous frame of a history target.
    pub fn previous(&self, name: &str) -> Option<&Target> {
        self.entries
            .iter()
            .find(|e| e.spec.name == name)
            .and_then(|e| e.previous.as_ref())
    }

    /// End of a frame: history targets keep this frame as the previous one.
    pub fn swap_history(&mut self) {
        for e in &mut self.entries {
            if let Some(p) = e.previous.as_mut() {
                std::mem::swap(p, &mut e.current);
            }
        }
    }

    /// Free every target.
    pub fn delete(self, gl: &glow::Context) {
        for e in self.entries {
            e.current.delete(gl);
            if let Some(p) = e.previous {
                p.delete(gl);
            }
        }
    }
}

/// Run `passes` over `targets`; a scene pass renders the whole of its target (its size is
/// the scene's resolution). Returns false when a pass names a missing target or no
/// program is loaded.
pub fn run(
    engine: &mut Engine,
    targets: &Targets,
    passes: &[Pass],
    config: &SceneConfig,
    clock: FrameClock,
) -> bool {
    for pass in passes {
        let Some(target) = targets.get(pass.target) else {
            return false;
        };
        match &pass.kind {
            PassKind::Scene {
                jitter,
                accumulate,
                band,
            } => {
                let clock = FrameClock {
                    jitter: *jitter,
                    accumulate: *accumulate,
                    band: *band,
                    ..clock
                };
                let size = [target.width, target.height];
                if !engine.draw(target, config, clock, size, [0, 0]) {
                    return false;
                }
            }
            PassKind::Copy { from, linear } => {
                let Some(src) = targets.get(from) else {
                    return false;
                };
                src.blit_to(&engine.gl, target, *linear);
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn target_sizes_follow_the_output() {
        let spec = |scale| TargetSpec {
            name: "t",
            scale,
            format: ColorFormat::Rgba8,
            stats: false,
            history: false,
        };
        assert_eq!(spec(1.0).size([1024, 700]), [1024, 700]);
        assert_eq!(spec(0.25).size([1024, 700]), [256, 175]);
        assert_eq!(spec(0.125).size([3, 1]), [1, 1], "never below a pixel");
        assert_eq!(spec(0.5).size([0, 0]), [1, 1]);
    }

    #[test]
    fn bands_cover_every_row_once() {
        for (bands, height) in [(1, 7), (3, 10), (16, 700), (5, 3)] {
            let rows: Vec<[u32; 2]> = (0..bands).map(|b| band_rows(b, bands, height)).collect();
            assert_eq!(rows[0][0], 0);
            assert_eq!(rows[bands as usize - 1][1], height);
            assert!(rows.windows(2).all(|w| w[0][1] == w[1][0]), "{rows:?}");
        }
    }

    #[test]
    fn samples_weigh_into_a_running_mean() {
        let weights: Vec<f32> = (0..4)
            .map(|i| match sample_pass("a", i).kind {
                PassKind::Scene { accumulate, .. } => accumulate.unwrap_or(0.0),
                PassKind::Copy { .. } => 0.0,
            })
            .collect();
        assert_eq!(weights, vec![1.0, 0.5, 1.0 / 3.0, 0.25]);
    }
}
