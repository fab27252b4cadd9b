//! Whole-image cases through the renderer: repetition far from the origin, deep Menger
//! iterations, and every preset at a grid of cameras and times.

use super::CaseError;
use glam::DVec3;

use super::{Case, Ctx, Outcome};
use crate::image_diff::compare_rgba;
use marchlab_scene::scene::{Marcher, SceneConfig};

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "far_repetition", description: "the infinitely repeated fractal with the camera 1e4, 1e5, 1e6 units out (whole periods): equals the image near the origin because the host re-centres the camera in f64; error = max RMSE (0..1)", guards: &["transforms"], run: far_repetition },
        Case { name: "menger_deep", description: "Menger sponge at 7 iterations (detail far below a pixel): no NaN/Inf pixel and steps bounded by max steps; error = NaN pixels + pixels over the step budget", guards: &["marcher"], run: menger_deep },
        Case { name: "bounding_encloses", description: "every preset's bounding sphere encloses its objects: turning the bounding marcher feature on leaves the image unchanged; error = 50 dB minus the worst PSNR (0 = all at 50 dB or better)", guards: &["bounding"], run: bounding_encloses },
        Case { name: "cone_prepass_skips_nothing", description: "poles and beads thinner than a pixel (and than the pre-pass's 8x8 tiles) over a grazing plane: with the cone pre-pass no primary ray ends past the surface the plain marcher finds (also at half its hit threshold); error = such rays (missing, or farther by over 2 pixel footprints on another surface: a normal over 8 degrees apart)", guards: &["cone_prepass"], run: cone_prepass_skips_nothing },
        Case { name: "cone_prepass_jittered", description: "a wall of dots two pixels wide, several cones apart, against the sky (160x128) (three views, wherever the dots fall in their tiles) and the thin poles, beads and grazing plane from four views (with relative_eps in one of each, the poles against the sky in one), each ray jittered as the window's samples and to its pixel's corners (farthest from its tile's cone axis): with the cone pre-pass no ray ends past the plain marcher's hit at the same jitter (one it also makes at half the threshold); error = such rays", guards: &["cone_prepass"], run: cone_prepass_jittered },
        Case { name: "presets_no_nan", description: "every preset at 5 camera positions x 2 times: error = NaN/Inf pixels", guards: &["marcher"], run: presets_no_nan },
    ]
}

const SIZE: (u32, u32) = (48, 36);

fn preset(ctx: &Ctx, name: &str) -> Result<SceneConfig, CaseError> {
    SceneConfig::from_preset(&ctx.project.preset_path(name)).map_err(|e| CaseError(e.to_string()))
}

fn render(ctx: &mut Ctx, config: &SceneConfig) -> Result<marchlab_gpu::Readback, CaseError> {
    ctx.engine
        .load(ctx.project, config)
        .map_err(|e| CaseError(e.to_string()))?;
    ctx.engine
        .render(
            config,
            &marchlab_render::engine::RenderRequest::new(SIZE.0, SIZE.1),
        )
        .map_err(|e| CaseError(e.to_string()))
}

fn far_repetition(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut config = preset(ctx, "fractal")?;
    let period = config.period.ok_or("fractal preset has no period")?;
    let near = render(ctx, &config)?;
    let base = config.camera.position;
    let mut worst = 0.0f64;
    let mut notes = Vec::new();
    for far in [1e4, 1e5, 1e6] {
        let k = (far / period).round();
        config.camera.position = base + DVec3::new(k * period, k * period, -k * period);
        let img = render(ctx, &config)?;
        let e = compare_rgba(&img.color, &near.color);
        worst = worst.max(e.rmse);
        notes.push(format!("{far:.0e}: RMSE {:.4}", e.rmse));
    }
    // Without the fix (no host re-centring) float32 cannot hold the camera.
    config.period = None;
    let raw = render(ctx, &config)?;
    let e = compare_rgba(&raw.color, &near.color);
    notes.push(format!("without re-centring at 1e6: RMSE {:.3}", e.rmse));
    Ok(Outcome::new(worst, 1.0 / 255.0, notes.join("; ")))
}

fn menger_deep(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut config = preset(ctx, "fractal")?;
    let specs = ctx
        .engine
        .load(ctx.project, &config)
        .map_err(|e| CaseError(e.to_string()))?
        .assembly
        .specs
        .clone();
    config
        .set_value(&specs, "uMengerIterations", "7")
        .map_err(|e| CaseError(e.to_string()))?;
    config
        .set_value(&specs, "uMaxSteps", "256")
        .map_err(|e| CaseError(e.to_string()))?;
    let img = render(ctx, &config)?;
    let over = img.stats.chunks_exact(4).filter(|p| p[1] > 256.0).count();
    let nan = img.nan_pixels();
    let mean_steps = img.stat_mean(1);
    Ok(Outcome::new(
        (nan + over) as f64,
        0.0,
        format!("NaN pixels {nan}; mean steps {mean_steps:.1} of 256; pixels over budget {over}"),
    ))
}

