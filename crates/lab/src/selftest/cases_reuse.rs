//! depth_reuse: a later refinement sample starts where the first sample proved its pixel's
//! cone empty. Each case draws that first sample at pixel centres, then a later one at the
//! window's jitters and at the pixel's corners (farthest from the cone's axis), and compares
//! every ray with the plain marcher's at the same jitter.

use glam::DVec3;

use super::{Case, CaseError, Ctx, Outcome};
use crate::metric::{later_sample_rays, rays_at};
use marchlab_scene::scene::{Marcher, SceneConfig, View};
use marchlab_shader::UniformValue;

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "depth_reuse_thin_features", description: "poles a tenth of a pixel wide and a sheet a twentieth of a pixel thick, turned 30 degrees with its edge between pixel centres, in front of a far wall (80x60, three views): a later sample with depth_reuse (at six window jitters and the four corners) ends no ray past the plain marcher's hit at the same jitter (one it also makes at half the threshold); error = such rays", guards: &["depth_reuse"], run: thin_features },
        Case { name: "depth_reuse_appearing_surface", description: "a thin strip appears in front of the poles between the first sample (time 0) and a later one (time 1): the later sample sees it wherever the plain marcher does (the kept distances are of another image); error = rays that pass it", guards: &["depth_reuse"], run: appearing_surface },
        Case { name: "depth_reuse_step_budget", description: "a ground plane seen at a grazing angle with 24 steps per ray, so most far rays run out: a later sample with depth_reuse resumes the first sample's march and runs out about where the plain marcher does (its count resumes at the steps the centre ray took to the proof it starts from, not its own; a fresh budget differs on far more rays: mutant reuse_fresh_budget); error = share of rays (percent) whose hit or miss differs from the plain marcher's at the same jitter, tolerance 3", guards: &["depth_reuse"], run: step_budget },
    ]
}

const SIZE: (u32, u32) = (80, 60);

/// The later samples' jitters: the window's first six and the pixel's corners.
fn jitters() -> Vec<[f32; 2]> {
    let mut j: Vec<[f32; 2]> = (1..7).map(marchlab_render::refine::jitter).collect();
    j.extend([[0.49, 0.49], [-0.49, 0.49], [0.49, -0.49], [-0.49, -0.49]]);
    j
}

/// `file` (under shaders/) seen from `position` at `pitch` degrees, plain, normals view.
pub(super) fn probe(ctx: &Ctx, file: &str, position: DVec3, pitch: f64) -> SceneConfig {
    let file = crate::selftest::mutants::library_root(ctx.project).join(file);
    let mut c = SceneConfig::from_shader(&file);
    c.camera.position = position;
    c.camera.pitch = pitch;
    c.view = View::Normals;
    c
}

pub(super) fn with_reuse(plain: &SceneConfig) -> SceneConfig {
    let mut c = plain.clone();
    c.marcher.push(Marcher::DepthReuse);
    c
}

fn err(e: impl std::fmt::Display) -> CaseError {
    CaseError(e.to_string())
}

/// Rays the plain marcher sees hit (at `tight`'s half threshold too, there) that the later sample
/// misses or ends beyond by over 2 pixel footprints; and the plain hits.
pub(super) fn skipped(
    plain: &[f32],
    tight: &[f32],
    later: &[f32],
    footprint_per_t: f64,
) -> (usize, usize) {
    let mut skipped = 0;
    let mut hits = 0;
    for ((t0, tt), t1) in plain.iter().zip(tight).zip(later) {
        let footprint = f64::from(*t0) * footprint_per_t;
        // A ray passing a pole closer than the hit threshold hits it or not by a hair: only
        // hits the plain marcher also makes, on the same surface, at half the threshold.
        if *t0 < 0.0 || *tt < 0.0 || f64::from((*tt - *t0).abs()) > 2.0 * footprint {
            continue;
        }
        hits += 1;
        if *t1 < 0.0 || f64::from(*t1 - *t0) > 2.0 * footprint {
            skipped += 1;
        }
    }
    (skipped, hits)
}

