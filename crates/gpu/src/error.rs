//! A GL request the driver refused: what marchlab asked for, and the driver's word.

/// A GL object or call that failed (glow reports these as text).
#[derive(Debug, thiserror::Error)]
#[error("{what}: {cause}")]
pub struct GlError {
    /// What was asked for (`a ping-pong texture`, `the vertex array`).
    pub what: String,
    /// The driver's or glow's message.
    pub cause: String,
}

impl GlError {
    /// `what` failed because of `cause`.
    pub fn new(what: impl Into<String>, cause: impl Into<String>) -> Self {
        Self {
            what: what.into(),
            cause: cause.into(),
        }
    }
}
