//! Which programs an opened file is part of, GL-free: the presets whose include tree reaches
//! it, the Shadertoy project it belongs to, or the file itself when it is a whole shader.
//! Every target is checked the way the playground builds it.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use marchlab_scene::dialects::shadertoy::SETTINGS;
use marchlab_scene::scene::{LibraryCopy, Project, SceneConfig};
use marchlab_shader::content_hash;
use marchlab_shader::glsl_scan::{defines_fn, mentions_ident};
use marchlab_shader::{Reads, Seen, Unsaved};

/// One program to build.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Target {
    /// A preset: its name and file.
    Preset(String, PathBuf),
    /// A Shadertoy project folder.
    Project(PathBuf),
    /// A whole shader (`main` or `mainImage`) no preset uses.
    Shader(PathBuf),
}

impl Target {
    /// How messages name it: `preset demo1`, `project sky`, `shader a.glsl`.
    pub fn label(&self) -> String {
        let name = |p: &Path| {
            p.file_name()
                .map_or_else(|| p.display().to_string(), |n| n.to_string_lossy().into())
        };
        match self {
            Self::Preset(n, _) => format!("preset {n}"),
            Self::Project(d) => format!("project {}", name(d)),
            Self::Shader(f) => format!("shader {}", name(f)),
        }
    }

    /// The file a message without a location of its own is put on.
    pub fn file(&self) -> PathBuf {
        match self {
            Self::Preset(_, f) | Self::Shader(f) => f.clone(),
            Self::Project(d) => d.join("image.glsl"),
        }
    }

    /// The scene as the playground would build it, with the editor's unsaved texts.
    pub fn config(
        &self,
        unsaved: &Unsaved,
    ) -> Result<SceneConfig, marchlab_scene::scene::SceneError> {
        let mut config = match self {
            Self::Preset(_, file) => return SceneConfig::from_preset_unsaved(file, unsaved),
            Self::Project(dir) => SceneConfig::from_project(dir),
            Self::Shader(file) => SceneConfig::from_shader(file),
        };
        config.unsaved = unsaved.clone();
        Ok(config)
    }
}

/// Where a file lies: the checkout or workspace's project, or the embedded library's for a
/// file outside every one.
pub struct Place {
    /// Shader roots and presets.
    pub project: Project,
    /// Whether the file lies in a checkout or workspace.
    pub in_workspace: bool,
}

/// The project for `file` (its folder's checkout or workspace).
pub fn place_of(file: &Path) -> Result<Place, String> {
    let dir = file.parent().unwrap_or(Path::new("/"));
    let (project, library, _) = Project::discover_from(dir, &[]).map_err(|e| e.to_string())?;
    Ok(Place {
        project,
        in_workspace: !matches!(library, LibraryCopy::Embedded(_)),
    })
}

/// The targets of `file`: `chosen` preset names narrow the presets looked at (all when empty).
/// `Err` says, in words, why nothing uses it.
pub fn targets_of(
    file: &Path,
    place: &Place,
    unsaved: &Unsaved,
    chosen: &[String],
    reach: &mut Reach,
) -> Result<Vec<Target>, String> {
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_default();
    let folder = file.parent().unwrap_or(Path::new("/"));
    if name == SETTINGS || (is_glsl(file) && folder.join("image.glsl").is_file()) {
        return Ok(vec![Target::Project(folder.to_path_buf())]);
    }
    if name.ends_with(".toml") {
        let name = name.trim_end_matches(".toml").to_string();
        return Ok(vec![Target::Preset(name, file.to_path_buf())]);
    }
    if !is_glsl(file) {
        return Err(
            "not a GLSL file, preset or shadertoy.toml: marchlab checks .glsl and .toml files"
                .into(),
        );
    }
    let mut targets = Vec::new();
    if place.in_workspace {
        for (preset, preset_file) in place.project.preset_files() {
            if !chosen.is_empty() && !chosen.contains(&preset) {
                continue;
            }
            if reach.reaches(&place.project, &preset_file, file, unsaved) {
                targets.push(Target::Preset(preset, preset_file));
            }
        }
    }
    if targets.is_empty() && is_whole_shader(file, unsaved) {
        targets.push(Target::Shader(file.to_path_buf()));
    }
    if targets.is_empty() {
        let why = if !place.in_workspace {
            "outside every marchlab checkout or workspace, and not a whole shader (no `main` or `mainImage`); open it from a workspace (`marchlab init`) or include it from a scene"
        } else if chosen.is_empty() {
            "no preset includes this file and it is not a whole shader (no `main` or `mainImage`); include it from a scene, or name the presets to check in marchlab-lsp.toml"
        } else {
            "none of the presets named in marchlab-lsp.toml or the initialisation options includes this file"
        };
        return Err(why.into());
    }
    Ok(targets)
}

fn is_glsl(file: &Path) -> bool {
    file.extension()
        .is_some_and(|x| x == "glsl" || x == "frag" || x == "fs")
}

/// What each preset's program read when last assembled: a preset is assembled again only
/// when one of those files (the editor's text or the disk) holds something else now.
#[derive(Default)]
pub struct Reach {
    reads: HashMap<PathBuf, Reads>,
}

impl Reach {
    /// Whether the preset's program reads `file` (its include tree, assembled GL-free; a
    /// tree that fails to assemble counts what it read up to the failure).
    pub fn reaches(
        &mut self,
        project: &Project,
        preset: &Path,
        file: &Path,
        unsaved: &Unsaved,
    ) -> bool {
        let fresh = self
            .reads
            .get(preset)
            .is_some_and(|r| unchanged(r, unsaved));
        if !fresh {
            let reads = match SceneConfig::from_preset_unsaved(preset, unsaved) {
                Ok(config) => config.assemble_traced(project).1,
                Err(_) => {
                    let mut r = Reads::default();
                    let key = preset
                        .canonicalize()
                        .unwrap_or_else(|_| preset.to_path_buf());
                    r.files.insert(key.clone(), seen(&key, unsaved));
                    r
                }
            };
            self.reads.insert(preset.to_path_buf(), reads);
        }
        self.reads
            .get(preset)
            .is_some_and(|r| r.files.contains_key(file))
    }
}

/// What a build would see at `path` now.
fn seen(path: &Path, unsaved: &Unsaved) -> Seen {
    match unsaved.read(path) {
        Ok(bytes) => Seen::Content(content_hash(&bytes)),
        Err(_) => Seen::Missing,
    }
}

fn unchanged(reads: &Reads, unsaved: &Unsaved) -> bool {
    reads.files.iter().all(|(p, was)| seen(p, unsaved) == *was)
}

fn is_whole_shader(file: &Path, unsaved: &Unsaved) -> bool {
    let Ok(bytes) = unsaved.read(file) else {
        return false;
    };
    let text = String::from_utf8_lossy(&bytes);
    defines_fn(&text, "main") || mentions_ident(&text, "mainImage")
}
