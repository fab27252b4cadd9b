//! `forward_normals`: a hit's normal by one-sided differences whose centre tap is the
//! march's last evaluation. Checked against exact normals in f64 (a sphere at every
//! incidence, box faces, a sphere 9000 away) and on the hits where no evaluation is there to
//! reuse (the analytic plane, a camera inside), which must fall back to the tetrahedron.

use glam::DVec3;
use marchlab_scene::scene::Marcher;

use super::cases_march::march;
use super::{Case, CaseError, Ctx, Outcome};

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "forward_normals_f64", description: "normals with forward_normals at hits on a unit sphere (incidence from head-on to grazing), on a box's faces and on a sphere of radius 1000 hit at t = 9000 (relative epsilon) vs the exact normals in f64: error = the largest angle error over its bound e kappa (e = 5e-4 max(1, t), kappa the curvature; 1e-5 rad on a face); each normal must cost 3 evaluations", guards: &["forward_normals", "normals"], run: against_f64 },
        Case { name: "forward_normals_fallbacks", description: "hits with no evaluation of their own to reuse — the analytic ground plane below a sphere, the sphere itself, rays starting inside it: the plane's normal is (0, 1, 0) from 4 tetrahedron taps, the sphere's within e times its curvature from 3, the inside hits unit and finite; error = normals off + tap counts off", guards: &["forward_normals", "analytic_planes"], run: fallbacks },
    ]
}

/// What a one-sided difference may be off by at a hit t away on a surface of curvature
/// `kappa`: about e kappa / 2 (e = uNormalEps max(1, t), 5e-4 by default) plus the hit's own
/// offset from the surface; e kappa leaves that margin, and 1e-5 rad is float noise on a
/// flat face.
fn bound(t: f64, kappa: f64) -> f64 {
    (5e-4 * t.max(1.0) * kappa).max(1e-5)
}

const FORWARD: &[Marcher] = &[Marcher::RelativeEps, Marcher::ForwardNormals];

/// The angle between a probe's normal (output 2) and `want`; PI when not finite.
fn angle(o: &[[f32; 4]], want: DVec3) -> f64 {
    let got = DVec3::new(o[2][0].into(), o[2][1].into(), o[2][2].into());
    if !got.is_finite() || got.length() < 0.5 {
        return std::f64::consts::PI;
    }
    got.normalize().dot(want).clamp(-1.0, 1.0).acos()
}

/// Rays at the unit sphere from 4 units away, aimed at impact parameters from 0 to 0.999.
fn sphere_rays() -> Vec<(DVec3, DVec3, f64)> {
    let mut rays = Vec::new();
    for (i, b) in [0.0, 0.3, 0.6, 0.8, 0.9, 0.97, 0.99, 0.999]
        .iter()
        .enumerate()
    {
        let a = i as f64 * 0.9;
        let side = DVec3::new(a.cos(), 0.0, a.sin());
        let o = side * 4.0 + DVec3::new(0.0, 0.3, 0.0);
        let up = side.cross(DVec3::Y).normalize();
        rays.push((o, (up * *b - o).normalize(), 10.0));
    }
    rays
}

