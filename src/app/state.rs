//! The parts of a [`super::session::Session`], one job each: the clock, input, console
//! I/O, frame statistics and the builds of the program in use.

use std::collections::VecDeque;
use std::path::PathBuf;
use std::time::Instant;

use super::controls::Controls;
use super::worker::Worker;
use crate::shader::UniformSpec;
use crate::watch::Watcher;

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
    /// A `resize` the window should apply.
    pub resize: Option<(u32, u32)>,
    /// A `resize` whose answer waits until the window has that size (or the deadline).
    pub resize_ack: Option<((u32, u32), Instant)>,
    /// `quit` was answered.
    pub quit: bool,
    /// A `wait-frames`: the frame count to reach, and its deadline.
    pub wait_frames: Option<(i32, Instant)>,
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
