//! Marching cases: grazing planes, tangent rays, camera inside, far hits, epsilon below
//! float resolution, normals, bend/twist Lipschitz correction, over-relaxation past plates.

use super::CaseError;
use glam::DVec3;
use marchlab_scene::scene::{Effect, Marcher};

use super::probe::ProbeSpec;
use super::{Case, Ctx, Outcome};

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "grazing_plane_analytic", description: "rays grazing the ground plane at 0.3..1e-4 rad with analytic_planes: hit distance vs h/sin(angle); error = max relative error; parallel rays must miss", guards: &["analytic_planes"], run: grazing_analytic },
        Case { name: "grazing_plane_plain", description: "the same rays with the thesis's plain marcher: each either hits within epsilon of the plane or reports exhaustion; error = false hits", guards: &["marcher"], run: grazing_plain },
        Case { name: "tangent_sphere", description: "rays tangent to a unit sphere and just missing it (plain and relative epsilon): error = false hits + missed hits + NaN", guards: &["marcher", "relative_eps"], run: tangent_sphere },
        Case { name: "camera_inside", description: "ray origins inside a sphere: documented result is a hit at t = 0 with a finite unit normal; error = rays that differ or NaN", guards: &["marcher"], run: camera_inside },
        Case { name: "far_distance", description: "spheres hit at t = 900, 9000 with the relative epsilon; error = max relative hit error; a sphere beyond the far plane must miss", guards: &["relative_eps"], run: far_distance },
        Case { name: "eps_below_resolution", description: "hit epsilon 1e-9 far below float resolution at t = 900: the marcher stops (stalled flag) instead of looping to max steps; error = max steps used / max steps", guards: &["marcher"], run: eps_below_resolution },
        Case { name: "normals", description: "normals on a box's faces, edges and corners and on a far sphere (t = 9000): unit length, no NaN, far normals accurate because the epsilon scales with t; error = max angle error (rad) on the far sphere", guards: &["normals"], run: normals },
        Case { name: "bend_twist_lipschitz", description: "twisted and bent boxes vs a tiny fixed-step reference march: with the Lipschitz-corrected step no ray overshoots; without it overshoot is detected; error = overshooting rays with the fix", guards: &["transforms"], run: bend_twist },
        Case { name: "overrelax_thin_plate", description: "over-relaxation (omega 1.9, Keinert fallback) towards a 0.01-thick plate at many angles: no ray skips it; error = skipped rays + hits off the plate", guards: &["overrelax"], run: overrelax_thin },
    ]
}

/// Marching probe outputs per ray: (t, hit, exhausted, steps), (stalled, plane, evals, bad),
/// (normal, |n|), (reference t).
pub(super) fn march(
    ctx: &mut Ctx,
    marcher: &[Marcher],
    defines: &[&str],
    values: &[(&str, &str)],
    rays: &[(DVec3, DVec3, f64)],
) -> Result<super::probe::Outputs, CaseError> {
    let inputs: Vec<[[f64; 4]; 2]> = rays
        .iter()
        .map(|(o, d, tmax)| [[o.x, o.y, o.z, *tmax], [d.x, d.y, d.z, 0.0]])
        .collect();
    let spec = ProbeSpec {
        file: "march.glsl",
        effects: &[],
        marcher,
        defines,
        values,
    };
    ctx.probe(&spec, &inputs, 4)
}

const ANGLES: &[f64] = &[0.3, 0.1, 0.03, 0.01, 3e-3, 1e-3, 3e-4, 1e-4];

fn grazing_rays() -> Vec<(DVec3, DVec3, f64)> {
    let mut rays: Vec<(DVec3, DVec3, f64)> = ANGLES
        .iter()
        .map(|a| {
            (
                DVec3::new(0.0, 1.0, 0.0),
                DVec3::new(a.cos(), -a.sin(), 0.0),
                1e5,
            )
        })
        .collect();
    rays.push((DVec3::new(0.0, 1.0, 0.0), DVec3::X, 1e5));
    rays.push((
        DVec3::new(0.0, 1.0, 0.0),
        DVec3::new(1.0, 1e-3, 0.0).normalize(),
        1e5,
    ));
    rays
}

fn grazing_analytic(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let rays = grazing_rays();
    let out = march(
        ctx,
        &[Marcher::AnalyticPlanes],
        &["PROBE_PLANE"],
        &[("uScene", "7"), ("uMaxDist", "100000")],
        &rays,
    )?;
    let mut worst = 0.0f64;
    let mut wrong = 0;
    for (i, o) in out.iter().enumerate() {
        if i < ANGLES.len() {
            let want = 1.0 / ANGLES[i].sin();
            if o[0][1] < 0.5 {
                wrong += 1;
            } else {
                worst = worst.max((f64::from(o[0][0]) - want).abs() / want);
            }
        } else {
            wrong += usize::from(o[0][1] > 0.5);
        }
        wrong += usize::from(o[1][3] > 0.5);
    }
    let error = if wrong > 0 { f64::INFINITY } else { worst };
    Ok(Outcome::new(error, 2e-6, format!("{} grazing rays exact to {worst:.1e} relative; parallel and rising rays miss; wrong: {wrong}", ANGLES.len())))
}

