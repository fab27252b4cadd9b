//! A scene made programs: the one way from a [`SceneConfig`] to its [`Assembly`]. A
//! Shadertoy folder is built by its dialect; any other file (a preset's scene, a `--shader`
//! file) by the home its source names ([`crate::dialects`]). This module sits above the
//! dialects, so none of them reaches back into it.

use marchlab_shader::Reads;

use crate::project::Project;
use crate::scene::{Assembly, SceneConfig, SceneError, Source};

impl SceneConfig {
    /// Assemble and check annotations and preset values (GL-free).
    pub fn assemble(&self, project: &Project) -> Result<Assembly, SceneError> {
        self.assemble_traced(project).0
    }

    /// Like [`Self::assemble`], and also every file it read (the preset's bytes as parsed,
    /// textures, shader files) or looked for in vain, success or not: what a reload watches.
    pub fn assemble_traced(&self, project: &Project) -> (Result<Assembly, SceneError>, Reads) {
        let mut reads = Reads::default();
        if let Source::Preset { file, preset, hash } = &self.source {
            let file = file.canonicalize().unwrap_or_else(|_| file.clone());
            reads
                .files
                .insert(file.clone(), marchlab_shader::Seen::Content(*hash));
            for r in &self.roots(project) {
                let scene = r.join(&preset.scene);
                match scene.canonicalize() {
                    Ok(_) => break,
                    Err(_) => reads.missing(&scene),
                }
            }
            for tex in preset.textures.values() {
                let p = preset.texture_path(&file, tex);
                let p = p.canonicalize().unwrap_or(p);
                reads
                    .files
                    .insert(p.clone(), marchlab_shader::Seen::now(&p));
            }
        }
        let result = match &self.source {
            Source::Project { dir } => {
                crate::dialects::shadertoy::folder::assemble_folder(self, dir, project, &mut reads)
            }
            _ => crate::dialects::assemble_file(self, project, &mut reads),
        };
        (result, reads)
    }
}
