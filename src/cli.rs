//! Command-line interface (clap derive). Dispatch lives in main.rs, work in `commands/`.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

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
        /// Preset names, preset files (.toml) or shader files (.glsl); default: all presets.
        items: Vec<String>,
    },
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
    #[arg(long, conflicts_with = "shader")]
    pub preset: Option<String>,
    /// A fragment shader file (complete `main`, or Shadertoy `mainImage`).
    #[arg(long)]
    pub shader: Option<PathBuf>,
    /// Override a uniform: NAME=VALUE (vectors as 1,2,3); repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Scene time in seconds.
    #[arg(long)]
    pub time: Option<f64>,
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
}

/// `marchlab render`.
#[derive(Args, Debug, Clone)]
pub struct RenderArgs {
    /// The scene.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output PNG.
    #[arg(long)]
    pub out: PathBuf,
    /// Image size WxH.
    #[arg(long, default_value = "600x400", value_parser = parse_size)]
    pub size: (u32, u32),
}

/// Parse `WxH`.
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}` is not WxH (e.g. 600x400)"))?;
    let w: u32 = w
        .trim()
        .parse()
        .map_err(|_| format!("`{w}` is not a width"))?;
    let h: u32 = h
        .trim()
        .parse()
        .map_err(|_| format!("`{h}` is not a height"))?;
    if w == 0 || h == 0 {
        return Err(format!("`{s}`: width and height must be at least 1"));
    }
    Ok((w, h))
}