fn grazing_plain(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let rays = grazing_rays();
    let eps = 1e-3;
    let out = march(
        ctx,
        &[],
        &["PROBE_PLANE"],
        &[
            ("uScene", "7"),
            ("uMaxDist", "100000"),
            ("uHitEps", "0.001"),
            ("uMaxSteps", "256"),
        ],
        &rays,
    )?;
    let (mut false_hits, mut hits, mut exhausted) = (0usize, 0usize, 0usize);
    for (i, o) in out.iter().enumerate() {
        let (t, hit, exh) = (f64::from(o[0][0]), o[0][1] > 0.5, o[0][2] > 0.5);
        exhausted += usize::from(exh);
        if !hit {
            continue;
        }
        hits += 1;
        let ok = match ANGLES.get(i) {
            // Height above the plane at the hit must be within [0, eps] (+ float slack).
            Some(a) => {
                let y = 1.0 - t * a.sin();
                (-1e-4..=eps + 1e-4).contains(&y)
            }
            None => false,
        };
        false_hits += usize::from(!ok) + usize::from(o[1][3] > 0.5);
    }
    Ok(Outcome::new(false_hits as f64, 0.0, format!("{hits} rays hit within epsilon, {exhausted} reported step exhaustion (256 steps), {false_hits} false hits")))
}

fn tangent_sphere(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let offsets = [
        0.0, 0.5, 0.9, 0.99, 0.999, 0.9999, 1.0, 1.0001, 1.001, 1.003, 1.01, 1.1, 2.0,
    ];
    let rays: Vec<(DVec3, DVec3, f64)> = offsets
        .iter()
        .map(|b| (DVec3::new(-5.0, *b, 0.0), DVec3::X, 20.0))
        .collect();
    let mut errors = 0;
    let mut notes = Vec::new();
    for (marcher, allowance) in [(&[][..], 1e-3), (&[Marcher::RelativeEps][..], 1e-4 * 5.0)] {
        let out = march(
            ctx,
            marcher,
            &[],
            &[("uScene", "0"), ("uHitEps", "0.001"), ("uRelEps", "0.0001")],
            &rays,
        )?;
        for (b, o) in offsets.iter().zip(&out) {
            let (t, hit) = (f64::from(o[0][0]), o[0][1] > 0.5);
            // Closest approach of the ray is b: a hit is legitimate when b < 1 + allowance.
            let should_hit = *b < 1.0 - 1e-3;
            let may_hit = *b < 1.0 + allowance + 1e-5;
            let p = DVec3::new(-5.0 + t, *b, 0.0);
            let near_surface = (p.length() - 1.0).abs() <= allowance * 1.5 + 1e-5;
            let bad = (hit && (!may_hit || !near_surface)) || (should_hit && !hit) || o[1][3] > 0.5;
            if bad {
                errors += 1;
                notes.push(format!(
                    "{}b={b} hit={hit} t={t:.5}",
                    if marcher.is_empty() {
                        "plain "
                    } else {
                        "relative "
                    }
                ));
            }
        }
    }
    Ok(Outcome::new(
        errors as f64,
        0.0,
        if notes.is_empty() {
            format!(
                "{} offsets x 2 marchers: hits only within epsilon of the surface, no NaN",
                offsets.len()
            )
        } else {
            notes.join("; ")
        },
    ))
}

fn camera_inside(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let dirs = [
        DVec3::X,
        DVec3::NEG_X,
        DVec3::Y,
        DVec3::NEG_Y,
        DVec3::Z,
        DVec3::new(1.0, 1.0, 1.0).normalize(),
    ];
    let rays: Vec<(DVec3, DVec3, f64)> = dirs
        .iter()
        .map(|d| (DVec3::new(0.1, 0.2, 0.0), *d, 10.0))
        .collect();
    let mut errors = 0;
    for marcher in [&[][..], &[Marcher::RelativeEps, Marcher::Overrelax][..]] {
        let out = march(ctx, marcher, &[], &[("uScene", "0")], &rays)?;
        for o in &out {
            let ok = o[0][1] > 0.5
                && o[0][0] == 0.0
                && o[1][3] < 0.5
                && (f64::from(o[2][3]) - 1.0).abs() < 1e-4;
            errors += usize::from(!ok);
        }
    }
    Ok(Outcome::new(errors as f64, 0.0, "plain and relaxed marchers: hit at t = 0, unit normal, no NaN (the camera is treated as on the surface)"))
}

