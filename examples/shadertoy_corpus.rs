//! Shadertoy shaders held against Shadertoy's host: every file of DIR — Shadertoy's passes
//! one after another under `// ==== Name (type) ====` lines, or a bare `mainImage` — is
//! rendered by marchlab as a project (the same engine as `render --project`) and by headless
//! Chromium wrapped as Shadertoy wraps a pass (tests/browser/page.html), at 160x120 and time
//! T (default 1.25), and the two pictures' PSNR printed. Multi-pass shaders, and those that
//! read a channel (their inputs are not in the file) or `iDate`, are listed and skipped.
//! `cargo run --release --example shadertoy_corpus -- DIR [T]`, inside the checkout.

#[path = "../tests/common/browser.rs"]
mod browser;
#[path = "../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};

use marchlab_scene::scene::SceneConfig;

/// The passes of a file: (type, code).
fn passes(text: &str) -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = Vec::new();
    for line in text.lines() {
        let header = line
            .strip_prefix("// ==== ")
            .and_then(|l| l.strip_suffix(" ===="))
            .and_then(|l| l.rsplit_once(" ("))
            .and_then(|(_, kind)| kind.strip_suffix(')'));
        match (header, out.last_mut()) {
            (Some(kind), _) => out.push((kind.to_string(), String::new())),
            (None, Some((_, code))) => {
                code.push_str(line);
                code.push('\n');
            }
            (None, None) => out.push(("image".into(), format!("{line}\n"))),
        }
    }
    out
}

/// Why a shader is left out of the comparison, if it is.
fn skipped(passes: &[(String, String)]) -> Option<String> {
    let kinds: Vec<&str> = passes.iter().map(|(k, _)| k.as_str()).collect();
    if kinds != ["image"] {
        return Some(format!("passes {kinds:?}"));
    }
    let code = &passes[0].1;
    if let Some(c) = (0..4).find(|c| code.contains(&format!("iChannel{c}"))) {
        return Some(format!("reads iChannel{c}"));
    }
    code.contains("iDate").then(|| "reads iDate".into())
}

fn main() {
    let mut args = std::env::args().skip(1);
    let Some(dir) = args.next().map(PathBuf::from) else {
        eprintln!("usage: shadertoy_corpus DIR [T]");
        std::process::exit(2);
    };
    let time: f64 = args.next().and_then(|t| t.parse().ok()).unwrap_or(1.25);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    let scratch = tempfile::tempdir().expect("scratch");
    let (_ctx, mut engine) = common::engine();
    let (mut compared, mut close, mut ours_failed, mut skipped_n, mut both_refuse) =
        (0, 0, 0, 0, 0);
    for file in &files {
        let name = file
            .file_stem()
            .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
        let text = std::fs::read_to_string(file).unwrap_or_default();
        let passes = passes(&text);
        if let Some(why) = skipped(&passes) {
            println!("{name}: skipped ({why})");
            skipped_n += 1;
            continue;
        }
        let code = &passes[0].1;
        let project = scratch.path().join(format!("p{compared}"));
        common::write(&project, "image.glsl", code);
        let mine = ours(&mut engine, &project, time);
        let result = browser::run_page(scratch.path(), &[browser::pass(&name, code, time, &[])]);
        let theirs = &result["results"][0];
        match (mine, theirs["pixels"].as_str()) {
            (Err(e), None) => {
                println!(
                    "{name}: both refuse it; marchlab: {}",
                    e.lines().next().unwrap_or("")
                );
                both_refuse += 1;
            }
            (Err(e), Some(_)) => {
                println!(
                    "{name}: only marchlab refuses it: {}",
                    e.lines().next().unwrap_or("")
                );
                ours_failed += 1;
            }
            (Ok(_), None) => println!("{name}: only the browser refuses it: {}", theirs["error"]),
            (Ok(pixels), Some(hex)) => {
                let e = marchlab_lab::image_diff::compare_rgba(&browser::unhex(hex), &pixels);
                compared += 1;
                if e.psnr_db >= 40.0 {
                    close += 1;
                }
                println!("{name}: {:.1} dB", e.psnr_db);
            }
        }
    }
    println!(
        "{} files: {compared} compared, {close} at 40 dB or more; {both_refuse} refused by both; {ours_failed} refused by marchlab alone; {skipped_n} skipped",
        files.len()
    );
}

/// marchlab's picture of the project at `time`, or its error.
fn ours(
    engine: &mut marchlab_render::engine::Engine,
    project: &Path,
    time: f64,
) -> Result<Vec<u8>, String> {
    let mut config = SceneConfig::from_project(project);
    config.time = time;
    engine
        .load(&common::project(), &config)
        .map_err(|e| e.to_string())?;
    engine
        .render(
            &config,
            &marchlab_render::engine::RenderRequest::new(common::W, common::H),
        )
        .map(|rb| rb.color)
        .map_err(|e| e.to_string())
}
