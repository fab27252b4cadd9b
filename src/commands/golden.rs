//! `marchlab golden [--update]`: compare every preset with its reference image, or rewrite
//! the references.

use std::path::Path;
use std::process::ExitCode;

use anyhow::Result;
use marchlab_gpu::HeadlessContext;
use marchlab_lab::golden;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::Project;

pub fn run(project: &Project, update: bool) -> Result<ExitCode> {
    let root = project
        .presets_dir
        .parent()
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let ctx = HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let (w, h) = golden::SIZE;
    let mut failed = 0;
    for (name, file) in project.preset_files() {
        let rgba = golden::render(&mut engine, project, &file)?;
        if update {
            let out = golden::dir(&root).join(format!("{name}.png"));
            marchlab_capture::capture::write_png(&out, w, h, &rgba, &[])?;
            println!("wrote {}", out.display());
            continue;
        }
        match golden::compare_with_reference(&root, &name, &rgba) {
            Ok(e) if e.psnr_db >= golden::MIN_PSNR_DB => {
                println!("ok {name}: PSNR {:.1} dB", e.psnr_db)
            }
            Ok(e) => {
                failed += 1;
                println!(
                    "FAILED {name}: PSNR {:.1} dB < {} dB",
                    e.psnr_db,
                    golden::MIN_PSNR_DB
                );
            }
            Err(msg) => {
                failed += 1;
                println!("FAILED {name}: {msg}");
            }
        }
    }
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
