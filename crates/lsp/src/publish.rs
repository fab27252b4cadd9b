//! What the editor is shown: the latest messages of every target, merged per file. A file
//! several presets build gets one message per distinct text, naming the presets it came
//! from; a file whose messages are gone is sent an empty list (the editor clears it).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use lsp_server::{Message, Notification};
use lsp_types::notification::{Notification as _, PublishDiagnostics};
use lsp_types::{Diagnostic, DiagnosticSeverity, Position, PublishDiagnosticsParams, Range, Url};
use marchlab_shader::{Severity, Unsaved};

use super::messages::Found;
use super::targets::Target;

/// The messages in force, by target and kind (`build`, `numerics`).
#[derive(Default)]
pub struct Board {
    by_source: BTreeMap<(Target, &'static str), Vec<Found>>,
}

impl Board {
    /// Replace what `target` said for `kind`; the files whose messages may have changed.
    pub fn set(
        &mut self,
        target: &Target,
        kind: &'static str,
        found: Vec<Found>,
    ) -> BTreeSet<PathBuf> {
        let key = (target.clone(), kind);
        let mut touched: BTreeSet<PathBuf> = found.iter().map(|f| f.file.clone()).collect();
        if let Some(old) = self.by_source.insert(key, found) {
            touched.extend(old.into_iter().map(|f| f.file));
        }
        touched
    }

    /// Every message on `file`, one per distinct text, naming the targets that gave it.
    pub fn on(&self, file: &Path, unsaved: &Unsaved) -> Vec<Diagnostic> {
        let mut merged: BTreeMap<(u32, Option<u32>, String, bool), Vec<String>> = BTreeMap::new();
        for ((target, _), found) in &self.by_source {
            for f in found.iter().filter(|f| f.file == file) {
                let key = (
                    f.line,
                    f.column,
                    f.message.clone(),
                    f.severity == Severity::Error,
                );
                let labels = merged.entry(key).or_default();
                if !labels.contains(&target.label()) {
                    labels.push(target.label());
                }
            }
        }
        let text = unsaved
            .read(file)
            .map(|b| String::from_utf8_lossy(&b).into_owned())
            .unwrap_or_default();
        merged
            .into_iter()
            .map(|((line, column, message, error), labels)| Diagnostic {
                range: range_of(&text, line, column),
                severity: Some(if error {
                    DiagnosticSeverity::ERROR
                } else {
                    DiagnosticSeverity::WARNING
                }),
                source: Some("marchlab".into()),
                message: format!("{message} [{}]", labels.join(", ")),
                ..Default::default()
            })
            .collect()
    }
}

/// The range of a 1-based line (0: the first line) from a 1-based column to the line's end,
/// in UTF-16 units as LSP counts them.
pub fn range_of(text: &str, line: u32, column: Option<u32>) -> Range {
    let index = line.saturating_sub(1);
    let content = crate::symbols::lsp_lines(text)
        .nth(index as usize)
        .unwrap_or("");
    let end = content.encode_utf16().count() as u32;
    let start = column
        .map(|c| {
            let chars: String = content.chars().take(c.saturating_sub(1) as usize).collect();
            chars.encode_utf16().count() as u32
        })
        .unwrap_or_else(|| (content.len() - content.trim_start().len()) as u32)
        .min(end);
    Range::new(
        Position::new(index, start),
        Position::new(index, end.max(start)),
    )
}

/// The notification that shows `diagnostics` on `uri`.
pub fn notification(uri: Url, diagnostics: Vec<Diagnostic>, version: Option<i32>) -> Message {
    Message::Notification(Notification::new(
        PublishDiagnostics::METHOD.to_string(),
        PublishDiagnosticsParams {
            uri,
            diagnostics,
            version,
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn found(file: &str, line: u32, message: &str) -> Found {
        Found {
            file: PathBuf::from(file),
            line,
            column: None,
            severity: Severity::Error,
            message: message.into(),
        }
    }

    #[test]
    fn one_message_from_two_presets_is_shown_once_naming_both_and_cleared_when_both_fix_it() {
        let a = Target::Preset("a".into(), "/p/a.toml".into());
        let b = Target::Preset("b".into(), "/p/b.toml".into());
        let mut board = Board::default();
        board.set(&a, "build", vec![found("/lib.glsl", 2, "bad")]);
        let touched = board.set(&b, "build", vec![found("/lib.glsl", 2, "bad")]);
        assert!(touched.contains(Path::new("/lib.glsl")));
        let shown = board.on(Path::new("/lib.glsl"), &Unsaved::default());
        assert_eq!(shown.len(), 1, "{shown:?}");
        assert_eq!(shown[0].message, "bad [preset a, preset b]");
        assert_eq!(shown[0].range.start.line, 1);
        board.set(&a, "build", Vec::new());
        assert_eq!(
            board.on(Path::new("/lib.glsl"), &Unsaved::default()).len(),
            1
        );
        let touched = board.set(&b, "build", Vec::new());
        assert!(
            touched.contains(Path::new("/lib.glsl")),
            "the old file is touched to clear it"
        );
        assert!(board
            .on(Path::new("/lib.glsl"), &Unsaved::default())
            .is_empty());
    }

    #[test]
    fn a_range_covers_the_line_from_its_column_or_first_character_in_utf16_units() {
        let text = "one\n  two é\n";
        assert_eq!(
            range_of(text, 2, None),
            Range::new(Position::new(1, 2), Position::new(1, 7))
        );
        assert_eq!(
            range_of(text, 2, Some(4)),
            Range::new(Position::new(1, 3), Position::new(1, 7))
        );
        assert_eq!(
            range_of(text, 0, None),
            Range::new(Position::new(0, 0), Position::new(0, 3))
        );
        assert_eq!(
            range_of(text, 99, Some(5)),
            Range::new(Position::new(98, 0), Position::new(98, 0))
        );
    }
}
