//! Relaxed marching (`overrelax`, `auto_relax`): on features thinner than a pixel and on
//! grazing rays no relaxed hit lies farther than the plain marcher's on the same ray, and
//! each ray's recorded steps keep the promises the code states: ω in its range, every
//! stretch of the ray vouched for by an evaluated sphere (the back-step keeps the overlap),
//! an origin inside an object a hit at tmin.

use glam::DVec3;

use super::steps::{self, TraceSpec};
use super::{Case, CaseError, Ctx, Outcome};
use marchlab_scene::scene::Marcher;

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "relax_thin_features", description: "overrelax (omega 1.9) and auto_relax, each with and without relative_eps, on poles, beads and a slab thinner than a pixel and on rays grazing a plane at 0.3..1e-3 rad: vs the plain marcher on the same rays; error = rays whose relaxed hit is farther than the plain hit (by over 3 hit thresholds) or missing", guards: &["overrelax", "auto_relax"], run: thin_features },
        Case { name: "relax_steps_safe", description: "the same rays' steps replayed on the driver (steps.glsl), checked in f64: every stretch from tmin to the hit lies in an evaluated sphere (no gap the back-step left), omega in [1, 2] for auto_relax and in {1, uOmega} for overrelax, an origin inside a box a hit at t = 0; error = rays breaking one", guards: &["overrelax", "auto_relax"], run: steps_safe },
    ]
}

/// Rays at the thin features of probe scene 11 (poles x = -1..1 step 0.2 at z = -3, a bead
/// on each at y = -0.5, z = -2.7, a slab at y = 1.3) and grazing the plane y = 0.
pub(super) fn rays() -> Vec<(DVec3, DVec3, f64)> {
    let o = DVec3::new(0.05, 0.2, 1.0);
    let mut rays = Vec::new();
    for i in 0..11 {
        let x = -1.0 + 0.2 * f64::from(i);
        // Straight at the pole, and just beside it (the pole's radius is 0.003).
        for dx in [0.0, 0.0025, -0.0028] {
            rays.push((o, (DVec3::new(x + dx, 0.4, -3.0) - o).normalize(), 20.0));
        }
        rays.push((o, (DVec3::new(x, -0.5, -2.7) - o).normalize(), 20.0));
        rays.push((o, (DVec3::new(x * 1.4, 1.3, -4.0) - o).normalize(), 20.0));
    }
    for a in [0.3, 0.1, 0.03, 0.01, 3e-3, 1e-3] {
        rays.push((o, DVec3::new(0.2, -f64::sin(a), -1.0).normalize(), 50.0));
    }
    rays
}

const SCENE: &[(&str, &str)] = &[("uScene", "11"), ("uOmega", "1.9"), ("uMaxSteps", "1024")];

/// The relaxed configurations checked, under the same defines as presets use them.
pub(super) const RELAXED: &[&[Marcher]] = &[
    &[Marcher::Overrelax],
    &[Marcher::RelativeEps, Marcher::Overrelax],
    &[Marcher::AutoRelax],
    &[Marcher::RelativeEps, Marcher::AutoRelax],
];

/// The hit threshold of `marcher` at t (marcher.glsl hitThreshold with the defaults).
pub(super) fn threshold(marcher: &[Marcher], t: f64) -> f64 {
    if marcher.contains(&Marcher::RelativeEps) {
        1e-4 * t.max(1e-3)
    } else {
        1e-3
    }
}

