//! The files the editor holds open: their unsaved text by canonical path. A build reads these
//! in place of the disk; every other file comes from the disk.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use lsp_types::Url;
use marchlab_shader::Unsaved;

/// Texts larger than the assembler reads are refused before they are held.
pub const MAX_TEXT_BYTES: usize = marchlab_shader::MAX_FILE_BYTES as usize;

/// One open file.
#[derive(Clone, Debug)]
pub struct Document {
    /// As the editor names it.
    pub uri: Url,
    /// The editor's text, unsaved or not.
    pub text: String,
    /// The editor's version of it (`didOpen` / `didChange`).
    pub version: i32,
}

/// The open files by canonical path.
#[derive(Clone, Debug, Default)]
pub struct Documents {
    open: BTreeMap<PathBuf, Document>,
}

/// The canonical path of a `file:` URI (the absolute path for a file not yet on disk).
pub fn path_of(uri: &Url) -> Option<PathBuf> {
    let path = uri.to_file_path().ok()?;
    Some(path.canonicalize().unwrap_or(path))
}

/// The `file:` URI of a path.
pub fn uri_of(path: &Path) -> Option<Url> {
    Url::from_file_path(path).ok()
}

impl Documents {
    /// The editor opened or changed `uri` to `text`; its path.
    pub fn set(&mut self, uri: &Url, text: String, version: i32) -> Option<PathBuf> {
        let path = path_of(uri)?;
        let doc = Document {
            uri: uri.clone(),
            text,
            version,
        };
        self.open.insert(path.clone(), doc);
        Some(path)
    }

    /// The editor closed `uri`: the disk holds the file again.
    pub fn close(&mut self, uri: &Url) -> Option<PathBuf> {
        let path = path_of(uri)?;
        self.open.remove(&path);
        Some(path)
    }

    /// The open file at `path`.
    pub fn get(&self, path: &Path) -> Option<&Document> {
        self.open.get(path)
    }

    /// Every open text, for a build.
    pub fn unsaved(&self) -> Unsaved {
        Unsaved::new(
            self.open
                .iter()
                .map(|(p, d)| (p.clone(), d.text.clone()))
                .collect(),
        )
    }
}

/// Why a text is not checked (binary, huge), in words for the editor; `None` when it is.
pub fn unfit(text: &str) -> Option<String> {
    if text.len() > MAX_TEXT_BYTES {
        return Some(format!(
            "{} bytes: marchlab reads shader files of at most {} MiB; split it into included files",
            text.len(),
            MAX_TEXT_BYTES >> 20
        ));
    }
    if text.contains('\0') {
        return Some("a binary file (it holds NUL bytes): not GLSL or TOML".into());
    }
    None
}

impl Documents {
    /// The URI the editor names each open file by.
    pub fn uris(&self) -> BTreeMap<PathBuf, Url> {
        self.open
            .iter()
            .map(|(p, d)| (p.clone(), d.uri.clone()))
            .collect()
    }

    /// Open files' versions.
    pub fn versions(&self) -> BTreeMap<PathBuf, i32> {
        self.open
            .iter()
            .map(|(p, d)| (p.clone(), d.version))
            .collect()
    }
}
