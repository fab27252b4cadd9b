//! Shadow-ray features: relaxed shadow rays (`auto_relax`), `shadow_exit` (dark exit, step
//! floor, bound clip) and the closest-approach penumbra estimate, each against a reference
//! the case computes itself: f64 ray-object intersection and closest approach, or the same
//! ray without the feature.

use glam::DVec3;

use super::steps::{self, TraceSpec};
use super::{Case, CaseError, Ctx, Outcome};
use crate::exact;
use marchlab_scene::scene::{Effect, Marcher};

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "shadow_occluders_f64", description: "hard shadow rays past, into, beside and tangent to a sphere and down into the ground plane, and past poles thinner than the step floor, plain, auto_relax, shadow_exit and both: occluded exactly when the f64 segment meets an object (rays within 0.01 of grazing skipped there; past the poles auto_relax as the plain ray says), and without the step floor every lit ray's stretch to the end lies in an evaluated sphere; error = rays wrong", guards: &["shadows", "auto_relax", "shadow_exit"], run: occluders },
        Case { name: "shadow_step_floor", description: "hard shadow rays through a plate 1.25x as thick as the shadow_exit step floor at its distance (and thicker nearer), with and without auto_relax: the floor skips no occluder thicker than it; error = rays that pass", guards: &["shadow_exit", "shadows"], run: step_floor },
        Case { name: "shadow_dark_exit_8bit", description: "soft shadows (k 8, 32) on the ground around a sphere's umbra and penumbra: shadow_exit's dark exit (step floor 0) vs the full march; error = factors whose 8-bit value differs (float noise under 1e-5 aside)", guards: &["shadow_exit", "soft_shadows"], run: dark_exit },
        Case { name: "shadow_bound_clip", description: "the renderer's soft shadow rays (shadowSetup, k 4) from 3..16 away passing a sphere at 0.05..6: bounding + shadow_exit (clip at the penumbra-inflated bound) vs no bound at all; error = factors whose 8-bit value differs", guards: &["shadow_exit", "bounding", "soft_shadows"], run: bound_clip },
        Case { name: "shadow_closest_approach", description: "soft shadow rays passing a sphere at 0.02..1 (k 8): the penumbra before smoothing vs the f64 minimum of k*d/t along the ray, plain (iq's estimate), auto_relax, shadow_exit and both (the general two-sphere estimate), the factor its smoothstep and (without the floor) every stretch in an evaluated sphere: never lighter by over 0.02 (a leak), never darker by over 0.1 (0.2 with relaxed steps, whose longer gaps make the estimate less tight); error = rays outside", guards: &["soft_shadows", "auto_relax", "shadow_exit"], run: closest_approach },
    ]
}

const CONFIGS: &[&[Marcher]] = &[
    &[],
    &[Marcher::AutoRelax],
    &[Marcher::ShadowExit],
    &[Marcher::AutoRelax, Marcher::ShadowExit],
];

fn name(marcher: &[Marcher]) -> String {
    if marcher.is_empty() {
        "plain".into()
    } else {
        marchlab_scene::scene::join(marcher, "+")
    }
}

fn eight_bit(v: f64) -> i64 {
    (v.clamp(0.0, 1.0) * 255.0).round() as i64
}

/// Rays from above the ground (y = 0) around the sphere at (0, 1, 0), radius 1.
fn occluder_rays() -> Vec<(DVec3, DVec3, f64)> {
    let mut rng = exact::Lcg(2024);
    let mut rays = Vec::new();
    // Tangent to the sphere (1.002..1.3 from its centre) from 2..8 away: relaxed steps
    // overshoot here and must step back.
    for i in 0..48 {
        let pass = 1.002 + 0.3 * (f64::from(i) / 47.0).powi(2);
        let (o, d, maxt) = passing(&mut rng, pass, 2.0 + 6.0 * f64::from(i % 4) / 3.0, 20.0);
        rays.push((o + DVec3::Y, d, maxt));
    }
    for _ in 0..96 {
        let mut o = rng.point(4.0);
        o.y = 0.05 + o.y.abs() * 0.5;
        if (o - DVec3::Y).length() < 1.1 {
            o.x += 2.5;
        }
        // Half aimed near the sphere, half anywhere (some down into the ground).
        let aim = DVec3::Y + rng.point(1.3);
        let d = if rays.len() % 2 == 0 {
            (aim - o).normalize()
        } else {
            rng.point(1.0).normalize()
        };
        rays.push((o, d, 20.0));
    }
    rays
}

