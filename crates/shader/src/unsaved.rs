//! What an editor holds and has not saved: the language server assembles a scene from these
//! texts where it has them, and from the disk for every other file.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Unsaved texts by canonical path; empty (the disk only) by default. Cheap to clone.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Unsaved(Arc<BTreeMap<PathBuf, String>>);

impl Unsaved {
    /// These texts in place of the files at their (canonical) paths.
    pub fn new(texts: BTreeMap<PathBuf, String>) -> Self {
        Self(Arc::new(texts))
    }

    /// These texts and `text` at `path` (a file marchlab writes itself, never on disk).
    pub fn with(&self, path: &Path, text: &str) -> Self {
        let mut texts = (*self.0).clone();
        texts.insert(path.to_path_buf(), text.to_string());
        Self::new(texts)
    }

    /// The unsaved text of `path`, if an editor holds one.
    pub fn get(&self, path: &Path) -> Option<&str> {
        self.0.get(path).map(String::as_str)
    }

    /// The bytes a build reads for `path`: the unsaved text, else the file.
    pub fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        match self.get(path) {
            Some(text) => Ok(text.as_bytes().to_vec()),
            None => std::fs::read(path),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unsaved_text_wins_over_the_disk_and_other_files_read_the_disk() {
        let dir = tempfile::tempdir().expect("temp dir");
        let held = dir.path().join("held.glsl");
        let other = dir.path().join("other.glsl");
        std::fs::write(&held, "on disk").expect("write");
        std::fs::write(&other, "other on disk").expect("write");
        let unsaved = Unsaved::new(BTreeMap::from([(held.clone(), "in the editor".into())]));
        assert_eq!(unsaved.read(&held).expect("read"), b"in the editor");
        assert_eq!(unsaved.read(&other).expect("read"), b"other on disk");
        assert_eq!(std::fs::read(&held).expect("read"), b"on disk");
    }
}
