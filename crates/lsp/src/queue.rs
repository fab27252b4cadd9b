//! The files waiting to be checked and the newest texts, in steps a test can drive: each
//! edit is a new generation; a check of an older one is superseded and its files wait again.

use std::collections::BTreeSet;
use std::path::PathBuf;

use super::checker::Snapshot;

/// The files waiting to be checked and the newest texts. Each edit is a new generation; a
/// check of an older one is superseded and its files go back in the queue.
#[derive(Default)]
pub struct Queue {
    dirty: BTreeSet<PathBuf>,
    snapshot: Snapshot,
    generation: u64,
    /// The server is stopping.
    pub stop: bool,
}

/// Files taken to check, with the texts and generation they were taken at.
pub struct Job {
    /// The files.
    pub files: BTreeSet<PathBuf>,
    /// The texts.
    pub snapshot: Snapshot,
    /// The edit they belong to.
    pub generation: u64,
}

impl Queue {
    pub fn submit(&mut self, file: PathBuf, snapshot: Snapshot) {
        self.dirty.insert(file);
        self.snapshot = snapshot;
        self.generation += 1;
    }

    /// Every waiting file, with the newest texts.
    pub fn take(&mut self) -> Option<Job> {
        if self.dirty.is_empty() {
            return None;
        }
        Some(Job {
            files: std::mem::take(&mut self.dirty),
            snapshot: self.snapshot.clone(),
            generation: self.generation,
        })
    }

    /// Whether a newer edit (or the end) came after `generation`.
    pub fn superseded(&self, generation: u64) -> bool {
        self.stop || self.generation != generation
    }

    /// A superseded job's files wait again, to be checked with the newer texts.
    pub fn give_back(&mut self, files: BTreeSet<PathBuf>) {
        self.dirty.extend(files);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use marchlab_shader::Unsaved;
    use std::path::Path;

    fn texts(word: &str) -> Snapshot {
        Snapshot {
            unsaved: Unsaved::new([(PathBuf::from("/a.glsl"), word.to_string())].into()),
            ..Default::default()
        }
    }

    #[test]
    fn a_newer_edit_supersedes_a_check_in_flight_and_its_files_are_checked_with_the_newer_texts() {
        let mut q = Queue::default();
        q.submit("/a.glsl".into(), texts("one"));
        q.submit("/a.glsl".into(), texts("two"));
        let first = q.take().expect("a job");
        assert_eq!(
            first.files.len(),
            1,
            "two edits before a take are one check"
        );
        assert_eq!(
            first.snapshot.unsaved.get(Path::new("/a.glsl")),
            Some("two")
        );
        assert!(q.take().is_none());
        assert!(!q.superseded(first.generation));
        q.submit("/b.glsl".into(), texts("three"));
        assert!(
            q.superseded(first.generation),
            "an edit during the check supersedes it"
        );
        q.give_back(first.files);
        let second = q.take().expect("a job");
        let files: Vec<&str> = second.files.iter().filter_map(|p| p.to_str()).collect();
        assert_eq!(files, ["/a.glsl", "/b.glsl"]);
        assert_eq!(
            second.snapshot.unsaved.get(Path::new("/a.glsl")),
            Some("three")
        );
        assert!(!q.superseded(second.generation));
        q.stop = true;
        assert!(
            q.superseded(second.generation),
            "stopping supersedes every check"
        );
    }
}
