//! The parts of a [`super::session::Session`], one job each: the clock, input, console
//! I/O, frame statistics and the builds of the program in use.

use std::collections::VecDeque;
use std::path::PathBuf;
use std::time::Instant;

use super::controls::Controls;
use super::worker::Worker;
use marchlab_live::watch::Watcher;
use marchlab_shader::UniformSpec;

/// Scene time and the frame counter.
pub struct Clock {
    /// Seconds the scene has run (what `iTime` reads).
    pub time: f64,
    /// Time stands still (P, `pause`).
    pub paused: bool,
    /// Frames drawn.
    pub frame: i32,
    /// `frame` at the last restart (T): iFrame counts from here.
    pub frame_origin: i32,
    /// When the previous frame started.
    pub last_frame: Instant,
}

impl Clock {
    /// Starting at `time`, playing.
    pub fn new(time: f64) -> Self {
        Self {
            time,
            paused: false,
            frame: 0,
            frame_origin: 0,
            last_frame: Instant::now(),
        }
    }
}

/// Keys, mouse and the fly camera's state.
#[derive(Default)]
pub struct Input {
    /// Shadertoy `iMouse`: xy while the left button is down, zw the click position,
    /// negative once released.
    pub mouse: [f32; 4],
    /// The cursor in pixels, bottom-left origin.
    pub cursor: [f32; 2],
    /// Held keys and mouse look.
    pub controls: Controls,
}

/// Console lines waiting, and the requests that hold answers back.
#[derive(Default)]
pub struct ConsoleIo {
    /// Console lines not yet handled (`Err`: not UTF-8).
    pub queue: VecDeque<Result<String, super::console::ConsoleError>>,
    /// Screenshots of the next frame (path, asked by the console).
    pub screenshots: Vec<(PathBuf, bool)>,
    /// `screenshot-window` requests (overlay included).
    pub window_shots: Vec<PathBuf>,
    /// `screenshot-output` paths the output window's next frame answers.
    pub output_shots: Vec<PathBuf>,
    /// A `resize` the window should apply.
    pub resize: Option<(u32, u32)>,
    /// A `resize` whose answer waits until the window has that size (or the deadline).
    pub resize_ack: Option<((u32, u32), Instant)>,
    /// `quit` was answered.
    pub quit: bool,
    /// A `wait-frames`: the frame count to reach, and its deadline.
    pub wait_frames: Option<(i32, Instant)>,
    /// `wait-osc`: messages handled in all to wait for, and until when.
    pub wait_osc: Option<(u64, Instant)>,
    /// `wait-midi`: MIDI messages handled in all to wait for, and until when.
    pub wait_midi: Option<(u64, Instant)>,
    /// `wait-level`: the sound-in level to wait for, and until when.
    pub wait_level: Option<(f64, Instant)>,
    /// `wait-audio`: seconds of sound in to wait for, and until when.
    pub wait_audio: Option<(f64, Instant)>,
    /// A `wait-sound`: the seconds of sound to reach, and its deadline.
    pub wait_sound: Option<(f64, Instant)>,
}

/// Figures of recent frames (the `fps` answer).
#[derive(Default)]
pub struct FrameStats {
    /// (when, CPU ms, drawn while a compile ran) of recent frames.
    pub frame_ms: VecDeque<(Instant, f64, bool)>,
    /// GPU time of the last timed frame (real GPUs only).
    pub gpu_ms: Option<f64>,
    /// Mean SDF evaluations and marching steps per pixel, sampled every 30 frames.
    pub evals_steps: Option<(f64, f64)>,
    /// Longest frame while a compile was in flight, since the last `fps`.
    pub max_compile_frame_ms: f64,
}

/// The compile worker, the watcher and what the newest builds left.
pub struct Builds {
    /// Compiles off the render thread.
    pub worker: Worker,
    /// Keeps the folder watch alive.
    pub watcher: Option<Watcher>,
    /// Annotated uniforms of the program in use.
    pub specs: Vec<UniformSpec>,
    /// Annotated uniforms the program in use compiles out.
    pub compiled_out: Vec<String>,
    /// Diagnostics of the newest build (empty when it succeeded), warnings included.
    pub diagnostics: Vec<String>,
    /// The image comes from an older build than the newest attempt.
    pub stale: bool,
    /// The newest build's compile time.
    pub compile_ms: f64,
    /// The first frame drawn with the newest program (llvmpipe may still JIT there).
    pub first_frame_ms: f64,
    /// Prefetch the effect toggles after the next successful install (a preset opened).
    pub prefetch_pending: bool,
}

impl Builds {
    /// Nothing built yet.
    pub fn new(worker: Worker, prefetch_pending: bool) -> Self {
        Self {
            worker,
            watcher: None,
            specs: Vec::new(),
            compiled_out: Vec::new(),
            diagnostics: Vec::new(),
            stale: false,
            compile_ms: 0.0,
            first_frame_ms: 0.0,
            prefetch_pending,
        }
    }
}

/// The overlay's figures that change every frame (frame times, the scene's time), as a
/// snapshot refreshed every [`LiveFigures::EVERY_MS`]: between refreshes an unchanged
/// overlay is composited from its cache instead of repainted (`overlay.rs`).
#[derive(Default)]
pub struct LiveFigures {
    /// When the snapshot was taken.
    pub at: Option<Instant>,
    /// CPU ms of the recent frames.
    pub frame_ms: Vec<f64>,
    /// The scene time, seconds.
    pub time: f64,
}

impl LiveFigures {
    /// Refresh period, ms: four times a second.
    pub const EVERY_MS: u128 = 250;

    /// Take a new snapshot when the last is older than the period (or there is none).
    pub fn refresh(&mut self, now: Instant, stats: &FrameStats, time: f64) {
        if self
            .at
            .is_some_and(|at| now.duration_since(at).as_millis() < Self::EVERY_MS)
        {
            return;
        }
        self.at = Some(now);
        self.frame_ms = stats.frame_ms.iter().map(|(_, ms, _)| *ms).collect();
        self.time = time;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn live_figures_refresh_four_times_a_second_not_every_frame() {
        let t0 = Instant::now();
        let mut stats = FrameStats::default();
        let mut live = LiveFigures::default();
        let frame = |stats: &mut FrameStats, ms: f64| stats.frame_ms.push_back((t0, ms, false));
        frame(&mut stats, 30.0);
        live.refresh(t0, &stats, 1.0);
        assert_eq!(
            (live.frame_ms.clone(), live.time),
            (vec![30.0], 1.0),
            "first"
        );
        for (after_ms, time, shown) in [
            (100, 1.1, vec![30.0]),
            (249, 1.2, vec![30.0]),
            (250, 1.3, vec![30.0, 31.0, 31.0, 31.0]),
            (400, 1.4, vec![30.0, 31.0, 31.0, 31.0]),
        ] {
            frame(&mut stats, 31.0);
            live.refresh(t0 + Duration::from_millis(after_ms), &stats, time);
            assert_eq!(live.frame_ms, shown, "at {after_ms} ms");
        }
        assert_eq!(live.time, 1.3, "the time of the last snapshot");
    }
}