fn far_distance(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut worst = 0.0f64;
    let mut wrong = 0;
    for d in [1e3, 1e4] {
        let sphere = format!("0,0,{},{}", -d, d / 10.0);
        let dirs = [
            DVec3::NEG_Z,
            DVec3::new(0.02, 0.01, -1.0).normalize(),
            DVec3::new(-0.05, 0.0, -1.0).normalize(),
        ];
        let mut rays: Vec<(DVec3, DVec3, f64)> =
            dirs.iter().map(|v| (DVec3::ZERO, *v, 2.0 * d)).collect();
        rays.push((DVec3::ZERO, DVec3::NEG_Z, 0.5 * d));
        let out = march(
            ctx,
            &[Marcher::RelativeEps],
            &[],
            &[("uScene", "0"), ("uSphere", &sphere), ("uMaxSteps", "512")],
            &rays,
        )?;
        for (i, (ro, rd, _)) in rays.iter().enumerate() {
            let o = &out[i];
            if i == 3 {
                wrong += usize::from(o[0][1] > 0.5);
                continue;
            }
            match crate::exact::ray_sphere(*ro, *rd, DVec3::new(0.0, 0.0, -d), d / 10.0) {
                Some(t) if o[0][1] > 0.5 => worst = worst.max((f64::from(o[0][0]) - t).abs() / t),
                _ => wrong += 1,
            }
        }
    }
    let error = if wrong > 0 { f64::INFINITY } else { worst };
    Ok(Outcome::new(error, 2e-4, format!("relative epsilon 1e-4: max relative hit error {worst:.2e} at t up to 9000; beyond-far-plane sphere missed; wrong: {wrong}")))
}

fn eps_below_resolution(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let rays: Vec<(DVec3, DVec3, f64)> = (0..32)
        .map(|i| {
            (
                DVec3::ZERO,
                DVec3::new(0.003 * f64::from(i), 0.0017 * f64::from(i % 5), -1.0).normalize(),
                3000.0,
            )
        })
        .collect();
    let out = march(
        ctx,
        &[],
        &[],
        &[
            ("uScene", "0"),
            ("uSphere", "0,0,-1000,100"),
            ("uHitEps", "1e-9"),
            ("uMaxSteps", "1000"),
        ],
        &rays,
    )?;
    let max_steps = out.iter().map(|o| f64::from(o[0][3])).fold(0.0, f64::max);
    let stalled = out.iter().filter(|o| o[1][0] > 0.5).count();
    let accurate = rays.iter().zip(&out).all(|((ro, rd, _), o)| {
        crate::exact::ray_sphere(*ro, *rd, DVec3::new(0.0, 0.0, -1000.0), 100.0)
            .is_some_and(|t| (f64::from(o[0][0]) - t).abs() / t < 1e-5)
    });
    // Each ray stops either because float rounding drove d to <= 0 (a hit) or because |d|
    // fell below the float resolution at t (the stall check): both end the march, where an
    // endless loop would use all 1000 steps.
    let error = if accurate && stalled > 0 {
        max_steps / 1000.0
    } else {
        f64::INFINITY
    };
    Ok(Outcome::new(error, 0.2, format!("{} rays: all stopped within {max_steps} of 1000 steps, {stalled} of them by the stall check (|d| below float resolution at t), the rest by d rounding to <= 0; hits accurate: {accurate}", rays.len())))
}

