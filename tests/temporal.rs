//! Temporal reprojection with upsampling (the window's moving frames): through the real
//! engine and resolve programs, a camera flying past Demo 1 at 1/4 and 1/8 resolution per
//! axis stays closer to the full-resolution 16-sample image of the same camera than the
//! plain upscaled frame does, a still camera converges towards it, pixels an object that
//! moves (iTime, no motion vectors) left look like the background alone within four frames
//! (with the fill of pixels new to the history; without it they do not), and the upscale
//! pass that shows the history equals the driver's linear blit.

mod common;

use marchlab_lab::image_diff::compare_rgba;
use marchlab_render::engine::passes::Targets;
use marchlab_render::engine::{FrameClock, RenderRequest};
use marchlab_render::temporal::{moving_frame, Temporal};
use marchlab_scene::scene::SceneConfig;

const SCALE: f64 = 0.25;

fn reference(engine: &mut marchlab_render::engine::Engine, config: &SceneConfig) -> Vec<u8> {
    engine
        .render(
            config,
            &RenderRequest::new(common::W, common::H).samples(16),
        )
        .expect("reference")
        .color
}

/// One moving frame through the history, as the window draws it; the output's pixels.
fn temporal_frame(
    engine: &mut marchlab_render::engine::Engine,
    targets: &Targets,
    temporal: &mut Temporal,
    config: &SceneConfig,
) -> Vec<u8> {
    assert!(moving_frame(engine, targets, temporal, config, FrameClock::default()).expect("frame"));
    targets
        .get("output")
        .expect("output")
        .read(&engine.gl)
        .color
}

#[test]
fn a_moving_camera_stays_sharper_than_the_upscaled_frame_and_a_still_one_converges() {
    // 1/4: the history has the output's resolution.
    fly_past_demo1(SCALE);
}

#[test]
fn with_a_half_resolution_history_too() {
    // 1/8: the history holds 4x the frame per axis (half the output's), shown upscaled.
    assert_eq!(
        marchlab_render::temporal::history_size([20, 15], [common::W, common::H]),
        [80, 60]
    );
    fly_past_demo1(SCALE / 2.0);
}

