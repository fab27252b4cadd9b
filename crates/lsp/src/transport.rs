//! The stdio transport: LSP's `Content-Length` frames read from stdin and written to
//! stdout. Unlike `lsp-server`'s own, a frame that is not a JSON-RPC message gets a
//! Parse error (-32700) or Invalid Request (-32600) reply with a null id, as JSON-RPC asks,
//! and the server reads on: a malformed frame never ends the session.

use std::io::{self, BufRead, Write};
use std::thread::JoinHandle;

use crossbeam_channel::{select, unbounded, Receiver, Sender};
use lsp_server::{Connection, Message};

/// The writer thread: it ends once the server's side of the connection is dropped.
pub struct Transport {
    writer: JoinHandle<()>,
}

impl Transport {
    /// Wait until every reply the server sent has been written.
    pub fn join(self) {
        let _ = self.writer.join();
    }
}

/// A connection over stdin / stdout.
pub fn stdio() -> (Connection, Transport) {
    let (server, client) = Connection::memory();
    let (raw_tx, raw_rx) = unbounded::<String>();
    let to_server = client.sender;
    std::thread::spawn(move || {
        let stdin = io::stdin();
        let mut input = stdin.lock();
        read_frames(&mut input, &to_server, &raw_tx);
    });
    let from_server = client.receiver;
    let writer = std::thread::spawn(move || write_frames(&from_server, &raw_rx));
    (server, Transport { writer })
}

/// Frames from `input` until it ends or the editor says `exit`.
fn read_frames(input: &mut impl BufRead, to_server: &Sender<Message>, raw: &Sender<String>) {
    loop {
        let body = match read_frame(input) {
            Ok(Some(body)) => body,
            Ok(None) => return,
            Err(e) => {
                let _ = raw.send(error_reply(-32700, &format!("unreadable frame: {e}")));
                continue;
            }
        };
        match parse(&body) {
            Ok(msg) => {
                let exit = matches!(&msg, Message::Notification(n) if n.method == "exit");
                if to_server.send(msg).is_err() || exit {
                    return;
                }
            }
            Err(reply) => {
                let _ = raw.send(reply);
            }
        }
    }
}

/// One frame's body; `None` at the end of input. A frame without a usable
/// `Content-Length` is an error, and reading goes on after its headers.
fn read_frame(input: &mut impl BufRead) -> io::Result<Option<Vec<u8>>> {
    let mut length = None;
    let mut any = false;
    loop {
        let mut line = String::new();
        if input.read_line(&mut line)? == 0 {
            return Ok(None);
        }
        let line = line.trim_end_matches(['\r', '\n']);
        if line.is_empty() {
            if any {
                break;
            }
            continue;
        }
        any = true;
        if let Some((name, value)) = line.split_once(':') {
            if name.trim().eq_ignore_ascii_case("content-length") {
                length = value.trim().parse::<usize>().ok();
            }
        }
    }
    let length = length.filter(|n| *n <= 64 << 20).ok_or_else(|| {
        io::Error::new(io::ErrorKind::InvalidData, "no valid Content-Length header")
    })?;
    let mut body = vec![0; length];
    input.read_exact(&mut body)?;
    Ok(Some(body))
}

/// The message in `body`, or the error reply it gets.
fn parse(body: &[u8]) -> Result<Message, String> {
    let value: serde_json::Value = serde_json::from_slice(body)
        .map_err(|e| error_reply(-32700, &format!("Parse error: {e}")))?;
    if value.is_array() {
        return Err(error_reply(
            -32600,
            "Invalid Request: batches (JSON arrays) are not part of LSP; send one message a frame",
        ));
    }
    serde_json::from_value(value).map_err(|e| error_reply(-32600, &format!("Invalid Request: {e}")))
}

fn error_reply(code: i32, message: &str) -> String {
    serde_json::json!({"jsonrpc": "2.0", "id": null, "error": {"code": code, "message": message}})
        .to_string()
}

fn write_frames(from_server: &Receiver<Message>, raw: &Receiver<String>) {
    let stdout = io::stdout();
    loop {
        let written = select! {
            recv(from_server) -> msg => match msg {
                Ok(msg) => msg.write(&mut stdout.lock()),
                Err(_) => return,
            },
            recv(raw) -> text => match text {
                Ok(text) => write_raw(&mut stdout.lock(), &text),
                Err(_) => continue,
            },
        };
        if written.is_err() {
            return;
        }
    }
}

fn write_raw(out: &mut impl Write, text: &str) -> io::Result<()> {
    write!(out, "Content-Length: {}\r\n\r\n{text}", text.len())?;
    out.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(body: &str) -> String {
        format!("Content-Length: {}\r\n\r\n{body}", body.len())
    }

    #[test]
    fn malformed_frames_get_error_replies_and_reading_goes_on() {
        let ok = r#"{"jsonrpc":"2.0","method":"initialized","params":{}}"#;
        let input = [
            frame("{not json"),
            frame("[]"),
            frame(r#"{"jsonrpc":"2.0","params":{}}"#),
            "X-Other: 1\r\n\r\n".to_string(),
            frame(ok),
        ]
        .concat();
        let (tx, rx) = unbounded();
        let (raw_tx, raw_rx) = unbounded();
        read_frames(&mut io::Cursor::new(input.into_bytes()), &tx, &raw_tx);
        let replies: Vec<serde_json::Value> = raw_rx
            .try_iter()
            .map(|t| serde_json::from_str(&t).expect("json"))
            .collect();
        let codes: Vec<i64> = replies
            .iter()
            .map(|r| r["error"]["code"].as_i64().expect("code"))
            .collect();
        assert_eq!(codes, [-32700, -32600, -32600, -32700]);
        assert!(replies.iter().all(|r| r["id"].is_null()));
        let got: Vec<Message> = rx.try_iter().collect();
        assert!(
            matches!(&got[..], [Message::Notification(n)] if n.method == "initialized"),
            "{got:?}"
        );
    }
}
