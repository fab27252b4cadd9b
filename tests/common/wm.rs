//! A real window manager on a test's Xvfb (Debian's openbox; .ci/run installs it) and the
//! X tools that act as a performer's hands and eyes: `xdotool` presses keys, clicks and
//! minimises through the server (XTEST and the WM's own requests), `xprop` reads the state
//! the window manager gives each window. Without a window manager nothing honours
//! fullscreen or minimise requests, so what those tests check needs one.
#![allow(dead_code)]

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// A running openbox on one display, killed on drop; its [`Hands`] act on that display.
pub struct WindowManager {
    child: Child,
    hands: Hands,
}

/// The X tools on one display (with or without a window manager).
pub struct Hands {
    display: String,
}

impl std::ops::Deref for WindowManager {
    type Target = Hands;
    fn deref(&self) -> &Hands {
        &self.hands
    }
}

impl WindowManager {
    /// Start openbox on `display` and return once it manages the screen: it has set
    /// `_NET_SUPPORTING_WM_CHECK` on the root window (its acknowledgement that it runs).
    pub fn start(display: &str) -> Self {
        let child = Command::new("openbox")
            .args(["--sm-disable"])
            .env("DISPLAY", display)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap_or_else(|e| {
                panic!(
                    "cannot start openbox ({e}): install the Debian package openbox (.ci/run does)"
                )
            });
        let wm = Self {
            child,
            hands: Hands::new(display),
        };
        wm.until("openbox manages the screen", || {
            wm.prop("-root", "_NET_SUPPORTING_WM_CHECK")
                .contains("window id")
        });
        wm
    }
}

impl Hands {
    /// The tools on `display`.
    pub fn new(display: &str) -> Self {
        Self {
            display: display.to_string(),
        }
    }

    /// Run `xdotool ARGS` on this display; its stdout.
    pub fn xdotool(&self, args: &[&str]) -> String {
        let out = Command::new("xdotool")
            .args(args)
            .env("DISPLAY", &self.display)
            .output()
            .unwrap_or_else(|e| {
                panic!(
                    "cannot run xdotool ({e}): install the Debian package xdotool (.ci/run does)"
                )
            });
        assert!(
            out.status.success(),
            "xdotool {args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    /// `xprop` of one property of a window id (or `-root`).
    pub fn prop(&self, window: &str, property: &str) -> String {
        let mut command = Command::new("xprop");
        if window == "-root" {
            command.arg("-root");
        } else {
            command.args(["-id", window]);
        }
        let out = command
            .arg(property)
            .env("DISPLAY", &self.display)
            .output()
            .expect("xprop (Debian's x11-utils)");
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    /// The one window whose title is exactly `title`, once it is mapped.
    pub fn window(&self, title: &str) -> String {
        let pattern = format!("^{title}$");
        let mut found = String::new();
        self.until(&format!("a window titled {title:?}"), || {
            let out = Command::new("xdotool")
                .args(["search", "--onlyvisible", "--name", &pattern])
                .env("DISPLAY", &self.display)
                .output()
                .expect("xdotool");
            found = String::from_utf8_lossy(&out.stdout).trim().to_string();
            !found.is_empty() && !found.contains('\n')
        });
        found
    }

    /// Whether the window manager has `state` (`_NET_WM_STATE_FULLSCREEN`, …) on `window`.
    pub fn has_state(&self, window: &str, state: &str) -> bool {
        self.prop(window, "_NET_WM_STATE")
            .split([' ', ',', '='])
            .any(|w| w.trim() == state)
    }

    /// Whether `window` is iconic (minimised) by its ICCCM `WM_STATE`.
    pub fn iconic(&self, window: &str) -> bool {
        self.prop(window, "WM_STATE")
            .contains("window state: Iconic")
    }

    /// Poll `done` until it holds (an X server answers each question at once; the deadline
    /// only turns a never into a failure).
    pub fn until(&self, what: &str, mut done: impl FnMut() -> bool) {
        let deadline = Instant::now() + Duration::from_secs(20);
        while !done() {
            assert!(Instant::now() < deadline, "never: {what}");
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

impl Drop for WindowManager {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
