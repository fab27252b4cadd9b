//! The shader library and the shipped presets, embedded in the binary at build time
//! (`build.rs`). An installed marchlab with no checkout around writes them out once, to a
//! folder named by their content hash, and uses that folder like a checkout (read-only by
//! convention: the host never writes into it, "Save as" goes elsewhere).

use std::path::{Path, PathBuf};

include!(concat!(env!("OUT_DIR"), "/embedded.rs"));

/// Hash of every embedded path and byte: names the written-out folder.
pub fn content_hash() -> u64 {
    let mut bytes = Vec::new();
    for (path, data) in FILES {
        bytes.extend_from_slice(path.as_bytes());
        bytes.push(0);
        bytes.extend_from_slice(data);
    }
    marchlab_shader::content_hash(&bytes)
}

/// Write every embedded file under `dir` (`dir/shaders/...`, `dir/presets/...`).
pub fn write_out(dir: &Path) -> std::io::Result<()> {
    for (rel, data) in FILES {
        let p = dir.join(rel);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(p, data)?;
    }
    Ok(())
}

/// Why the embedded library cannot be used from disk; each names the folder.
#[derive(Debug, thiserror::Error)]
pub enum LibraryError {
    /// `MARCHLAB_HOME=` (set, empty).
    #[error("MARCHLAB_HOME is set but empty; unset it or set it to a folder marchlab may write")]
    EmptyHome,
    /// The folder cannot be made or written.
    #[error("{}: cannot write the embedded shader library there ({cause}); set MARCHLAB_HOME to a writable folder", dir.display())]
    Unwritable {
        /// The folder.
        dir: PathBuf,
        /// The OS's reason.
        cause: std::io::Error,
    },
}

/// Something the caller should tell the user about the written-out copy.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LibraryNote {
    /// It differed from the binary's library and was written again.
    #[error("{}: {} differ from this marchlab's library; writing it again (edit a workspace from `marchlab init` instead)", dir.display(), files.join(", "))]
    Rewritten {
        /// The folder.
        dir: PathBuf,
        /// The differing files (the first few, `…` when there were more).
        files: Vec<String>,
    },
}

/// The files of the written-out copy in `dir` that differ from the embedded ones (edited,
/// missing or unreadable), by relative path; empty when it is intact.
pub fn damaged_files(dir: &Path) -> Vec<&'static str> {
    FILES
        .iter()
        .filter(|(rel, data)| std::fs::read(dir.join(rel)).map_or(true, |b| b != *data))
        .map(|(rel, _)| *rel)
        .collect()
}

/// The folder that holds written-out libraries: `$MARCHLAB_HOME`, else
/// `$XDG_DATA_HOME/marchlab`, else `~/.local/share/marchlab`, else the temp folder.
fn home() -> Result<PathBuf, LibraryError> {
    if let Some(h) = std::env::var_os("MARCHLAB_HOME") {
        return if h.is_empty() {
            Err(LibraryError::EmptyHome)
        } else {
            Ok(PathBuf::from(h))
        };
    }
    Ok(std::env::var_os("XDG_DATA_HOME")
        .filter(|d| !d.is_empty())
        .map(|d| PathBuf::from(d).join("marchlab"))
        .or_else(|| {
            std::env::var_os("HOME")
                .filter(|h| !h.is_empty())
                .map(|h| PathBuf::from(h).join(".local/share/marchlab"))
        })
        .unwrap_or_else(|| std::env::temp_dir().join("marchlab")))
}

/// Where the written-out library is (or would be), without writing or checking it.
pub fn installed_path() -> Option<PathBuf> {
    home()
        .ok()
        .map(|b| b.join(format!("library-{:016x}", content_hash())))
}

/// Where the embedded library lives on disk (`<home>/library-<hash>`), written out on first
/// use and checked byte for byte on every use: a copy that was edited or left incomplete
/// is written again (the warning says which files), so what renders is what the binary
/// ships. Concurrent first runs each write a private folder and rename it into place.
pub fn installed_dir() -> Result<(PathBuf, Option<LibraryNote>), LibraryError> {
    installed_in(home()?)
}