/// Whether the f64 segment from `o` along `d` over [0.01, maxt] meets the sphere or the
/// ground, and whether it passes within `margin` of either without meeting it.
fn truth(o: DVec3, d: DVec3, maxt: f64, margin: f64) -> (bool, bool) {
    let c = DVec3::Y;
    let hits_sphere = exact::ray_sphere(o, d, c, 1.0).is_some_and(|t| (0.01..=maxt).contains(&t))
        || (o - c).length() < 1.0;
    let hits_ground = d.y < 0.0 && -o.y / d.y <= maxt;
    let tc = (c - o).dot(d).clamp(0.01, maxt);
    let closest = (o + d * tc - c).length() - 1.0;
    let near = (closest.abs() < margin) || (d.y < 0.0 && (-o.y / d.y - maxt).abs() < margin);
    (hits_sphere || hits_ground, near)
}

fn occluders(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let rays = occluder_rays();
    let mut wrong = Vec::new();
    let mut checked = 0;
    for marcher in CONFIGS {
        let spec = TraceSpec {
            effects: &[Effect::Shadows],
            marcher,
            defines: &["PROBE_PLANE"],
            values: &[
                ("uScene", "0"),
                ("uSphere", "0,1,0,1"),
                ("uShadowSteps", "256"),
            ],
            max_steps: 256,
        };
        let traces = steps::shadow(ctx, &spec, &rays, false)?;
        for (i, ((o, d, maxt), tr)) in rays.iter().zip(&traces).enumerate() {
            if tr.steps.len() >= 256 {
                continue;
            }
            let lit = tr.result > 0.5;
            if lit && !marcher.contains(&Marcher::ShadowExit) {
                let end = tr.steps.last().map_or(0.0, |s| s.next).min(*maxt);
                if let Some(gap) = steps::uncovered(&tr.steps, 0.01, end, 2e-6 * end.max(1.0)) {
                    wrong.push(format!(
                        "{} ray {i}: no sphere covers t = {gap:.5}",
                        name(marcher)
                    ));
                }
            }
            let (blocked, near) = truth(*o, *d, *maxt, 0.01);
            if near {
                continue;
            }
            checked += 1;
            if lit == blocked {
                wrong.push(format!(
                    "{} ray {i}: lit {lit}, f64 blocked {blocked}",
                    name(marcher)
                ));
            }
        }
    }
    let (thin_checked, thin_wrong) = thin_occluders(ctx)?;
    checked += thin_checked;
    wrong.extend(thin_wrong);
    let detail = format!(
        "{checked} ray checks over {} configurations; {}",
        CONFIGS.len(),
        summary(&wrong)
    );
    Ok(Outcome::new(wrong.len() as f64, 0.0, detail))
}

