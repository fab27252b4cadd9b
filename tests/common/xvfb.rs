//! A private Xvfb server for window tests (the Debian package xvfb; .ci/run installs it).
//! `-displayfd` lets the server pick a free display itself, so tests running in parallel
//! never share (and kill) each other's server. `-noreset`: without it the server resets
//! when its last client disconnects, and a window started right after another one quit
//! could not connect during the reset ("Failed to open connection to X server": seen when
//! a test opens two windows one after the other on a loaded machine).

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};

/// A running Xvfb, killed on drop.
pub struct Xvfb {
    child: Child,
    /// `:N`
    pub display: String,
}

impl Xvfb {
    /// Start on a free display.
    #[allow(dead_code)] // Not every test that includes this file opens the default screen.
    pub fn start() -> Self {
        Self::start_with_screen("1280x800x24")
    }

    /// Start on a free display whose screen is `screen` (`WxHxDEPTH`).
    pub fn start_with_screen(screen: &str) -> Self {
        let mut child = Command::new("Xvfb")
            .args([
                "-displayfd",
                "1",
                "-screen",
                "0",
                screen,
                "-nolisten",
                "tcp",
                "-noreset",
            ])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .unwrap_or_else(|e| {
                panic!("cannot start Xvfb ({e}): install the Debian package xvfb (.ci/run does)")
            });
        let mut line = String::new();
        let read = BufReader::new(child.stdout.take().expect("Xvfb stdout")).read_line(&mut line);
        let n: u32 = match (read, line.trim().parse()) {
            (Ok(_), Ok(n)) => n,
            _ => {
                let _ = child.kill();
                let _ = child.wait();
                panic!("Xvfb did not report its display (got {line:?})");
            }
        };
        Self {
            child,
            display: format!(":{n}"),
        }
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
