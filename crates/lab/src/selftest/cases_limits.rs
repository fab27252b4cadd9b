//! Cases 26-28: the marcher's bounding sphere when it is tight, soft shadows leaving a
//! surface (where the improved estimate's closest approach is invalid), and a strongly
//! bent thick shape (the k*y term of bend's Lipschitz factor).

use super::CaseError;
use glam::DVec3;
use marchlab_scene::scene::{Effect, Marcher};

use super::probe::ProbeSpec;
use super::{Case, Ctx, Outcome};
use crate::exact::{self, Lcg};

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "bounding_tight", description: "a sphere whose bounding sphere is the sphere itself, marched with the bounding feature: every hit at the exact ray-sphere distance (marching starts at the bound's entry); error = max |t - t_exact|", guards: &["bounding"], run: bounding_tight },
        Case { name: "soft_shadow_leaving", description: "improved soft shadows from points above a surface towards a light straight above, nothing in between: lit (where the closest-approach estimate is invalid the k*h/t fallback must be used); error = 1 - the darkest factor", guards: &["soft_shadows"], run: soft_shadow_leaving },
        Case { name: "mirror_reflection", description: "a perfect mirror sphere (reflectivity 1, white) under the default sky: every pixel is the sky in the exactly reflected direction, one bounce, no energy added or lost; error = max colour difference", guards: &["reflection"], run: mirror },
        Case { name: "overrelax_before_plane", description: "over-relaxed marching (omega 1.9) with the analytic ground plane towards a thin plate standing just in front of where the ray meets the plane: every ray must stop on the plate, not jump over it and past the plane limit; error = rays that miss the plate", guards: &["overrelax", "analytic_planes"], run: overrelax_before_plane },
        Case { name: "bend_thick", description: "a thick box bent strongly (k = 1.2, k y up to 0.7) vs a tiny fixed-step reference march: no ray overshoots with the Lipschitz-corrected step; error = overshooting rays", guards: &["transforms"], run: bend_thick },
    ]
}

fn bounding_tight(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rng = Lcg(71);
    let o = DVec3::new(0.0, 0.0, 5.0);
    let rays: Vec<(DVec3, DVec3)> = (0..64)
        .map(|_| {
            let q = rng.point(1.0);
            let aim = DVec3::new(q.x * 0.95, q.y * 0.95, 0.0);
            (o, (aim - o).normalize())
        })
        .collect();
    let inputs: Vec<[[f64; 4]; 2]> = rays
        .iter()
        .map(|(o, d)| [[o.x, o.y, o.z, 20.0], [d.x, d.y, d.z, 0.0]])
        .collect();
    let probe = ProbeSpec {
        file: "march.glsl",
        effects: &[],
        marcher: &[Marcher::Bounding],
        defines: &["PROBE_BOUND"],
        values: &[("uScene", "0"), ("uHitEps", "0.0001")],
    };
    let out = ctx.probe(&probe, &inputs, 1)?;
    let (mut worst, mut missed) = (0.0f64, 0);
    for ((o, d), r) in rays.iter().zip(&out) {
        let Some(want) = exact::ray_sphere(*o, *d, DVec3::ZERO, 1.0) else {
            continue;
        };
        if r[0][1] < 0.5 {
            missed += 1;
            continue;
        }
        worst = worst.max((f64::from(r[0][0]) - want).abs());
    }
    let error = if missed > 0 { f64::INFINITY } else { worst };
    Ok(Outcome::new(
        error,
        1e-3,
        format!(
            "{} rays through the sphere; max |t - t_exact| {worst:.2e}; missed {missed}",
            rays.len()
        ),
    ))
}

fn soft_shadow_leaving(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    // Scene 5 is the corner x, y, z >= 0 planes; far from the x and z planes only y = 0
    // matters, and the light straight above leaves it unobstructed.
    let mut inputs = Vec::new();
    for h in [0.002, 0.01, 0.05, 0.2, 0.5] {
        for tilt in [0.0, 0.05, 0.3] {
            let d = DVec3::new(tilt, 1.0, 0.0).normalize();
            inputs.push([[6.0, h, 6.0, 0.01], [d.x, d.y, d.z, 1.0]]);
        }
    }
    let probe = ProbeSpec {
        file: "shading.glsl",
        effects: &[Effect::SoftShadows, Effect::Ao],
        marcher: &[],
        defines: &[],
        values: &[
            ("uScene", "5"),
            ("uShadowImproved", "true"),
            ("uShadowK", "8"),
        ],
    };
    let out = ctx.probe(&probe, &inputs, 1)?;
    let darkest = out
        .iter()
        .map(|o| f64::from(o[0][0]))
        .fold(f64::INFINITY, f64::min);
    let error = if darkest.is_finite() {
        1.0 - darkest
    } else {
        f64::INFINITY
    };
    Ok(Outcome::new(error, 1e-3, format!("{} points 0.002-0.5 above the surface, light straight up or tilted: darkest soft-shadow factor {darkest:.4}", inputs.len())))
}

/// The default background (core.glsl) in f64.
fn sky(d: DVec3) -> DVec3 {
    let f = (d.y * 1.5 + 0.3).clamp(0.0, 1.0);
    DVec3::new(0.75, 0.82, 0.9).lerp(DVec3::new(0.3, 0.5, 0.85), f)
}

