//! `marchlab render`: one image through the shared engine, written as a PNG.

use std::process::ExitCode;

use anyhow::Result;
use marchlab::scene::Project;

use crate::cli::RenderArgs;

pub fn run(project: &Project, args: &RenderArgs) -> Result<ExitCode> {
    let mut config = super::scene_config(project, &args.scene)?;
    let (_ctx, mut engine) = super::headless_engine(project, &mut config, &args.scene.set)?;
    let (w, h) = args.size;
    let image = engine
        .render(&config, w, h, (1, 1))
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    marchlab::capture::write_png(&args.out, w, h, &image.color, &[])?;
    eprintln!("wrote {} ({w}x{h})", args.out.display());
    Ok(ExitCode::SUCCESS)
}
