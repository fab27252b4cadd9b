//! `marchlab lsp`: a language server over stdio. Diagnostics come from the real build — the
//! playground's assembler, roots, defines and Shadertoy wrapper, compiled on the GL driver
//! by a worker ([`checker`]) — mapped to the file and line each message came from. Hover,
//! go-to-definition and completion read the include tree ([`symbols`]) and the SDF library
//! table. The protocol is `lsp-server` and `lsp-types`; nothing here writes a user's file.

pub mod bench;
mod checker;
mod documents;
mod handlers;
mod messages;
mod numerics;
mod publish;
mod queue;
mod settings;
mod symbols;
mod targets;
mod transport;

use anyhow::{Context, Result};
use lsp_server::{Connection, Message, Notification, Request, Response};
use lsp_types::notification::{
    DidChangeTextDocument, DidCloseTextDocument, DidOpenTextDocument, DidSaveTextDocument,
    LogMessage, Notification as _, ShowMessage,
};
use lsp_types::{
    CompletionOptions, HoverProviderCapability, InitializeParams, MessageType, OneOf, SaveOptions,
    ServerCapabilities, TextDocumentSyncCapability, TextDocumentSyncKind, TextDocumentSyncOptions,
    TextDocumentSyncSaveOptions,
};

use checker::{Checker, Snapshot};
use documents::Documents;
use settings::Settings;

/// Serve one editor on stdin / stdout until it shuts down or goes away.
pub fn serve() -> Result<()> {
    // A client that goes away must not kill the server mid-write: see the error instead.
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition; no handler runs.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_IGN);
    }
    let (connection, transport) = transport::stdio();
    let served = serve_on(&connection);
    drop(connection);
    // Every reply sent is written before the process ends.
    transport.join();
    served
}

fn serve_on(connection: &Connection) -> Result<()> {
    let init = match connection.initialize(serde_json::to_value(capabilities())?) {
        Ok(v) => v,
        Err(e) if e.channel_is_disconnected() => {
            eprintln!("marchlab lsp: the editor went away before initialising; stopping");
            return Ok(());
        }
        Err(e) => return Err(e).context("the editor's initialize request"),
    };
    let params: InitializeParams = serde_json::from_value(init).unwrap_or_default();
    let sender = connection.sender.clone();
    let send: checker::Send = Box::new(move |m| {
        let _ = sender.send(m);
    });
    let settings = match Settings::from_options(params.initialization_options.as_ref()) {
        Ok(s) => s,
        Err(e) => {
            show(&send, MessageType::WARNING, &e);
            Settings::default()
        }
    };
    let worker_sender = connection.sender.clone();
    let checker = Checker::start(Box::new(move |m| {
        let _ = worker_sender.send(m);
    }))
    .context("cannot start the compile worker")?;
    // `version` goes with published diagnostics only to a client that says it reads it.
    let versioned = params
        .capabilities
        .text_document
        .as_ref()
        .and_then(|t| t.publish_diagnostics.as_ref())
        .and_then(|p| p.version_support)
        .unwrap_or(false);
    let mut server = Server {
        versioned,
        docs: Documents::default(),
        checker,
        settings,
        send,
    };
    for msg in &connection.receiver {
        match msg {
            Message::Request(req) => {
                match connection.handle_shutdown(&req) {
                    Ok(true) => return Ok(()),
                    Ok(false) => {}
                    // Shut down, and the editor went without sending `exit`: done all the same.
                    Err(e) => {
                        eprintln!("marchlab lsp: shut down; {e}");
                        return Ok(());
                    }
                }
                let response = server.request(req);
                (server.send)(Message::Response(response));
            }
            Message::Notification(n) => server.notify(n),
            Message::Response(_) => {}
        }
    }
    eprintln!("marchlab lsp: the editor closed the connection without shutting down; stopping");
    Ok(())
}

