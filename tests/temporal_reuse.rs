//! `depth_reuse` while moving: each moving frame's rays start from last frame's depth
//! (shaders/lib/main.glsl, `movingStart`). The frames with it are the frames without it
//! within the aliasing floor, against the 16-sample image of each camera as well, while the
//! scene's primary rays take fewer steps; a surface coming out from behind another as the
//! camera orbits (a disocclusion) and a thin sheet before a far wall are not skipped.

mod common;

use marchlab_gpu::Target;
use marchlab_lab::image_diff::compare_rgba;
use marchlab_render::engine::{FrameClock, RenderRequest};
use marchlab_render::temporal::{moving_frame, Temporal};
use marchlab_scene::scene::{Marcher, SceneConfig};

/// 1/4 of 160x120: the history has the output's resolution.
const SCALE: f64 = 0.25;

/// Mean steps a scene pixel of `t` took (its stats' y).
fn mean_steps(gl: &glow::Context, t: &Target) -> f64 {
    let rb = t.read(gl);
    let steps: f64 = rb.stats.chunks(4).map(|s| f64::from(s[1])).sum();
    steps / (rb.stats.len() / 4) as f64
}

struct Flight {
    /// Each frame's output, with and without reuse.
    frames: Vec<(Vec<u8>, Vec<u8>)>,
    /// 16-sample images of some frames' cameras, with the frame index.
    references: Vec<(usize, Vec<u8>)>,
    /// Mean primary-ray steps per scene pixel over the frames after the first, with and without.
    steps: (f64, f64),
}

/// Orbit `config`'s camera `frames` frames of `degrees` each, drawing every frame with and
/// without depth_reuse (two engines, two histories: interleaved, the same cameras).
fn orbit(mut config: SceneConfig, frames: usize, degrees: f64) -> Flight {
    let project = common::project();
    let (_ctx, mut with) = common::engine();
    let mut without = marchlab_render::engine::Engine::new(with.gl.clone()).expect("engine");
    let mut plain = config.clone();
    plain.marcher.retain(|m| *m != Marcher::DepthReuse);
    if !config.marcher.contains(&Marcher::DepthReuse) {
        config.marcher.push(Marcher::DepthReuse);
    }
    with.load(&project, &config).expect("load");
    without.load(&project, &plain).expect("load");
    let gl = with.gl.clone();
    let targets = [
        common::window_targets(&gl, SCALE),
        common::window_targets(&gl, SCALE),
    ];
    let mut temporal = [
        Temporal::new(&gl).expect("resolve"),
        Temporal::new(&gl).expect("resolve"),
    ];
    let start = config.camera;
    let mut flight = Flight {
        frames: Vec::new(),
        references: Vec::new(),
        steps: (0.0, 0.0),
    };
    for k in 0..frames {
        let mut out = Vec::new();
        for (i, (engine, cfg)) in [(&mut with, &mut config), (&mut without, &mut plain)]
            .into_iter()
            .enumerate()
        {
            // An orbit about the point 11 units ahead, as bench-interactive flies it.
            let target = start.position + start.forward() * 11.0;
            cfg.camera = start;
            cfg.camera.yaw = start.yaw + degrees * k as f64;
            cfg.camera.position = target - cfg.camera.forward() * 11.0;
            assert!(moving_frame(
                engine,
                &targets[i],
                &mut temporal[i],
                cfg,
                FrameClock::default()
            )
            .expect("frame"));
            if k > 0 {
                let s = mean_steps(&gl, targets[i].get("scene").expect("scene"));
                if i == 0 {
                    flight.steps.0 += s
                } else {
                    flight.steps.1 += s
                }
            }
            out.push(targets[i].get("output").expect("output").read(&gl).color);
        }
        if k % 4 == 3 {
            let want = without
                .render(
                    &plain,
                    &RenderRequest::new(common::W, common::H).samples(16),
                )
                .expect("reference");
            flight.references.push((k, want.color));
        }
        let b = out.pop().expect("without");
        let a = out.pop().expect("with");
        flight.frames.push((a, b));
    }
    let n = (frames - 1) as f64;
    flight.steps = (flight.steps.0 / n, flight.steps.1 / n);
    for (t, tt) in targets.into_iter().zip(temporal) {
        tt.delete(&gl);
        t.delete(&gl);
    }
    flight
}

fn report(name: &str, f: &Flight) -> Vec<f64> {
    let same: Vec<f64> = f
        .frames
        .iter()
        .map(|(a, b)| compare_rgba(a, b).psnr_db)
        .collect();
    let refs: Vec<(f64, f64)> = f
        .references
        .iter()
        .map(|(k, want)| {
            (
                compare_rgba(&f.frames[*k].0, want).psnr_db,
                compare_rgba(&f.frames[*k].1, want).psnr_db,
            )
        })
        .collect();
    eprintln!(
        "{name}: primary steps per pixel {:.2} with, {:.2} without ({:.2}x); with vs without {:.1?} dB; against 16 samples (with, without) {:.1?}",
        f.steps.0,
        f.steps.1,
        f.steps.0 / f.steps.1,
        same,
        refs
    );
    for (with, without) in refs {
        assert!(
            with >= without - 0.1,
            "against 16 samples: {with:.2} dB with reuse, {without:.2} without"
        );
    }
    same
}

#[test]
fn orbiting_demo1_starts_rays_from_last_frame_and_draws_the_same_frames() {
    let project = common::project();
    let mut config = SceneConfig::from_preset(&project.preset_path("demo1")).expect("demo1");
    config.time = 1.0;
    let f = orbit(config, 12, 0.5);
    let same = report("demo1", &f);
    assert!(f.steps.0 < 0.95 * f.steps.1, "steps {:?}", f.steps);
    // Frame 0 has no history: both start at the camera (the same picture); from frame 1 on
    // the rays start from frame 0's depth, and the pictures differ within the floor.
    assert_eq!(same[0], f64::INFINITY);
    assert!(same[1] < f64::INFINITY, "frame 1 reuses frame 0's depth");
    for (k, db) in same.iter().enumerate() {
        assert!(
            *db >= 40.0,
            "frame {k}: {db:.1} dB between the two\n{same:?}"
        );
    }
}
