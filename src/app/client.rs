//! The console's other end: a `marchlab run` child driven one line at a time, each line
//! answered by exactly one `ok …` / `error: …` line. The benches, the soak and the window
//! tests all drive the window through this one client.

use std::io::{BufRead, BufReader, Write};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};

/// Why the window could not be asked.
#[derive(Debug, thiserror::Error)]
pub enum ClientError {
    /// The child did not start.
    #[error("cannot start marchlab run: {0}")]
    Spawn(std::io::Error),
    /// Writing the line or reading the answer failed.
    #[error("the console pipe failed (asked `{line}`): {cause}")]
    Pipe {
        /// The line sent.
        line: String,
        /// The OS's reason.
        cause: std::io::Error,
    },
    /// The window exited before it answered.
    #[error("the window exited (asked `{line}`)")]
    Exited {
        /// The line sent.
        line: String,
    },
}

/// A running window and its console.
pub struct ConsoleClient {
    child: Child,
    stdin: Option<ChildStdin>,
    stdout: BufReader<ChildStdout>,
}

impl ConsoleClient {
    /// Start `command` (a `marchlab run …`) with its stdin and stdout as the console; its
    /// stderr (the log) stays as the caller set it.
    pub fn spawn(mut command: Command) -> Result<Self, ClientError> {
        let mut child = command
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .map_err(ClientError::Spawn)?;
        let stdin = child.stdin.take();
        let stdout = child
            .stdout
            .take()
            .ok_or_else(|| ClientError::Spawn(std::io::Error::other("no stdout pipe")))?;
        Ok(Self {
            child,
            stdin,
            stdout: BufReader::new(stdout),
        })
    }

    /// Send `line` and read its one answer (trimmed).
    pub fn ask(&mut self, line: &str) -> Result<String, ClientError> {
        self.send_raw(format!("{line}\n").as_bytes())
    }

    /// Send raw bytes (a line, newline included: not necessarily UTF-8) and read the answer.
    pub fn send_raw(&mut self, bytes: &[u8]) -> Result<String, ClientError> {
        let line = String::from_utf8_lossy(bytes).trim_end().to_string();
        self.write(bytes, &line)?;
        self.read(&line)
    }

    /// Send `line` and read nothing (its answer comes later: [`Self::read_answer`]).
    pub fn send_only(&mut self, line: &str) -> Result<(), ClientError> {
        self.write(format!("{line}\n").as_bytes(), line)
    }

    /// Read the next answer line (trimmed).
    pub fn read_answer(&mut self) -> Result<String, ClientError> {
        self.read("")
    }

    /// Write `bytes` (the line `line`, for errors) to the console.
    fn write(&mut self, bytes: &[u8], line: &str) -> Result<(), ClientError> {
        let pipe = |cause| ClientError::Pipe {
            line: line.to_string(),
            cause,
        };
        let stdin = self
            .stdin
            .as_mut()
            .ok_or_else(|| pipe(std::io::Error::other("stdin was closed")))?;
        stdin.write_all(bytes).map_err(pipe)?;
        stdin.flush().map_err(pipe)
    }

    /// Read one answer line (to `line`, for errors).
    fn read(&mut self, line: &str) -> Result<String, ClientError> {
        let mut answer = String::new();
        let read = self
            .stdout
            .read_line(&mut answer)
            .map_err(|cause| ClientError::Pipe {
                line: line.to_string(),
                cause,
            })?;
        if read == 0 {
            return Err(ClientError::Exited {
                line: line.to_string(),
            });
        }
        Ok(answer.trim().to_string())
    }

    /// Close the console (the window keeps running).
    pub fn close_stdin(&mut self) {
        self.stdin = None;
    }

    /// The window's process.
    pub fn child(&mut self) -> &mut Child {
        &mut self.child
    }
}

impl Drop for ConsoleClient {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The value of `key=` in an answer (`fps`: `frames=12 … idle=true`).
pub fn field<'a>(answer: &'a str, key: &str) -> Option<&'a str> {
    answer
        .split_whitespace()
        .find_map(|w| w.strip_prefix(key)?.strip_prefix('='))
}

#[cfg(test)]
mod tests {
    #[test]
    fn fields_are_read_by_whole_key() {
        let a = "ok fps=30.0 frame_ms=2.5 max_compile_frame_ms=9 frames=12 idle=true";
        assert_eq!(super::field(a, "frames"), Some("12"));
        assert_eq!(super::field(a, "frame_ms"), Some("2.5"));
        assert_eq!(super::field(a, "idle"), Some("true"));
        assert_eq!(super::field(a, "nope"), None);
    }
}
