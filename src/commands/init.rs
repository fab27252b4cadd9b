//! `marchlab init DIR`: a workspace to edit — the library (copied from the binary), a scene
//! copied from the template and a preset for it. Its `shaders/` is a shader root for every
//! preset under it (see `Project::roots_for_preset`).

use std::path::Path;
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use marchlab_scene::embedded::FILES;

/// The scene a new workspace starts from.
const TEMPLATE_SCENE: &str = "shaders/scenes/basic.glsl";
const TEMPLATE_PRESET: &str = "presets/basic.toml";

/// Longest `--name`: it names `NAME.glsl` and `NAME.toml`, and file names stop at 255 bytes.
const MAX_NAME: usize = 200;

pub fn run(dir: &Path, name: &str) -> Result<ExitCode> {
    if name.is_empty()
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
    {
        bail!(
            "--name {name}: use letters, digits, `_` and `-` (it names the scene and preset files)"
        );
    }
    if name.len() > MAX_NAME {
        bail!(
            "--name: {} characters; use at most {MAX_NAME} (it names the scene and preset files; nothing was written)",
            name.len()
        );
    }
    if dir.exists()
        && std::fs::read_dir(dir)
            .with_context(|| format!("{}: cannot read the folder", dir.display()))?
            .next()
            .is_some()
    {
        bail!(
            "{}: the folder is not empty; give a new or empty folder (nothing was written)",
            dir.display()
        );
    }
    // Everything is written into a folder beside DIR, then renamed into place: a failure
    // leaves DIR as it was.
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent)
        .with_context(|| format!("{}: cannot create the folder", parent.display()))?;
    let staging = tempfile::Builder::new()
        .prefix(".marchlab-init-")
        .tempdir_in(&parent)
        .with_context(|| {
            format!(
                "{}: cannot write there (nothing was written)",
                parent.display()
            )
        })?;
    let preset_file = write_workspace(staging.path(), name).context("nothing was written")?;
    if dir.exists() {
        // Empty (checked above): rename replaces an empty folder.
        std::fs::remove_dir(dir)
            .with_context(|| format!("{}: cannot replace the empty folder", dir.display()))?;
    }
    let staged = staging.keep();
    if let Err(e) = std::fs::rename(&staged, dir) {
        let _ = std::fs::remove_dir_all(&staged);
        bail!(
            "{}: cannot create the workspace ({e}); nothing was written",
            dir.display()
        );
    }
    let scene_rel = format!("shaders/scenes/{name}.glsl");
    let preset_file = dir.join(preset_file);
    println!("created workspace {}", dir.display());
    println!("  scene   {}", dir.join(&scene_rel).display());
    println!("  preset  {}", preset_file.display());
    println!("  library {}", dir.join("shaders/lib").display());
    println!(
        "run it:   marchlab run --preset {}",
        shell_quote(&preset_file.to_string_lossy())
    );
    Ok(ExitCode::SUCCESS)
}

/// Write the workspace's files under `dir`; returns the preset's path relative to it.
fn write_workspace(dir: &Path, name: &str) -> Result<String> {
    let file = |rel: &str| -> Result<&[u8]> {
        FILES
            .iter()
            .find(|(p, _)| *p == rel)
            .map(|(_, b)| *b)
            .with_context(|| format!("{rel} is missing from this build"))
    };
    let write = |rel: &str, bytes: &[u8]| -> Result<()> {
        let p = dir.join(rel);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("{}: cannot create the folder", parent.display()))?;
        }
        std::fs::write(&p, bytes).with_context(|| format!("{}: cannot write", p.display()))
    };
    for (rel, bytes) in FILES.iter().filter(|(p, _)| p.starts_with("shaders/lib/")) {
        write(rel, bytes)?;
    }
    let scene_rel = format!("shaders/scenes/{name}.glsl");
    write(&scene_rel, file(TEMPLATE_SCENE)?)?;
    let mut preset: marchlab_scene::preset::Preset =
        toml::from_str(std::str::from_utf8(file(TEMPLATE_PRESET)?)?)
            .context("the template preset")?;
    preset.title = name.to_string();
    preset.description = format!("A new scene, copied from {TEMPLATE_SCENE}.");
    preset.figure = None;
    preset.scene = format!("scenes/{name}.glsl").into();
    let preset_rel = format!("presets/{name}.toml");
    std::fs::create_dir_all(dir.join("presets"))
        .with_context(|| format!("{}: cannot create presets/", dir.display()))?;
    preset.save(&dir.join(&preset_rel))?;
    Ok(preset_rel)
}

/// `text` as one shell word: as it is when it needs no quoting, else in single quotes.
fn shell_quote(text: &str) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || "/._-+:,=@%".contains(c);
    if !text.is_empty() && text.chars().all(plain) {
        text.to_string()
    } else {
        format!("'{}'", text.replace('\'', "'\\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::shell_quote;

    #[test]
    fn hints_quote_what_a_shell_would_split() {
        for (text, want) in [
            ("ws/presets/a.toml", "ws/presets/a.toml"),
            ("my ws/presets/a.toml", "'my ws/presets/a.toml'"),
            ("it's/a.toml", "'it'\\''s/a.toml'"),
        ] {
            assert_eq!(shell_quote(text), want, "{text}");
        }
    }
}
