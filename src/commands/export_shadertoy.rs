//! `marchlab export-shadertoy`: a preset, shader or project as Shadertoy runs it, compiled
//! as Shadertoy's WebGL2 compiles it before it is written (atomically); an existing file is
//! replaced only with `--force`, through the writer the window's console and button use.

use std::process::ExitCode;

use anyhow::Result;
use marchlab::export_write::{write, Asked};
use marchlab_gpu::HeadlessContext;
use marchlab_scene::dialects::shadertoy::export::ExportOptions;
use marchlab_scene::scene::Project;

use crate::cli::ExportShadertoyArgs;

pub fn run(project: &Project, args: &ExportShadertoyArgs) -> Result<ExitCode> {
    let mut config = super::scene_config(project, &args.scene)?;
    if !args.scene.set.is_empty() {
        let assembly = config.assemble(project)?;
        super::apply_sets(&mut config, &assembly, &args.scene.set)?;
    }
    let opts = ExportOptions {
        mouse_orbit: args.mouse_orbit,
        keep_uniforms: args.keep_uniforms,
    };
    let exported = marchlab_scene::export::shadertoy(&config, project, opts)?;
    let ctx = HeadlessContext::new()?;
    let written = write(&ctx.gl, &exported, &args.out, args.force, Asked::Cli)?;
    for note in &exported.notes {
        println!("note: {note}");
    }
    println!(
        "exported {} ({written} bytes, {} pass{})",
        args.out.display(),
        exported.passes.len(),
        if exported.passes.len() == 1 { "" } else { "es" }
    );
    Ok(ExitCode::SUCCESS)
}