/// Shadow rays past the poles, beads and slab of probe scene 11: each configuration's
/// verdict equals the plain one's, and (without the floor) every lit ray is covered.
fn thin_occluders(ctx: &mut Ctx) -> Result<(usize, Vec<String>), CaseError> {
    let mut rays = Vec::new();
    for i in 0..11 {
        let x = -1.0 + 0.2 * f64::from(i);
        for (k, dx) in [0.0, 0.002, 0.0045, 0.009, 0.02].iter().enumerate() {
            let o = DVec3::new(x + 0.7 * f64::from(k as u8) - 1.4, 0.3, -1.0);
            let target = DVec3::new(x + dx, 0.2 + 0.1 * f64::from(k as u8), -3.0);
            let d = (target - o).normalize();
            rays.push((o, d, 6.0));
        }
    }
    let mut verdicts: Vec<Vec<bool>> = Vec::new();
    let mut wrong = Vec::new();
    for marcher in CONFIGS {
        let spec = TraceSpec {
            effects: &[Effect::Shadows],
            marcher,
            defines: &[],
            values: &[("uScene", "11"), ("uShadowSteps", "512")],
            max_steps: 512,
        };
        let traces = steps::shadow(ctx, &spec, &rays, false)?;
        let lit: Vec<bool> = traces.iter().map(|t| t.result > 0.5).collect();
        for (i, (tr, (_, _, maxt))) in traces.iter().zip(&rays).enumerate() {
            if lit[i] && !marcher.contains(&Marcher::ShadowExit) {
                let end = tr.steps.last().map_or(0.0, |s| s.next).min(*maxt);
                if let Some(gap) = steps::uncovered(&tr.steps, 0.01, end, 2e-6 * end.max(1.0)) {
                    wrong.push(format!(
                        "{} thin ray {i}: no sphere covers t = {gap:.5}",
                        name(marcher)
                    ));
                }
            }
            // The floor may skip a pole thinner than itself: shadow_exit's verdicts differ.
            if let Some(plain) = verdicts
                .first()
                .filter(|_| !marcher.contains(&Marcher::ShadowExit))
            {
                if plain[i] != lit[i] {
                    wrong.push(format!(
                        "{} thin ray {i}: lit {}, plain {}",
                        name(marcher),
                        lit[i],
                        plain[i]
                    ));
                }
            }
        }
        verdicts.push(lit);
    }
    Ok((rays.len() * CONFIGS.len(), wrong))
}

fn summary(problems: &[String]) -> String {
    if problems.is_empty() {
        "all as expected".into()
    } else {
        let mut shown: Vec<String> = problems.iter().take(6).cloned().collect();
        if problems.len() > 6 {
            shown.push(format!("… {} more", problems.len() - 6));
        }
        shown.join("; ")
    }
}

fn step_floor(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    // The plate of scene 3: |z + 5| <= 0.05, |x|, |y| <= 2. The floor is 0.01 * max(1, t):
    // 0.08 where the plate is 8 away, so the 0.1 plate is 1.25 floors thick there.
    let mut rays = Vec::new();
    for i in 0..48 {
        let z = 3.0 - 6.0 * f64::from(i % 6) / 5.0;
        let o = DVec3::new(0.1 * f64::from(i % 5), -0.05 * f64::from(i % 3), z);
        let target = DVec3::new(-1.5 + 3.0 * f64::from(i / 6) / 7.0, 0.9, -5.0);
        rays.push((o, (target - o).normalize(), 20.0));
    }
    let mut passed = Vec::new();
    for marcher in [
        &[Marcher::ShadowExit][..],
        &[Marcher::ShadowExit, Marcher::AutoRelax],
    ] {
        let spec = TraceSpec {
            effects: &[Effect::Shadows],
            marcher,
            defines: &[],
            values: &[
                ("uScene", "3"),
                ("uPlateHalf", "0.05"),
                ("uShadowSteps", "256"),
            ],
            max_steps: 256,
        };
        for (i, tr) in steps::shadow(ctx, &spec, &rays, false)?.iter().enumerate() {
            if tr.result > 0.5 {
                passed.push(format!(
                    "{} ray {i} (from z = {:.1})",
                    name(marcher),
                    rays[i].0.z
                ));
            }
        }
    }
    let detail = format!(
        "{} rays x 2 configurations; {}",
        rays.len(),
        summary(&passed)
    );
    Ok(Outcome::new(passed.len() as f64, 0.0, detail))
}

