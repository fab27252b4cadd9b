//! A project's passes assembled (GL-free): each pass is `common.glsl` then its own file,
//! wrapped like any Shadertoy shader; buffer passes keep their alpha.

use std::path::{Path, PathBuf};

use super::project::{Channel, ProjectSpec, BUFFERS, SETTINGS};
use crate::scene::BuildError;
use crate::shader::{assemble_traced, AssembleOptions, Assembled, Reads, Seen};

/// One buffer pass, ready to compile.
#[derive(Clone, Debug)]
pub struct PassAssembly {
    /// Buffer index (0..3 = A..D).
    pub buffer: usize,
    /// Its file.
    pub file: PathBuf,
    /// Source and map.
    pub assembled: Assembled,
    /// `iChannel0..3`.
    pub channels: [Option<Channel>; 4],
}

/// The project in `dir`: its spec, the image pass and the buffer passes. Everything read or
/// looked for goes into `reads` (a new buffer file, the settings file, textures).
pub fn assemble_project(
    dir: &Path,
    roots: &[PathBuf],
    defines: &[(String, String)],
    reads: &mut Reads,
) -> Result<(ProjectSpec, Assembled, Vec<PassAssembly>), BuildError> {
    let base = dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf());
    for name in ["image.glsl", "common.glsl"]
        .iter()
        .map(|s| s.to_string())
        .chain(BUFFERS.iter().map(|b| format!("{b}.glsl")))
    {
        let p = base.join(name);
        if !p.is_file() {
            reads.missing(&p);
        }
    }
    let settings_file = base.join(SETTINGS);
    let settings = match std::fs::read(&settings_file) {
        Ok(bytes) => {
            reads.read(&settings_file, &bytes);
            Some(
                String::from_utf8(bytes).map_err(|_| super::ProjectError::Syntax {
                    file: settings_file.clone(),
                    line: 1,
                    message: "not UTF-8; save it as UTF-8".into(),
                })?,
            )
        }
        Err(_) => {
            reads.missing(&settings_file);
            None
        }
    };
    let spec = ProjectSpec::parse(dir, settings.as_deref())?;
    for t in spec.texture_files() {
        reads.files.insert(t.clone(), Seen::now(&t));
    }
    let mut image = None;
    let mut passes = Vec::new();
    for pass in &spec.passes {
        let mut defines = defines.to_vec();
        if pass.buffer.is_some() {
            defines.push(("MARCHLAB_BUFFER_PASS".into(), "1".into()));
        }
        let opts = AssembleOptions {
            roots: std::iter::once(spec.dir.clone())
                .chain(roots.iter().cloned())
                .collect(),
            effects: Vec::new(),
            defines,
            prelude: spec.common.clone(),
        };
        let (assembled, r) = assemble_traced(&pass.file, &opts);
        reads.merge(r);
        let assembled = assembled?;
        if !assembled.shadertoy {
            return Err(crate::shader::AssembleError::NoEntry {
                file: pass.file.clone(),
            }
            .into());
        }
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
    let image = image.ok_or_else(|| super::ProjectError::Folder {
        dir: spec.dir.clone(),
        what: "no image pass".into(),
    })?;
    Ok((spec, image, passes))
}
