//! `marchlab export-isf`: a preset or shader file as an ISF generator. The `.fs` and the
//! pictures it imports are staged, compiled as marchlab runs an ISF file (GLSL ES 1.00 on the
//! driver), and only then written, all of them or none; an existing file is replaced only
//! with `--force`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::OnceLock;

use anyhow::{bail, Context, Result};
use marchlab_gpu::HeadlessContext;
use marchlab_render::engine::Engine;
use marchlab_scene::dialects::isf::export::IsfExport;
use marchlab_scene::scene::{Project, SceneConfig};

use crate::cli::ExportIsfArgs;

pub fn run(project: &Project, args: &ExportIsfArgs) -> Result<ExitCode> {
    let mut config = super::scene_config(project, &args.scene)?;
    if !args.scene.set.is_empty() {
        let assembly = config.assemble(project)?;
        super::apply_sets(&mut config, &assembly, &args.scene.set)?;
    }
    let out = &args.out;
    if out.is_dir() || out.extension().and_then(|e| e.to_str()) != Some("fs") {
        bail!(
            "{}: error: give FILE.fs (an ISF fragment file), e.g. --out scene.fs",
            out.display()
        );
    }
    let exported = marchlab_scene::export::isf(&config, project)?;
    let files = files(&exported, out)?;
    if !args.force {
        // The .fs is never replaced unasked; a picture beside it only when its bytes differ.
        let taken = |(i, (p, bytes)): &(usize, &(PathBuf, Vec<u8>))| {
            if *i == 0 {
                p.exists()
            } else {
                differs(p, bytes)
            }
        };
        if let Some((_, (path, _))) = files.iter().enumerate().find(|f| taken(f)) {
            bail!(
                "{}: error: exists; pass --force to replace it (nothing was written)",
                path.display()
            );
        }
    }
    compile_staged(project, &exported, &files)?;
    marchlab_output::write_set(&files).with_context(|| format!("writing {}", out.display()))?;
    for note in &exported.notes {
        println!("note: {note}");
    }
    println!(
        "exported {} ({} bytes, {} imported picture{})",
        out.display(),
        exported.text.len(),
        exported.images.len(),
        if exported.images.len() == 1 { "" } else { "s" }
    );
    Ok(ExitCode::SUCCESS)
}

/// The `.fs` and each imported picture, at their places beside `out`.
fn files(exported: &IsfExport, out: &Path) -> Result<Vec<(PathBuf, Vec<u8>)>> {
    let dir = out.parent().unwrap_or(Path::new(""));
    let mut files = vec![(out.to_path_buf(), exported.text.clone().into_bytes())];
    for (name, source) in &exported.images {
        let bytes = std::fs::read(source)
            .with_context(|| format!("{}: cannot read the picture to import", source.display()))?;
        files.push((dir.join(name), bytes));
    }
    Ok(files)
}

/// A file is there with other bytes (the same picture again is no loss).
fn differs(path: &Path, bytes: &[u8]) -> bool {
    path.exists() && std::fs::read(path).map_or(true, |old| old != bytes)
}

/// The files written to a folder of their own and the `.fs` loaded and compiled there as
/// `render --shader` would; a refusal names the user's file and line.
fn compile_staged(
    project: &Project,
    exported: &IsfExport,
    files: &[(PathBuf, Vec<u8>)],
) -> Result<()> {
    let stage = tempfile::Builder::new()
        .prefix("marchlab-isf-")
        .tempdir()
        .context("a folder to compile the export in")?;
    // A private folder, removed after: not an output, so plain writes.
    let mut entry = None;
    for (path, bytes) in files {
        let staged = stage.path().join(path.file_name().unwrap_or_default());
        std::fs::write(&staged, bytes).with_context(|| format!("{}", staged.display()))?;
        entry.get_or_insert(staged);
    }
    let entry = entry.context("nothing to write")?;
    let ctx = HeadlessContext::new()?;
    let mut engine = Engine::new(ctx.gl.clone())?;
    if let Err(e) = engine.load(project, &SceneConfig::from_shader(&entry)) {
        // A staged picture's error names the user's picture it was copied from.
        let diagnostics: Vec<String> = e
            .diagnostics()
            .into_iter()
            .map(|d| {
                exported.images.iter().fold(d, |d, (name, source)| {
                    let staged = stage.path().join(name).display().to_string();
                    d.replace(&staged, &source.display().to_string())
                })
            })
            .collect();
        bail!("{}", located(exported, &entry, &diagnostics));
    }
    Ok(())
}

/// The first error of the staged file's compile, at the line it came from.
fn located(exported: &IsfExport, entry: &Path, diagnostics: &[String]) -> String {
    static RE: OnceLock<regex::Regex> = OnceLock::new();
    let re = RE.get_or_init(|| {
        regex::Regex::new(r"^(.*?):(\d+)(?::\d+)?: error: (.*)$").expect("pattern")
    });
    let staged = entry.display().to_string();
    for d in diagnostics {
        let Some(c) = re.captures(d) else { continue };
        let what = format!(
            "an ISF host's GLSL ES 1.00 refuses the export: {}; nothing was written",
            &c[3]
        );
        if c[1] != *staged {
            return format!("{}: error: {what}", &c[1]);
        }
        let line: usize = c[2].parse().unwrap_or(0);
        return match exported.origins.get(line.wrapping_sub(1)).cloned().flatten() {
            Some((file, l)) => format!("{}:{l}: error: {what}", file.display()),
            None => format!("<exported .fs>:{line}: error: {what} (a line the exporter wrote: please report it)"),
        };
    }
    // Not a line: a file the export reads (an imported picture that is not one).
    match diagnostics.iter().find_map(|d| d.split_once(": error: ")) {
        Some((file, what)) => format!("{file}: error: {what}; nothing was written"),
        None => format!(
            "the export does not load as ISF ({}); nothing was written",
            diagnostics.join("; ")
        ),
    }
}
