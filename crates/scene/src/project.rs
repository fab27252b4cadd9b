//! Where shaders and presets are found: the user's roots, a checkout's or workspace's
//! library, or the one embedded in the binary.

use std::path::{Path, PathBuf};

/// Where shaders and presets are found.
#[derive(Clone, Debug)]
pub struct Project {
    /// Shader roots, searched in order (the user's `--shaders`, then the library's).
    pub shader_roots: Vec<PathBuf>,
    /// Folder of the presets: a checkout's, a workspace's or the embedded library's.
    pub presets_dir: PathBuf,
    /// A workspace's second folder of presets: the embedded library's (the thesis scenes),
    /// listed after the workspace's own and shadowed by them.
    pub fallback_presets: Option<PathBuf>,
}

/// Which copy of the library a [`Project`] uses (said in the start-up log).
#[derive(Clone, Debug, PartialEq)]
pub enum LibraryCopy {
    /// A checkout's `shaders/` (the working directory or one of its ancestors).
    Checkout(PathBuf),
    /// The copy embedded in the binary, written out to this folder.
    Embedded(PathBuf),
    /// A workspace from `marchlab init` (its own `shaders/` and `presets/`), with the
    /// embedded library's presets too.
    Workspace(PathBuf, PathBuf),
}

impl std::fmt::Display for LibraryCopy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Checkout(d) => write!(f, "the checkout's library in {}", d.display()),
            Self::Embedded(d) => write!(f, "the embedded library (written out to {})", d.display()),
            Self::Workspace(w, e) => write!(
                f,
                "the workspace {} and the embedded library's presets (written out to {})",
                w.display(),
                e.display()
            ),
        }
    }
}

/// The folder above `start` (itself included) that holds a marchlab library
/// (`shaders/lib/prelude.glsl`) and presets: a checkout or a workspace from `marchlab init`.
pub fn find_checkout(start: &Path) -> Option<PathBuf> {
    let start = start.canonicalize().ok()?;
    start
        .ancestors()
        .find(|d| d.join("shaders/lib/prelude.glsl").is_file() && d.join("presets").is_dir())
        .map(Path::to_path_buf)
}

/// Whether a folder [`find_checkout`] found is marchlab's source tree (its presets are
/// the shipped ones) rather than a workspace from `marchlab init`.
fn is_source_tree(dir: &Path) -> bool {
    std::fs::read_to_string(dir.join("Cargo.toml")).is_ok_and(|t| t.contains("name = \"marchlab\""))
}

impl Project {
    /// The library of the checkout or workspace the working directory lies in, else the
    /// embedded one (written out on first use; `extra` roots go first): the project, which
    /// library it chose, and what to tell the user about the written-out copy (it was edited
    /// and written again).
    pub fn discover(
        extra: &[PathBuf],
    ) -> Result<
        (Self, LibraryCopy, Option<crate::embedded::LibraryNote>),
        crate::embedded::LibraryError,
    > {
        Self::discover_from(Path::new("."), extra)
    }

    /// Like [`Self::discover`], for the checkout or workspace `start` lies in (the language
    /// server's: an opened file's folder, whatever the working directory).
    pub fn discover_from(
        start: &Path,
        extra: &[PathBuf],
    ) -> Result<
        (Self, LibraryCopy, Option<crate::embedded::LibraryNote>),
        crate::embedded::LibraryError,
    > {
        let (base, library, fallback, note) = match find_checkout(start) {
            Some(dir) if is_source_tree(&dir) => (
                dir.clone(),
                LibraryCopy::Checkout(dir.join("shaders")),
                None,
                None,
            ),
            Some(ws) => {
                let (lib, note) = crate::embedded::installed_dir()?;
                let presets = lib.join("presets");
                (
                    ws.clone(),
                    LibraryCopy::Workspace(ws, lib),
                    Some(presets),
                    note,
                )
            }
            None => {
                let (dir, note) = crate::embedded::installed_dir()?;
                (dir.clone(), LibraryCopy::Embedded(dir), None, note)
            }
        };
        let mut shader_roots: Vec<PathBuf> = extra.to_vec();
        shader_roots.push(base.join("shaders"));
        let project = Self {
            shader_roots: shader_roots
                .into_iter()
                .map(|p| p.canonicalize().unwrap_or(p))
                .collect(),
            presets_dir: base.join("presets"),
            fallback_presets: fallback,
        };
        Ok((project, library, note))
    }

    /// The shader roots for a preset file: a workspace's or checkout's `shaders/` the preset
    /// lies in comes right after the user's roots.
    pub fn roots_for_preset(&self, preset_file: &Path) -> Vec<PathBuf> {
        let mut roots = self.shader_roots.clone();
        let dir = preset_file.parent().filter(|d| !d.as_os_str().is_empty());
        // The project's own presets use the project's library (a baseline, a mutant copy).
        let own = |ws: &Path| {
            self.presets_dir
                .canonicalize()
                .is_ok_and(|p| p.starts_with(ws))
        };
        if let Some(ws) = dir.and_then(find_checkout).filter(|ws| !own(ws)) {
            let shaders = ws.join("shaders");
            if !roots.contains(&shaders) {
                let at = roots.len().saturating_sub(1);
                roots.insert(at, shaders);
            }
        }
        roots
    }

    /// A preset by name (`fractal`: the workspace's own, else the embedded one) or path
    /// (`presets/fractal.toml`).
    pub fn preset_path(&self, name_or_path: &str) -> PathBuf {
        let p = PathBuf::from(name_or_path);
        if p.extension().is_some() || p.components().count() > 1 {
            return p;
        }
        let own = self.presets_dir.join(format!("{name_or_path}.toml"));
        match &self.fallback_presets {
            Some(dir) if !own.exists() => dir.join(format!("{name_or_path}.toml")),
            _ => own,
        }
    }

    /// All presets: (name, file), sorted by name; a workspace's own shadow the embedded
    /// ones of the same name.
    pub fn preset_files(&self) -> Vec<(String, PathBuf)> {
        let mut out = presets_in(&self.presets_dir);
        if let Some(dir) = &self.fallback_presets {
            for (name, file) in presets_in(dir) {
                if !out.iter().any(|(n, _)| *n == name) {
                    out.push((name, file));
                }
            }
        }
        out.sort();
        out
    }
}

fn presets_in(dir: &Path) -> Vec<(String, PathBuf)> {
    std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .filter_map(|p| Some((p.file_stem()?.to_string_lossy().into_owned(), p)))
        .collect()
}
