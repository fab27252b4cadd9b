//! What `depth_reuse` saves a moving frame, headless: Demo 1 at WxH (default 1024x700) and
//! SCALE (default 1/8) orbiting DEGREES a frame (default 0.5, the bench's orbit) about the
//! point 11 units ahead for 60 frames, the temporal moving frame with and without
//! depth_reuse (two engines, two histories, interleaved, each waited for): median ms, the
//! scene's primary steps and SDF evaluations per pixel, and the PSNR of the last frame of
//! each against a 16-sample render of that camera.
//! `cargo run --release -p marchlab-render --example reusecost [WxH] [SCALE] [DEGREES]`,
//! inside the checkout (it reads its `shaders/` and `presets/`).

use std::time::Instant;

use marchlab_render::engine::passes::Targets;
use marchlab_render::engine::{Engine, FrameClock, RenderRequest};
use marchlab_render::progressive::specs;
use marchlab_render::temporal::{moving_frame, Temporal};
use marchlab_scene::scene::{Marcher, Project, SceneConfig};

struct Side {
    engine: Engine,
    targets: Targets,
    temporal: Temporal,
    config: SceneConfig,
    ms: Vec<f64>,
    steps: Vec<f64>,
    evals: Vec<f64>,
    image: Vec<u8>,
}

fn main() {
    let mut args = std::env::args().skip(1);
    let size: Vec<u32> = args
        .next()
        .unwrap_or_else(|| "1024x700".into())
        .split('x')
        .filter_map(|v| v.parse().ok())
        .collect();
    let scale: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(0.125);
    let degrees: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(0.5);
    let (project, _, _) = Project::discover(&[]).expect("the checkout's shaders");
    let ctx = marchlab_gpu::HeadlessContext::new().expect("headless GL");
    let plain = SceneConfig::from_preset(&project.preset_path("demo1")).expect("demo1");
    let mut reuse = plain.clone();
    reuse.marcher.push(Marcher::DepthReuse);
    let mut sides: Vec<Side> = [plain, reuse]
        .into_iter()
        .map(|config| {
            let mut engine = Engine::new(ctx.gl.clone()).expect("engine");
            engine.load(&project, &config).expect("build");
            let mut targets = Targets::default();
            targets
                .ensure(&ctx.gl, &specs(scale), [size[0], size[1]])
                .expect("targets");
            Side {
                engine,
                targets,
                temporal: Temporal::new(&ctx.gl).expect("resolve"),
                config,
                ms: Vec::new(),
                steps: Vec::new(),
                evals: Vec::new(),
                image: Vec::new(),
            }
        })
        .collect();
    let start = sides[0].config.camera;
    let target = start.position + start.forward() * 11.0;
    for k in 0..60 {
        for s in &mut sides {
            s.config.camera.yaw = start.yaw + degrees * f64::from(k);
            s.config.camera.position = target - s.config.camera.forward() * 11.0;
            let t = Instant::now();
            let clock = FrameClock::default();
            assert!(
                moving_frame(&mut s.engine, &s.targets, &mut s.temporal, &s.config, clock)
                    .expect("frame")
            );
            s.engine.finish();
            s.ms.push(t.elapsed().as_secs_f64() * 1e3);
            let scene = s.targets.get("scene").expect("scene").read(&ctx.gl);
            let n = (scene.stats.len() / 4) as f64;
            s.evals
                .push(scene.stats.chunks(4).map(|p| f64::from(p[0])).sum::<f64>() / n);
            s.steps
                .push(scene.stats.chunks(4).map(|p| f64::from(p[1])).sum::<f64>() / n);
            s.image = s.targets.get("output").expect("output").read(&ctx.gl).color;
        }
    }
    let last = sides[0].config.clone();
    let want = sides[0]
        .engine
        .render(&last, &RenderRequest::new(size[0], size[1]).samples(16))
        .expect("reference")
        .color;
    let median = |v: &[f64]| {
        let mut v = v[1..].to_vec();
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let mean = |v: &[f64]| v[1..].iter().sum::<f64>() / (v.len() - 1) as f64;
    for (name, s) in ["plain", "depth_reuse"].iter().zip(&sides) {
        println!(
            "Demo 1 {}x{} at scale {scale}, {degrees} deg a frame, {name}: {:.1} ms a moving frame (median), {:.2} primary steps and {:.2} evaluations per scene pixel, {:.1} dB",
            size[0],
            size[1],
            median(&s.ms),
            mean(&s.steps),
            mean(&s.evals),
            psnr(&s.image, &want)
        );
    }
    println!(
        "ratios depth_reuse / plain: time {:.2}, steps {:.2}, evaluations {:.2}",
        median(&sides[1].ms) / median(&sides[0].ms),
        mean(&sides[1].steps) / mean(&sides[0].steps),
        mean(&sides[1].evals) / mean(&sides[0].evals)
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
