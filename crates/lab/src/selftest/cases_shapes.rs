//! Cases 20-24: the shapes the primitives case does not reach — interiors of every exact
//! primitive, the hex prism, the ellipsoid bound, uniform scale by 1e-3 and 1e3,
//! repetition cells — and normals at cusps.

use super::CaseError;
use glam::DVec3;
use marchlab_scene::scene::Effect;

use super::primitives::PRIMITIVES;
use super::probe::ProbeSpec;
use super::{Case, Ctx, Outcome};
use crate::exact::{self, Lcg};

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "primitive_interiors", description: "points well inside every exact primitive: the distance is negative and equals the exact one; error = max |d_gpu - d_exact| / max(1, |p|), infinite on a sign error", guards: &["primitives"], run: interiors },
        Case { name: "hex_prism", description: "the hex prism vs an exact f64 distance from the hexagon's edges, inside and outside; error = max |d_gpu - d_exact| / max(1, |p|)", guards: &["primitives"], run: hex_prism },
        Case { name: "ellipsoid_bound", description: "sdEllipsoid vs the exact ellipsoid distance: a bound must never overestimate outside and must be negative inside; error = max overestimate", guards: &["primitives"], run: ellipsoid },
        Case { name: "scaled_uniform", description: "a box scaled uniformly by 1e-3 and 1e3 (distance multiplied back) vs the exact scaled box; error = max |d_gpu - d_exact| / (s max(1, |p| / s))", guards: &["primitives"], run: scaled_uniform },
        Case { name: "repetition_cells", description: "spheres repeated every 2 units vs the exact distance to the nearest lattice sphere; error = max |d_gpu - d_exact|", guards: &["transforms"], run: repetition },
        Case { name: "cusp_normals", description: "normals at a cone apex and octahedron vertices and edges (gradient undefined): finite and unit length; error = max | |n| - 1 |, infinite on NaN", guards: &["normals"], run: cusp_normals },
    ]
}