fn capabilities() -> ServerCapabilities {
    ServerCapabilities {
        text_document_sync: Some(TextDocumentSyncCapability::Options(
            TextDocumentSyncOptions {
                open_close: Some(true),
                change: Some(TextDocumentSyncKind::FULL),
                save: Some(TextDocumentSyncSaveOptions::SaveOptions(SaveOptions {
                    include_text: Some(false),
                })),
                ..Default::default()
            },
        )),
        hover_provider: Some(HoverProviderCapability::Simple(true)),
        definition_provider: Some(OneOf::Left(true)),
        completion_provider: Some(CompletionOptions::default()),
        ..Default::default()
    }
}

/// The request loop's state.
struct Server {
    /// The client reads `version` in published diagnostics.
    versioned: bool,
    docs: Documents,
    checker: Checker,
    settings: Settings,
    send: checker::Send,
}

impl Server {
    fn request(&mut self, req: Request) -> Response {
        let id = req.id.clone();
        match handlers::answer(&self.docs, &self.settings, req) {
            Ok(value) => Response {
                id,
                result: Some(value),
                error: None,
            },
            Err((code, message)) => Response::new_err(id, code as i32, message),
        }
    }

    fn notify(&mut self, n: Notification) {
        let changed = match n.method.as_str() {
            DidOpenTextDocument::METHOD => n
                .extract::<lsp_types::DidOpenTextDocumentParams>(DidOpenTextDocument::METHOD)
                .ok()
                .and_then(|p| {
                    self.take_text(
                        &p.text_document.uri,
                        p.text_document.text,
                        p.text_document.version,
                    )
                }),
            DidChangeTextDocument::METHOD => n
                .extract::<lsp_types::DidChangeTextDocumentParams>(DidChangeTextDocument::METHOD)
                .ok()
                .and_then(|p| {
                    let text = p.content_changes.into_iter().last()?.text;
                    self.take_text(&p.text_document.uri, text, p.text_document.version)
                }),
            DidSaveTextDocument::METHOD => n
                .extract::<lsp_types::DidSaveTextDocumentParams>(DidSaveTextDocument::METHOD)
                .ok()
                .and_then(|p| documents::path_of(&p.text_document.uri)),
            DidCloseTextDocument::METHOD => n
                .extract::<lsp_types::DidCloseTextDocumentParams>(DidCloseTextDocument::METHOD)
                .ok()
                .and_then(|p| self.docs.close(&p.text_document.uri)),
            _ => None,
        };
        if let Some(path) = changed {
            self.checker.submit(path, self.snapshot());
        }
    }

    /// Hold `text` as `uri`'s; the path to check, or `None` (and a message) for a text
    /// marchlab does not check.
    fn take_text(
        &mut self,
        uri: &lsp_types::Url,
        text: String,
        version: i32,
    ) -> Option<std::path::PathBuf> {
        if documents::path_of(uri).is_none() {
            show(
                &self.send,
                MessageType::WARNING,
                &format!("{uri}: not checked: marchlab checks files on disk (file: URIs)"),
            );
            return None;
        }
        if let Some(why) = documents::unfit(&text) {
            show(
                &self.send,
                MessageType::WARNING,
                &format!("{uri}: not checked: {why}"),
            );
            self.docs.close(uri);
            return None;
        }
        self.docs.set(uri, text, version)
    }

    fn snapshot(&self) -> Snapshot {
        Snapshot {
            unsaved: self.docs.unsaved(),
            uris: self.docs.uris(),
            versions: if self.versioned {
                self.docs.versions()
            } else {
                Default::default()
            },
            settings: self.settings.clone(),
        }
    }
}

/// `window/showMessage`: something the user should see.
pub(crate) fn show(send: &checker::Send, typ: MessageType, message: &str) {
    send(Message::Notification(Notification::new(
        ShowMessage::METHOD.to_string(),
        lsp_types::ShowMessageParams {
            typ,
            message: message.to_string(),
        },
    )));
}

/// `window/logMessage`: what the server did (timings, cancelled checks).
pub(crate) fn log(send: &checker::Send, message: &str) {
    send(Message::Notification(Notification::new(
        LogMessage::METHOD.to_string(),
        lsp_types::LogMessageParams {
            typ: MessageType::LOG,
            message: message.to_string(),
        },
    )));
}
