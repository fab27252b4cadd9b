//! Hits lie on the surface, from outside: where a relaxed march or a cone pre-pass start
//! reports a hit, the scene's distance in f64 at that point is between 0 (f32 rounding
//! aside) and the hit threshold. Landing inside and calling it a hit (a relaxed step that
//! overshot within the threshold; a cone start that grew past its sphere) is a hit at the
//! wrong place that a comparison of hit distances on the same surface does not see.

use glam::DVec3;

use super::cases_relax::{threshold, RELAXED};
use super::{Case, CaseError, Ctx, Outcome};
use marchlab_scene::scene::Marcher;

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "relax_hits_on_surface", description: "overrelax (omega 1.9) and auto_relax, each with and without relative_eps: the thin-feature rays and oblique rays at a plane from heights 3e-3..3 at slopes 0.50..0.99 (where a relaxed step lands just below it): the f64 distance of every hit point to the exact scene; error = hits inside (below -4e-6 (1 + t)) or beyond the hit threshold", guards: &["overrelax", "auto_relax"], run: relax_hits_on_surface },
        Case { name: "cone_prepass_starts_outside", description: "a plane seen almost along its normal at 96x72 (cone tiles 8x8, half-angle 0.115 rad; tiles within 0.23 rad of the normal are where a cone grown past its sphere reaches behind the plane): with the cone pre-pass every pixel's hit point lies outside the plane within the hit threshold, in f64 (a start that grew past its sphere lies behind the plane, and the pixel hits there); error = pixels whose hit is inside or beyond the threshold", guards: &["cone_prepass"], run: cone_starts_outside },
    ]
}

/// The f64 distance to probe scene 11 (scenes.glsl) with its plane y = 0: exact at the
/// surfaces the rays hit (the poles' ends, a bound, are not hit).
fn scene11(p: DVec3) -> f64 {
    let mut q = p - DVec3::new(0.0, 0.0, -3.0);
    q.x -= 0.2 * (q.x / 0.2).round().clamp(-5.0, 5.0);
    let pole = (q.x.hypot(q.z) - 0.003).max(p.y.abs() - 1.0);
    let bead = (q - DVec3::new(0.0, -0.5, 0.3)).length() - 0.004;
    let b = (p - DVec3::new(0.0, 1.3, -4.0)).abs() - DVec3::new(1.5, 0.002, 1.0);
    let slab = b.max(DVec3::ZERO).length() + b.x.max(b.y).max(b.z).min(0.0);
    pole.min(bead).min(slab).min(p.y)
}

/// Oblique rays at the plane y = 0 from height h with downward slope s: the first relaxed
/// step (1.9 h) lands h (1.9 s - 1) below it, within the threshold for s just over 1 / 1.9.
fn oblique_rays() -> Vec<(DVec3, DVec3, f64)> {
    let mut rays = Vec::new();
    for h in [3e-3, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0] {
        for k in 0..50 {
            let s = 0.5 + 0.01 * f64::from(k);
            let dir = DVec3::new((1.0 - s * s).sqrt(), -s, 0.0);
            rays.push((DVec3::new(0.05, h, 1.0), dir, 50.0));
        }
    }
    rays
}

/// Whether a hit with f64 distance `d` at `t` lies outside within `thr`.
fn on_surface(d: f64, t: f64, thr: f64) -> bool {
    let tol = 4e-6 * (1.0 + t);
    d >= -tol && d <= thr + tol
}

fn relax_hits_on_surface(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut rays = super::cases_relax::rays();
    rays.extend(oblique_rays());
    let values = [("uScene", "11"), ("uOmega", "1.9"), ("uMaxSteps", "1024")];
    let (mut bad, mut hits) = (Vec::new(), 0usize);
    let mut worst = 0.0f64;
    for relaxed in RELAXED {
        let out = super::cases_march::march(ctx, relaxed, &["PROBE_PLANE"], &values, &rays)?;
        for (i, (r, (o, dir, _))) in out.iter().zip(&rays).enumerate() {
            if r[0][1] < 0.5 {
                continue;
            }
            hits += 1;
            let t = f64::from(r[0][0]);
            let d = scene11(*o + *dir * t);
            worst = worst.min(d);
            if !on_surface(d, t, threshold(relaxed, t)) {
                bad.push(format!(
                    "{} ray {i}: d = {d:.3e} at t = {t:.5}",
                    marchlab_scene::scene::join(relaxed, "+")
                ));
            }
        }
    }
    let detail = format!(
        "{hits} hits over {} configurations, the deepest at d = {worst:.2e}; {}",
        RELAXED.len(),
        if bad.is_empty() {
            "all on the surface from outside".to_string()
        } else {
            bad.iter().take(6).cloned().collect::<Vec<_>>().join("; ")
        }
    );
    Ok(Outcome::new(bad.len() as f64, 0.0, detail))
}

fn cone_starts_outside(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let file = crate::selftest::mutants::library_root(ctx.project).join("probes/tilted_scene.glsl");
    let mut config = marchlab_scene::scene::SceneConfig::from_shader(&file);
    // Looking almost straight at the plane: the tiles near the middle meet it within
    // 2 tan(a) of its normal, where a cone start past its sphere reaches behind it.
    config.camera.position = DVec3::new(0.0, 3.0, 0.0);
    config.camera.yaw = -56.3;
    config.camera.pitch = -70.6;
    config.marcher = vec![Marcher::ConePrepass];
    let size = (96, 72);
    let map = crate::metric::rays_at(ctx.engine, ctx.project, &config, size, [0.0, 0.0])
        .map_err(|e| CaseError(e.to_string()))?;
    let cam = config.render_camera();
    let n = DVec3::new(0.3, 1.0, 0.2).normalize();
    let (mut bad, mut hits) = (0usize, 0usize);
    let mut worst = 0.0f64;
    for (i, t) in map.t.iter().enumerate() {
        if *t < 0.0 {
            continue;
        }
        hits += 1;
        let (x, y) = ((i as u32) % size.0, (i as u32) / size.0);
        let t = f64::from(*t);
        let p = cam.position + cam.pixel_ray((x, y), size) * t;
        let d = p.dot(n) + 1.0;
        worst = worst.min(d);
        bad += usize::from(!on_surface(d, t, 1e-3));
    }
    Ok(Outcome::new(
        bad as f64,
        0.0,
        format!("{bad} of {hits} hits off the surface; the deepest at d = {worst:.2e}"),
    ))
}