/// [`skipped`] for a later sample of `first` drawn as `later`, at every jitter.
fn skipped_over_jitters(
    ctx: &mut Ctx,
    first: &SceneConfig,
    later: &SceneConfig,
) -> Result<(usize, usize), CaseError> {
    let mut tight = later.clone();
    tight
        .values
        .insert("uHitEps".into(), UniformValue::Float(0.0005));
    let (reuse_first, reuse_later) = (with_reuse(first), with_reuse(later));
    let (mut s, mut h) = (0, 0);
    for j in jitters() {
        let a = rays_at(ctx.engine, ctx.project, later, SIZE, j).map_err(err)?;
        let b = rays_at(ctx.engine, ctx.project, &tight, SIZE, j).map_err(err)?;
        let c = later_sample_rays(
            ctx.engine,
            ctx.project,
            [&reuse_first, &reuse_later],
            SIZE,
            j,
        )
        .map_err(err)?;
        let (ds, dh) = skipped(&a.t, &b.t, &c.t, a.footprint_per_t);
        s += ds;
        h += dh;
    }
    Ok((s, h))
}

fn thin_features(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let views = [
        (DVec3::new(0.0, 0.0, 3.0), 0.0),
        (DVec3::new(0.31, 0.17, 2.6), 2.0),
        (DVec3::new(-0.22, -0.3, 3.4), -3.0),
    ];
    let (mut skipped, mut hits) = (0, 0);
    let mut notes = Vec::new();
    for (position, pitch) in views {
        let plain = probe(ctx, "probes/reuse_scene.glsl", position, pitch);
        let (s, h) = skipped_over_jitters(ctx, &plain, &plain)?;
        if s > 0 {
            notes.push(format!("view at {position}: {s} of {h}"));
        }
        skipped += s;
        hits += h;
    }
    let detail = format!(
        "{} views x {} jitters: {skipped} of {hits} hits skipped{}",
        views.len(),
        jitters().len(),
        if notes.is_empty() {
            String::new()
        } else {
            format!(" ({})", notes.join("; "))
        }
    );
    Ok(Outcome::new(skipped as f64, 0.0, detail))
}

fn appearing_surface(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let before = probe(
        ctx,
        "probes/reuse_scene.glsl",
        DVec3::new(0.0, 0.0, 3.0),
        0.0,
    );
    let mut after = before.clone();
    after.time = 1.0;
    let (skipped, hits) = skipped_over_jitters(ctx, &before, &after)?;
    Ok(Outcome::new(
        skipped as f64,
        0.0,
        format!("{skipped} of {hits} hits at time 1 skipped"),
    ))
}

fn step_budget(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut plain = probe(
        ctx,
        "probes/thin_scene.glsl",
        DVec3::new(0.0, -0.8, 6.0),
        -2.0,
    );
    plain
        .values
        .insert("uMaxSteps".into(), UniformValue::Int(24));
    let reuse = with_reuse(&plain);
    let (mut differ, mut rays) = (0usize, 0usize);
    for j in jitters() {
        let a = rays_at(ctx.engine, ctx.project, &plain, SIZE, j).map_err(err)?;
        let c =
            later_sample_rays(ctx.engine, ctx.project, [&reuse, &reuse], SIZE, j).map_err(err)?;
        differ +=
            a.t.iter()
                .zip(&c.t)
                .filter(|(t0, t1)| (**t0 >= 0.0) != (**t1 >= 0.0))
                .count();
        rays += c.t.len();
    }
    let pct = 100.0 * differ as f64 / rays.max(1) as f64;
    Ok(Outcome::new(
        pct,
        3.0,
        format!("{differ} of {rays} rays hit where the plain marcher misses or miss where it hits ({pct:.2} %)"),
    ))
}
