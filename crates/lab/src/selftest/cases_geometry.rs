//! Cases 1 and 16: every primitive against its exact f64 distance; non-uniform scale stays
//! a bound.

use super::CaseError;
use glam::DVec3;

use super::primitives::{Exact, PRIMITIVES};
use super::probe::ProbeSpec;
use super::{Case, Ctx, Outcome};
use crate::exact::{self, Lcg};

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "primitives", description: "every SDF vs its exact f64 distance at random, surface, edge and corner points; error = max |d_gpu - d_exact| / max(1, |p|)", guards: &["primitives"], run: primitives },
        Case { name: "nonuniform_scale", description: "non-uniform scale of a sphere vs the exact ellipsoid distance; error = max overestimate (d_gpu - d_exact), must never be positive beyond float rounding", guards: &["transforms"], run: nonuniform_scale },
    ]
}

/// The probe's primitives but the hex prism, which has a case of its own (`hex_prism`).
fn prims() -> &'static [Exact] {
    &PRIMITIVES[..PRIMITIVES.len() - 1]
}

fn sample_points(rng: &mut Lcg) -> Vec<DVec3> {
    let mut pts: Vec<DVec3> = (0..160).map(|_| rng.point(2.0)).collect();
    // Near the surfaces, edges and corners of the shapes above.
    for s in [1.0, 1.0 + 1e-3, 1.0 - 1e-3] {
        pts.push(DVec3::new(1.0, 0.5, 0.25) * s);
        pts.push(DVec3::new(1.0, -0.5, 0.0) * s);
        pts.push(DVec3::new(1.0, 0.0, 0.0) * s);
        pts.push(DVec3::new(0.0, -1.0, 0.5) * s);
        pts.push(DVec3::new(0.5, 0.5, 0.0) * s);
        pts.push(DVec3::new(0.0, 0.0, 1.25) * s);
    }
    pts.extend((0..40).map(|_| rng.point(1.0).normalize()));
    pts.push(DVec3::ZERO);
    pts
}

fn primitives(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rng = Lcg(7);
    let pts = sample_points(&mut rng);
    let inputs: Vec<[[f64; 4]; 2]> = pts
        .iter()
        .map(|p| [[p.x, p.y, p.z, 0.0], [0.0; 4]])
        .collect();
    let (mut worst, mut worst_rel, mut at) = (0.0f64, 0.0f64, String::new());
    let mut bad = 0;
    for (id, name, f) in prims() {
        let prim = id.to_string();
        let spec = ProbeSpec {
            file: "primitives.glsl",
            effects: &[],
            marcher: &[],
            defines: &[],
            values: &[("uPrim", &prim)],
        };
        let out = ctx.probe(&spec, &inputs, 1)?;
        for (p, o) in pts.iter().zip(&out) {
            // Compare with the f32-rounded point the GPU saw.
            let p32 = p.as_vec3().as_dvec3();
            let want = f(p32);
            let got = f64::from(o[0][0]);
            bad += usize::from(o[0][1] > 0.5);
            let err = (got - want).abs() / p32.length().max(1.0);
            if err > worst {
                worst = err;
                at = format!("{name} at {p32:.3}: {got:.7} vs {want:.7}");
            }
            if want.abs() > 1e-3 {
                worst_rel = worst_rel.max((got - want).abs() / want.abs());
            }
        }
    }
    let error = if bad > 0 { f64::INFINITY } else { worst };
    Ok(Outcome::new(error, 2e-6, format!("{} primitives x {} points; worst {at}; max relative error {worst_rel:.2e}; NaN/Inf: {bad}", prims().len(), pts.len())))
}

fn nonuniform_scale(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let s = DVec3::new(1.0, 0.5, 0.25);
    let mut rng = Lcg(11);
    let pts: Vec<DVec3> = (0..256).map(|_| rng.point(2.0)).collect();
    let inputs: Vec<[[f64; 4]; 2]> = pts
        .iter()
        .map(|p| [[p.x, p.y, p.z, 0.0], [0.0; 4]])
        .collect();
    let spec = ProbeSpec {
        file: "primitives.glsl",
        effects: &[],
        marcher: &[],
        defines: &[],
        values: &[("uPrim", "9")],
    };
    let out = ctx.probe(&spec, &inputs, 1)?;
    let (mut over, mut sign_errors, mut tightness) = (f64::NEG_INFINITY, 0, 0.0f64);
    for (p, o) in pts.iter().zip(&out) {
        let p32 = p.as_vec3().as_dvec3();
        let want = exact::ellipsoid(p32, s);
        let got = f64::from(o[0][0]);
        if want < 0.0 {
            sign_errors += usize::from(got > 1e-6);
            continue;
        }
        over = over.max(got - want);
        tightness = tightness.max(1.0 - got / want.max(1e-9));
    }
    let error = if sign_errors > 0 {
        f64::INFINITY
    } else {
        over.max(0.0)
    };
    Ok(Outcome::new(error, 1e-6, format!("{} points; max overestimate {over:.2e}; bound is at most {:.0}% below the exact distance; inside/outside sign errors {sign_errors}", pts.len(), tightness * 100.0)))
}
