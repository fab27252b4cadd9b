//! File watching that survives real editors: notify (debounced) over directories, never
//! single files (vim and JetBrains save by renaming), editor temp files ignored. Which
//! events matter, and whether content changed, is the live loop's call ([`crate::live`]).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use notify_debouncer_full::notify::{RecommendedWatcher, RecursiveMode};
use notify_debouncer_full::{new_debouncer, DebounceEventResult, Debouncer, RecommendedCache};

/// Debounce window: merges the several events of one save (write + rename + chmod).
pub const DEBOUNCE: Duration = Duration::from_millis(5);

/// Why a folder cannot be watched.
#[derive(Debug, thiserror::Error)]
pub enum WatchError {
    /// The OS watcher did not start.
    #[error("cannot start the file watcher: {0}; saves will not reload (check inotify limits: fs.inotify.max_user_watches)")]
    Start(notify_debouncer_full::notify::Error),
    /// A folder could not be added.
    #[error("{}: cannot watch: {cause}; saves there will not reload", dir.display())]
    Folder {
        /// The folder.
        dir: PathBuf,
        /// The OS's reason.
        cause: notify_debouncer_full::notify::Error,
    },
}

/// Keeps the watch alive; drop to stop.
pub struct Watcher {
    debouncer: Debouncer<RecommendedWatcher, RecommendedCache>,
    /// Folders watched recursively, and folders watched alone.
    recursive: Vec<PathBuf>,
    single: Vec<PathBuf>,
}

impl Watcher {
    /// Make sure events in `dir` arrive: nothing to do inside a watched tree; otherwise
    /// watch `dir` itself, or while it does not exist its nearest existing ancestor (whose
    /// event for the new folder makes the next [`Self::cover`] watch it).
    pub fn cover(&mut self, dir: &Path) -> Result<(), WatchError> {
        if self.recursive.iter().any(|r| dir.starts_with(r)) {
            return Ok(());
        }
        let Some(existing) = dir.ancestors().find(|a| a.is_dir()) else {
            return Ok(());
        };
        if self.single.iter().any(|s| s == existing) {
            return Ok(());
        }
        self.debouncer
            .watch(existing, RecursiveMode::NonRecursive)
            .map_err(|cause| WatchError::Folder {
                dir: existing.to_path_buf(),
                cause,
            })?;
        self.single.push(existing.to_path_buf());
        Ok(())
    }
}

/// Watch `dirs` recursively; `on_change` gets the changed paths (canonical where they exist)
/// and when the first event of the batch happened.
pub fn watch(
    dirs: &[PathBuf],
    on_change: impl Fn(Vec<PathBuf>, Instant) + Send + 'static,
) -> Result<Watcher, WatchError> {
    let mut debouncer = new_debouncer(
        DEBOUNCE,
        Some(Duration::from_millis(1)),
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
    .map_err(WatchError::Start)?;
    for dir in dirs {
        debouncer
            .watch(dir, RecursiveMode::Recursive)
            .map_err(|cause| WatchError::Folder {
                dir: dir.clone(),
                cause,
            })?;
    }
    Ok(Watcher {
        debouncer,
        recursive: dirs.to_vec(),
        single: Vec::new(),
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
}
