//! File watching that survives real editors: notify (debounced) over directories, never
//! single files (vim and JetBrains save by renaming), filtered by the program's dependency
//! set, editor temp files ignored, and a rebuild only when a dependency's content changed
//! and is not momentarily empty (VS Code truncates, then writes).

use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use notify_debouncer_full::notify::{RecommendedWatcher, RecursiveMode};
use notify_debouncer_full::{new_debouncer, DebounceEventResult, Debouncer, RecommendedCache};

/// Debounce window: merges the several events of one save (write + rename + chmod).
pub const DEBOUNCE: Duration = Duration::from_millis(15);

/// Keeps the watch alive; drop to stop.
pub struct Watcher {
    _debouncer: Debouncer<RecommendedWatcher, RecommendedCache>,
}

/// Watch `dirs` recursively; `on_change` gets the changed paths (canonical where they exist)
/// and when the first event of the batch happened.
pub fn watch(
    dirs: &[PathBuf],
    on_change: impl Fn(Vec<PathBuf>, Instant) + Send + 'static,
) -> Result<Watcher, String> {
    let mut debouncer = new_debouncer(
        DEBOUNCE,
        Some(Duration::from_millis(3)),
        move |res: DebounceEventResult| {
            if let Ok(events) = res {
                let first = events
                    .iter()
                    .map(|e| e.time)
                    .min()
                    .unwrap_or_else(Instant::now);
                let mut paths: BTreeSet<PathBuf> = BTreeSet::new();
                for e in &events {
                    for p in &e.event.paths {
                        if !is_editor_temp(p) {
                            paths.insert(p.canonicalize().unwrap_or_else(|_| p.clone()));
                        }
                    }
                }
                if !paths.is_empty() {
                    on_change(paths.into_iter().collect(), first);
                }
            }
        },
    )
    .map_err(|e| format!("cannot start the file watcher: {e}"))?;
    for dir in dirs {
        debouncer
            .watch(dir, RecursiveMode::Recursive)
            .map_err(|e| format!("{}: cannot watch: {e}", dir.display()))?;
    }
    Ok(Watcher {
        _debouncer: debouncer,
    })
}

/// Editor temp and backup files: vim's `4913` probe, `*~`, swap files, JetBrains
/// `___jb_tmp___` / `___jb_old___`, emacs `.#lock`, `*.tmp`.
pub fn is_editor_temp(path: &Path) -> bool {
    let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
        return true;
    };
    name == "4913"
        || name.ends_with('~')
        || name.ends_with(".swp")
        || name.ends_with(".swx")
        || name.ends_with(".swo")
        || name.ends_with(".tmp")
        || name.contains("___jb_tmp___")
        || name.contains("___jb_old___")
        || name.starts_with(".#")
}

/// Content hashes of the dependency set of the program in use.
#[derive(Debug, Default)]
pub struct DepTracker {
    hashes: HashMap<PathBuf, u64>,
}

fn hash(bytes: &[u8]) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    bytes.hash(&mut h);
    h.finish()
}

impl DepTracker {
    /// Track `deps` with their current contents.
    pub fn new(deps: impl IntoIterator<Item = PathBuf>) -> Self {
        let hashes = deps.into_iter().map(|p| {
            let h = std::fs::read(&p).map(|b| hash(&b)).unwrap_or(0);
            (p, h)
        });
        Self {
            hashes: hashes.collect(),
        }
    }

    /// Whether `path` is a dependency.
    pub fn contains(&self, path: &Path) -> bool {
        self.hashes.contains_key(path)
    }

    /// Of `paths`, the dependencies whose content changed (and is not empty); their new
    /// hashes are remembered so the same content never triggers twice.
    pub fn changed(&mut self, paths: &[PathBuf]) -> Vec<PathBuf> {
        let mut out = Vec::new();
        for p in paths {
            let Some(old) = self.hashes.get(p).copied() else {
                continue;
            };
            let Ok(bytes) = std::fs::read(p) else {
                continue;
            };
            if bytes.is_empty() {
                continue;
            }
            let h = hash(&bytes);
            if h != old {
                self.hashes.insert(p.clone(), h);
                out.push(p.clone());
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn editor_temp_files_are_ignored() {
        for (name, temp) in [
            ("4913", true),
            ("scene.glsl~", true),
            (".scene.glsl.swp", true),
            ("scene.glsl___jb_tmp___", true),
            ("scene.glsl___jb_old___", true),
            (".#scene.glsl", true),
            ("scene.glsl", false),
            ("fractal.toml", false),
        ] {
            assert_eq!(is_editor_temp(Path::new(name)), temp, "{name}");
        }
    }

    #[test]
    fn only_changed_nonempty_dependencies_count() {
        let dir = tempfile::tempdir().expect("tmp");
        let a = dir.path().join("a.glsl");
        let b = dir.path().join("b.glsl");
        std::fs::write(&a, "one").expect("w");
        std::fs::write(&b, "two").expect("w");
        let mut t = DepTracker::new([a.clone(), b.clone()]);
        assert!(
            t.changed(std::slice::from_ref(&a)).is_empty(),
            "unchanged content"
        );
        std::fs::write(&a, "").expect("w");
        assert!(
            t.changed(std::slice::from_ref(&a)).is_empty(),
            "empty (truncated) file"
        );
        std::fs::write(&a, "one!").expect("w");
        assert_eq!(
            t.changed(&[a.clone(), b.clone(), dir.path().join("other.glsl")]),
            vec![a.clone()]
        );
        assert!(
            t.changed(std::slice::from_ref(&a)).is_empty(),
            "same new content twice"
        );
    }
}