/// Points on the ground around the sphere (0, 1, 0) r 1 and directions towards a light.
fn ground_points() -> Vec<[[f64; 4]; 2]> {
    let mut inputs = Vec::new();
    for light in [
        DVec3::new(0.3, 1.0, 0.2),
        DVec3::new(-1.0, 0.6, 0.1),
        DVec3::new(0.05, 1.0, -0.6),
    ] {
        let l = light.normalize();
        // The shadow's centre on the ground, then a grid around it.
        let centre = DVec3::Y - l * (1.0 / l.y);
        for i in 0..9 {
            for j in 0..9 {
                let p = centre + DVec3::new(f64::from(i - 4) * 0.55, 0.0, f64::from(j - 4) * 0.55);
                inputs.push([[p.x, 0.0, p.z, 0.02], [l.x, l.y, l.z, 1.0]]);
            }
        }
        // A fine line across the penumbra's edge, where the factor passes 8-bit levels.
        let across = l.cross(DVec3::Y).normalize();
        for i in 0..120 {
            let p = centre + across * (0.6 + 1.4 * f64::from(i) / 119.0);
            inputs.push([[p.x, 0.0, p.z, 0.02], [l.x, l.y, l.z, 1.0]]);
        }
    }
    inputs
}

fn dark_exit(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let inputs = ground_points();
    let mut differ = Vec::new();
    let mut dark = 0;
    for k in ["8", "32"] {
        let values = [
            ("uScene", "0"),
            ("uSphere", "0,1,0,1"),
            ("uShadowK", k),
            ("uShadowImproved", "true"),
        ];
        let full = ctx.probe(
            &super::probe::ProbeSpec {
                file: "shading.glsl",
                effects: &[Effect::SoftShadows, Effect::Ao],
                marcher: &[],
                defines: &["PROBE_PLANE"],
                values: &values,
            },
            &inputs,
            1,
        )?;
        let exit = ctx.probe(
            &super::probe::ProbeSpec {
                file: "shading.glsl",
                effects: &[Effect::SoftShadows, Effect::Ao],
                marcher: &[Marcher::ShadowExit],
                defines: &["PROBE_PLANE", "SHADOW_MIN_STEP=0.0"],
                values: &values,
            },
            &inputs,
            1,
        )?;
        for (i, (a, b)) in full.iter().zip(&exit).enumerate() {
            let (a, b) = (f64::from(a[0][0]), f64::from(b[0][0]));
            dark += usize::from(eight_bit(a) == 0);
            if eight_bit(a) != eight_bit(b) && (a - b).abs() > 1e-5 {
                differ.push(format!("k {k} point {i}: {a:.5} vs {b:.5}"));
            }
        }
    }
    let detail = format!(
        "{} points x 2 k ({dark} fully dark); {}",
        inputs.len(),
        summary(&differ)
    );
    Ok(Outcome::new(differ.len() as f64, 0.0, detail))
}

fn bound_clip(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rng = exact::Lcg(77);
    let mut rays = Vec::new();
    for i in 0..96 {
        let before = 3.0 + 13.0 * f64::from(i % 12) / 11.0;
        let pass = 1.05 + 6.0 * (f64::from(i / 12) / 7.0).powi(2);
        rays.push(passing(&mut rng, pass, before, 40.0));
    }
    let values: &[(&str, &str)] = &[
        ("uScene", "0"),
        ("uSphere", "0,0,0,1"),
        ("uShadowK", "4"),
        ("uShadowSteps", "256"),
    ];
    let spec = |marcher, defines| TraceSpec {
        effects: &[Effect::SoftShadows],
        marcher,
        defines,
        values,
        max_steps: 256,
    };
    let clipped = steps::shadow(
        ctx,
        &spec(
            &[Marcher::Bounding, Marcher::ShadowExit],
            &["PROBE_SETUP", "PROBE_BOUND"],
        ),
        &rays,
        true,
    )?;
    let full = steps::shadow(
        ctx,
        &spec(&[Marcher::ShadowExit], &["PROBE_SETUP"]),
        &rays,
        true,
    )?;
    let mut differ = Vec::new();
    let mut penumbra = 0;
    for (i, (a, b)) in full.iter().zip(&clipped).enumerate() {
        penumbra += usize::from(eight_bit(a.result) < 255);
        if eight_bit(a.result) != eight_bit(b.result) {
            differ.push(format!(
                "ray {i}: unclipped {:.4}, clipped {:.4}",
                a.result, b.result
            ));
        }
    }
    let detail = format!(
        "{} rays ({penumbra} in a penumbra); {}",
        rays.len(),
        summary(&differ)
    );
    Ok(Outcome::new(differ.len() as f64, 0.0, detail))
}