fn presets_no_nan(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut nan = 0;
    let mut frames = 0;
    let mut worst = String::new();
    for (name, file) in ctx.project.preset_files() {
        let base = SceneConfig::from_preset(&file).map_err(|e| CaseError(e.to_string()))?;
        ctx.engine
            .load(ctx.project, &base)
            .map_err(|e| CaseError(e.to_string()))?;
        for offset in [
            DVec3::ZERO,
            DVec3::new(1.5, 0.0, 0.0),
            DVec3::new(-1.5, 0.5, 0.0),
            DVec3::new(0.0, 0.0, 2.0),
            DVec3::new(0.0, 2.0, -1.0),
        ] {
            for time in [0.0, 3.7] {
                let mut c = base.clone();
                c.camera.position += offset;
                c.time = time;
                let img = ctx
                    .engine
                    .render(
                        &c,
                        &marchlab_render::engine::RenderRequest::new(SIZE.0, SIZE.1),
                    )
                    .map_err(|e| CaseError(e.to_string()))?;
                frames += 1;
                let n = img.nan_pixels();
                if n > 0 && worst.is_empty() {
                    worst = format!("; first: {name} offset {offset} time {time}: {n} pixels");
                }
                nan += n;
            }
        }
    }
    Ok(Outcome::new(
        nan as f64,
        0.0,
        format!("{frames} frames, {nan} NaN/Inf pixels{worst}"),
    ))
}

/// Every preset's bounding sphere (SCENE_BOUND) really encloses its objects: with the
/// bounding marcher feature the image must not change.
pub fn bounding_encloses(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let mut worst = f64::INFINITY;
    let mut notes = Vec::new();
    for (name, file) in ctx.project.preset_files() {
        let mut base = SceneConfig::from_preset(&file).map_err(|e| CaseError(e.to_string()))?;
        base.marcher.retain(|m| *m != Marcher::Bounding);
        // Compare with exact planes on both sides: the bound only applies with them.
        if !base.marcher.contains(&Marcher::AnalyticPlanes) {
            base.marcher.push(Marcher::AnalyticPlanes);
        }
        let mut bounded = base.clone();
        bounded.marcher.push(Marcher::Bounding);
        let a = render(ctx, &base)?;
        let b = render(ctx, &bounded)?;
        let e = compare_rgba(&b.color, &a.color);
        if e.psnr_db < worst {
            worst = e.psnr_db;
        }
        if e.psnr_db < 50.0 {
            notes.push(format!("{name}: {:.1} dB", e.psnr_db));
        }
    }
    // Error in dB below 50 (0 when every preset is unchanged to 50 dB or better).
    let error = (50.0 - worst).max(0.0);
    Ok(Outcome::new(
        error,
        0.0,
        if notes.is_empty() {
            format!("all presets unchanged by bounding (worst {worst:.1} dB)")
        } else {
            format!("bound too small: {}", notes.join(", "))
        },
    ))
}

fn cone_prepass_skips_nothing(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let (plain, _) = thin_scene(ctx, DVec3::new(0.0, -0.96, 6.0), -1.0);
    let (skipped, hits) = cone_skips(ctx, &plain, (96, 72), [0.0, 0.0])?;
    Ok(Outcome::new(
        skipped as f64,
        0.0,
        format!("{skipped} of {hits} hits skipped"),
    ))
}

/// probes/thin_scene.glsl seen from `position` at `pitch` degrees: plain and with the cone.
fn thin_scene(ctx: &Ctx, position: DVec3, pitch: f64) -> (SceneConfig, SceneConfig) {
    probe_scene(ctx, "probes/thin_scene.glsl", position, pitch)
}

/// A probe scene seen from `position` at `pitch` degrees: plain and with the cone.
fn probe_scene(ctx: &Ctx, file: &str, position: DVec3, pitch: f64) -> (SceneConfig, SceneConfig) {
    let file = crate::selftest::mutants::library_root(ctx.project).join(file);
    let mut plain = SceneConfig::from_shader(&file);
    plain.camera.position = position;
    plain.camera.pitch = pitch;
    let mut cone = plain.clone();
    cone.marcher = vec![Marcher::ConePrepass];
    (plain, cone)
}

