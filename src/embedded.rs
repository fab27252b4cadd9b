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

/// Where the embedded library lives on disk, written out on first use:
/// `$MARCHLAB_HOME`, else `$XDG_DATA_HOME/marchlab`, else `~/.local/share/marchlab`, else the
/// temp folder; then `library-<hash>`. Concurrent first runs each write a private folder and
/// rename it into place; the loser's rename fails harmlessly.
pub fn installed_dir() -> std::io::Result<PathBuf> {
    let base = std::env::var_os("MARCHLAB_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("XDG_DATA_HOME").map(|d| PathBuf::from(d).join("marchlab")))
        .or_else(|| {
            std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".local/share/marchlab"))
        })
        .unwrap_or_else(|| std::env::temp_dir().join("marchlab"));
    let dir = base.join(format!("library-{:016x}", content_hash()));
    if dir.join(".complete").is_file() {
        return Ok(dir);
    }
    std::fs::create_dir_all(&base)?;
    let tmp = base.join(format!(".library-{}.tmp", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    write_out(&tmp)?;
    std::fs::write(tmp.join(".complete"), b"")?;
    if std::fs::rename(&tmp, &dir).is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    if dir.join(".complete").is_file() {
        Ok(dir)
    } else {
        Err(std::io::Error::other(format!(
            "{}: cannot write the embedded shader library there; set MARCHLAB_HOME to a writable folder",
            dir.display()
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
        let here =
            std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders/lib/prelude.glsl"))
                .expect("checkout");
        assert_eq!(on_disk, here);
    }
}