/// A ray whose closest approach to the origin is `pass`, reached `before` along it.
fn passing(rng: &mut exact::Lcg, pass: f64, before: f64, maxt: f64) -> (DVec3, DVec3, f64) {
    let side = rng.point(1.0).normalize();
    let along = side.cross(rng.point(1.0)).normalize();
    (side * pass - along * before, along, maxt)
}

/// The f64 minimum of k * d / t along the ray over [t0, maxt] past the unit sphere at the
/// origin, clamped to 1 (dense samples, then a local refinement).
fn exact_penumbra(o: DVec3, d: DVec3, t0: f64, maxt: f64, k: f64) -> f64 {
    let f = |t: f64| k * ((o + d * t).length() - 1.0) / t;
    let n = 20_000;
    let (mut best, mut at) = (f64::INFINITY, t0);
    for i in 0..=n {
        let t = t0 + (maxt - t0) * f64::from(i) / f64::from(n);
        if f(t) < best {
            (best, at) = (f(t), t);
        }
    }
    let h = (maxt - t0) / f64::from(n);
    for i in 0..=200 {
        let t = (at - h + 2.0 * h * f64::from(i) / 200.0).clamp(t0, maxt);
        best = best.min(f(t));
    }
    best.min(1.0)
}

/// How much lighter than the f64 penumbra an estimate may be (sampling between steps).
const LEAK: f64 = 0.02;

fn closest_approach(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rng = exact::Lcg(5);
    let mut rays = Vec::new();
    for i in 0..48 {
        let before = 1.5 + 4.0 * f64::from(i % 8) / 7.0;
        let pass = 1.02 + (f64::from(i / 8) / 5.0).powi(2);
        rays.push(passing(&mut rng, pass, before, 20.0));
    }
    let mut worst = Vec::new();
    let mut outside = 0;
    for marcher in CONFIGS {
        let spec = TraceSpec {
            effects: &[Effect::SoftShadows],
            marcher,
            defines: &[],
            values: &[
                ("uScene", "0"),
                ("uSphere", "0,0,0,1"),
                ("uShadowK", "8"),
                ("uShadowSteps", "256"),
                ("uShadowImproved", "true"),
            ],
            max_steps: 256,
        };
        // The estimate is a lower bound on the distance at its point (darker), less tight
        // with the longer gaps of relaxed steps; lighter than the truth is a leak.
        let darker = if marcher.contains(&Marcher::AutoRelax) {
            0.2
        } else {
            0.1
        };
        let (mut e, mut at) = (0.0f64, String::new());
        let traces = steps::shadow(ctx, &spec, &rays, true)?;
        for (i, ((o, d, maxt), tr)) in rays.iter().zip(traces).enumerate() {
            let Some(last) = tr.steps.last() else {
                continue;
            };
            let got = last.omega_or_res.clamp(0.0, 1.0);
            let want = exact_penumbra(*o, *d, 1e-2, *maxt, 8.0);
            // The improved variant's factor is the smoothstep of the penumbra.
            let smooth = got * got * (3.0 - 2.0 * got);
            if got > want + LEAK || got < want - darker || (tr.result - smooth).abs() > 1e-5 {
                outside += 1;
            }
            // Without the floor every stretch to the end lies in an evaluated sphere.
            let end = last.next.min(*maxt);
            if !marcher.contains(&Marcher::ShadowExit)
                && steps::uncovered(&tr.steps, 1e-2, end, 2e-6 * end.max(1.0)).is_some()
            {
                outside += 1;
            }
            if (got - want).abs() > e {
                e = (got - want).abs();
                at = format!("ray {i}: {got:.3} vs {want:.3}, {} steps", tr.steps.len());
            }
        }
        worst.push(format!(
            "{} {e:.3} ({at}; band -{darker}..+{LEAK})",
            name(marcher)
        ));
    }
    Ok(Outcome::new(
        outside as f64,
        0.0,
        format!(
            "{} rays; max |estimate - f64| per configuration: {}",
            rays.len(),
            worst.join(", ")
        ),
    ))
}
