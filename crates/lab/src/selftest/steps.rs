//! Step traces: a ray's sphere-tracing steps as the driver ran them (the `steps.glsl` and
//! `shadow_steps.glsl` probes replay the library's own marchers, one pixel per step), and
//! the host's f64 checks on them: which stretch of the ray no evaluated sphere vouched for.

use glam::DVec3;

use super::probe::ProbeSpec;
use super::{CaseError, Ctx};
use marchlab_scene::scene::{Effect, Marcher};

/// One evaluation of the field along a ray.
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// Where along the ray.
    pub t: f64,
    /// The field there (primary: the marched field; shadow: the shadow field).
    pub d: f64,
    /// Primary: ω after the step; shadow: the penumbra so far (before smoothing).
    pub omega_or_res: f64,
    /// Primary: the step length chosen; shadow: t after the step.
    pub next: f64,
}

/// A ray's steps and how it ended.
#[derive(Clone, Debug, Default)]
pub struct Trace {
    /// Every evaluation, in order.
    pub steps: Vec<Step>,
    /// Primary: a hit; shadow: the light reached (`lit`, 0..1).
    pub result: f64,
    /// Primary: the hit (or end) distance; shadow: the ray's (possibly clipped) maxt.
    pub end: f64,
    /// Shadow rays: the origin after the renderer's offset.
    pub origin: DVec3,
}

/// What to trace with: the probe's scene values, defines and features.
pub struct TraceSpec<'a> {
    /// Effects compiled in.
    pub effects: &'a [Effect],
    /// Marcher features compiled in.
    pub marcher: &'a [Marcher],
    /// Extra defines.
    pub defines: &'a [&'a str],
    /// Uniform values.
    pub values: &'a [(&'a str, &'a str)],
    /// The most steps recorded per ray.
    pub max_steps: usize,
}

/// Trace primary rays `(origin, direction, tmax)` (steps.glsl).
pub fn primary(
    ctx: &mut Ctx,
    spec: &TraceSpec,
    rays: &[(DVec3, DVec3, f64)],
) -> Result<Vec<Trace>, CaseError> {
    let inputs: Vec<[[f64; 4]; 2]> = rays
        .iter()
        .flat_map(|(o, d, tmax)| {
            (0..spec.max_steps).map(move |k| [[o.x, o.y, o.z, *tmax], [d.x, d.y, d.z, k as f64]])
        })
        .collect();
    let out = run(ctx, "steps.glsl", spec, &inputs, 3)?;
    Ok(out
        .chunks(spec.max_steps)
        .map(|ray| {
            let mut trace = Trace::default();
            for o in ray.iter().take_while(|o| o[1][0] > 0.5) {
                trace.steps.push(step(o[0]));
                trace.result = f64::from(o[1][2]);
                trace.end = f64::from(o[1][3]);
            }
            trace
        })
        .collect())
}

/// Trace shadow rays `(origin, direction, maxt)` (shadow_steps.glsl); `soft`: penumbrae.
pub fn shadow(
    ctx: &mut Ctx,
    spec: &TraceSpec,
    rays: &[(DVec3, DVec3, f64)],
    soft: bool,
) -> Result<Vec<Trace>, CaseError> {
    let inputs: Vec<[[f64; 4]; 2]> = rays
        .iter()
        .flat_map(|(o, d, maxt)| {
            (0..=spec.max_steps).map(move |k| {
                let packed = (k * 2 + usize::from(soft)) as f64;
                [[o.x, o.y, o.z, *maxt], [d.x, d.y, d.z, packed]]
            })
        })
        .collect();
    let out = run(ctx, "shadow_steps.glsl", spec, &inputs, 3)?;
    Ok(out
        .chunks(spec.max_steps + 1)
        .map(|ray| {
            let mut trace = Trace {
                origin: DVec3::new(
                    f64::from(ray[0][2][0]),
                    f64::from(ray[0][2][1]),
                    f64::from(ray[0][2][2]),
                ),
                ..Trace::default()
            };
            for o in ray {
                if o[1][0] > 0.5 {
                    trace.steps.push(step(o[0]));
                }
                trace.result = f64::from(o[1][2]);
                trace.end = f64::from(o[1][3]);
                if o[1][1] > 0.5 {
                    break;
                }
            }
            trace
        })
        .collect())
}

fn step(o: [f32; 4]) -> Step {
    Step {
        t: f64::from(o[0]),
        d: f64::from(o[1]),
        omega_or_res: f64::from(o[2]),
        next: f64::from(o[3]),
    }
}

fn run(
    ctx: &mut Ctx,
    file: &'static str,
    spec: &TraceSpec,
    inputs: &[[[f64; 4]; 2]],
    outputs: usize,
) -> Result<super::probe::Outputs, CaseError> {
    let probe = ProbeSpec {
        file,
        effects: spec.effects,
        marcher: spec.marcher,
        defines: spec.defines,
        values: spec.values,
    };
    ctx.probe(&probe, inputs, outputs)
}

/// The first point of `[from, to]` that none of the spheres (centre t, radius |d|) covers,
/// allowing `slack` for float rounding; `None`: every point was vouched for.
pub fn uncovered(steps: &[Step], from: f64, to: f64, slack: f64) -> Option<f64> {
    let mut spans: Vec<(f64, f64)> = steps
        .iter()
        .map(|s| (s.t - s.d.abs(), s.t + s.d.abs()))
        .collect();
    spans.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut reach = from;
    for (lo, hi) in spans {
        if reach >= to {
            break;
        }
        if lo > reach + slack {
            return Some(reach);
        }
        reach = reach.max(hi);
    }
    (reach + slack < to).then_some(reach)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(t: f64, d: f64) -> Step {
        Step {
            t,
            d,
            omega_or_res: 1.0,
            next: 0.0,
        }
    }

    #[test]
    fn coverage_finds_the_first_gap() {
        // Plain steps cover the ray; a relaxed jump past its sphere leaves a gap.
        let plain = [at(0.0, 1.0), at(1.0, 0.5), at(1.5, 0.25), at(1.75, 0.0)];
        assert_eq!(uncovered(&plain, 0.0, 1.75, 1e-9), None);
        let jump = [at(0.0, 1.0), at(1.6, 0.5), at(2.1, 0.1)];
        assert_eq!(uncovered(&jump, 0.0, 2.1, 1e-9), Some(1.0));
        // A back-step fills it, in any order.
        let back = [at(0.0, 1.0), at(1.9, 0.1), at(1.0, 0.95)];
        assert_eq!(uncovered(&back, 0.0, 1.9, 1e-9), None);
        // Not reaching the end is a gap too.
        assert_eq!(uncovered(&[at(0.0, 1.0)], 0.0, 3.0, 1e-9), Some(1.0));
    }
}
