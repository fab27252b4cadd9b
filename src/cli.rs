//! Command-line interface (clap derive). Dispatch lives in `commands::dispatch`
//! (commands/mod.rs), the work in the other files of `commands/`.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use marchlab_lab::args::{
    frame_count, marcher_help, parse_budget, parse_fps, parse_seconds, parse_size, parse_time,
};

/// marchlab — live-coding playground for ray-marched (sphere-traced) GLSL scenes.
#[derive(Parser, Debug)]
#[command(name = "marchlab", version, about)]
pub struct Cli {
    /// Extra shader root (searched before the library's); repeatable.
    #[arg(long = "shaders", global = true, value_name = "DIR")]
    pub shaders: Vec<PathBuf>,
    /// What to do; no command opens the playground on the default preset.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The commands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Open the interactive playground.
    Run(RunArgs),
    /// Render a preset or shader to a PNG, headless.
    Render(RenderArgs),
    /// Compile presets or shader files and print diagnostics; non-zero exit on any failure.
    Check {
        /// Preset names, preset files (.toml) or shader files (.glsl, .frag, .fs, .fsh); default: all presets.
        items: Vec<String>,
        /// Shadertoy project folders to check (every pass); repeatable.
        #[arg(long, value_name = "DIR")]
        project: Vec<PathBuf>,
        /// A picture for a shader's sampler by name (an ISF image input), as `render` takes it.
        #[arg(long = "image", value_name = "NAME=FILE", value_parser = marchlab_lab::args::parse_image)]
        image: Vec<(String, PathBuf)>,
        /// Also check the field's numerics along every primary and shadow ray: the largest
        /// secant slope (above 1 it is no distance), proven overshoots; exit 1 on an overshoot.
        #[arg(long)]
        numerics: bool,
        /// Image size WxH of the numerics check.
        #[arg(long, value_parser = parse_size, default_value = "320x240")]
        size: (u32, u32),
        /// Output format of the numerics check.
        #[arg(long, value_enum, default_value = "md")]
        format: marchlab_lab::report::Format,
    },
    /// Turn Shadertoy's JSON (API or export) into a project folder.
    ImportShadertoy {
        /// The JSON file.
        file: PathBuf,
        /// The project folder to write (new or without project files).
        #[arg(long)]
        out: PathBuf,
        /// Substitute generated 256x256 noise for media not available offline.
        #[arg(long)]
        noise: bool,
    },
    /// A preset, shader or Shadertoy project as Shadertoy runs it: one GLSL ES 3.00 Image
    /// pass to paste (`.glsl`) or Shadertoy's JSON (`.json`, which import-shadertoy reads).
    ExportShadertoy(ExportShadertoyArgs),
    /// A preset or shader file as an ISF generator (`.fs`) for VJ hosts: sliders as ISF
    /// inputs, textures as IMPORTED pictures written beside it.
    ExportIsf(ExportIsfArgs),
    /// Print the assembled source the driver sees.
    Assemble {
        /// Preset name or path.
        #[arg(long)]
        preset: Option<String>,
        /// Shader file.
        #[arg(long)]
        shader: Option<PathBuf>,
    },
    /// List presets: name, title, thesis figure.
    Presets,
    /// List the sound devices (capture and playback) that `run --audio-in NAME` can name.
    Devices,
    /// A language server on stdin/stdout: errors from the real compile at their file and
    /// line in your editor, hover, go to definition and completion (docs/lsp.md).
    Lsp,
    /// The shader library's table: every function, its kind, what it promises (exact, a
    /// bound, or its Lipschitz factor), its signature and file. No GL needed.
    Library {
        /// Output format (md or json).
        #[arg(long, value_enum, default_value = "md")]
        format: marchlab_lab::report::Format,
    },
    /// Frame time, FPS and SDF evaluations per preset and size (the thesis's Tables 2 and 3).
    Bench(marchlab_lab::commands::bench::BenchArgs),
    /// Hot-reload latency on the real window (needs a display; xvfb-run works).
    BenchReload(BenchReloadArgs),
    /// The window driven along a camera path: frame times while moving, scale, frames during
    /// a compile, time to converge, idle CPU (needs a display; xvfb-run works).
    BenchInteractive(BenchInteractiveArgs),
    /// Gesture to screen on stage: OSC message, MIDI CC and sound onset → the first frame
    /// that shows each (a private JACK server; needs a display: xvfb-run works).
    BenchLatency(BenchLatencyArgs),
    /// The uncached cost of a program: assemble, compile + link, first draw (headless).
    BenchCompile(marchlab_lab::commands::bench_compile::BenchCompileArgs),
    /// What `marchlab lsp` costs: keystroke to diagnostics against the uncached compile of the
    /// same program (interleaved), a cached keystroke against the assembly, idle memory and CPU.
    BenchLsp(marchlab_lsp::bench::BenchLspArgs),
    /// What writing an animation adds to rendering it: frames rendered and discarded vs
    /// rendered into GIF, APNG and (with ffmpeg) MP4, interleaved; medians and ratios.
    BenchExport(BenchExportArgs),
    /// One pixel's rays replayed on the GL driver by the scene's own program: every step of
    /// the primary ray, its shadow rays, AO samples and reflection / refraction segments and
    /// why each stopped (steps.csv, steps.json), and the slice through the ray (slice.png,
    /// slice.svg).
    Inspect(InspectArgs),
    /// Hot-reload soak on the real window and watcher: every editor save pattern and bursts
    /// of two saves; counts missed and stale reloads (needs a display; xvfb-run works).
    SoakReload(SoakReloadArgs),
    /// Accuracy against time: sweep uniforms, compare each image with a high-accuracy reference.
    Sweep(marchlab_lab::commands::sweep::SweepArgs),
    /// What each effect and each marcher variant costs.
    Cost(marchlab_lab::commands::cost::CostArgs),
    /// Run the catalogue of numerically hard cases on this GL driver; non-zero exit on failure.
    Selftest {
        /// Only cases whose name contains this.
        #[arg(long = "case")]
        case: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value = "md")]
        format: marchlab_lab::report::Format,
        /// Mutation testing: apply each mutant of FILE (default shaders/probes/mutants.toml)
        /// to a copy of the library and run the catalogue on it; exit 1 if one survives.
        #[arg(long, value_name = "FILE", num_args = 0..=1, default_missing_value = "@library")]
        mutants: Option<PathBuf>,
        /// Print which cases and mutants guard each feature (Markdown) and exit; no GL needed.
        #[arg(long, conflicts_with_all = ["case", "mutants"])]
        guards: bool,
    },
    /// Compare two PNGs: RMSE, PSNR, share of pixels off; optionally write a difference image.
    Diff {
        /// The image.
        a: PathBuf,
        /// The reference.
        b: PathBuf,
        /// Write |a - b| (x8) as a PNG.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Create a workspace to edit: the library, a scene copied from the template and a
    /// preset for it (then `marchlab run --preset DIR/presets/NAME.toml`).
    Init {
        /// A new or empty folder.
        dir: PathBuf,
        /// Name of the scene and preset files.
        #[arg(long, default_value = "my_scene")]
        name: String,
    },
    /// Compare every preset with its golden image (tests/golden), or rewrite them.
    Golden {
        /// Rewrite the references from the current renders.
        #[arg(long)]
        update: bool,
    },
}

