//! The window's frame rules on the real driver, driven frame by frame with the times a test
//! chooses (no window, no sleeping): a still scene refines to its samples and idles, its
//! image is the headless render's, a change starts over, time that plays blocks refinement
//! and says why.

use std::time::{Duration, Instant};

use marchlab_render::engine::{Engine, FrameClock, RenderRequest};
use marchlab_render::progressive::{FrameState, Progressive, TaaMode};
use marchlab_render::refine::FramePlan;
use marchlab_scene::scene::SceneConfig;
use marchlab_testgl::{H, W};

fn basic() -> SceneConfig {
    let file = marchlab_testgl::repo_root().join("presets/basic.toml");
    SceneConfig::from_preset(&file).expect("basic preset")
}

fn state(config: &SceneConfig, paused: bool, frame: i32) -> FrameState<'_> {
    FrameState {
        config,
        size: [W, H],
        paused,
        time: config.time,
        frame,
        building: false,
        clock: FrameClock {
            frame,
            ..FrameClock::default()
        },
    }
}

/// Draw frames 200 ms apart (past the settle time) from `t0` until idle or `max` frames;
/// the plans drawn.
fn run(
    p: &mut Progressive,
    engine: &mut Engine,
    config: &SceneConfig,
    paused: bool,
    t0: Instant,
    max: u32,
) -> Vec<FramePlan> {
    let gl = engine.gl.clone();
    let mut plans = Vec::new();
    for k in 0..max {
        let now = t0 + Duration::from_millis(200 * u64::from(k));
        let drawn = p
            .draw(&gl, engine, &state(config, paused, k as i32), now)
            .expect("targets");
        assert!(drawn.warnings.is_empty(), "{:?}", drawn.warnings);
        p.finish_frame(now);
        p.presented(5.0);
        plans.push(p.status().plan);
        if p.idle() {
            break;
        }
    }
    plans
}

#[test]
fn a_still_scene_refines_to_its_samples_idles_and_matches_the_headless_render() {
    let ctx = marchlab_testgl::context();
    let mut engine = Engine::new(ctx.gl.clone()).expect("engine");
    let config = basic();
    engine
        .load(&marchlab_testgl::project(), &config)
        .expect("builds");
    let mut p = Progressive::new(0.0, 4);
    let t0 = Instant::now();
    let plans = run(&mut p, &mut engine, &config, true, t0, 12);
    use FramePlan::{Changing, Done, Refine};
    assert_eq!(
        plans,
        [
            Changing,
            Refine { index: 0 },
            Refine { index: 1 },
            Refine { index: 2 },
            Refine { index: 3 },
            Done
        ]
    );
    let status = p.status();
    assert_eq!((status.samples, status.refined, status.bands), (4, 4, 1));
    p.wait_converged(t0 + Duration::from_secs(60));
    let answer = p.converged_answer(t0, true).expect("converged");
    assert!(answer.starts_with("ok samples=4 ms="), "{answer}");
    assert_eq!(p.converged_deadline(), None, "answered once");

    let shown = p.output().expect("output").read(&ctx.gl);
    let headless = engine
        .render(&config, &RenderRequest::new(W, H).samples(4))
        .expect("render");
    assert_eq!(shown.color, headless.color, "the window's refined image");
}

#[test]
fn a_change_starts_over_and_time_that_plays_blocks_refinement_with_its_reason() {
    let ctx = marchlab_testgl::context();
    let mut engine = Engine::new(ctx.gl.clone()).expect("engine");
    let mut config = basic();
    let project = marchlab_testgl::project();
    engine.load(&project, &config).expect("builds");
    let mut p = Progressive::new(0.0, 2);
    let t0 = Instant::now();
    run(&mut p, &mut engine, &config, true, t0, 12);
    assert!(p.idle());
    config.camera.yaw += 10.0;
    let again = run(
        &mut p,
        &mut engine,
        &config,
        true,
        t0 + Duration::from_secs(10),
        12,
    );
    assert_eq!(again.first(), Some(&FramePlan::Changing), "{again:?}");
    assert_eq!(again.last(), Some(&FramePlan::Done), "{again:?}");
    p.restart();
    assert!(!p.idle(), "restart shows the next frame first");

    // A program that reads iTime, playing: every frame is a new image.
    let file = marchlab_testgl::repo_root().join("presets/demo1.toml");
    let demo = SceneConfig::from_preset(&file).expect("demo1");
    engine.load(&project, &demo).expect("builds");
    let mut p = Progressive::new(0.0, 2);
    p.set_taa(TaaMode::Off);
    let plans = run(&mut p, &mut engine, &demo, false, t0, 6);
    assert!(
        plans.iter().all(|pl| *pl == FramePlan::Changing),
        "{plans:?}"
    );
    let why = p.status().blocked.expect("a reason");
    assert!(why.contains("pause"), "{why}");
    p.wait_converged(t0);
    let answer = p.converged_answer(t0 + Duration::from_secs(1), true);
    assert_eq!(
        answer.as_deref(),
        Some(format!("error: timeout ({why})").as_str())
    );
}