fn against_f64(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    // Per marcher (forward, tetrahedron) and surface (unit sphere, box, far sphere): the
    // largest angle error, and forward's largest error over its bound.
    let mut worst = [[0.0f64; 3]; 2];
    let mut ratio = 0.0f64;
    let mut taps_off = 0;
    let mut misses = 0;
    for (m, marcher) in [FORWARD, &[Marcher::RelativeEps][..]].iter().enumerate() {
        // The unit sphere at the origin.
        let rays = sphere_rays();
        let out = march(ctx, marcher, &[], &[("uScene", "0")], &rays)?;
        for ((o, d, _), r) in rays.iter().zip(&out) {
            let p = *o + *d * f64::from(r[0][0]);
            misses += usize::from(r[0][1] < 0.5);
            let e = angle(r, p.normalize());
            worst[m][0] = worst[m][0].max(e);
            ratio = ratio.max(if m == 0 {
                e / bound(r[0][0].into(), 1.0)
            } else {
                0.0
            });
            taps_off += usize::from(m == 0 && r[3][1] != 3.0);
        }
        // A unit box's faces, away from its edges.
        let faces = [DVec3::X, DVec3::NEG_Y, DVec3::Z, DVec3::NEG_X];
        let rays: Vec<_> = faces
            .iter()
            .map(|n| (*n * 3.0 + n.any_orthonormal_vector() * 0.4, -*n, 10.0))
            .collect();
        let out = march(ctx, marcher, &[], &[("uScene", "4")], &rays)?;
        for (n, r) in faces.iter().zip(&out) {
            misses += usize::from(r[0][1] < 0.5);
            let e = angle(r, *n);
            worst[m][1] = worst[m][1].max(e);
            ratio = ratio.max(if m == 0 {
                e / bound(r[0][0].into(), 0.0)
            } else {
                0.0
            });
            taps_off += usize::from(m == 0 && r[3][1] != 3.0);
        }
        // A sphere of radius 1000 hit at t = 9000: the epsilon scales with t.
        let rays: Vec<_> = [0.0, 0.03, 0.07, -0.05]
            .iter()
            .map(|x: &f64| (DVec3::ZERO, DVec3::new(*x, 0.02, -1.0).normalize(), 20000.0))
            .collect();
        let values = [
            ("uScene", "0"),
            ("uSphere", "0,0,-10000,1000"),
            ("uMaxSteps", "512"),
        ];
        let out = march(ctx, marcher, &[], &values, &rays)?;
        for ((o, d, _), r) in rays.iter().zip(&out) {
            let p = *o + *d * f64::from(r[0][0]);
            misses += usize::from(r[0][1] < 0.5);
            let e = angle(r, (p - DVec3::new(0.0, 0.0, -10000.0)).normalize());
            worst[m][2] = worst[m][2].max(e);
            ratio = ratio.max(if m == 0 {
                e / bound(r[0][0].into(), 1e-3)
            } else {
                0.0
            });
            taps_off += usize::from(m == 0 && r[3][1] != 3.0);
        }
    }
    let [f, t] = worst;
    let error = if taps_off + misses > 0 {
        f64::INFINITY
    } else {
        ratio
    };
    Ok(Outcome::new(error, 1.0, format!("forward_normals: worst {ratio:.2} of e times the curvature; unit sphere {:.1e}, box faces {:.1e}, far sphere {:.1e} rad (the tetrahedron's: {:.1e}, {:.1e}, {:.1e}); normals not of 3 taps: {taps_off}; misses: {misses}", f[0], f[1], f[2], t[0], t[1], t[2])))
}

fn fallbacks(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut marcher = FORWARD.to_vec();
    marcher.push(Marcher::AnalyticPlanes);
    // A unit sphere resting 1.5 above the plane y = 0; rays down past it onto the plane,
    // and down onto its top.
    let centre = DVec3::new(0.0, 2.5, 0.0);
    let mut rays = Vec::new();
    for i in 0..8 {
        let a = f64::from(i) * 0.8;
        let o = DVec3::new(5.0 * a.cos(), 6.0, 5.0 * a.sin());
        let ground = DVec3::new(2.0 * (a + 1.0).cos(), 0.0, 2.0 * (a + 1.0).sin());
        rays.push((o, (ground - o).normalize(), 50.0));
        let top = centre + DVec3::new(0.3 * a.cos(), 0.8, 0.3 * a.sin());
        rays.push((o, (top - o).normalize(), 50.0));
    }
    let values = [
        ("uScene", "0"),
        ("uSphere", "0,2.5,0,1"),
        ("uMaxDist", "50"),
    ];
    let out = march(ctx, &marcher, &["PROBE_PLANE"], &values, &rays)?;
    let (mut off, mut plane_hits) = (0usize, 0usize);
    let mut worst = 0.0f64;
    for ((o, d, _), r) in rays.iter().zip(&out) {
        if r[0][1] < 0.5 {
            off += 1;
            continue;
        }
        if r[1][1] > 0.5 {
            plane_hits += 1;
            off += usize::from(angle(r, DVec3::Y) > 1e-5 || r[3][1] != 4.0);
        } else {
            let p = *o + *d * f64::from(r[0][0]);
            let e = angle(r, (p - centre).normalize());
            worst = worst.max(e);
            off += usize::from(e > bound(r[0][0].into(), 1.0) || r[3][1] != 3.0);
        }
    }
    // Rays from inside the sphere: a hit at t = 0 whose normal is still unit and finite.
    let inside: Vec<_> = [
        DVec3::X,
        DVec3::NEG_Y,
        DVec3::new(1.0, 1.0, 1.0).normalize(),
    ]
    .iter()
    .map(|d| (DVec3::new(0.1, 0.2, 0.0), *d, 10.0))
    .collect();
    let out = march(ctx, FORWARD, &[], &[("uScene", "0")], &inside)?;
    let inside_off = out
        .iter()
        .filter(|r| r[0][1] < 0.5 || r[1][3] > 0.5 || (f64::from(r[2][3]) - 1.0).abs() > 1e-4)
        .count();
    let error = (off + inside_off) as f64;
    Ok(Outcome::new(error, 0.0, format!("{plane_hits} analytic-plane hits and {} sphere hits (worst {worst:.1e} rad), {} rays from inside: {} off", rays.len() - plane_hits, inside.len(), off + inside_off)))
}
