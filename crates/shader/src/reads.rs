//! What a build read, byte for byte: the content hash of every file it opened, and the
//! paths it looked for and did not find.
//!
//! Hot reload compares the disk against *this* record — never against a re-read after the
//! build — so a save that lands while a build runs is always seen as a change.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Hash of a file's bytes (stable within one process, which is all reload needs).
pub fn content_hash(bytes: &[u8]) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    bytes.hash(&mut h);
    h.finish()
}

/// What a path held on disk when it was looked at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Seen {
    /// The file's bytes had this hash.
    Content(u64),
    /// The file did not exist (or could not be opened).
    Missing,
}

impl Seen {
    /// Look at `path` now.
    pub fn now(path: &Path) -> Self {
        match std::fs::read(path) {
            Ok(b) => Self::Content(content_hash(&b)),
            Err(_) => Self::Missing,
        }
    }
}

/// The files one build read (or tried to), by canonical path where the file exists.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Reads {
    /// Path → what the build saw there.
    pub files: BTreeMap<PathBuf, Seen>,
}

/// How a path on disk compares with what a build saw there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Drift {
    /// Same content (or still missing).
    Same,
    /// Different, settled content: a rebuild would read something new.
    Changed,
    /// Empty or gone right now: an editor in the middle of a save (truncate, delete and
    /// recreate); wait for its next event instead of building a half-written file.
    Unsettled,
}

impl Reads {
    /// Record bytes read from `path`.
    pub fn read(&mut self, path: &Path, bytes: &[u8]) {
        self.files
            .insert(path.to_path_buf(), Seen::Content(content_hash(bytes)));
    }

    /// Record a path that was looked for and not found (a missing include's candidates).
    pub fn missing(&mut self, path: &Path) {
        self.files
            .entry(path.to_path_buf())
            .or_insert(Seen::Missing);
    }

    /// Add everything `other` read (later reads of the same path win).
    pub fn merge(&mut self, other: Reads) {
        self.files.extend(other.files);
    }

    /// Whether `path` is one of the files, or a folder above one of them (a folder
    /// created, renamed or removed can change what a build would find).
    pub fn concerns(&self, path: &Path) -> bool {
        self.files.keys().any(|f| f == path || f.starts_with(path))
    }

    /// How `path` on disk now compares with what was read.
    pub fn drift(&self, path: &Path) -> Drift {
        let Some(seen) = self.files.get(path) else {
            return Drift::Same;
        };
        match std::fs::read(path) {
            Ok(b) if b.is_empty() => Drift::Unsettled,
            Ok(b) if *seen == Seen::Content(content_hash(&b)) => Drift::Same,
            Ok(_) => Drift::Changed,
            Err(_) if *seen == Seen::Missing => Drift::Same,
            Err(_) => Drift::Unsettled,
        }
    }

    /// The files whose settled content on disk differs from what was read.
    pub fn changed_on_disk(&self) -> Vec<PathBuf> {
        self.files
            .keys()
            .filter(|p| self.drift(p) == Drift::Changed)
            .cloned()
            .collect()
    }

    /// Files that were read and are gone now: a deletion, or an editor between deleting
    /// and writing again (the live loop tells the two apart by waiting a moment).
    pub fn gone_on_disk(&self) -> Vec<PathBuf> {
        self.files
            .iter()
            .filter(|(p, seen)| matches!(seen, Seen::Content(_)) && std::fs::metadata(p).is_err())
            .map(|(p, _)| p.clone())
            .collect()
    }

    /// Folders whose events matter: the parent of every path (existing or not).
    pub fn folders(&self) -> Vec<PathBuf> {
        let mut dirs: Vec<PathBuf> = self
            .files
            .keys()
            .filter_map(|p| p.parent().map(Path::to_path_buf))
            .collect();
        dirs.sort();
        dirs.dedup();
        dirs
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drift_compares_with_the_bytes_read_not_a_reread() {
        let dir = tempfile::tempdir().expect("tmp");
        let a = dir.path().join("a.glsl");
        let gone = dir.path().join("inc/new.glsl");
        let mut r = Reads::default();
        r.read(&a, b"one");
        r.missing(&gone);
        std::fs::write(&a, "one").expect("w");
        assert_eq!(r.drift(&a), Drift::Same);
        assert_eq!(r.drift(&gone), Drift::Same, "still missing");
        std::fs::write(&a, "").expect("w");
        assert_eq!(r.drift(&a), Drift::Unsettled, "truncated mid-save");
        std::fs::remove_file(&a).expect("rm");
        assert_eq!(r.drift(&a), Drift::Unsettled, "deleted mid-save");
        std::fs::write(&a, "two").expect("w");
        assert_eq!(r.drift(&a), Drift::Changed);
        std::fs::create_dir_all(gone.parent().expect("dir")).expect("mkdir");
        std::fs::write(&gone, "x").expect("w");
        assert_eq!(r.changed_on_disk(), vec![a.clone(), gone.clone()]);
        assert!(
            r.concerns(&dir.path().join("inc")),
            "a folder above a read path"
        );
        assert!(!r.concerns(&dir.path().join("other.glsl")));
        assert_eq!(r.drift(&dir.path().join("never.glsl")), Drift::Same);
    }
}
