//! An editor's side of the Language Server Protocol, for driving `marchlab lsp` over stdio:
//! `lsp-server` frames the messages, `lsp-types` types them. Waits are for answers (a
//! response, a notification that says what the test needs), with a deadline as the guard.
#![allow(dead_code)]

use std::io::{BufReader, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use lsp_server::{Message, Notification, Request, RequestId};
use lsp_types::notification::{Notification as _, PublishDiagnostics};
use lsp_types::{PublishDiagnosticsParams, Url};

/// How long any answer may take before the test fails (a cold llvmpipe compile of a large
/// scene takes seconds; this only guards against a hang).
pub const DEADLINE: Duration = Duration::from_secs(180);

/// A running `marchlab lsp` and what it sent that no one has taken yet.
pub struct Client {
    child: Option<Child>,
    stdin: Option<ChildStdin>,
    incoming: Receiver<Message>,
    pub pending: Vec<Message>,
    next_id: i32,
}

impl Client {
    /// Start the server in `cwd` and initialise it with `options`.
    pub fn start(cwd: &Path, options: serde_json::Value) -> Self {
        Self::start_with(cwd, options, &[])
    }

    /// Like [`Self::start`], with `env` set for the server.
    pub fn start_with(cwd: &Path, options: serde_json::Value, env: &[(&str, &str)]) -> Self {
        Self::start_full(cwd, options, env, serde_json::json!({}))
    }

    /// Like [`Self::start_with`], declaring the client's `capabilities`.
    pub fn start_full(
        cwd: &Path,
        options: serde_json::Value,
        env: &[(&str, &str)],
        capabilities: serde_json::Value,
    ) -> Self {
        let mut child = Command::new(env!("CARGO_BIN_EXE_marchlab"))
            .arg("lsp")
            .envs(env.iter().copied())
            .current_dir(cwd)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn marchlab lsp");
        let stdout = child.stdout.take().expect("stdout");
        let (tx, incoming) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stdout);
            while let Ok(Some(m)) = Message::read(&mut reader) {
                if tx.send(m).is_err() {
                    break;
                }
            }
        });
        let stdin = child.stdin.take();
        let mut client = Self {
            child: Some(child),
            stdin,
            incoming,
            pending: Vec::new(),
            next_id: 1,
        };
        let params = serde_json::json!({
            "processId": null,
            "rootUri": null,
            "capabilities": capabilities,
            "initializationOptions": options,
        });
        let result = client.request_raw("initialize", params);
        assert!(result.get("capabilities").is_some(), "{result}");
        client.notify_raw("initialized", serde_json::json!({}));
        client
    }

    /// Send a notification.
    pub fn notify<N: lsp_types::notification::Notification>(&mut self, params: N::Params) {
        self.notify_raw(N::METHOD, serde_json::to_value(params).expect("params"));
    }

    fn notify_raw(&mut self, method: &str, params: serde_json::Value) {
        self.send(Message::Notification(Notification::new(
            method.into(),
            params,
        )));
    }

    /// Send a request and wait for its response's result.
    pub fn request<R: lsp_types::request::Request>(&mut self, params: R::Params) -> R::Result {
        let value = self.request_raw(R::METHOD, serde_json::to_value(params).expect("params"));
        serde_json::from_value(value).expect("result type")
    }

    fn request_raw(&mut self, method: &str, params: serde_json::Value) -> serde_json::Value {
        let id = RequestId::from(self.next_id);
        self.next_id += 1;
        self.send(Message::Request(Request::new(
            id.clone(),
            method.into(),
            params,
        )));
        let m = self.take(|m| matches!(m, Message::Response(r) if r.id == id), method);
        let Message::Response(r) = m else {
            unreachable!()
        };
        assert!(r.error.is_none(), "{method}: {:?}", r.error);
        r.result.unwrap_or(serde_json::Value::Null)
    }

    fn send(&mut self, m: Message) {
        let stdin = self.stdin.as_mut().expect("connected");
        m.write(stdin).expect("write to the server");
        stdin.flush().expect("flush");
    }

    /// The first message (sent since the last take) that `want` accepts.
    pub fn take(&mut self, want: impl Fn(&Message) -> bool, what: &str) -> Message {
        if let Some(i) = self.pending.iter().position(&want) {
            return self.pending.remove(i);
        }
        let end = Instant::now() + DEADLINE;
        loop {
            let left = end.saturating_duration_since(Instant::now());
            match self.incoming.recv_timeout(left) {
                Ok(m) if want(&m) => return m,
                Ok(m) => self.pending.push(m),
                Err(RecvTimeoutError::Timeout) => {
                    panic!("no {what} within {DEADLINE:?}; had: {:#?}", self.pending)
                }
                Err(RecvTimeoutError::Disconnected) => panic!(
                    "the server went away waiting for {what}; had: {:#?}",
                    self.pending
                ),
            }
        }
    }

    /// The next diagnostics published on `uri` that `want` accepts.
    pub fn diagnostics(
        &mut self,
        uri: &Url,
        want: impl Fn(&PublishDiagnosticsParams) -> bool,
    ) -> PublishDiagnosticsParams {
        let m = self.take(
            |m| published(m).is_some_and(|p| p.uri == *uri && want(&p)),
            &format!("diagnostics on {uri}"),
        );
        published(&m).expect("publish")
    }

    /// The next `window/showMessage` whose text contains `part`.
    pub fn shown(&mut self, part: &str) -> String {
        let m = self.take(
            |m| matches!(m, Message::Notification(n) if n.method == "window/showMessage" && n.params["message"].as_str().is_some_and(|t| t.contains(part))),
            &format!("a message saying {part:?}"),
        );
        let Message::Notification(n) = m else {
            unreachable!()
        };
        n.params["message"].as_str().unwrap_or_default().to_string()
    }

    /// The next `window/logMessage` whose text contains `part`.
    pub fn logged(&mut self, part: &str) -> String {
        let m = self.take(
            |m| matches!(m, Message::Notification(n) if n.method == "window/logMessage" && n.params["message"].as_str().is_some_and(|t| t.contains(part))),
            &format!("a log line saying {part:?}"),
        );
        let Message::Notification(n) = m else {
            unreachable!()
        };
        n.params["message"].as_str().unwrap_or_default().to_string()
    }

    /// Close the server's stdin without a shutdown, as a crashed editor does.
    pub fn hang_up(&mut self) {
        self.stdin = None;
    }

    /// Shut down and exit as an editor does; the exit status and what it wrote to stderr.
    pub fn shutdown(mut self) -> (std::process::ExitStatus, String) {
        if self.stdin.is_some() {
            self.request_raw("shutdown", serde_json::Value::Null);
            self.notify_raw("exit", serde_json::Value::Null);
        }
        self.finish()
    }

    /// Wait for the process to end (a deadline guards it); exit status and stderr.
    pub fn finish(mut self) -> (std::process::ExitStatus, String) {
        self.stdin = None;
        let mut child = self.child.take().expect("running");
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let status = child.wait();
            let mut err = String::new();
            if let Some(mut e) = child.stderr.take() {
                use std::io::Read;
                let _ = e.read_to_string(&mut err);
            }
            let _ = tx.send((status, err, child));
        });
        let (status, err, _child) = rx
            .recv_timeout(DEADLINE)
            .unwrap_or_else(|_| panic!("the server did not exit within {DEADLINE:?}"));
        assert!(!err.contains("panicked"), "{err}");
        (status.expect("wait"), err)
    }
}

impl Drop for Client {
    fn drop(&mut self) {
        if let Some(child) = self.child.as_mut() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

/// A `textDocument/publishDiagnostics`'s parameters.
pub fn published(m: &Message) -> Option<PublishDiagnosticsParams> {
    match m {
        Message::Notification(n) if n.method == PublishDiagnostics::METHOD => {
            serde_json::from_value(n.params.clone()).ok()
        }
        _ => None,
    }
}

/// The `file:` URI of a path (canonical, as the server names files it was not sent).
pub fn uri(path: &Path) -> Url {
    Url::from_file_path(path.canonicalize().expect("exists")).expect("absolute")
}
