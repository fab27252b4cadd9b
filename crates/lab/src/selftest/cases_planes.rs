//! `analytic_planes`: the ground plane intersected exactly must give the hits the plain
//! marcher finds with the plane in the field, objects that stand in it included, and no hit
//! past the far plane.

use glam::DVec3;

use super::{Case, CaseError, Ctx, Outcome};
use marchlab_scene::scene::Marcher;

pub fn cases() -> Vec<Case> {
    vec![Case { name: "analytic_planes_field", description: "rays at the ground just in front of and beside poles that stand in it (and below it), grazing rays and rays whose far plane ends before the ground, with analytic_planes (and with relative_eps) vs the plain marcher with the plane in its field: the same hit within 3 hit thresholds, flagged as the plane exactly when it is one; error = rays that differ", guards: &["analytic_planes"], run: plane_vs_field }]
}

fn rays() -> Vec<(DVec3, DVec3, f64)> {
    let o = DVec3::new(0.03, 0.35, 0.5);
    let mut rays = Vec::new();
    for i in 0..11 {
        let x = -1.0 + 0.2 * f64::from(i);
        for (dx, dz) in [
            (0.0, 0.004),
            (0.0, 0.012),
            (0.006, 0.0),
            (-0.005, -0.002),
            (0.0, 0.03),
        ] {
            let ground = DVec3::new(x + dx, 0.0, -3.0 + dz);
            rays.push((o, (ground - o).normalize(), 20.0));
        }
    }
    for a in [0.1, 0.03, 0.01, 3e-3] {
        let d = DVec3::new(0.15, -f64::sin(a), -1.0).normalize();
        rays.push((o, d, 400.0));
        // The ground lies at 0.35 / sin(a) along it: a far plane before that misses.
        rays.push((o, d, 0.2 / f64::sin(a)));
    }
    rays
}

fn plane_vs_field(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let rays = rays();
    let values = &[("uScene", "11"), ("uMaxSteps", "2048")];
    let mut wrong = Vec::new();
    let mut compared = 0;
    for base in [&[][..], &[Marcher::RelativeEps]] {
        let mut with = base.to_vec();
        with.push(Marcher::AnalyticPlanes);
        let plain = super::cases_march::march(ctx, base, &["PROBE_PLANE"], values, &rays)?;
        let exact = super::cases_march::march(ctx, &with, &["PROBE_PLANE"], values, &rays)?;
        for (i, ((o, d, _), (p, e))) in rays.iter().zip(plain.iter().zip(&exact)).enumerate() {
            if p[0][2] > 0.5 {
                continue; // the plain marcher ran out of steps
            }
            compared += 1;
            let (tp, te) = (f64::from(p[0][0]), f64::from(e[0][0]));
            let (hp, he) = (p[0][1] > 0.5, e[0][1] > 0.5);
            let threshold = if base.is_empty() {
                1e-3
            } else {
                1e-4 * tp.max(1e-3)
            };
            let on_plane = hp && (o.y + d.y * tp).abs() < 2.0 * threshold + 1e-4;
            let same = hp == he
                && (!hp
                    || (tp - te).abs() <= 3.0 * threshold / d.y.abs().clamp(1e-3, 1.0) + 1e-5 * tp);
            if !same || (he && (e[1][1] > 0.5) != on_plane) {
                wrong.push(format!(
                    "ray {i}: plain hit {hp} t {tp:.5}, analytic hit {he} t {te:.5} plane {}",
                    e[1][1] > 0.5
                ));
            }
        }
    }
    let detail = format!(
        "{compared} rays compared; {}",
        if wrong.is_empty() {
            "all agree".to_string()
        } else {
            wrong.join("; ")
        }
    );
    Ok(Outcome::new(wrong.len() as f64, 0.0, detail))
}