/// Which scene to load.
#[derive(Args, Debug, Clone)]
pub struct SceneArgs {
    /// Preset name (see `marchlab presets`) or path to a preset TOML.
    #[arg(long, conflicts_with_all = ["shader", "project"])]
    pub preset: Option<String>,
    /// A fragment shader file (complete `main`, or Shadertoy `mainImage`).
    #[arg(long, conflicts_with = "project")]
    pub shader: Option<PathBuf>,
    /// A Shadertoy project folder (image.glsl, buffer_a..d.glsl, common.glsl, shadertoy.toml).
    #[arg(long, value_name = "DIR")]
    pub project: Option<PathBuf>,
    /// Override a uniform: NAME=VALUE (vectors as 1,2,3); repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Bind a picture (PNG, JPEG) to a sampler by name: an ISF image input, or a preset's
    /// texture in its place (repeatable).
    #[arg(long = "image", value_name = "NAME=FILE", value_parser = marchlab_lab::args::parse_image)]
    pub image: Vec<(String, PathBuf)>,
    /// Scene time in seconds (negative times too).
    #[arg(long, value_parser = parse_time, allow_hyphen_values = true)]
    pub time: Option<f64>,
    /// Read the --shader file as this dialect instead of the one its source shows: marchlab,
    /// shadertoy, glslcanvas, glslsandbox, isf, vscode.
    #[arg(long, value_name = "NAME", value_parser = marchlab_shader::dialects::Dialect::parse)]
    pub dialect: Option<marchlab_shader::dialects::Dialect>,
}

/// `marchlab run`.
#[derive(Args, Debug, Clone)]
pub struct RunArgs {
    /// The scene.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Window size WxH.
    #[arg(long, default_value = "960x640", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Frame budget in ms while the image changes: the scene renders at a lower resolution
    /// to hold it (0: always full resolution).
    #[arg(long, default_value_t = 33.0, value_parser = parse_budget)]
    pub budget_ms: f64,
    /// Jittered samples a still image refines to (default: the preset's `samples`, else 16).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: Option<u32>,
    /// Tempo, OSC and sound in.
    #[command(flatten)]
    pub stage: StageArgs,
}

