//! How the temporal resolve ghosts, headless: the ghost scene (a sphere crossing a still
//! checkered ground, iTime) at WxH (default 1024x700) and SCALE (default 1/8), time stepping
//! DT seconds a frame (default 1/30), 40 frames through the history (new pixels filled and
//! topped up, filled only, waiting) and as plain upscaled frames, each also run on the
//! background alone, scored by `marchlab_lab::ghosting::score` (bench-interactive's ghost
//! figure). With a fourth argument DIR (`-`: none), the topped-up frames are written there
//! as PNGs. SETTLE and STRIDE: SETTLE frames first, then 24 scored frames STRIDE apart, ages
//! counted in those (bench-interactive's ghost window: 21 and 1, DT about 0.042, one frame a
//! screenshot). TOPUP (default 1) is how much filled pixels are topped up a frame
//! (`Temporal::top_up`; the window sets it from its spare time).
//! `cargo run --release --example ghostcost [WxH] [SCALE] [DT] [DIR] [SETTLE] [STRIDE] [TOPUP]`,
//! inside the checkout.

use marchlab_lab::ghosting::{alone, references, score};
use marchlab_render::engine::passes::{self, Targets};
use marchlab_render::engine::{Engine, FrameClock};
use marchlab_render::progressive::{pass_list, specs};
use marchlab_render::refine::FramePlan;
use marchlab_render::temporal::{moving_frame, Temporal};
use marchlab_scene::scene::{Project, SceneConfig};

/// How the moving frames are made.
#[derive(Clone, Copy)]
enum Pipeline {
    /// New pixels filled, and those filled topped up by this many frames' pixels a frame.
    TopUp(f64),
    Filled,
    Waiting,
    Plain,
}

fn main() {
    let mut args = std::env::args().skip(1);
    let size: Vec<u32> = args
        .next()
        .unwrap_or_else(|| "1024x700".into())
        .split('x')
        .filter_map(|v| v.parse().ok())
        .collect();
    let (w, h) = (size[0], size[1]);
    let scale: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(0.125);
    let dt: f64 = args
        .next()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0 / 30.0);
    let dir = args
        .next()
        .filter(|d| d != "-")
        .map(std::path::PathBuf::from);
    let settle: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(0);
    let stride: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(1).max(1);
    let top_up: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let scored = if settle == 0 && stride == 1 { 40 } else { 24 };
    let kept: Vec<usize> = (0..scored).map(|k| settle + k * stride).collect();
    let total = settle + (scored - 1) * stride + 1;
    let (project, _, _) = Project::discover(&[]).expect("the checkout's shaders");
    let ctx = marchlab_gpu::HeadlessContext::new().expect("headless GL");
    let mut engine = Engine::new(ctx.gl.clone()).expect("engine");
    let shader = project.shader_roots[0].join("probes/ghost.glsl");
    let configs: Vec<SceneConfig> = (0..total)
        .map(|k| {
            let mut c = SceneConfig::from_shader(&shader);
            c.time = 0.3 + dt * k as f64;
            c
        })
        .collect();
    let alone_configs: Vec<SceneConfig> = configs.iter().map(alone).collect();
    let scored_configs: Vec<SceneConfig> = kept.iter().map(|k| configs[*k].clone()).collect();
    let (masks, bg) = references(
        &mut engine,
        &project,
        &scored_configs,
        &alone_configs[0],
        (w, h),
    )
    .expect("references");
    let mut targets = Targets::default();
    targets
        .ensure(&ctx.gl, &specs(scale), [w, h])
        .expect("targets");
    println!("ghost scene {w}x{h} at scale {scale}, {dt:.4} s a frame, {total} frames, scored from {settle} every {stride}; PSNR by age 1..8, with the sphere / the background alone");
    let topped = format!("temporal, filled, top-up {top_up:<4}");
    for (name, pipeline) in [
        (topped.as_str(), Pipeline::TopUp(top_up)),
        ("temporal, new pixels filled ", Pipeline::Filled),
        ("temporal, new pixels waiting", Pipeline::Waiting),
        ("plain upscaled frame        ", Pipeline::Plain),
    ] {
        let mut run = |configs: &[SceneConfig]| {
            engine.load(&project, &configs[0]).expect("ghost scene");
            let all = frames(&mut engine, &targets, configs, pipeline, scale);
            kept.iter().map(|k| all[*k].clone()).collect::<Vec<_>>()
        };
        let with = run(&configs);
        let alone = run(&alone_configs);
        if let (Some(dir), Pipeline::TopUp(_)) = (&dir, pipeline) {
            std::fs::create_dir_all(dir).expect("DIR");
            for (k, f) in with.iter().enumerate() {
                let path = dir.join(format!("ghost-{k:03}.png"));
                image::save_buffer(path, f, w, h, image::ColorType::Rgba8).expect("png");
            }
        }
        let s = score(&with, &alone, &masks, &bg, w as usize);
        let ages: Vec<String> = s
            .by_age_db
            .iter()
            .zip(&s.alone_by_age_db)
            .map(|(a, b)| format!("{a:.1}/{b:.1}"))
            .collect();
        println!("{name}: ghost frames {:?}; {}", s.frames, ages.join(" "));
    }
}

/// The output of each of `configs` as one moving frame after another through `pipeline`.
fn frames(
    engine: &mut Engine,
    targets: &Targets,
    configs: &[SceneConfig],
    pipeline: Pipeline,
    scale: f64,
) -> Vec<Vec<u8>> {
    let gl = engine.gl.clone();
    let mut temporal = Temporal::new(&gl).expect("resolve");
    temporal.set_mode(
        false,
        matches!(pipeline, Pipeline::Filled | Pipeline::TopUp(_)),
    );
    if let Pipeline::TopUp(units) = pipeline {
        temporal.set_top_up(units);
    }
    let plain = pass_list(FramePlan::Changing, scale, None).0;
    let out = configs
        .iter()
        .map(|config| {
            let clock = FrameClock::default();
            let drew = match pipeline {
                Pipeline::Plain => passes::run(engine, targets, &plain, config, clock),
                _ => moving_frame(engine, targets, &mut temporal, config, clock).expect("frame"),
            };
            assert!(drew);
            targets.get("output").expect("output").read(&gl).color
        })
        .collect();
    temporal.delete(&gl);
    out
}