fn mirror(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rng = Lcg(81);
    let o = DVec3::new(0.0, 0.3, 4.0);
    let rays: Vec<DVec3> = (0..64)
        .map(|_| {
            let q = rng.point(1.0);
            (DVec3::new(q.x * 0.9, q.y * 0.9, 0.0) - o).normalize()
        })
        .collect();
    let inputs: Vec<[[f64; 4]; 2]> = rays
        .iter()
        .map(|d| [[o.x, o.y, o.z, 0.0], [d.x, d.y, d.z, 0.0]])
        .collect();
    let probe = ProbeSpec {
        file: "render.glsl",
        effects: &[Effect::Reflection],
        marcher: &[],
        defines: &[],
        values: &[("uScene", "10"), ("uBounces", "1"), ("uHitEps", "0.00001")],
    };
    let out = ctx.probe(&probe, &inputs, 1)?;
    let (mut worst, mut missed) = (0.0f64, 0);
    for (d, r) in rays.iter().zip(&out) {
        let Some(t) = exact::ray_sphere(o, *d, DVec3::ZERO, 1.0) else {
            continue;
        };
        if r[0][3] < 0.0 {
            missed += 1;
            continue;
        }
        let n = (o + *d * t).normalize();
        let want = sky(exact::reflect(*d, n));
        let got = DVec3::new(f64::from(r[0][0]), f64::from(r[0][1]), f64::from(r[0][2]));
        worst = worst.max((got - want).abs().max_element());
    }
    let error = if missed > 0 { f64::INFINITY } else { worst };
    Ok(Outcome::new(
        error,
        2e-3,
        format!(
            "{} rays on the mirror: max colour error {worst:.2e}; missed {missed}",
            rays.len()
        ),
    ))
}

fn overrelax_before_plane(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    // The plate (scene 3) is the slab |z + 5| <= 0.005 for |x|, |y| <= 2; the plane is y = 0.
    let mut rays = Vec::new();
    for i in 0..48 {
        let gap = 0.006 + 0.3 * (i as f64 / 47.0).powi(2);
        let x = -1.0 + 2.0 * (i % 6) as f64 / 5.0;
        let o = DVec3::new(x * 0.2, 0.5, 0.0);
        let hit_plane = DVec3::new(x, 0.0, -5.0 - gap);
        rays.push((o, (hit_plane - o).normalize()));
    }
    let inputs: Vec<[[f64; 4]; 2]> = rays
        .iter()
        .map(|(o, d)| [[o.x, o.y, o.z, 50.0], [d.x, d.y, d.z, 0.0]])
        .collect();
    let probe = ProbeSpec {
        file: "march.glsl",
        effects: &[],
        marcher: &[Marcher::Overrelax, Marcher::AnalyticPlanes],
        defines: &["PROBE_PLANE"],
        values: &[
            ("uScene", "3"),
            ("uOmega", "1.9"),
            ("uPlateHalf", "0.005"),
            ("uMaxSteps", "512"),
        ],
    };
    let out = ctx.probe(&probe, &inputs, 1)?;
    let mut bad = 0;
    for ((o, d), r) in rays.iter().zip(&out) {
        let p = *o + *d * f64::from(r[0][0]);
        bad += usize::from(!(r[0][1] > 0.5 && (p.z + 5.0).abs() < 0.005 + 2e-3));
    }
    Ok(Outcome::new(
        bad as f64,
        0.0,
        format!(
            "{} rays meeting the plane 0.006-0.306 behind the plate: {} stop on it",
            rays.len(),
            rays.len() - bad
        ),
    ))
}

fn bend_thick(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rays = Vec::new();
    for i in 0..32 {
        let a = i as f64 / 32.0 * std::f64::consts::TAU;
        let o = DVec3::new(3.0 * a.cos(), -1.2 + 0.08 * i as f64, 3.0 * a.sin());
        let target = DVec3::new(0.8 * (a * 3.0).sin(), 0.5 * (a * 2.0).cos(), 0.2 * a.sin());
        rays.push((o, (target - o).normalize()));
    }
    let inputs: Vec<[[f64; 4]; 2]> = rays
        .iter()
        .map(|(o, d)| [[o.x, o.y, o.z, 8.0], [d.x, d.y, d.z, 0.0]])
        .collect();
    let probe = ProbeSpec {
        file: "march.glsl",
        effects: &[],
        marcher: &[],
        defines: &[],
        values: &[
            ("uScene", "9"),
            ("uBendK", "2.0"),
            ("uRefStep", "0.002"),
            ("uHitEps", "0.0005"),
            ("uMaxSteps", "1024"),
        ],
    };
    let out = ctx.probe(&probe, &inputs, 4)?;
    let (mut over, mut reached) = (0, 0);
    for o in &out {
        let (t, hit, tref) = (o[0][0], o[0][1] > 0.5, o[3][0]);
        if tref > 0.0 {
            reached += 1;
            over += usize::from(!hit || t > tref + 0.001);
        }
    }
    let error = if reached == 0 {
        f64::INFINITY
    } else {
        over as f64
    };
    Ok(Outcome::new(
        error,
        0.0,
        format!(
            "{} rays, {reached} reach the shape: {over} overshoot",
            rays.len()
        ),
    ))
}
