//! Linked programs kept by the hash of their assembled source, so that undoing an edit,
//! toggling an effect back or reopening a preset swaps a program in at once instead of
//! compiling it again. Least recently used out; an evicted program is deleted. The program
//! in use is never in the cache (the engine takes it out when installing it), so eviction
//! can never delete what is on screen.

use super::Program;

/// Programs not in use, most recently used last.
pub struct ProgramCache {
    capacity: usize,
    entries: Vec<(u64, Program)>,
}

impl ProgramCache {
    /// Keep at most `capacity` programs (0: keep none).
    pub fn new(capacity: usize) -> Self {
        Self {
            capacity,
            entries: Vec::new(),
        }
    }

    /// Programs kept.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether none are kept.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Whether `key` is kept.
    pub fn contains(&self, key: u64) -> bool {
        self.entries.iter().any(|(k, _)| *k == key)
    }

    /// Take the program for `key` out (to install it).
    pub fn take(&mut self, key: u64) -> Option<Program> {
        let i = self.entries.iter().position(|(k, _)| *k == key)?;
        Some(self.entries.remove(i).1)
    }

    /// Keep `program` under `key` (replacing and deleting an older one with the same key),
    /// evicting and deleting the least recently used beyond the capacity.
    pub fn put(&mut self, gl: &glow::Context, key: u64, program: Program) {
        if let Some(old) = self.take(key) {
            old.delete(gl);
        }
        self.entries.push((key, program));
        while self.entries.len() > self.capacity {
            let (_, evicted) = self.entries.remove(0);
            evicted.delete(gl);
        }
    }

    /// Delete every program.
    pub fn clear(&mut self, gl: &glow::Context) {
        for (_, p) in self.entries.drain(..) {
            p.delete(gl);
        }
    }
}