fn normals(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    // Box faces, edges, corners (probe: shading.glsl returns calcNormal at a point).
    let mut pts = vec![
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(1.0, 1.0, 1.0),
        DVec3::new(-1.0, 1.0, -1.0),
        DVec3::new(0.0, -1.0, 1.0),
        DVec3::new(0.3, 1.0, -0.2),
    ];
    pts.extend(pts.clone().iter().map(|p| *p * 1.000_01));
    let inputs: Vec<[[f64; 4]; 2]> = pts
        .iter()
        .map(|p| [[p.x, p.y, p.z, 0.0], [0.0, 1.0, 0.0, 4.0]])
        .collect();
    let spec = ProbeSpec {
        file: "shading.glsl",
        effects: &[Effect::SoftShadows, Effect::Ao],
        marcher: &[],
        defines: &[],
        values: &[("uScene", "4")],
    };
    let out = ctx.probe(&spec, &inputs, 2)?;
    let unit_err = out
        .iter()
        .map(|o| (f64::from(o[1][3]) - 1.0).abs())
        .fold(0.0, f64::max);
    let nan = out
        .iter()
        .filter(|o| o[1].iter().any(|v| !v.is_finite()))
        .count();
    // Far sphere: hit points from the march probe, normal vs analytic.
    let rays: Vec<(DVec3, DVec3, f64)> = [0.0, 0.03, 0.07, -0.05]
        .iter()
        .map(|x: &f64| (DVec3::ZERO, DVec3::new(*x, 0.02, -1.0).normalize(), 20000.0))
        .collect();
    let mut angle = |eps: &str| -> Result<f64, CaseError> {
        let out = march(
            ctx,
            &[Marcher::RelativeEps],
            &[],
            &[
                ("uScene", "0"),
                ("uSphere", "0,0,-10000,1000"),
                ("uNormalEps", eps),
                ("uMaxSteps", "512"),
            ],
            &rays,
        )?;
        let mut worst = 0.0f64;
        for ((ro, rd, _), o) in rays.iter().zip(&out) {
            let p = *ro + *rd * f64::from(o[0][0]);
            let want = (p - DVec3::new(0.0, 0.0, -10000.0)).normalize();
            let got = DVec3::new(o[2][0].into(), o[2][1].into(), o[2][2].into());
            worst = worst.max(if got.is_finite() {
                got.normalize_or_zero().dot(want).clamp(-1.0, 1.0).acos()
            } else {
                std::f64::consts::PI
            });
        }
        Ok(worst)
    };
    let scaled = angle("0.0005")?;
    let unscaled = angle("5e-8")?;
    let error = if nan > 0 || unit_err > 1e-5 {
        f64::INFINITY
    } else {
        scaled
    };
    Ok(Outcome::new(error, 1e-2, format!("box: max | |n| - 1 | {unit_err:.1e}, NaN {nan}; far sphere at t = 9000: angle error {scaled:.1e} rad with epsilon scaled by t, {unscaled:.2} rad with a fixed 5e-4 epsilon")))
}

fn bend_twist(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rays = Vec::new();
    for i in 0..24 {
        let a = i as f64 / 24.0 * std::f64::consts::TAU;
        let o = DVec3::new(3.0 * a.cos(), -1.5 + 0.125 * i as f64, 3.0 * a.sin());
        let target = DVec3::new(0.3 * (a * 3.0).sin(), o.y * 0.8, 0.3 * (a * 2.0).cos());
        rays.push((o, (target - o).normalize(), 8.0));
    }
    let mut counts = Vec::new();
    for (scene, k) in [("1", ("uTwistK", "1.5")), ("2", ("uBendK", "0.5"))] {
        for fix in ["true", "false"] {
            let out = march(
                ctx,
                &[],
                &[],
                &[
                    ("uScene", scene),
                    k,
                    ("uLipschitzFix", fix),
                    ("uRefStep", "0.002"),
                    ("uHitEps", "0.0005"),
                    ("uMaxSteps", "512"),
                ],
                &rays,
            )?;
            let over = out
                .iter()
                .filter(|o| {
                    let (t, hit, tref) = (o[0][0], o[0][1] > 0.5, o[3][0]);
                    // Overshoot: marched past the first crossing, or through it (missed).
                    (tref > 0.0 && (!hit || t > tref + 0.001)) || o[1][3] > 0.5
                })
                .count();
            counts.push(over);
        }
    }
    let (twist_fix, twist_raw, bend_fix, bend_raw) = (counts[0], counts[1], counts[2], counts[3]);
    let detected = twist_raw + bend_raw > 0;
    let error = if detected {
        (twist_fix + bend_fix) as f64
    } else {
        f64::INFINITY
    };
    Ok(Outcome::new(error, 0.0, format!("{} rays each: overshoot with fix twist {twist_fix} bend {bend_fix}; without fix twist {twist_raw} bend {bend_raw} (detected: {detected})", rays.len())))
}

fn overrelax_thin(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rays = Vec::new();
    for i in 0..32 {
        let x = -1.5 + 3.0 * (i % 8) as f64 / 7.0;
        let y = -1.5 + 3.0 * (i / 8) as f64 / 3.0;
        rays.push((
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(x, y, -5.0).normalize(),
            20.0,
        ));
    }
    let out = march(
        ctx,
        &[Marcher::RelativeEps, Marcher::Overrelax],
        &[],
        &[
            ("uScene", "3"),
            ("uOmega", "1.9"),
            ("uPlateHalf", "0.005"),
            ("uMaxSteps", "512"),
        ],
        &rays,
    )?;
    let mut bad = 0;
    for ((ro, rd, _), o) in rays.iter().zip(&out) {
        let p = *ro + *rd * f64::from(o[0][0]);
        let on_plate = o[0][1] > 0.5 && (p.z + 5.0).abs() < 0.005 + 2e-3;
        bad += usize::from(!on_plate || o[1][3] > 0.5);
    }
    Ok(Outcome::new(
        bad as f64,
        0.0,
        format!(
            "{} rays at omega 1.9: {} hit the 0.01-thick plate",
            rays.len(),
            rays.len() - bad
        ),
    ))
}
