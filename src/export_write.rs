//! Writing an export: compiled as Shadertoy's WebGL2 compiles it, then written whole;
//! never over a file unless asked. `export-shadertoy`, the console and the window's button
//! all write through here.

use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use marchlab_scene::dialects::shadertoy::export::Exported;

/// How a refusal to replace a file says to replace it.
#[derive(Clone, Copy)]
pub enum Asked {
    /// The command line: `--force`.
    Cli,
    /// The console: `export-shadertoy FILE --force`.
    Console,
}

/// The export's text for `out`'s extension, compiled as Shadertoy compiles it, then written
/// whole (bytes written). Nothing is written when any check fails.
pub fn write(
    gl: &glow::Context,
    exported: &Exported,
    out: &Path,
    force: bool,
    asked: Asked,
) -> Result<usize> {
    if out.is_dir() {
        bail!(
            "{}: error: is a folder; give FILE.glsl or FILE.json (e.g. {})",
            out.display(),
            out.join("scene.json").display()
        );
    }
    let text = exported
        .text_for(out)
        .map_err(|e| anyhow::anyhow!("{}: error: {e}", out.display()))?;
    if out.exists() && !force {
        let o = out.display();
        match asked {
            Asked::Cli => {
                bail!("{o}: error: exists; pass --force to replace it (nothing was written)")
            }
            Asked::Console => {
                bail!("{o} exists; export-shadertoy {o} --force replaces it (nothing was written)")
            }
        }
    }
    marchlab_render::export_check::compile_export(gl, exported)?;
    marchlab_output::write(out, text.as_bytes())?;
    Ok(text.len())
}

/// `NAME.shadertoy.glsl`, or the first `NAME.shadertoy-K.glsl` that does not exist: the
/// window's button never replaces a file.
pub fn fresh_name(stem: &str) -> PathBuf {
    let first = PathBuf::from(format!("{stem}.shadertoy.glsl"));
    if !first.exists() {
        return first;
    }
    (2..)
        .map(|k| PathBuf::from(format!("{stem}.shadertoy-{k}.glsl")))
        .find(|p| !p.exists())
        .unwrap_or(first)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_buttons_name_is_never_a_file_that_exists() {
        let dir = tempfile::tempdir().expect("dir");
        let stem = dir.path().join("demo1");
        let stem = stem.to_str().expect("utf-8");
        let first = fresh_name(stem);
        assert_eq!(first, PathBuf::from(format!("{stem}.shadertoy.glsl")));
        std::fs::write(&first, "x").expect("write");
        let second = fresh_name(stem);
        assert_eq!(second, PathBuf::from(format!("{stem}.shadertoy-2.glsl")));
        std::fs::write(&second, "x").expect("write");
        assert_eq!(
            fresh_name(stem),
            PathBuf::from(format!("{stem}.shadertoy-3.glsl"))
        );
    }
}
