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
    crate::shader::reads::content_hash(&bytes)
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
    let base = home()?;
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
    let tmp = base.join(format!(".library-{}.tmp", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    write_out(&tmp)
        .and_then(|()| std::fs::write(tmp.join(".complete"), b""))
        .map_err(|e| {
            let _ = std::fs::remove_dir_all(&tmp);
            unwritable(e)
        })?;
    if dir.exists() {
        // Edited or incomplete: set it aside, then put the fresh copy in its place.
        let old = base.join(format!(".library-{}.old", std::process::id()));
        std::fs::rename(&dir, &old).map_err(unwritable)?;
        let _ = std::fs::remove_dir_all(&old);
    }
    if std::fs::rename(&tmp, &dir).is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    if dir.join(".complete").is_file() && damaged_files(&dir).is_empty() {
        Ok((dir, note))
    } else {
        Err(unwritable(std::io::Error::other(
            "the written copy does not read back",
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
