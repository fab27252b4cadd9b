//! `marchlab init DIR`: a workspace to edit — the library (copied from the binary), a scene
//! copied from the template and a preset for it. Its `shaders/` is a shader root for every
//! preset under it (see `Project::roots_for_preset`).

use std::path::Path;
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use marchlab::embedded::FILES;

/// The scene a new workspace starts from.
const TEMPLATE_SCENE: &str = "shaders/scenes/basic.glsl";
const TEMPLATE_PRESET: &str = "presets/basic.toml";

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
    let mut preset: marchlab::preset::Preset =
        toml::from_str(std::str::from_utf8(file(TEMPLATE_PRESET)?)?)
            .context("the template preset")?;
    preset.title = name.to_string();
    preset.description = format!("A new scene, copied from {TEMPLATE_SCENE}.");
    preset.figure = None;
    preset.scene = format!("scenes/{name}.glsl").into();
    let preset_file = dir.join(format!("presets/{name}.toml"));
    std::fs::create_dir_all(dir.join("presets"))
        .with_context(|| format!("{}: cannot create presets/", dir.display()))?;
    preset.save(&preset_file)?;
    println!("created workspace {}", dir.display());
    println!("  scene   {}", dir.join(&scene_rel).display());
    println!("  preset  {}", preset_file.display());
    println!("  library {}", dir.join("shaders/lib").display());
    println!("run it:   marchlab run --preset {}", preset_file.display());
    Ok(ExitCode::SUCCESS)
}
