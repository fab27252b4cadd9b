//! depth_reuse while moving: a moving frame's rays start from the last moving frame's cones
//! (main.glsl, `movingStart`). Each case draws two moving frames through the window's
//! temporal pipeline (last frame at one camera and time, this one after a move) and compares
//! this frame's primary rays with the plain marcher's at the same camera, time and jitter.

use glam::DVec3;

use super::cases_reuse::{probe, skipped, with_reuse};
use super::{Case, CaseError, Ctx, Outcome};
use crate::metric::{ray_map, rays_at, RayMap};
use marchlab_render::engine::passes::Targets;
use marchlab_render::engine::FrameClock;
use marchlab_render::temporal::{moving_frame, Temporal};
use marchlab_scene::scene::SceneConfig;
use marchlab_shader::UniformValue;

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "depth_reuse_moving_thin_features", description: "the poles (a tenth of a pixel wide) and the turned thin sheet before the far wall, seen in two moving frames (80x60 scene samples) with the camera stepped sideways, forwards and turned between them — the wall coming out from behind the sheet and poles (disocclusions): this frame's rays with depth_reuse end none past the plain marcher's hit (one it also makes at half the threshold); error = such rays", guards: &["depth_reuse"], run: thin_features },
        Case { name: "depth_reuse_moving_appearing_surface", description: "a thin strip appears in the open before the far wall between two moving frames (time 0, then 1, the camera stepped sideways; last frame's cones reach past where it appears): this frame sees it wherever the plain marcher does (those cones are of another field); error = rays that pass it", guards: &["depth_reuse"], run: appearing_surface },
    ]
}

const SIZE: (u32, u32) = (80, 60);

fn err(e: impl std::fmt::Display) -> CaseError {
    CaseError(e.to_string())
}

/// This moving frame's rays after `last` (both with depth_reuse), and its jitter.
fn moving_rays(
    ctx: &mut Ctx,
    [last, this]: [&SceneConfig; 2],
) -> Result<(RayMap, [f32; 2]), CaseError> {
    let normals = |c: &SceneConfig| {
        let mut c = with_reuse(c);
        c.view = marchlab_scene::scene::View::Normals;
        c
    };
    let (last, this) = (normals(last), normals(this));
    ctx.engine.load(ctx.project, &this).map_err(err)?;
    let gl = ctx.engine.gl.clone();
    let mut targets = Targets::default();
    targets
        .ensure(
            &gl,
            &marchlab_render::progressive::specs(0.5),
            [SIZE.0 * 2, SIZE.1 * 2],
        )
        .map_err(err)?;
    let mut temporal = Temporal::new(&gl).map_err(err)?;
    let frames = (|| {
        moving_frame(
            ctx.engine,
            &targets,
            &mut temporal,
            &last,
            FrameClock::default(),
        )?;
        let jitter = temporal.jitter();
        moving_frame(
            ctx.engine,
            &targets,
            &mut temporal,
            &this,
            FrameClock::default(),
        )?;
        Ok::<_, marchlab_gpu::GlError>(jitter)
    })();
    let read = targets
        .get("scene")
        .map(|s| (s.read_stats(&gl), s.read_color_f32(&gl)));
    temporal.delete(&gl);
    targets.delete(&gl);
    let jitter = frames.map_err(err)?;
    let (stats, color) = read.ok_or_else(|| err("no scene target"))?;
    Ok((ray_map(&this, SIZE, &stats, &color), jitter))
}

/// Plain hits (also at half the threshold) this moving frame ends past, and the plain hits.
/// Past by half a pixel's footprint: a start past a surface ends at least the camera's move
/// beyond it, and the moves here are a few footprints.
fn skipped_after(
    ctx: &mut Ctx,
    last: &SceneConfig,
    this: &SceneConfig,
) -> Result<(usize, usize), CaseError> {
    let (moving, jitter) = moving_rays(ctx, [last, this])?;
    let plain = rays_at(ctx.engine, ctx.project, this, SIZE, jitter).map_err(err)?;
    let mut tight = this.clone();
    tight
        .values
        .insert("uHitEps".into(), UniformValue::Float(0.0005));
    let tight = rays_at(ctx.engine, ctx.project, &tight, SIZE, jitter).map_err(err)?;
    Ok(skipped(
        &plain.t,
        &tight.t,
        &moving.t,
        plain.footprint_per_t / 4.0,
    ))
}

fn thin_features(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let last = probe(
        ctx,
        "probes/reuse_scene.glsl",
        DVec3::new(0.0, 0.0, 3.0),
        0.0,
    );
    let moves = [
        ("sideways", DVec3::new(0.03, 0.0, 3.0), 0.0, 0.0),
        ("forwards", DVec3::new(0.0, 0.01, 2.98), 0.0, 0.5),
        ("turned", DVec3::new(-0.08, 0.0, 3.05), 1.5, -0.5),
    ];
    let (mut skipped, mut hits) = (0, 0);
    let mut notes = Vec::new();
    for (name, position, yaw, pitch) in moves {
        let mut this = last.clone();
        this.camera.position = position;
        this.camera.yaw += yaw;
        this.camera.pitch += pitch;
        let (s, h) = skipped_after(ctx, &last, &this)?;
        notes.push(format!("{name}: {s} of {h}"));
        skipped += s;
        hits += h;
    }
    Ok(Outcome::new(
        skipped as f64,
        0.0,
        format!("{skipped} of {hits} hits skipped ({})", notes.join(", ")),
    ))
}

fn appearing_surface(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let last = probe(
        ctx,
        "probes/reuse_moving_scene.glsl",
        DVec3::new(0.0, 0.0, 3.0),
        0.0,
    );
    let mut this = last.clone();
    this.time = 1.0;
    // A small step: a wider one makes the window too wide, and the rays start at the camera.
    this.camera.position.x += 0.02;
    let (skipped, hits) = skipped_after(ctx, &last, &this)?;
    Ok(Outcome::new(
        skipped as f64,
        0.0,
        format!("{skipped} of {hits} hits at time 1 skipped"),
    ))
}