/// [`installed_dir`] under `base`.
fn installed_in(base: PathBuf) -> Result<(PathBuf, Option<LibraryNote>), LibraryError> {
    let dir = base.join(format!("library-{:016x}", content_hash()));
    let unwritable = |cause: std::io::Error| LibraryError::Unwritable {
        dir: base.clone(),
        cause,
    };
    let mut note = None;
    if dir.join(".complete").is_file() {
        let damaged = damaged_files(&dir);
        if damaged.is_empty() {
            return Ok((dir, None));
        }
        let mut files: Vec<String> = damaged.iter().take(3).map(|f| f.to_string()).collect();
        if damaged.len() > 3 {
            files.push("…".into());
        }
        note = Some(LibraryNote::Rewritten {
            dir: dir.clone(),
            files,
        });
    }
    std::fs::create_dir_all(&base).map_err(unwritable)?;
    let writer = format!("{}-{:?}", std::process::id(), std::thread::current().id())
        .replace(|c: char| !c.is_ascii_alphanumeric() && c != '-', "");
    let tmp = base.join(format!(".library-{writer}.tmp"));
    let _ = std::fs::remove_dir_all(&tmp);
    write_out(&tmp)
        .and_then(|()| std::fs::write(tmp.join(".complete"), b""))
        .map_err(|e| {
            let _ = std::fs::remove_dir_all(&tmp);
            unwritable(e)
        })?;
    let sound = |dir: &Path| dir.join(".complete").is_file() && damaged_files(dir).is_empty();
    // Another first run may have put a sound copy in place meanwhile: keep it (the folder
    // is named by the content, so it is the same bytes); only a damaged one is replaced,
    // set aside first. A concurrent run may be between setting a damaged copy aside and
    // renaming its own in: then the folder is free and ours goes in. Each round either
    // finds a sound copy or installs ours, so a few rounds settle any interleaving.
    for _ in 0..8 {
        if sound(&dir) {
            let _ = std::fs::remove_dir_all(&tmp);
            return Ok((dir, note));
        }
        // Looked at again right before: a copy another run put in meanwhile is sound.
        if dir.exists() && !sound(&dir) {
            let old = base.join(format!(".library-{writer}.old"));
            if std::fs::rename(&dir, &old).is_ok() {
                let _ = std::fs::remove_dir_all(&old);
            }
        }
        let _ = std::fs::rename(&tmp, &dir);
    }
    let _ = std::fs::remove_dir_all(&tmp);
    Err(unwritable(std::io::Error::other(
        "the written copy does not read back",
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn concurrent_first_runs_all_get_a_sound_copy() {
        // Eight first runs at once (an upgrade, then several windows and commands started
        // together), twenty times: each writes its own copy; none may find the folder mid-swap.
        for _ in 0..20 {
            let home = tempfile::tempdir().expect("home");
            let start = std::sync::Arc::new(std::sync::Barrier::new(8));
            let runs: Vec<_> = (0..8)
                .map(|_| {
                    let (base, start) = (home.path().to_path_buf(), start.clone());
                    std::thread::spawn(move || {
                        start.wait();
                        installed_in(base).map(|(dir, _)| dir)
                    })
                })
                .collect();
            for run in runs {
                let dir = run.join().expect("thread").expect("a sound copy");
                assert!(dir.join(".complete").is_file());
                assert!(damaged_files(&dir).is_empty());
            }
            let left = std::fs::read_dir(home.path()).expect("home").count();
            assert_eq!(left, 1, "only the library folder is left");
        }
    }

    #[test]
    fn the_library_and_presets_are_embedded() {
        let has = |p: &str| FILES.iter().any(|(f, _)| *f == p);
        assert!(has("shaders/lib/prelude.glsl"));
        assert!(has("shaders/scenes/basic.glsl"));
        assert!(has("presets/demo1.toml"));
        assert!(has("presets/textures/phone_screen.png"));
        let dir = tempfile::tempdir().expect("dir");
        write_out(dir.path()).expect("write");
        let on_disk = std::fs::read(dir.path().join("shaders/lib/prelude.glsl")).expect("read");
        let here = std::fs::read(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders/lib/prelude.glsl"),
        )
        .expect("checkout");
        assert_eq!(on_disk, here);
    }
}