fn thin_features(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let rays = rays();
    let mut bad = Vec::new();
    let mut compared = 0;
    for relaxed in RELAXED {
        let plain: Vec<Marcher> = relaxed
            .iter()
            .copied()
            .filter(|m| *m == Marcher::RelativeEps)
            .collect();
        let base = super::cases_march::march(ctx, &plain, &["PROBE_PLANE"], SCENE, &rays)?;
        let with = super::cases_march::march(ctx, relaxed, &["PROBE_PLANE"], SCENE, &rays)?;
        for (i, (p, r)) in base.iter().zip(&with).enumerate() {
            if p[0][1] < 0.5 || p[0][2] > 0.5 {
                continue; // the plain marcher found nothing (or ran out of steps)
            }
            compared += 1;
            let (tp, tr) = (f64::from(p[0][0]), f64::from(r[0][0]));
            if r[0][1] < 0.5 || tr > tp + 3.0 * threshold(relaxed, tp) + 1e-5 * tp {
                bad.push(format!(
                    "{} ray {i}: plain {tp:.5}, relaxed {tr:.5}",
                    marchlab_scene::scene::join(relaxed, "+")
                ));
            }
        }
    }
    let detail = format!(
        "{compared} plain hits compared over {} configurations; {}",
        RELAXED.len(),
        if bad.is_empty() {
            "none farther".to_string()
        } else {
            bad.join("; ")
        }
    );
    Ok(Outcome::new(bad.len() as f64, 0.0, detail))
}

fn steps_safe(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rays = rays();
    // Origins inside the unit box of scene 4 come after the scene-11 rays.
    let inside: Vec<(DVec3, DVec3, f64)> = [
        DVec3::X,
        DVec3::new(0.3, -1.0, 0.2),
        DVec3::new(-0.5, 0.5, -1.0),
    ]
    .iter()
    .map(|d| (DVec3::new(0.2, -0.1, 0.3), d.normalize(), 20.0))
    .collect();
    let mut problems = Vec::new();
    for relaxed in RELAXED {
        let spec = TraceSpec {
            effects: &[],
            marcher: relaxed,
            defines: &["PROBE_PLANE"],
            values: &[("uScene", "11"), ("uOmega", "1.9"), ("uMaxSteps", "512")],
            max_steps: 512,
        };
        let name = marchlab_scene::scene::join(relaxed, "+");
        let traces = steps::primary(ctx, &spec, &rays)?;
        for (i, tr) in traces.iter().enumerate() {
            if let Some(why) = check_trace(relaxed, tr) {
                problems.push(format!("{name} ray {i}: {why}"));
            }
        }
        let spec = TraceSpec {
            values: &[("uScene", "4"), ("uOmega", "1.9")],
            max_steps: 8,
            ..spec
        };
        for (i, tr) in steps::primary(ctx, &spec, &inside)?.iter().enumerate() {
            if tr.result < 0.5 || tr.end != 0.0 {
                problems.push(format!(
                    "{name} inside ray {i}: hit {} at t = {}",
                    tr.result, tr.end
                ));
            }
        }
    }
    rays.extend(inside);
    let detail = format!(
        "{} rays x {} configurations; {}",
        rays.len(),
        RELAXED.len(),
        if problems.is_empty() {
            "every step safe".to_string()
        } else {
            problems.join("; ")
        }
    );
    Ok(Outcome::new(problems.len() as f64, 0.0, detail))
}

/// What is wrong with one relaxed ray's steps, if anything.
fn check_trace(marcher: &[Marcher], tr: &steps::Trace) -> Option<String> {
    let Some(last) = tr.steps.last() else {
        return Some("no steps recorded".into());
    };
    let auto = marcher.contains(&Marcher::AutoRelax);
    for (k, s) in tr.steps.iter().enumerate() {
        let omega = s.omega_or_res;
        let ok = if auto {
            (1.0 - 1e-6..=2.0 + 1e-6).contains(&omega)
        } else {
            (omega - 1.0).abs() < 1e-6 || (omega - 1.9).abs() < 1e-6
        };
        if !ok {
            return Some(format!("step {k}: omega {omega}"));
        }
    }
    let end = if tr.result > 0.5 {
        last.t
    } else {
        last.t.min(tr.end)
    };
    let slack = 2e-6 * end.max(1.0);
    steps::uncovered(&tr.steps, 0.0, end, slack).map(|gap| {
        format!(
            "no sphere covers t = {gap:.6} (ray ends at {end:.6}, {} steps)",
            tr.steps.len()
        )
    })
}
