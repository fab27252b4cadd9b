//! The window's log on stderr: reload results, warnings, screenshots, the console's end.
//! Its lines are a contract scripts read; every one goes through [`line`], so the window
//! has one writer (the headless commands print their own reports).

use std::io::Write as _;

/// Write one log line (and flush, so a script reading stderr sees it now).
pub fn line(text: impl std::fmt::Display) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{text}");
    let _ = err.flush();
}
