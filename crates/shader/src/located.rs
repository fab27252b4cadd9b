//! Errors that say where: their message starts with `file[:line]: error:`, so the edge
//! prints them as they are (a compiler-style line an editor can jump to) instead of adding
//! its own `error:` prefix.

/// An error whose message names the file (and line) to fix.
pub trait Located: std::error::Error {
    /// Whether this value's message starts with `file[:line]: error:` (some variants of a
    /// type may not: a GL failure names no file).
    fn is_located(&self) -> bool {
        true
    }
}

impl Located for crate::AssembleError {}
