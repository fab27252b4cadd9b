//! Several files that belong together (the inspector's four): all of them or none.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::OutputError;
use crate::parts;
use crate::staged::Staged;

/// The files of a set that existed before and were replaced.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Replaced(pub Vec<PathBuf>);

/// Write every `(path, bytes)` or none: each is staged whole first; then the old files are
/// moved aside, the new ones renamed in, and the old ones removed — or, when a rename
/// fails, the new ones removed and the old ones put back.
pub fn write_set(files: &[(PathBuf, Vec<u8>)]) -> Result<Replaced, OutputError> {
    let mut staged = Vec::with_capacity(files.len());
    for (path, bytes) in files {
        let mut s = Staged::create(path)?;
        s.write_with(|w| w.write_all(bytes))?;
        s.finish()?;
        staged.push(s);
    }
    let mut aside: Vec<(PathBuf, PathBuf)> = Vec::new();
    let mut placed: Vec<PathBuf> = Vec::new();
    let moved = move_in(&mut staged, &mut aside, &mut placed);
    if let Err(e) = moved {
        for p in &placed {
            let _ = std::fs::remove_file(p);
        }
        for (old, path) in &aside {
            let _ = std::fs::rename(old, path);
            parts::unregister(old);
        }
        return Err(e);
    }
    for (old, _) in &aside {
        let _ = std::fs::remove_file(old);
        parts::unregister(old);
    }
    Ok(Replaced(aside.into_iter().map(|(_, p)| p).collect()))
}

fn move_in(
    staged: &mut [Staged],
    aside: &mut Vec<(PathBuf, PathBuf)>,
    placed: &mut Vec<PathBuf>,
) -> Result<(), OutputError> {
    for s in staged.iter() {
        let path = s.path().to_path_buf();
        if path.exists() {
            let old = aside_path(&path);
            parts::register(&old);
            std::fs::rename(&path, &old).map_err(|cause| OutputError::Rename {
                path: path.clone(),
                cause,
            })?;
            aside.push((old, path));
        }
    }
    for s in staged.iter_mut() {
        s.rename()?;
        placed.push(s.path().to_path_buf());
    }
    Ok(())
}

/// Where an old file waits while its set is renamed in (a part name, so an interrupted
/// set's leftovers are cleaned like any other).
fn aside_path(path: &Path) -> PathBuf {
    let part = parts::part_path(path);
    let name = part
        .file_name()
        .map(|n| n.to_string_lossy().replacen(".part", ".old.part", 1))
        .unwrap_or_default();
    part.with_file_name(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_replaces_and_says_which() {
        let tmp = tempfile::tempdir().expect("tmp");
        let (a, b) = (tmp.path().join("steps.csv"), tmp.path().join("slice.svg"));
        std::fs::write(&a, b"mine").expect("w");
        let replaced = write_set(&[
            (a.clone(), b"new a".to_vec()),
            (b.clone(), b"new b".to_vec()),
        ])
        .expect("set");
        assert_eq!(replaced, Replaced(vec![a.clone()]));
        assert_eq!(std::fs::read(&a).expect("a"), b"new a");
        assert_eq!(std::fs::read(&b).expect("b"), b"new b");
        assert_eq!(std::fs::read_dir(tmp.path()).expect("ls").count(), 2);
    }

    #[test]
    fn a_set_that_cannot_be_staged_writes_nothing() {
        let tmp = tempfile::tempdir().expect("tmp");
        let a = tmp.path().join("steps.csv");
        std::fs::write(&a, b"mine").expect("w");
        // The second file's name is a folder: staging fails after the first was staged.
        let folder = tmp.path().join("slice.svg");
        std::fs::create_dir(&folder).expect("dir");
        let e = write_set(&[(a.clone(), b"new".to_vec()), (folder, b"x".to_vec())]);
        assert!(e.is_err());
        assert_eq!(std::fs::read(&a).expect("a"), b"mine");
        assert_eq!(std::fs::read_dir(tmp.path()).expect("ls").count(), 2);
    }
}
