//! Shading and optics cases: soft shadows at t -> 0 and h -> 0, AO in concave corners,
//! refraction around the critical angle and through a sphere, Fresnel.

use super::CaseError;
use glam::DVec3;
use marchlab_scene::scene::{Effect, Marcher};

use super::probe::ProbeSpec;
use super::{Case, Ctx, Outcome};
use crate::exact;

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "soft_shadow_limits", description: "soft shadows (thesis k*h/t and improved) and hard shadows from points on surfaces (h -> 0) with mint = 0 (t -> 0), grazing and blocked directions: error = NaN/Inf or factors outside [0, 1]", guards: &["soft_shadows", "shadows"], run: soft_shadows },
        Case { name: "ao_concave", description: "ambient occlusion inside a concave corner (three planes), intensities 1 and 4: error = values outside [0, 1] or NaN; occlusion must darken towards the corner", guards: &["ao"], run: ao_concave },
        Case { name: "refraction", description: "glass->air and air->glass refraction below, at and beyond the critical angle (41.81 deg): vs f64 Snell, total internal reflection gives the mirror direction (never zero); and the double refraction through a sphere vs f64 tracing; error = max angle (rad)", guards: &["refraction"], run: refraction },
        Case { name: "fresnel", description: "Schlick Fresnel at normal, oblique and grazing incidence both ways vs f64: error = max absolute difference; values in [0, 1]", guards: &["fresnel"], run: fresnel },
    ]
}

fn soft_shadows(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let light = DVec3::new(0.3, 1.0, 0.2).normalize();
    let mut inputs = Vec::new();
    for i in 0..16 {
        let x = -2.0 + i as f64 * 0.25;
        let p = DVec3::new(x, 0.0, 0.3);
        for (dir, mint) in [
            (light, 0.0),
            (DVec3::new(1.0, 1e-4, 0.0), 0.0),
            (DVec3::new(1.0, 0.0, 0.0), 1e-6),
            (DVec3::new(-x, 1.0 - 0.0, -0.3).normalize(), 0.0),
        ] {
            inputs.push([[p.x, p.y, p.z, mint], [dir.x, dir.y, dir.z, 1.0]]);
        }
        // From the floor, rays passing just outside the sphere's silhouette: penumbra.
        for delta in [0.005, 0.02, 0.05] {
            let from = DVec3::new(x, 0.0, -3.0);
            let c = DVec3::new(0.0, 1.0, 0.0);
            let to_c = (c - from).normalize();
            let side = to_c.cross(DVec3::X).normalize();
            let aim = c + side * (1.0 + delta);
            let d = (aim - from).normalize();
            inputs.push([[from.x, from.y, from.z, 0.0], [d.x, d.y, d.z, 1.0]]);
        }
        // Just above the sphere (h -> 0), rays tangent to it.
        for lift in [1e-5, 1e-3] {
            let n = DVec3::new(x, 1.0, 0.7).normalize();
            let q = DVec3::new(0.0, 1.0, 0.0) + n * (1.0 + lift);
            let tangent = n.cross(DVec3::Z).normalize();
            inputs.push([[q.x, q.y, q.z, 0.0], [tangent.x, tangent.y, tangent.z, 1.0]]);
        }
        // A point exactly on the sphere, towards and away from it.
        let s = DVec3::new(x, 1.0, 0.0).normalize() + DVec3::new(0.0, 1.0, 0.0);
        inputs.push([[s.x, s.y, s.z, 0.0], [light.x, light.y, light.z, 1.0]]);
    }
    let mut bad = 0;
    let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
    let mut partial = 0;
    for improved in ["true", "false"] {
        let spec = ProbeSpec {
            file: "shading.glsl",
            effects: &[Effect::SoftShadows, Effect::Ao],
            marcher: &[],
            defines: &["PROBE_PLANE"],
            values: &[
                ("uScene", "0"),
                ("uSphere", "0,1,0,1"),
                ("uShadowImproved", improved),
                ("uShadowK", "128"),
            ],
        };
        for o in ctx.probe(&spec, &inputs, 1)? {
            partial += usize::from(o[0][0] > 0.0 && o[0][0] < 1.0);
            for v in [o[0][0], o[0][1]] {
                lo = lo.min(v);
                hi = hi.max(v);
                bad += usize::from(!v.is_finite() || !(0.0..=1.0).contains(&v));
            }
            bad += usize::from(o[0][3] > 0.5);
        }
    }
    // The penumbra path must be exercised, not only the lit / occluded returns.
    let bad = if partial == 0 { bad + 1 } else { bad };
    Ok(Outcome::new(bad as f64, 0.0, format!("{} points x 2 variants (k = 128): factors in [{lo}, {hi}], {partial} in the penumbra (0 < s < 1)", inputs.len())))
}