/// Playing live (`marchlab run`).
#[derive(Args, Debug, Clone, Default)]
pub struct StageArgs {
    /// Tempo in beats per minute (`uBeat`, `uBeatPhase`, `uBar`; tap B to set it live).
    #[arg(long, value_parser = parse_bpm)]
    pub bpm: Option<f64>,
    /// Listen for OSC on this UDP port (127.0.0.1), or ADDRESS:PORT for the network.
    #[arg(long, value_name = "PORT", value_parser = marchlab_stage::osc::server::parse_addr)]
    pub osc: Option<std::net::SocketAddr>,
    /// The capture device for sound in: an ALSA device, or `jack:PORT` to read a JACK
    /// port directly (`marchlab devices` lists both; default: ALSA's default device).
    #[arg(long, value_name = "NAME")]
    pub audio_in: Option<String>,
    /// MIDI in through JACK: connect every MIDI source, or those whose name contains PORT
    /// (`marchlab devices` lists them).
    #[arg(long, value_name = "PORT", num_args = 0..=1, default_missing_value = "")]
    pub midi: Option<String>,
    /// A second, borderless window for the audience showing only the image, fullscreen on
    /// MONITOR (a number from 1, or part of its name; default: the second monitor, else a
    /// window). F11 toggles fullscreen, Tab hides the control window's panels.
    #[arg(long, value_name = "MONITOR", num_args = 0..=1, default_missing_value = "")]
    pub output_window: Option<String>,
}

fn parse_bpm(s: &str) -> Result<f64, String> {
    let bpm: f64 = s.parse().map_err(|_| format!("`{s}` is not a number"))?;
    marchlab_stage::tempo::Tempo::new(bpm)
        .map(|_| bpm)
        .map_err(|e| e.to_string())
}

/// `marchlab render`.
#[derive(Args, Debug, Clone)]
pub struct RenderArgs {
    /// The scene.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output file: .png (keeps the render parameters) or .jpg; with --frames an animation
    /// (.gif, .png as APNG, .mp4, .webm, .mkv) or a pattern like out/frame_%04d.png.
    #[arg(long, required_unless_present = "sound")]
    pub out: Option<PathBuf>,
    /// A Shadertoy project's sound pass (sound.glsl) as a WAV: 44 100 Hz, stereo, 16-bit.
    #[arg(long, value_name = "FILE.wav")]
    pub sound: Option<PathBuf>,
    /// Seconds of sound (default 10).
    #[arg(long, value_parser = parse_seconds, requires = "sound")]
    pub seconds: Option<f64>,
    /// Image size WxH (default 600x400, or the size stored in --from-png).
    #[arg(long, value_parser = parse_size)]
    pub size: Option<(u32, u32)>,
    /// Debug view.
    #[arg(long, help = view_help())]
    pub view: Option<String>,
    /// Render in CxR tiles, each a separate draw (huge images, driver watchdogs).
    #[arg(long, value_parser = parse_size)]
    pub tiles: Option<(u32, u32)>,
    /// Render a sequence of N frames (time advances by 1/--fps).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub frames: Option<u32>,
    /// Frames per second of a sequence (default 30, or the rate stored in --from-png).
    #[arg(long, value_parser = parse_fps, allow_hyphen_values = true)]
    pub fps: Option<f64>,
    /// Re-render from the parameters stored in a marchlab PNG.
    #[arg(long, value_name = "FILE")]
    pub from_png: Option<PathBuf>,
    /// Jittered samples per pixel, accumulated as the window refines (default 1: pixel
    /// centres, today's image bit for bit).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: Option<u32>,
    /// Override the marcher features (comma list; empty = the plain sphere tracer).
    #[arg(long, help = marcher_help())]
    pub marcher: Option<String>,
    /// Override the effects (comma list; empty = none).
    #[arg(long, help = effects_help())]
    pub effects: Option<String>,
}

/// `--view`'s help: every view, from the one list of them.
fn view_help() -> String {
    use marchlab_scene::scene::{Named, View};
    format!("Debug view: {}", View::known())
}

/// `--effects`' help: every effect, from the one list of them.
fn effects_help() -> String {
    use marchlab_scene::scene::{Effect, Named};
    format!(
        "Override the effects: comma list of {} (empty = none)",
        Effect::known()
    )
}

