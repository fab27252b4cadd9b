//! The playground as a child process driven through its console, like a script would.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use marchlab::app::client::ConsoleClient;

/// A window under test, driven through the library's one console client; every answer
/// is logged to the test's stderr and must start with `ok` or `error:`.
pub struct App {
    pub client: ConsoleClient,
}

impl App {
    pub fn start(display: &str, shaders: &Path, preset: &str) -> Self {
        let shaders = shaders.to_string_lossy().into_owned();
        Self::spawn(
            display,
            &[
                "--shaders",
                &shaders,
                "run",
                "--preset",
                preset,
                "--size",
                "240x180",
            ],
            &[],
        )
    }

    pub fn spawn(display: &str, args: &[&str], env: &[(&str, &str)]) -> Self {
        Self::spawn_logged(display, args, env, None)
    }

    /// Like [`Self::spawn`], with stderr (the log) going to `log` when given.
    pub fn spawn_logged(
        display: &str,
        args: &[&str],
        env: &[(&str, &str)],
        log: Option<&Path>,
    ) -> Self {
        let stderr = match log {
            Some(p) => Stdio::from(std::fs::File::create(p).expect("log file")),
            None => Stdio::inherit(),
        };
        let mut command = Command::new(env!("CARGO_BIN_EXE_marchlab"));
        command
            .args(args)
            .env("DISPLAY", display)
            .env_remove("WAYLAND_DISPLAY")
            .envs(env.iter().copied())
            .current_dir(PathBuf::from(env!("CARGO_MANIFEST_DIR")))
            .stderr(stderr);
        Self {
            client: ConsoleClient::spawn(command).expect("spawn marchlab run"),
        }
    }

    /// Ask `cmd` until `done` accepts the answer (at most 30 s), for state one of the
    /// window's threads changes on its own time (a device that goes or comes back).
    pub fn ask_until(&mut self, cmd: &str, what: &str, done: impl Fn(&str) -> bool) -> String {
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(30);
        loop {
            let a = self.cmd(cmd);
            if done(&a) {
                return a;
            }
            assert!(std::time::Instant::now() < deadline, "never {what}: {a}");
            std::thread::sleep(std::time::Duration::from_millis(100));
        }
    }

    /// Wait for the build of the bytes a test just wrote: `wait-reload` until an answer
    /// `is_it` accepts. One `std::fs::write` can reach the watcher as two event batches (a
    /// 5 ms debounce), so the first answer may be the half-written file's build; the loop
    /// builds again, and its answer for the whole file follows. A few answers at most.
    pub fn wait_build(&mut self, secs: u32, is_it: impl Fn(&str) -> bool) -> String {
        let mut seen = Vec::new();
        for _ in 0..4 {
            let r = self.cmd(&format!("wait-reload {secs}"));
            if is_it(&r) {
                return r;
            }
            assert!(
                !r.starts_with("error: timeout"),
                "no build of the bytes written; answers: {seen:?}, then {r}"
            );
            seen.push(r);
        }
        panic!("no build of the bytes written in 4 reloads: {seen:?}");
    }

    /// Send a line without reading its answer (a `record` answers when its file is done).
    pub fn send(&mut self, line: &str) {
        self.client.send_only(line).expect("console line");
        eprintln!("> {line}");
    }

    /// Read the next answer line.
    pub fn answer(&mut self) -> String {
        let a = self.client.read_answer().expect("console answer");
        eprintln!("< {a}");
        a
    }

    pub fn cmd(&mut self, line: &str) -> String {
        self.send_raw(format!("{line}\n").as_bytes())
    }

    /// Send raw bytes (a line, newline included) and read the one answer line.
    pub fn send_raw(&mut self, bytes: &[u8]) -> String {
        let line = String::from_utf8_lossy(bytes).trim_end().to_string();
        let answer = self.client.send_raw(bytes).expect("console answer");
        eprintln!("> {line}\n< {answer}");
        assert!(
            answer.starts_with("ok") || answer.starts_with("error:"),
            "answer must start with ok or error: {answer}"
        );
        answer
    }

    /// The next answer of a command that answers more than once.
    pub fn read_answer(&mut self) -> String {
        let answer = self.client.read_answer().expect("console answer");
        eprintln!("< {answer}");
        answer
    }

    /// A screenshot once progressive refinement is done (images compared across states
    /// must have the same number of samples).
    pub fn converged_screenshot(&mut self, path: &Path) -> Vec<u8> {
        let a = self.cmd("wait-converged 60");
        assert!(a.starts_with("ok samples="), "{a}");
        self.screenshot(path)
    }

    pub fn screenshot(&mut self, path: &Path) -> Vec<u8> {
        let a = self.cmd(&format!("screenshot {}", path.display()));
        assert!(a.starts_with("ok"), "{a}");
        image::open(path)
            .expect("screenshot PNG")
            .to_rgba8()
            .into_raw()
    }
}

pub fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for e in std::fs::read_dir(from).expect("ls").flatten() {
        let p = e.path();
        let dest = to.join(e.file_name());
        if p.is_dir() {
            copy_dir(&p, &dest);
        } else {
            std::fs::copy(&p, &dest).expect("copy");
        }
    }
}