fn ao_concave(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let diag = DVec3::ONE.normalize();
    let mut inputs = Vec::new();
    for i in 0..12 {
        let d = 0.005 + i as f64 * 0.05;
        let p = diag * d;
        inputs.push([[p.x, p.y, p.z, 0.0], [diag.x, diag.y, diag.z, 1.0]]);
        let f = DVec3::new(d, 0.0, d);
        inputs.push([[f.x, f.y, f.z, 0.0], [0.0, 1.0, 0.0, 1.0]]);
    }
    let mut bad = 0;
    let mut notes = Vec::new();
    for intensity in ["1", "4"] {
        let spec = ProbeSpec {
            file: "shading.glsl",
            effects: &[Effect::SoftShadows, Effect::Ao],
            marcher: &[],
            defines: &[],
            values: &[
                ("uScene", "5"),
                ("uAoIntensity", intensity),
                ("uAoSamples", "8"),
                ("uAoRadius", "0.5"),
            ],
        };
        let out = ctx.probe(&spec, &inputs, 1)?;
        let ao: Vec<f32> = out.iter().map(|o| o[0][2]).collect();
        bad += ao
            .iter()
            .filter(|v| !v.is_finite() || !(0.0..=1.0).contains(*v))
            .count();
        bad += out.iter().filter(|o| o[0][3] > 0.5).count();
        // Towards the corner the diagonal samples must not get lighter.
        let diag_ao: Vec<f32> = ao.iter().step_by(2).copied().collect();
        bad += diag_ao.windows(2).filter(|w| w[0] > w[1] + 1e-6).count();
        notes.push(format!(
            "intensity {intensity}: AO {:.3} at the corner .. {:.3} away",
            diag_ao[0],
            diag_ao[diag_ao.len() - 1]
        ));
    }
    Ok(Outcome::new(bad as f64, 0.0, notes.join("; ")))
}

fn angle(a: DVec3, b: DVec3) -> f64 {
    a.normalize_or_zero()
        .dot(b.normalize_or_zero())
        .clamp(-1.0, 1.0)
        .acos()
}

