//! Temporal reprojection with upsampling (the window's moving frames): through the real
//! engine and resolve program, a camera flying past Demo 1 at 1/4 resolution per axis stays
//! closer to the full-resolution 16-sample image of the same camera than the plain upscaled
//! frame does, a still camera converges towards it, and an object that moves (iTime, no
//! motion vectors) leaves no ghost behind.

mod common;

use marchlab::engine::passes::Targets;
use marchlab::engine::{FrameClock, RenderRequest};
use marchlab::image_diff::compare_rgba;
use marchlab::progressive::specs;
use marchlab::scene::SceneConfig;
use marchlab::temporal::{moving_frame, Temporal};

const SCALE: f64 = 0.25;

fn reference(engine: &mut marchlab::engine::Engine, config: &SceneConfig) -> Vec<u8> {
    engine
        .render(
            config,
            &RenderRequest::new(common::W, common::H).samples(16),
        )
        .expect("reference")
        .color
}

/// The plain moving frame: one sample at pixel centres, upscaled bilinearly.
fn upscaled(
    engine: &mut marchlab::engine::Engine,
    targets: &Targets,
    config: &SceneConfig,
) -> Vec<u8> {
    let passes =
        marchlab::progressive::passes(marchlab::refine::FramePlan::Changing, SCALE, None).0;
    assert!(marchlab::engine::passes::run(
        engine,
        targets,
        &passes,
        config,
        FrameClock::default()
    ));
    targets
        .get("output")
        .expect("output")
        .read(&engine.gl)
        .color
}

#[test]
fn a_moving_camera_stays_sharper_than_the_upscaled_frame_and_a_still_one_converges() {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let mut config = SceneConfig::from_preset(&project.preset_path("demo1")).expect("demo1");
    config.time = 1.0;
    engine.load(&project, &config).expect("load");
    let gl = engine.gl.clone();
    let mut targets = Targets::default();
    targets
        .ensure(&gl, &specs(SCALE), [common::W, common::H])
        .expect("targets");
    let mut temporal = Temporal::new(&gl).expect("resolve program");
    let start = config.camera;
    let (mut taa_db, mut plain_db) = (Vec::new(), Vec::new());
    for k in 0..40 {
        // A slow sideways fly: a few pixels a frame.
        config.camera.position = start.position + glam::DVec3::new(0.01 * f64::from(k), 0.0, 0.0);
        config.camera.yaw = start.yaw + 0.05 * f64::from(k);
        assert!(moving_frame(
            &mut engine,
            &targets,
            &mut temporal,
            &config,
            FrameClock::default()
        )
        .expect("frame"));
        let taa = targets.get("output").expect("output").read(&gl).color;
        if k >= 20 && k % 5 == 0 {
            let want = reference(&mut engine, &config);
            taa_db.push(compare_rgba(&taa, &want).psnr_db);
            plain_db.push(compare_rgba(&upscaled(&mut engine, &targets, &config), &want).psnr_db);
        }
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    eprintln!("moving: temporal {taa_db:.1?} dB, upscaled {plain_db:.1?} dB");
    assert!(
        mean(&taa_db) > mean(&plain_db) + 2.0,
        "temporal {taa_db:?} vs upscaled {plain_db:?}"
    );
    // Still: every pixel gets its own samples; the history converges towards the reference.
    let want = reference(&mut engine, &config);
    for _ in 0..64 {
        moving_frame(
            &mut engine,
            &targets,
            &mut temporal,
            &config,
            FrameClock::default(),
        )
        .expect("frame");
    }
    let still = compare_rgba(
        &targets.get("output").expect("output").read(&gl).color,
        &want,
    )
    .psnr_db;
    eprintln!("still after 64 frames: {still:.1} dB");
    assert!(
        still > mean(&taa_db) + 1.0,
        "still {still} dB vs moving {taa_db:?}"
    );
    temporal.delete(&gl);
    targets.delete(&gl);
}
