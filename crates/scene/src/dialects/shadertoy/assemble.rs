//! A project's passes assembled (GL-free): each pass is `common.glsl` then its own file,
//! wrapped like any Shadertoy shader; buffer passes keep their alpha.

use std::path::{Path, PathBuf};

use super::entry::{check_entry, EntryKind};
use super::project::{PassSpec, ProjectSpec, SETTINGS};
use crate::channels::{Channel, PassAssembly, CUBE_A, PASSES};
use crate::error::SceneError;
use marchlab_shader::{
    assemble_traced, AssembleOptions, Assembled, ChannelSampler, Reads, Seen, Unsaved,
};

/// The project in `dir`: its spec, the image pass and the buffer passes. Everything read or
/// looked for goes into `reads` (a new buffer file, the settings file, textures).
pub fn assemble_project(
    dir: &Path,
    roots: &[PathBuf],
    defines: &[(String, String)],
    unsaved: &Unsaved,
    reads: &mut Reads,
) -> Result<(ProjectSpec, Assembled, Vec<PassAssembly>), SceneError> {
    let settings = read_settings(dir, unsaved, reads)?;
    let spec = ProjectSpec::parse(dir, settings.as_deref())?;
    assemble_spec(spec, roots, defines, unsaved, reads)
}

/// The passes of `spec` assembled (a project folder's, or a VS Code Shader Toy file's).
pub fn assemble_spec(
    spec: ProjectSpec,
    roots: &[PathBuf],
    defines: &[(String, String)],
    unsaved: &Unsaved,
    reads: &mut Reads,
) -> Result<(ProjectSpec, Assembled, Vec<PassAssembly>), SceneError> {
    let mut unsaved = unsaved.clone();
    for (path, text) in &spec.virtual_files {
        unsaved = unsaved.with(path, text);
    }
    let unsaved = &unsaved;
    for t in spec.texture_files() {
        reads.files.insert(t.clone(), Seen::now(&t));
    }
    let mut image = None;
    let mut passes = Vec::new();
    let mut errors: Vec<SceneError> = Vec::new();
    for pass in &spec.passes {
        let assembled = match assemble_pass(&spec, pass, roots, defines, unsaved, reads) {
            Ok(a) => a,
            Err(e) => {
                errors.push(e);
                continue;
            }
        };
        match pass.buffer {
            Some(buffer) => passes.push(PassAssembly {
                buffer,
                file: pass.file.clone(),
                assembled,
                channels: pass.channels.clone(),
            }),
            None => image = Some(assembled),
        }
    }
    match errors.len() {
        0 => {}
        1 => return Err(errors.remove(0)),
        _ => return Err(SceneError::Many(errors)),
    }
    let image = image.ok_or_else(|| crate::error::ProjectError::Folder {
        dir: spec.dir.clone(),
        what: "no image pass".into(),
    })?;
    Ok((spec, image, passes))
}

/// `shadertoy.toml`'s text, if the file exists; every pass file and the settings are put in
/// `reads`, found or not, so creating one later rebuilds.
fn read_settings(
    dir: &Path,
    unsaved: &Unsaved,
    reads: &mut Reads,
) -> Result<Option<String>, SceneError> {
    let base = dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf());
    for name in ["image.glsl", "common.glsl"]
        .iter()
        .map(|s| s.to_string())
        .chain(PASSES.iter().map(|b| format!("{b}.glsl")))
    {
        let p = base.join(name);
        if !p.is_file() {
            reads.missing(&p);
        }
    }
    let settings_file = base.join(SETTINGS);
    match unsaved.read(&settings_file) {
        Ok(bytes) => {
            reads.read(&settings_file, &bytes);
            let text =
                String::from_utf8(bytes).map_err(|_| crate::error::ProjectError::Syntax {
                    file: settings_file.clone(),
                    line: 1,
                    message: "not UTF-8; save it as UTF-8".into(),
                })?;
            Ok(Some(text))
        }
        Err(_) if !settings_file.exists() => {
            reads.missing(&settings_file);
            Ok(None)
        }
        Err(e) => {
            reads.read(&settings_file, &[]);
            Err(crate::error::ProjectError::Folder {
                dir: settings_file.clone(),
                what: format!("cannot read the project's settings ({e}); {SETTINGS} must be a file: remove or replace it"),
            }
            .into())
        }
    }
}

/// One pass: `common.glsl` as its prelude, the project folder as its first root.
fn assemble_pass(
    spec: &ProjectSpec,
    pass: &PassSpec,
    roots: &[PathBuf],
    defines: &[(String, String)],
    unsaved: &Unsaved,
    reads: &mut Reads,
) -> Result<Assembled, SceneError> {
    let mut defines = defines.to_vec();
    if pass.buffer.is_some() {
        defines.push(("MARCHLAB_BUFFER_PASS".into(), "1".into()));
    }
    if pass.buffer == Some(CUBE_A) {
        defines.push(("MARCHLAB_CUBE_PASS".into(), "1".into()));
    }
    let opts = AssembleOptions {
        roots: std::iter::once(spec.dir.clone())
            .chain(roots.iter().cloned())
            .collect(),
        effects: Vec::new(),
        defines,
        shared_defines: Vec::new(),
        channel_samplers: pass.channels.clone().map(|c| match c {
            Some(Channel::Volume { .. }) => ChannelSampler::Volume,
            Some(Channel::Cubemap { .. }) => ChannelSampler::Cube,
            _ => ChannelSampler::Flat,
        }),
        prelude: spec.common.clone(),
        preamble: None,
        unsaved: unsaved.clone(),
        version: None,
        vscode_directives: spec.vscode,
    };
    let (assembled, r) = assemble_traced(&pass.file, &opts);
    reads.merge(r);
    let assembled = assembled?;
    let cube = pass.buffer == Some(CUBE_A);
    if cube || !assembled.shadertoy {
        // The entry at the user's own line, before the driver could point into the wrapper.
        let text = unsaved
            .read(&pass.file)
            .map(|b| String::from_utf8_lossy(&b).into_owned())
            .unwrap_or_default();
        let kind = if cube {
            EntryKind::Cube
        } else {
            EntryKind::Image
        };
        check_entry(&pass.file, &text, kind)?;
    }
    Ok(assembled)
}