/// `marchlab bench-reload`.
#[derive(Args, Debug, Clone)]
pub struct BenchReloadArgs {
    /// Preset whose scene file is saved.
    #[arg(long, default_value = "demo1")]
    pub preset: String,
    /// Number of saves.
    #[arg(long, default_value_t = 10, value_parser = frame_count)]
    pub saves: usize,
    /// Window size.
    #[arg(long, default_value = "600x400", value_parser = parse_size)]
    pub size: (u32, u32),
    /// What each save changes: `code` (the scene's last float literal, by a millionth: the
    /// compiled program differs, so no shader cache can answer) or `comment` (a comment
    /// line: the driver's cache may hold the compiled code).
    #[arg(long, value_parser = ["code", "comment"], default_value = "code")]
    pub edit: String,
    /// Before each save, once the window is idle, time one uncached compile of the scene in
    /// a process of its own (`bench-compile --repeat 1`): each save's ratio save-to-frame /
    /// (that compile + the save's first frame), interleaved so the machine's drift is shared.
    #[arg(long)]
    pub idle_compile: bool,
}

/// `marchlab soak-reload`.
#[derive(Args, Debug, Clone)]
pub struct SoakReloadArgs {
    /// Saves per save pattern.
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u32).range(0..=100_000))]
    pub saves: u32,
    /// Bursts of two saves 5-50 ms apart.
    #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u32).range(0..=100_000))]
    pub doubles: u32,
    /// Only these patterns (comma-separated names, as printed); default all.
    #[arg(long)]
    pub patterns: Option<String>,
    /// Seconds a save may take to appear before it counts as missed.
    #[arg(long, default_value_t = 10.0, value_parser = parse_seconds)]
    pub timeout: f64,
    /// Window size.
    #[arg(long, default_value = "64x48", value_parser = parse_size)]
    pub size: (u32, u32),
}

/// `marchlab export-shadertoy`.
#[derive(Args, Debug, Clone)]
pub struct ExportShadertoyArgs {
    /// The scene (`--set` values are baked; `--time` fixes the camera of a camera path).
    #[command(flatten)]
    pub scene: SceneArgs,
    /// FILE.json or FILE.glsl.
    #[arg(long)]
    pub out: PathBuf,
    /// Drive the camera by the mouse (an orbit) instead of fixing it.
    #[arg(long)]
    pub mouse_orbit: bool,
    /// Annotated uniforms as #defines with their ranges in a comment (tweakable), not constants.
    #[arg(long)]
    pub keep_uniforms: bool,
    /// Replace an existing file.
    #[arg(long)]
    pub force: bool,
}

/// `marchlab export-isf`.
#[derive(Args, Debug, Clone)]
pub struct ExportIsfArgs {
    /// The scene (`--set` values become the inputs' defaults; `--time` fixes the camera of a
    /// camera path).
    #[command(flatten)]
    pub scene: SceneArgs,
    /// FILE.fs; imported pictures are written beside it.
    #[arg(long)]
    pub out: PathBuf,
    /// Replace existing files.
    #[arg(long)]
    pub force: bool,
}

/// `marchlab inspect`.
#[derive(Args, Debug, Clone)]
pub struct InspectArgs {
    /// The scene.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The pixel X,Y (from the top-left, as in the image).
    #[arg(long, value_parser = parse_pixel, allow_hyphen_values = true)]
    pub pixel: (u32, u32),
    /// Image size WxH the pixel belongs to.
    #[arg(long, value_parser = parse_size, default_value = "600x400")]
    pub size: (u32, u32),
    /// Folder for steps.csv, steps.json, slice.png and slice.svg (created).
    #[arg(long)]
    pub out: PathBuf,
    /// The slice's plane: through the ray and the camera's up, or the hit normal.
    #[arg(long, value_enum, default_value = "up")]
    pub plane: SlicePlaneArg,
    /// The pixel's refinement sample to trace (its jitter; 0: the centre). With the marcher
    /// feature depth_reuse, a later sample starts where the first one proved it may.
    #[arg(long, default_value_t = 0)]
    pub sample: u32,
}

/// `--plane`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum SlicePlaneArg {
    /// The ray and the camera's up.
    Up,
    /// The ray and the hit normal.
    Normal,
}

impl From<SlicePlaneArg> for marchlab_render::inspect::slice::Plane {
    fn from(p: SlicePlaneArg) -> Self {
        match p {
            SlicePlaneArg::Up => Self::Up,
            SlicePlaneArg::Normal => Self::Normal,
        }
    }
}