fn refraction(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let n = DVec3::Y;
    let degs = [0.0, 20.0, 41.0, 41.8103149, 42.5, 60.0, 89.0];
    let mut inputs = Vec::new();
    let mut cases = Vec::new();
    for (n1, n2) in [(1.5, 1.0), (1.0, 1.5)] {
        for deg in degs {
            let a = f64::to_radians(deg);
            let d = DVec3::new(a.sin(), -a.cos(), 0.0);
            inputs.push([[d.x, d.y, d.z, n1], [n.x, n.y, n.z, n2]]);
            cases.push((d, n1, n2, deg));
        }
    }
    let spec = ProbeSpec {
        file: "optics.glsl",
        effects: &[Effect::Refraction],
        marcher: &[],
        defines: &[],
        values: &[("uMode", "0")],
    };
    let out = ctx.probe(&spec, &inputs, 2)?;
    let mut worst = 0.0f64;
    let mut bad = 0;
    for ((d, n1, n2, deg), o) in cases.iter().zip(&out) {
        let got = DVec3::new(o[0][0].into(), o[0][1].into(), o[0][2].into());
        let tir = o[0][3] > 0.5;
        bad += usize::from((f64::from(o[1][1]) - 1.0).abs() > 1e-4);
        // At the critical angle itself either answer is right in float32.
        if (deg - 41.8103149).abs() < 1e-3 && *n1 > *n2 {
            continue;
        }
        match exact::refract(*d, n, *n1, *n2) {
            Some(want) => {
                bad += usize::from(tir);
                worst = worst.max(angle(got, want));
            }
            None => {
                bad += usize::from(!tir);
                worst = worst.max(angle(got, exact::reflect(*d, n)));
            }
        }
    }
    // Through a unit glass sphere.
    let offsets = [0.0, 0.2, 0.5, 0.8];
    let rays: Vec<[[f64; 4]; 2]> = offsets
        .iter()
        .map(|b| [[-5.0, *b, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]])
        .collect();
    let spec = ProbeSpec {
        file: "optics.glsl",
        effects: &[Effect::Refraction],
        marcher: &[Marcher::RelativeEps],
        defines: &[],
        values: &[
            ("uMode", "1"),
            ("uScene", "0"),
            ("uIor", "1.5"),
            ("uRelEps", "1e-5"),
        ],
    };
    let out = ctx.probe(&spec, &rays, 2)?;
    let mut sphere_worst = 0.0f64;
    for (b, o) in offsets.iter().zip(&out) {
        let (_, want) =
            exact::through_sphere(DVec3::new(-5.0, *b, 0.0), DVec3::X, DVec3::ZERO, 1.0, 1.5)
                .ok_or("analytic ray missed")?;
        let got = DVec3::new(o[0][0].into(), o[0][1].into(), o[0][2].into());
        sphere_worst = sphere_worst.max(angle(got, want));
        bad += usize::from(o[1][3] < 0.5);
    }
    let error = if bad > 0 {
        f64::INFINITY
    } else {
        worst.max(sphere_worst)
    };
    Ok(Outcome::new(error, 2e-3, format!("Snell/TIR max angle error {worst:.1e} rad over {} directions; through a sphere {sphere_worst:.1e} rad; failures {bad}", cases.len())))
}

fn fresnel(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut inputs = Vec::new();
    let mut want = Vec::new();
    for (n1, n2) in [(1.0, 1.5), (1.5, 1.0), (1.0, 2.4)] {
        for deg in [0.0f64, 30.0, 45.0, 60.0, 80.0, 89.9, 90.0] {
            let a = deg.to_radians();
            let d = DVec3::new(a.sin(), -a.cos(), 0.0);
            inputs.push([[d.x, d.y, d.z, n1], [0.0, 1.0, 0.0, n2]]);
            want.push(exact::schlick(a.cos().max(0.0), n1, n2));
        }
    }
    let spec = ProbeSpec {
        file: "optics.glsl",
        effects: &[Effect::Refraction],
        marcher: &[],
        defines: &[],
        values: &[("uMode", "0")],
    };
    let out = ctx.probe(&spec, &inputs, 2)?;
    let mut worst = 0.0f64;
    let mut outside = 0;
    for (w, o) in want.iter().zip(&out) {
        let f = f64::from(o[1][0]);
        outside += usize::from(!(0.0..=1.0).contains(&f));
        worst = worst.max((f - w).abs());
    }
    let normal = f64::from(out[0][1][0]);
    let error = if outside > 0 { f64::INFINITY } else { worst };
    Ok(Outcome::new(error, 1e-5, format!("{} angles: max |F - Schlick| {worst:.1e}; F(normal, air->glass) = {normal:.5} (0.04 expected); outside [0,1]: {outside}", want.len())))
}
