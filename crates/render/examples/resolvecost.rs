//! What temporal reprojection adds to a moving frame and what it gives, headless: Demo 1 at
//! WxH (default 1024x700) and SCALE (default 1/8) panning DEGREES a frame (default 0.05) for
//! 120 frames, the plain moving frame (scene + bilinear upscale) against the temporal one
//! (scene + analysis + resolve + the fill of pixels new to the history) and the temporal one
//! without the fill, interleaved, each waited for: median ms, and the PSNR of the last of
//! each against a 16-sample render of that camera.
//! `cargo run --release -p marchlab-render --example resolvecost [WxH] [SCALE] [DEGREES]`,
//! inside the checkout (it reads its `shaders/` and `presets/`).

use std::time::Instant;

use marchlab_render::engine::passes::{self, Targets};
use marchlab_render::engine::{Engine, FrameClock, RenderRequest};
use marchlab_render::progressive::{pass_list, specs};
use marchlab_render::refine::FramePlan;
use marchlab_render::temporal::{moving_frame, Temporal};
use marchlab_scene::scene::{Project, SceneConfig};

fn main() {
    let mut args = std::env::args().skip(1);
    let size: Vec<u32> = args
        .next()
        .unwrap_or_else(|| "1024x700".into())
        .split('x')
        .filter_map(|v| v.parse().ok())
        .collect();
    let scale: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(0.125);
    let degrees: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(0.05);
    let (project, _, _) = Project::discover(&[]).expect("the checkout's shaders");
    let ctx = marchlab_gpu::HeadlessContext::new().expect("headless GL");
    let mut engine = Engine::new(ctx.gl.clone()).expect("engine");
    let mut config = SceneConfig::from_preset(&project.preset_path("demo1")).expect("demo1");
    engine.load(&project, &config).expect("build");
    let mut targets = Targets::default();
    targets
        .ensure(&ctx.gl, &specs(scale), [size[0], size[1]])
        .expect("targets");
    let mut temporal = Temporal::new(&ctx.gl).expect("resolve");
    let mut unfilled = Temporal::new(&ctx.gl).expect("resolve");
    unfilled.set_mode(false, false);
    let plain = pass_list(FramePlan::Changing, scale, None).0;
    let (mut a, mut b, mut c) = (Vec::new(), Vec::new(), Vec::new());
    let start = config.camera;
    let (mut plain_image, mut temporal_image, mut unfilled_image) =
        (Vec::new(), Vec::new(), Vec::new());
    for k in 0..120 {
        config.camera.yaw = start.yaw + degrees * f64::from(k);
        let t = Instant::now();
        assert!(passes::run(
            &mut engine,
            &targets,
            &plain,
            &config,
            FrameClock::default()
        ));
        engine.finish();
        a.push(t.elapsed().as_secs_f64() * 1e3);
        let output = targets.get("output").expect("output");
        plain_image = output.read(&ctx.gl).color;
        let t = Instant::now();
        let clock = FrameClock::default();
        assert!(moving_frame(&mut engine, &targets, &mut temporal, &config, clock).expect("frame"));
        engine.finish();
        b.push(t.elapsed().as_secs_f64() * 1e3);
        temporal_image = targets.get("output").expect("output").read(&ctx.gl).color;
        let t = Instant::now();
        assert!(moving_frame(&mut engine, &targets, &mut unfilled, &config, clock).expect("frame"));
        engine.finish();
        c.push(t.elapsed().as_secs_f64() * 1e3);
        unfilled_image = targets.get("output").expect("output").read(&ctx.gl).color;
    }
    let want = engine
        .render(&config, &RenderRequest::new(size[0], size[1]).samples(16))
        .expect("reference")
        .color;
    let median = |v: &mut Vec<f64>| {
        v.remove(0);
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (pa, pb, pc) = (median(&mut a), median(&mut b), median(&mut c));
    println!(
        "Demo 1 {}x{} at scale {scale}: plain moving frame {pa:.1} ms {:.1} dB, temporal {pb:.1} ms (+{:.1} ms) {:.1} dB, without the fill of new pixels {pc:.1} ms {:.1} dB",
        size[0],
        size[1],
        psnr(&plain_image, &want),
        pb - pa,
        psnr(&temporal_image, &want),
        psnr(&unfilled_image, &want)
    );
}

/// PSNR of RGBA8 `a` against `b` over RGB, dB.
fn psnr(a: &[u8], b: &[u8]) -> f64 {
    let (mut sq, mut n) = (0.0, 0usize);
    for (x, y) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        for c in 0..3 {
            let d = (f64::from(x[c]) - f64::from(y[c])) / 255.0;
            sq += d * d;
            n += 1;
        }
    }
    10.0 * (n as f64 / f64::max(sq, 1e-12)).log10()
}
