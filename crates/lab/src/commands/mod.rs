//! The headless commands that measure: `bench` (frame time and SDF evaluations per preset
//! and size), `bench-compile` (the uncached cost of a program), `sweep` (accuracy against
//! time, swept uniforms against a high-accuracy reference) and `cost` (what each effect and
//! marcher variant costs). Each module holds its command's arguments and its `run`; the CLI
//! edge parses and dispatches.

use anyhow::Result;
use marchlab_scene::scene::SceneConfig;

pub mod bench;
pub mod bench_compile;
pub mod cost;
pub mod sweep;
mod sweep_report;

/// A progress bar on stderr (hidden when stderr is not a terminal).
pub fn progress(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} {elapsed}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    bar
}

/// Apply `NAME=VALUE` settings that the program declares; returns those applied.
pub fn apply_settings(
    config: &mut SceneConfig,
    specs: &[marchlab_shader::UniformSpec],
    settings: &[(String, String)],
) -> Result<Vec<String>> {
    let mut applied = Vec::new();
    for (name, value) in settings {
        if specs.iter().any(|s| &s.name == name) {
            config.set_value(specs, name, value)?;
            applied.push(format!("{name}={value}"));
        }
    }
    Ok(applied)
}