/// Fly sideways past Demo 1 at `scale`: the temporal frames beat the upscaled ones by 2 dB
/// against the 16-sample image of the same camera; then, still, they converge further.
fn fly_past_demo1(scale: f64) {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let mut config = SceneConfig::from_preset(&project.preset_path("demo1")).expect("demo1");
    config.time = 1.0;
    engine.load(&project, &config).expect("load");
    let gl = engine.gl.clone();
    let targets = common::window_targets(&gl, scale);
    let mut temporal = Temporal::new(&gl).expect("resolve program");
    let start = config.camera;
    let (mut taa_db, mut plain_db) = (Vec::new(), Vec::new());
    for k in 0..40 {
        // A slow sideways fly: a few pixels a frame.
        config.camera.position = start.position + glam::DVec3::new(0.01 * f64::from(k), 0.0, 0.0);
        config.camera.yaw = start.yaw + 0.05 * f64::from(k);
        let taa = temporal_frame(&mut engine, &targets, &mut temporal, &config);
        if k >= 20 && k % 5 == 0 {
            let want = reference(&mut engine, &config);
            taa_db.push(compare_rgba(&taa, &want).psnr_db);
            plain_db.push(
                compare_rgba(
                    &common::upscaled(&mut engine, &targets, &config, scale),
                    &want,
                )
                .psnr_db,
            );
        }
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    eprintln!("{scale}: moving: temporal {taa_db:.1?} dB, upscaled {plain_db:.1?} dB");
    assert!(
        mean(&taa_db) > mean(&plain_db) + 2.0,
        "temporal {taa_db:?} vs upscaled {plain_db:?}"
    );
    // Still: every pixel gets its own samples; the history converges towards the reference.
    let want = reference(&mut engine, &config);
    for _ in 0..64 {
        temporal_frame(&mut engine, &targets, &mut temporal, &config);
    }
    let still = compare_rgba(
        &targets.get("output").expect("output").read(&gl).color,
        &want,
    )
    .psnr_db;
    eprintln!("{scale}: still after 64 frames: {still:.1} dB");
    assert!(
        still > mean(&taa_db) + 1.0,
        "still {still} dB vs moving {taa_db:?}"
    );
    temporal.delete(&gl);
    targets.delete(&gl);
}

/// Paint `t` with a few coloured rectangles (scissored clears): edges in both axes.
fn paint_pattern(gl: &glow::Context, t: &marchlab_gpu::Target) {
    use glow::HasContext;
    t.bind(gl);
    let (w, h) = (t.width as i32, t.height as i32);
    // SAFETY: our target's framebuffer on the current context.
    unsafe {
        gl.clear_color(0.1, 0.2, 0.3, 1.0);
        gl.clear(glow::COLOR_BUFFER_BIT);
        gl.enable(glow::SCISSOR_TEST);
        for (i, (x, y, rw, rh)) in [(1, 1, 3, 2), (w / 2, 0, w / 2, h / 2), (2, h - 2, w - 3, 2)]
            .into_iter()
            .enumerate()
        {
            gl.scissor(x, y, rw, rh);
            let c = [0.9, 0.5 + 0.2 * i as f32, 0.05 * i as f32];
            gl.clear_color(c[0], c[1], c[2], 1.0);
            gl.clear(glow::COLOR_BUFFER_BIT);
        }
        gl.disable(glow::SCISSOR_TEST);
        gl.bind_framebuffer(glow::FRAMEBUFFER, None);
    }
}

#[test]
fn the_upscale_pass_is_the_drivers_bilinear_blit() {
    // The history is shown through a fragment pass (its alpha holds the sample count); it
    // must give what the driver's own linear blit gives, pixel centres and all.
    use marchlab_gpu::ColorFormat;
    use marchlab_gpu::Target;
    let (_ctx, engine) = common::engine();
    let gl = engine.gl.clone();
    let upscale = marchlab_gpu::Upscaler::new(&gl).expect("upscale pass");
    let small = Target::with(&gl, 13, 9, ColorFormat::Rgba8, true).expect("small");
    paint_pattern(&gl, &small);
    for (w, h) in [(104, 72), (160, 120), (13, 9)] {
        let by_pass = Target::with(&gl, w, h, ColorFormat::Rgba8, false).expect("target");
        let by_blit = Target::with(&gl, w, h, ColorFormat::Rgba8, false).expect("target");
        upscale.draw(&gl, &small, &by_pass);
        small.blit_to(&gl, &by_blit, true);
        let (a, b) = (by_pass.read(&gl).color, by_blit.read(&gl).color);
        let worst = a.iter().zip(&b).map(|(x, y)| x.abs_diff(*y)).max();
        assert!(worst <= Some(1), "{w}x{h}: off by {worst:?} of 255");
        let flat = a.chunks_exact(4).all(|p| p == &a[..4]);
        assert!(!flat, "{w}x{h}: the pattern came through");
        by_pass.delete(&gl);
        by_blit.delete(&gl);
    }
    small.delete(&gl);
    upscale.delete(&gl);
}

/// The output of each of `configs` as consecutive moving frames through a new history set
/// up by `setup` (the fill, its top-ups, the weight view).
fn history_frames(
    engine: &mut marchlab_render::engine::Engine,
    targets: &Targets,
    configs: &[SceneConfig],
    setup: &dyn Fn(&mut Temporal),
) -> Vec<Vec<u8>> {
    let gl = engine.gl.clone();
    let mut temporal = Temporal::new(&gl).expect("resolve program");
    setup(&mut temporal);
    let frames = configs
        .iter()
        .map(|c| temporal_frame(engine, targets, &mut temporal, c))
        .collect();
    temporal.delete(&gl);
    frames
}

/// `n` consecutive frames of the ghost scene, the sphere 0.2 units further each: at 160x120
/// the pixels it left are 16 px away from it (the ones the score counts) within a few frames.
fn ghost_frames(n: u32) -> Vec<SceneConfig> {
    let shader = common::root().join("shaders/probes/ghost.glsl");
    (0..n)
        .map(|k| {
            let mut c = SceneConfig::from_shader(&shader);
            c.time = 0.3 + 0.1 * f64::from(k);
            c
        })
        .collect()
}

#[test]
fn pixels_a_moving_object_left_are_background_again_within_four_frames() {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    // A sphere crossing a checkered ground (iTime: no motion vectors), a still camera; with
    // NO_SPHERE the background alone (bench-interactive's ghost scene).
    let configs = ghost_frames(36);
    let alone: Vec<SceneConfig> = configs.iter().map(marchlab_lab::ghosting::alone).collect();
    let size = (common::W, common::H);
    let (masks, bg) =
        marchlab_lab::ghosting::references(&mut engine, &project, &configs, &alone[0], size)
            .expect("references");
    let gl = engine.gl.clone();
    let targets = common::window_targets(&gl, SCALE);
    let mut score = |fill: bool| {
        let mut run = |configs: &[SceneConfig]| {
            engine.load(&project, &configs[0]).expect("load");
            history_frames(&mut engine, &targets, configs, &|t| t.set_mode(false, fill))
        };
        let (with, without) = (run(&configs), run(&alone));
        marchlab_lab::ghosting::score(&with, &without, &masks, &bg, common::W as usize)
    };
    let filled = score(true);
    let waiting = score(false);
    eprintln!("filled {filled:?}\nwaiting {waiting:?}");
    let scored = filled.by_age_db.iter().filter(|p| !p.is_nan()).count();
    assert!(scored >= 6, "pixels left at most ages: {filled:?}");
    assert!(
        matches!(filled.frames, Some(f) if f <= 4),
        "pixels the sphere left: {filled:?}"
    );
    // Without the fill those pixels wait for their own samples: the figure can fail.
    assert!(
        !matches!(waiting.frames, Some(f) if f <= 4),
        "the fill made no difference: {waiting:?}"
    );
    targets.delete(&gl);
}

/// The history's samples in each pixel of a weight-view frame (red: samples / MAX_SAMPLES).
fn samples_of(weights: &[u8]) -> Vec<f32> {
    weights
        .chunks_exact(4)
        .map(|p| f32::from(p[0]) / 255.0 * marchlab_render::temporal::MAX_SAMPLES)
        .collect()
}

#[test]
fn pixels_the_fill_drew_are_topped_up_with_the_time_the_window_spares() {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let configs = ghost_frames(24);
    let size = (common::W, common::H);
    let alone = marchlab_lab::ghosting::alone(&configs[0]);
    let (masks, _) =
        marchlab_lab::ghosting::references(&mut engine, &project, &configs, &alone, size)
            .expect("references");
    let gl = engine.gl.clone();
    let targets = common::window_targets(&gl, SCALE);
    engine.load(&project, &configs[0]).expect("load");
    let mut weights = |top_up: f64| -> Vec<Vec<f32>> {
        let setup = |t: &mut Temporal| {
            t.set_mode(true, true);
            t.set_top_up(top_up);
        };
        let frames = history_frames(&mut engine, &targets, &configs, &setup);
        frames.iter().map(|f| samples_of(f)).collect()
    };
    let (filled, topped) = (weights(0.0), weights(marchlab_render::temporal::TOP_UP_MAX));
    // The pixels the sphere left 2 to 8 frames before, away from it now.
    let w = common::W as usize;
    let (mut sums, mut n) = ([0.0f64; 2], 0usize);
    let mut last_covered = vec![None; masks[0].len()];
    for k in 0..configs.len() {
        let near = marchlab_lab::ghosting::dilate(&masks[k], w, 16);
        for i in 0..masks[k].len() {
            if masks[k][i] {
                last_covered[i] = Some(k);
            }
            let age = last_covered[i].map(|c| k - c);
            if matches!(age, Some(2..=8)) && !near[i] {
                sums[0] += f64::from(filled[k][i]);
                sums[1] += f64::from(topped[k][i]);
                n += 1;
            }
        }
    }
    assert!(n > 200, "pixels left: {n}");
    let [filled_mean, topped_mean] = sums.map(|v| v / n as f64);
    eprintln!("samples 2 to 8 frames after the sphere left: filled {filled_mean:.2}, topped up {topped_mean:.2} ({n} px)");
    // Filled only: the fill's samples (2 or 4), one own sample every 16 frames at 1/4.
    assert!(filled_mean < 5.0, "filled only: {filled_mean}");
    // Topped up towards FILL_TARGET (8) samples.
    assert!(
        topped_mean > filled_mean + 1.5,
        "topped up {topped_mean} against {filled_mean}"
    );
    targets.delete(&gl);
}

#[test]
fn reprojection_follows_only_a_program_marchlabs_camera_drives() {
    let (_ctx, mut engine) = common::engine();
    engine
        .load(&common::project(), &common::preset("basic"))
        .expect("preset builds");
    assert!(
        engine.drives_camera(),
        "a marchlab scene: its moving frames reproject"
    );
    let dir = tempfile::tempdir().expect("dir");
    let pass = common::write(dir.path(), "toy.glsl", "void mainImage(out vec4 o, in vec2 f) {\n    vec3 ro = vec3(sin(iTime), 0.0, 3.0);\n    o = vec4(fract(ro + f.xyx / iResolution.xyx), 1.0);\n}\n");
    engine
        .load(&common::project(), &SceneConfig::from_shader(&pass))
        .expect("pass builds");
    assert!(
        !engine.drives_camera(),
        "a Shadertoy pass moves its own camera: upscaled, not reprojected"
    );
}
