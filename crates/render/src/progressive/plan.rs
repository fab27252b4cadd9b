//! The rules of a window frame, GL-free: the targets and pass lists of a plan, what a
//! frame does while a build compiles, and the keys whose change restarts refinement.

use std::hash::{Hash, Hasher};

use crate::engine::passes::{sample_pass, Pass, PassKind, TargetSpec};
use crate::refine::FramePlan;
use marchlab_gpu::ColorFormat;
use marchlab_scene::scene::SceneConfig;

/// The targets the window's passes use at `scale`.
pub fn specs(scale: f64) -> [TargetSpec; 3] {
    [
        TargetSpec {
            name: "scene",
            scale,
            format: ColorFormat::Rgba8,
            stats: true,
            history: false,
        },
        TargetSpec {
            name: "accum",
            scale: 1.0,
            format: ColorFormat::Rgba32F,
            stats: true,
            history: false,
        },
        TargetSpec {
            name: "output",
            scale: 1.0,
            format: ColorFormat::Rgba8,
            stats: false,
            history: false,
        },
    ]
}

/// The pass list of a plan: what ends up in `output` and which target holds the stats.
/// `band`: the rows of the refinement sample this frame draws (None: all of it).
pub fn pass_list(
    plan: FramePlan,
    scale: f64,
    band: Option<[u32; 2]>,
) -> (Vec<Pass>, Option<&'static str>) {
    match plan {
        FramePlan::Changing => (
            vec![
                Pass {
                    target: "scene",
                    kind: PassKind::Scene {
                        jitter: [0.0, 0.0],
                        accumulate: None,
                        band: None,
                    },
                },
                Pass {
                    target: "output",
                    kind: PassKind::Copy {
                        from: "scene",
                        linear: scale < 1.0,
                    },
                },
            ],
            Some("scene"),
        ),
        FramePlan::Refine { index } => (
            vec![
                {
                    let mut p = sample_pass("accum", index);
                    if let PassKind::Scene { band: b, .. } = &mut p.kind {
                        *b = band;
                    }
                    p
                },
                Pass {
                    target: "output",
                    kind: PassKind::Copy {
                        from: "accum",
                        linear: false,
                    },
                },
            ],
            Some("accum"),
        ),
        FramePlan::Done => (Vec::new(), None),
    }
}

/// What a frame planned as `plan` does while a build compiles: it gets the CPU, so no
/// refinement samples are drawn (the new program's first frame would wait behind a slow
/// one, and it restarts refinement anyway) and a frame whose only change is time
/// (`only_time`: the scene reads iTime, nothing else moved) is held; a camera that moves is
/// still drawn. The image on screen stays as it is.
pub fn while_building(plan: FramePlan, only_time: bool) -> FramePlan {
    match plan {
        FramePlan::Refine { index } if index > 0 => FramePlan::Done,
        FramePlan::Changing if only_time => FramePlan::Done,
        other => other,
    }
}

/// The part of the clock that enters [`frame_key`]: nothing when the program reads no time;
/// the time alone while paused (a `time` command then restarts refinement; the frame
/// counter that runs on does not); time and frame while playing.
pub fn time_key(reads_time: bool, paused: bool, time: f64, frame: i32) -> Option<(f64, i32)> {
    reads_time.then_some((time, if paused { 0 } else { frame }))
}

/// Everything that changes the image: when it changes, refinement restarts. `time` counts
/// only when the program reads iTime (or iTimeDelta / iFrame).
pub fn frame_key(
    config: &SceneConfig,
    program_key: Option<u64>,
    size: [u32; 2],
    time: Option<(f64, i32)>,
) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    let cam = config.camera_now();
    for v in [
        cam.position.x,
        cam.position.y,
        cam.position.z,
        cam.yaw,
        cam.pitch,
        cam.fov,
    ] {
        v.to_bits().hash(&mut h);
    }
    for (name, value) in &config.values {
        name.hash(&mut h);
        value.to_string().hash(&mut h);
    }
    config.effects.hash(&mut h);
    config.marcher.hash(&mut h);
    config.defines.hash(&mut h);
    config.view.hash(&mut h);
    program_key.hash(&mut h);
    size.hash(&mut h);
    if let Some((t, frame)) = time {
        t.to_bits().hash(&mut h);
        frame.hash(&mut h);
    }
    h.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_build_holds_refinement_and_time_only_frames_but_not_a_moving_camera() {
        use FramePlan::{Changing, Done, Refine};
        let cases = [
            (Changing, true, Done),
            (Changing, false, Changing),
            (Refine { index: 0 }, true, Refine { index: 0 }),
            (Refine { index: 3 }, false, Done),
            (Done, true, Done),
        ];
        for (plan, only_time, want) in cases {
            assert_eq!(
                while_building(plan, only_time),
                want,
                "{plan:?}, only time {only_time}"
            );
        }
    }

    #[test]
    fn a_new_time_restarts_refinement_paused_or_not() {
        let c = SceneConfig::from_shader(std::path::Path::new("x.glsl"));
        let key = |reads, paused, t, frame| {
            frame_key(&c, Some(1), [8, 8], time_key(reads, paused, t, frame))
        };
        assert_ne!(
            key(true, true, 1.0, 5),
            key(true, true, 7.0, 5),
            "paused, time 7"
        );
        assert_eq!(
            key(true, true, 1.0, 5),
            key(true, true, 1.0, 6),
            "paused, frames run on"
        );
        assert_ne!(
            key(true, false, 1.0, 5),
            key(true, false, 1.0, 6),
            "playing"
        );
        assert_eq!(
            key(false, true, 1.0, 5),
            key(false, false, 7.0, 9),
            "reads no time"
        );
    }

    #[test]
    fn the_key_changes_with_what_changes_the_image_only() {
        let c = SceneConfig::from_shader(std::path::Path::new("x.glsl"));
        let base = frame_key(&c, Some(1), [64, 48], None);
        assert_eq!(base, frame_key(&c, Some(1), [64, 48], None));
        let mut moved = c.clone();
        moved.camera.yaw += 1.0;
        for other in [
            frame_key(&moved, Some(1), [64, 48], None),
            frame_key(&c, Some(2), [64, 48], None),
            frame_key(&c, Some(1), [65, 48], None),
            frame_key(&c, Some(1), [64, 48], Some((0.5, 3))),
        ] {
            assert_ne!(base, other);
        }
        let (changing, stats) = pass_list(FramePlan::Changing, 0.5, None);
        assert_eq!(stats, Some("scene"));
        assert!(matches!(
            changing[1].kind,
            PassKind::Copy { linear: true, .. }
        ));
        assert!(pass_list(FramePlan::Done, 1.0, None).0.is_empty());
        let (refine, _) = pass_list(FramePlan::Refine { index: 2 }, 1.0, Some([0, 10]));
        assert!(matches!(
            refine[0].kind,
            PassKind::Scene {
                band: Some([0, 10]),
                ..
            }
        ));
    }
}
