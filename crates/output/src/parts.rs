//! Part files: their names, the ones this process has open (removed on SIGINT / SIGTERM) and
//! stale ones of processes that died (removed by the next write into their folder).

use std::path::{Path, PathBuf};
use std::sync::{Mutex, Once};

static OPEN: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// The part file of `path`: `.NAME.PID.part.EXT` beside it (the same extension, so a tool
/// that picks its format by extension, as ffmpeg does, still can; hidden, so no one takes
/// it for the output).
pub fn part_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_default();
    let pid = std::process::id();
    match path.extension() {
        Some(ext) => path.with_file_name(format!(".{name}.{pid}.part.{}", ext.to_string_lossy())),
        None => path.with_file_name(format!(".{name}.{pid}.part")),
    }
}

/// The PID a part file's name carries, when it is one.
fn part_pid(file_name: &str) -> Option<u32> {
    let rest = file_name.strip_prefix('.')?;
    let at = rest.rfind(".part")?;
    let tail = &rest[at + ".part".len()..];
    if !(tail.is_empty() || tail.starts_with('.')) || tail[1.min(tail.len())..].contains('.') {
        return None;
    }
    let (_, pid) = rest[..at].rsplit_once('.')?;
    pid.parse().ok()
}

fn alive(pid: u32) -> bool {
    let Ok(pid) = libc::pid_t::try_from(pid) else {
        return false;
    };
    // SAFETY: signal 0 sends nothing; it only asks whether the process exists.
    let r = unsafe { libc::kill(pid, 0) };
    r == 0 || std::io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
}

/// Remove the part files in `dir` left by processes that no longer run.
pub fn remove_stale_parts(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().to_string();
        if let Some(pid) = part_pid(&name) {
            if pid != std::process::id() && !alive(pid) {
                let _ = std::fs::remove_file(entry.path());
            }
        }
    }
}

pub(crate) fn register(tmp: &Path) {
    if let Ok(mut open) = OPEN.lock() {
        open.push(tmp.to_path_buf());
    }
}

/// Forget `tmp`; whether it was open.
pub(crate) fn unregister(tmp: &Path) -> bool {
    let Ok(mut open) = OPEN.lock() else {
        return true;
    };
    let before = open.len();
    open.retain(|p| p != tmp);
    open.len() != before
}

/// On SIGINT or SIGTERM remove every open part file, then exit (130 / 143, as a shell
/// reports a process killed by the signal). Called once at start; later calls do nothing.
pub fn install_interrupt_cleanup() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        use signal_hook::consts::{SIGINT, SIGTERM};
        let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
            return;
        };
        let _ = std::thread::Builder::new()
            .name("marchlab-interrupt".into())
            .spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    let open = OPEN.lock().map(|o| o.clone()).unwrap_or_default();
                    for tmp in open {
                        let _ = std::fs::remove_file(tmp);
                    }
                    // _exit, not exit: atexit handlers (the GL driver's among them) would
                    // run while other threads still draw, and can crash the exit.
                    // SAFETY: ends the process at once; nothing runs after it.
                    unsafe { libc::_exit(128 + signal) };
                }
            });
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn part_names_carry_the_pid_and_extension() {
        let pid = std::process::id();
        assert_eq!(
            part_path(Path::new("out/f_000.png")),
            PathBuf::from(format!("out/.f_000.png.{pid}.part.png"))
        );
        assert_eq!(
            part_path(Path::new("README")),
            PathBuf::from(format!(".README.{pid}.part"))
        );
        for (name, want) in [
            (".a.gif.123.part.gif", Some(123)),
            (".README.7.part", Some(7)),
            (".a b.mp4.42.part.mp4", Some(42)),
            ("a.gif.123.part.gif", None),
            (".a.gif.x.part.gif", None),
            (".notes.part.txt.1", None),
            (".vimrc", None),
        ] {
            assert_eq!(part_pid(name), want, "{name}");
        }
    }

    #[test]
    fn stale_parts_of_dead_processes_go_and_live_ones_stay() {
        let tmp = tempfile::tempdir().expect("tmp");
        let mut child = std::process::Command::new("true").spawn().expect("true");
        let dead = child.id();
        child.wait().expect("wait");
        let stale = tmp.path().join(format!(".f.gif.{dead}.part.gif"));
        let live = tmp
            .path()
            .join(format!(".f.gif.{}.part.gif", std::process::id()));
        let user = tmp.path().join(".f.gif.1.partial");
        for f in [&stale, &live, &user] {
            std::fs::write(f, b"x").expect("w");
        }
        remove_stale_parts(tmp.path());
        assert!(!stale.exists());
        assert!(live.exists(), "this process's own part file stays");
        assert!(user.exists(), "not a part name: left alone");
    }
}
