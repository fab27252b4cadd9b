//! The binary run the way a user types it: in a folder, with some environment; stdout and
//! stderr together, and never a panic.
#![allow(dead_code)]

use std::ffi::OsStr;
use std::path::Path;
use std::process::Command;

/// Run `marchlab ARGS` in `cwd` with `env`; the exit code (None: killed by a signal) and
/// stdout + stderr.
pub fn marchlab_in(cwd: &Path, args: &[&str], env: &[(&str, &OsStr)]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args(args)
        .current_dir(cwd)
        .envs(env.iter().copied())
        .output()
        .expect("spawn");
    outcome(&out)
}

/// Run `marchlab ARGS` in `cwd`, which must succeed; its stdout + stderr.
pub fn marchlab_ok(cwd: &Path, args: &[&str]) -> String {
    let (code, text) = marchlab_in(cwd, args, &[]);
    assert_eq!(code, Some(0), "marchlab {args:?}:\n{text}");
    text
}

/// `marchlab render --project DIR` at 8x8, which must fail, write no image and say `want`;
/// its stdout + stderr.
pub fn project_refused(cwd: &Path, dir: &Path, want: &str) -> String {
    let out = cwd.join("refused.png");
    let (dir_s, out_s) = (dir.to_string_lossy(), out.to_string_lossy());
    let args = [
        "render",
        "--project",
        &dir_s,
        "--size",
        "8x8",
        "--out",
        &out_s,
    ];
    let (code, text) = marchlab_in(cwd, &args, &[]);
    assert_ne!(code, Some(0), "{}: {text}", dir.display());
    assert!(
        text.contains(want),
        "{}: want `{want}` in:\n{text}",
        dir.display()
    );
    assert!(!out.exists(), "{}: an image was written", dir.display());
    text
}

/// A finished run's exit code and stdout + stderr; it must not have panicked.
pub fn outcome(out: &std::process::Output) -> (Option<i32>, String) {
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!text.contains("panicked"), "{text}");
    (out.status.code(), text)
}