/// Rays at `jitter` that the plain marcher sees hit and the cone-started marcher ends
/// farther from (by over 2 pixel footprints) or misses; and the plain hits.
fn cone_skips(
    ctx: &mut Ctx,
    plain: &SceneConfig,
    size: (u32, u32),
    jitter: [f32; 2],
) -> Result<(usize, usize), CaseError> {
    let mut cone = plain.clone();
    cone.marcher.push(Marcher::ConePrepass);
    // A ray passing a pole closer than the hit threshold hits or not by where its samples
    // fall; only hits the plain marcher also makes at half the threshold are compared.
    let mut tight = plain.clone();
    for (name, v) in [("uHitEps", 0.0005), ("uRelEps", 0.00005)] {
        tight
            .values
            .insert(name.into(), marchlab_shader::UniformValue::Float(v));
    }
    let mut rays = |config: &SceneConfig| {
        crate::metric::rays_at(ctx.engine, ctx.project, config, size, jitter)
            .map_err(|e| CaseError(e.to_string()))
    };
    let (a, b, c) = (rays(plain)?, rays(&cone)?, rays(&tight)?);
    let mut skipped = 0usize;
    let mut hits = 0usize;
    for (i, (t0, t1)) in a.t.iter().zip(&b.t).enumerate() {
        if *t0 < 0.0 || c.t[i] < 0.0 {
            continue;
        }
        hits += 1;
        // Farther on the same surface is the hit threshold's slack along a grazing ray
        // (both points lie within it); another surface shows in the normal.
        let footprint = f64::from(*t0) * a.footprint_per_t;
        let (n0, n1) = (a.normal[i], b.normal[i]);
        let same_surface = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] > 0.99;
        if *t1 < 0.0 || (f64::from(*t1 - *t0) > 2.0 * footprint && !same_surface) {
            skipped += 1;
        }
    }
    Ok((skipped, hits))
}

/// The cone cases' views: file, camera position, pitch, whether with relative_eps.
const CONE_VIEWS: [(&str, DVec3, f64, bool); 7] = [
    (
        "probes/dots_scene.glsl",
        DVec3::new(0.0, 0.0, 2.0),
        0.0,
        false,
    ),
    (
        "probes/dots_scene.glsl",
        DVec3::new(0.217, 0.131, 2.0),
        0.0,
        false,
    ),
    (
        "probes/dots_scene.glsl",
        DVec3::new(-0.343, 0.287, 1.7),
        1.0,
        true,
    ),
    (
        "probes/thin_scene.glsl",
        DVec3::new(0.0, -0.96, 6.0),
        -1.0,
        false,
    ),
    (
        "probes/thin_scene.glsl",
        DVec3::new(0.6, 0.4, 4.0),
        -8.0,
        true,
    ),
    (
        "probes/thin_scene.glsl",
        DVec3::new(-0.3, -0.99, 2.5),
        -0.3,
        false,
    ),
    // Looking up: the poles against the sky, so a skipped pole is a miss.
    (
        "probes/thin_scene.glsl",
        DVec3::new(0.1, -0.2, 3.0),
        12.0,
        false,
    ),
];

fn cone_prepass_jittered(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    // The window's first jitter samples and the pixel's corners, where a ray lies farthest
    // from its tile's cone axis; silhouettes of poles, a grazing plane and relative_eps.
    let mut jitters: Vec<[f32; 2]> = (0..6).map(marchlab_render::refine::jitter).collect();
    jitters.extend([[0.49, 0.49], [-0.49, 0.49], [0.49, -0.49], [-0.49, -0.49]]);
    let views = CONE_VIEWS;
    let mut notes = Vec::new();
    let (mut skipped, mut hits) = (0, 0);
    for (file, position, pitch, relative) in views {
        let (mut plain, _) = probe_scene(ctx, file, position, pitch);
        if relative {
            plain.marcher.push(Marcher::RelativeEps);
        }
        let size = if file.contains("dots") {
            (160, 128)
        } else {
            (80, 64)
        };
        for j in &jitters {
            let (s, h) = cone_skips(ctx, &plain, size, *j)?;
            if s > 0 {
                notes.push(format!("view at {position}, jitter {j:?}: {s} of {h}"));
            }
            skipped += s;
            hits += h;
        }
    }
    let detail = format!(
        "{} views x {} jitters: {skipped} of {hits} hits skipped{}",
        views.len(),
        jitters.len(),
        if notes.is_empty() {
            String::new()
        } else {
            format!(" ({})", notes.join("; "))
        }
    );
    Ok(Outcome::new(skipped as f64, 0.0, detail))
}