/// `X,Y` pixel coordinates.
pub fn parse_pixel(s: &str) -> Result<(u32, u32), String> {
    let parts: Vec<&str> = s.split(',').collect();
    let [x, y] = parts[..] else {
        return Err(format!(
            "`{s}` is not X,Y: give two numbers (e.g. 300,200), not {}",
            parts.len()
        ));
    };
    let n = |v: &str| {
        let v = v.trim();
        if v.starts_with('-') && v[1..].parse::<f64>().is_ok() {
            return Err(format!(
                "`{v}` is negative; pixels count from 0 at the image's top-left"
            ));
        }
        v.parse::<u32>()
            .map_err(|_| format!("`{v}` is not a pixel coordinate (a whole number from 0)"))
    };
    Ok((n(x)?, n(y)?))
}

/// `marchlab bench-export`.
#[derive(Args, Debug, Clone)]
pub struct BenchExportArgs {
    /// The preset.
    #[arg(long, default_value = "demo1")]
    pub preset: String,
    /// Frame size WxH.
    #[arg(long, value_parser = parse_size, default_value = "320x240")]
    pub size: (u32, u32),
    /// Frames per animation.
    #[arg(long, default_value_t = 60, value_parser = clap::value_parser!(u32).range(1..=100000))]
    pub frames: u32,
    /// Rounds (each runs every format once, in turn).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=100))]
    pub rounds: u32,
}

/// `marchlab bench-latency`.
#[derive(Args, Debug, Clone)]
pub struct BenchLatencyArgs {
    /// Events of each kind (OSC, MIDI, sound onset).
    #[arg(long, default_value_t = 200, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub events: u32,
    /// The preset the window plays.
    #[arg(long, default_value = "demo1")]
    pub preset: String,
    /// The slider OSC and MIDI move.
    #[arg(long, default_value = "uAmbient")]
    pub control: String,
    /// Window size WxH.
    #[arg(long, value_parser = parse_size, default_value = "640x360")]
    pub size: (u32, u32),
    /// The window's frame budget in ms (its `--budget-ms`).
    #[arg(long, default_value_t = 33.0, value_parser = parse_budget)]
    pub budget_ms: f64,
    /// Events are sent after a random pause of up to this many ms (so they land anywhere
    /// in a frame).
    #[arg(long, default_value_t = 40.0)]
    pub frame_ms_max: f64,
    /// Frames per cycle of the private JACK server (48 kHz).
    #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub jack_period: u32,
    /// How the window hears the sound source: `jack` (`--audio-in jack:PORT`) or `alsa`
    /// (ALSA's JACK plugin, as a sound card is read).
    #[arg(long, value_enum, default_value = "jack")]
    pub audio_path: AudioPath,
    /// Output format.
    #[arg(long, value_enum, default_value = "md")]
    pub format: marchlab_lab::report::Format,
}

/// How `bench-latency`'s window hears its sound source.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum AudioPath {
    /// A JACK input port of the window's own.
    Jack,
    /// An ALSA device (ALSA's JACK plugin) through `plug`.
    Alsa,
}

/// `marchlab bench-interactive`.
#[derive(Args, Debug, Clone)]
pub struct BenchInteractiveArgs {
    /// Comma list of presets.
    #[arg(long, value_delimiter = ',', default_value = "demo1")]
    pub presets: Vec<String>,
    /// Comma list of window sizes WxH.
    #[arg(long, value_delimiter = ',', value_parser = parse_size, default_value = "1024x700")]
    pub sizes: Vec<(u32, u32)>,
    /// Seconds of camera motion.
    #[arg(long, default_value_t = 6.0, value_parser = parse_seconds)]
    pub seconds: f64,
    /// Seconds of idle CPU sampling after convergence.
    #[arg(long, default_value_t = 5.0, value_parser = parse_seconds)]
    pub idle_seconds: f64,
    /// The window's frame budget.
    #[arg(long, default_value_t = 33.0, value_parser = parse_budget)]
    pub budget_ms: f64,
    /// Samples to converge to.
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: u32,
    /// Temporal reprojection while moving: a row per mode (on, off, nofill: on without the
    /// fill of pixels new to the history, reuse: on with the marcher feature depth_reuse, each
    /// moving frame's rays starting from last frame's depth).
    #[arg(long, value_delimiter = ',', value_parser = ["on", "off", "nofill", "reuse"], default_value = "on,off")]
    pub taa: Vec<String>,
    /// Screenshots of moving frames compared with a 16-sample render (0: none).
    #[arg(long, default_value_t = 12, value_parser = clap::value_parser!(u32).range(0..=200))]
    pub psnr_frames: u32,
    /// Output format.
    #[arg(long, value_enum, default_value = "md")]
    pub format: marchlab_lab::report::Format,
}