fn spec(prim: &str) -> [(&'static str, String); 1] {
    [("uPrim", prim.to_string())]
}

/// Run the primitives probe for `prim` at `pts`: (distance, NaN flag) per point.
fn distances(ctx: &mut Ctx, prim: u32, pts: &[DVec3]) -> Result<Vec<(f64, bool)>, CaseError> {
    let inputs: Vec<[[f64; 4]; 2]> = pts
        .iter()
        .map(|p| [[p.x, p.y, p.z, 0.0], [0.0; 4]])
        .collect();
    let v = spec(&prim.to_string());
    let values: Vec<(&str, &str)> = v.iter().map(|(k, s)| (*k, s.as_str())).collect();
    let probe = ProbeSpec {
        file: "primitives.glsl",
        effects: &[],
        marcher: &[],
        defines: &[],
        values: &values,
    };
    let out = ctx.probe(&probe, &inputs, 1)?;
    Ok(out
        .iter()
        .map(|o| (f64::from(o[0][0]), o[0][1] > 0.5))
        .collect())
}

/// The f32 point the GPU sees.
fn f32p(p: DVec3) -> DVec3 {
    p.as_vec3().as_dvec3()
}

fn interiors(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let (mut worst, mut at, mut sign_errors, mut total) = (0.0f64, String::new(), 0, 0);
    for (id, name, f) in PRIMITIVES {
        let mut rng = Lcg(100 + u64::from(*id));
        let pts: Vec<DVec3> = (0..4000)
            .map(|_| f32p(rng.point(1.5)))
            .filter(|p| f(*p) < -0.01)
            .take(40)
            .collect();
        if pts.len() < 10 {
            return Err(format!("{name}: only {} interior sample points", pts.len()).into());
        }
        total += pts.len();
        for (p, (got, nan)) in pts.iter().zip(distances(ctx, *id, &pts)?) {
            let want = f(*p);
            sign_errors += usize::from(nan || got >= 0.0);
            let err = (got - want).abs() / p.length().max(1.0);
            if err > worst {
                worst = err;
                at = format!("{name} at {p:.3}: {got:.6} vs {want:.6}");
            }
        }
    }
    let error = if sign_errors > 0 {
        f64::INFINITY
    } else {
        worst
    };
    Ok(Outcome::new(
        error,
        2e-6,
        format!(
            "{} primitives, {total} interior points; sign errors {sign_errors}; worst {at}",
            PRIMITIVES.len()
        ),
    ))
}

fn hex_prism(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rng = Lcg(31);
    let mut pts: Vec<DVec3> = (0..300).map(|_| f32p(rng.point(1.2))).collect();
    // On and near the faces, edges and vertices.
    let c = 0.6 / 3f64.sqrt();
    for s in [1.0, 1.0 + 1e-3, 1.0 - 1e-3] {
        for p in [
            DVec3::new(0.0, 0.6, 0.0),
            DVec3::new(2.0 * c, 0.0, 0.1),
            DVec3::new(c, 0.6, 0.4),
            DVec3::new(0.1, 0.2, 0.4),
            DVec3::new(0.3, -0.3, -0.4),
        ] {
            pts.push(f32p(p * s));
        }
    }
    let (mut worst, mut at, mut bad) = (0.0f64, String::new(), 0);
    for (p, (got, nan)) in pts.iter().zip(distances(ctx, 10, &pts)?) {
        let want = exact::hexprism(*p, 0.6, 0.4);
        bad += usize::from(nan);
        let err = (got - want).abs() / p.length().max(1.0);
        if err > worst {
            worst = err;
            at = format!("at {p:.3}: {got:.6} vs {want:.6}");
        }
    }
    let error = if bad > 0 { f64::INFINITY } else { worst };
    Ok(Outcome::new(
        error,
        2e-6,
        format!("{} points; worst {at}; NaN {bad}", pts.len()),
    ))
}

fn ellipsoid(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let s = DVec3::new(1.0, 0.5, 0.25);
    let mut rng = Lcg(41);
    let pts: Vec<DVec3> = (0..400).map(|_| f32p(rng.point(2.0))).collect();
    let (mut over, mut sign_errors) = (f64::NEG_INFINITY, 0);
    for (p, (got, nan)) in pts.iter().zip(distances(ctx, 11, &pts)?) {
        let want = exact::ellipsoid(*p, s);
        if nan || (want < 0.0 && got > 1e-6) || (want > 1e-4 && got <= 0.0) {
            sign_errors += 1;
            continue;
        }
        if want > 0.0 {
            over = over.max(got - want);
        }
    }
    let error = if sign_errors > 0 {
        f64::INFINITY
    } else {
        over.max(0.0)
    };
    Ok(Outcome::new(
        error,
        1e-6,
        format!(
            "{} points; max overestimate {over:.2e}; sign errors {sign_errors}",
            pts.len()
        ),
    ))
}

fn scaled_uniform(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let b = DVec3::new(1.0, 0.5, 0.25);
    let mut worst = 0.0f64;
    let mut notes = Vec::new();
    for (prim, scale) in [(12, 1e-3), (13, 1e3)] {
        let mut rng = Lcg(51);
        let pts: Vec<DVec3> = (0..200).map(|_| f32p(rng.point(2.0) * scale)).collect();
        let mut w = 0.0f64;
        for (p, (got, nan)) in pts.iter().zip(distances(ctx, prim, &pts)?) {
            let want = exact::boxd(*p, b * scale);
            let err = if nan {
                f64::INFINITY
            } else {
                (got - want).abs() / (scale * (p.length() / scale).max(1.0))
            };
            w = w.max(err);
        }
        notes.push(format!("scale {scale:e}: {w:.2e}"));
        worst = worst.max(w);
    }
    Ok(Outcome::new(worst, 2e-6, notes.join(", ")))
}

fn repetition(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rng = Lcg(61);
    let pts: Vec<DVec3> = (0..400).map(|_| f32p(rng.point(5.0))).collect();
    let (mut worst, mut at) = (0.0f64, String::new());
    for (p, (got, nan)) in pts.iter().zip(distances(ctx, 14, &pts)?) {
        // Nearest sphere: the nearest lattice point 2k on every axis.
        let centre = (*p / 2.0).round() * 2.0;
        let want = (*p - centre).length() - 0.5;
        let err = if nan {
            f64::INFINITY
        } else {
            (got - want).abs()
        };
        if err > worst {
            worst = err;
            at = format!("at {p:.3}: {got:.6} vs {want:.6}");
        }
    }
    Ok(Outcome::new(
        worst,
        1e-5,
        format!("{} points; worst {at}", pts.len()),
    ))
}

fn cusp_normals(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let cases: [(&str, Vec<DVec3>); 2] = [
        (
            "7",
            vec![
                DVec3::ZERO,
                DVec3::new(0.0, 1e-6, 0.0),
                DVec3::new(0.5, -1.0, 0.0),
            ],
        ),
        (
            "8",
            vec![
                DVec3::X,
                DVec3::Y,
                DVec3::new(0.0, 0.0, -1.0),
                DVec3::new(0.5, 0.5, 0.0),
                DVec3::new(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0),
            ],
        ),
    ];
    let (mut worst, mut nan) = (0.0f64, 0);
    for (scene, pts) in cases {
        let inputs: Vec<[[f64; 4]; 2]> = pts
            .iter()
            .map(|p| [[p.x, p.y, p.z, 0.01], [0.0, 1.0, 0.0, 1.0]])
            .collect();
        let probe = ProbeSpec {
            file: "shading.glsl",
            effects: &[Effect::SoftShadows, Effect::Ao],
            marcher: &[],
            defines: &[],
            values: &[("uScene", scene)],
        };
        let out = ctx.probe(&probe, &inputs, 2)?;
        for o in &out {
            let len = f64::from(o[1][3]);
            if !len.is_finite() || o[0][3] > 0.5 {
                nan += 1;
            } else {
                worst = worst.max((len - 1.0).abs());
            }
        }
    }
    let error = if nan > 0 { f64::INFINITY } else { worst };
    Ok(Outcome::new(error, 1e-3, format!("cone apex and base rim, octahedron vertices, edge and face centre: max | |n| - 1 | {worst:.2e}, NaN {nan}")))
}
