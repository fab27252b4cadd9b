//! `marchlab check`: compile presets, shader files or Shadertoy projects (every pass, the sound pass too), print diagnostics compiler-style.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use marchlab_gpu::HeadlessContext;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};

/// What `check ITEMS...` names: preset names or files, and shader files; every preset when
/// none is given.
pub fn targets(project: &Project, items: &[String]) -> Vec<(String, PathBuf)> {
    if items.is_empty() {
        return project.preset_files();
    }
    items
        .iter()
        .map(|i| {
            let path = if i.ends_with(".glsl") {
                PathBuf::from(i)
            } else {
                project.preset_path(i)
            };
            (i.clone(), path)
        })
        .collect()
}

/// A project's sound pass compiled, as the window and `render --sound` build it (none: ok).
fn check_sound(gl: &glow::Context, dir: &Path, project: &Project) -> Result<(), String> {
    use marchlab_scene::dialects::shadertoy::sound::{assemble_sound, SOUND};
    let assembled = match assemble_sound(dir, &project.shader_roots) {
        Ok(Some(a)) => a,
        Ok(None) => return Ok(()),
        Err(e) => return Err(e.diagnostics().join("\n")),
    };
    let pass = marchlab_render::engine::sound::SoundPass::new(gl, &assembled, &dir.join(SOUND))
        .map_err(|e| e.diagnostics().join("\n"))?;
    pass.delete(gl);
    Ok(())
}

pub fn run(
    project: &Project,
    items: &[String],
    dirs: &[PathBuf],
    images: &[(String, PathBuf)],
) -> Result<ExitCode> {
    let mut targets = if items.is_empty() && !dirs.is_empty() {
        Vec::new()
    } else {
        targets(project, items)
    };
    targets.extend(dirs.iter().map(|d| (d.display().to_string(), d.clone())));
    let ctx = HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    let mut failed = 0;
    for (name, path) in &targets {
        let config = if dirs.contains(path) {
            if path.is_dir() {
                Ok(SceneConfig::from_project(path))
            } else {
                Err(format!(
                    "{}: error: not a folder; give a Shadertoy project folder",
                    path.display()
                ))
            }
        } else if path
            .extension()
            .and_then(|x| x.to_str())
            .is_some_and(|x| SHADER_EXTENSIONS.contains(&x))
        {
            if path.is_file() {
                let mut c = SceneConfig::from_shader(path);
                c.images = images.to_vec();
                Ok(c)
            } else {
                Err(format!(
                    "{}: error: shader file not found; check the path",
                    path.display()
                ))
            }
        } else {
            SceneConfig::from_preset(path).map_err(|e| e.to_string())
        };
        let result = config.and_then(|c| {
            let loaded = engine
                .load(project, &c)
                .map(|l| {
                    let mut warnings: Vec<String> =
                        l.program.warnings.iter().map(|w| w.to_string()).collect();
                    warnings.extend(l.assembly.warnings.iter().cloned());
                    (l.compile_ms, warnings)
                })
                .map_err(|e| e.to_string())?;
            if dirs.contains(path) {
                check_sound(&ctx.gl, path, project)?;
            }
            Ok(loaded)
        });
        match result {
            Ok((ms, warnings)) => {
                for w in warnings {
                    println!("{w}");
                }
                println!("ok {name} ({ms:.0} ms)");
            }
            Err(e) => {
                failed += 1;
                println!("{e}");
                println!("FAILED {name}");
            }
        }
    }
    println!("{} checked, {failed} failed", targets.len());
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// What `check` reads as a shader file, not a preset: marchlab's `.glsl` and the names other
/// homes give fragment shaders (The Book of Shaders' `.frag`, ISF's `.fs`, `.fsh`).
const SHADER_EXTENSIONS: &[&str] = &["glsl", "frag", "fs", "fsh"];
