//! `marchlab export-shadertoy`: a preset, shader or project as Shadertoy runs it, written
//! atomically; an existing file is replaced only with `--force`.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{bail, Result};
use marchlab_scene::scene::Project;
use marchlab_scene::shadertoy::export::{export_scene, ExportOptions, Exported};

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
    let exported = export_scene(&config, project, opts)?;
    let written = write(&exported, &args.out, args.force)?;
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

/// The export's text for `out`'s extension, written whole (bytes written).
pub fn write(exported: &Exported, out: &Path, force: bool) -> Result<usize> {
    let text = exported
        .text_for(out)
        .map_err(|e| anyhow::anyhow!("{}: error: {e}", out.display()))?;
    if out.exists() && !force {
        bail!(
            "{}: error: exists; pass --force to replace it (nothing was written)",
            out.display()
        );
    }
    marchlab_output::write(out, text.as_bytes())?;
    Ok(text.len())
}
