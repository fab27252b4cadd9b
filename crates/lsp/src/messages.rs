//! A failed build → messages at files and lines, as the editor shows them. The driver's
//! messages come mapped already (`Diagnostic`); every other error prints itself as
//! `file:line[:column]: error: …` (the house rule), which is read back here.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use marchlab_render::engine::BuildError;
use marchlab_scene::scene::SceneError;
use marchlab_shader::{Diagnostic, Severity};
use regex::Regex;

/// One message at a file and line.
#[derive(Clone, Debug, PartialEq)]
pub struct Found {
    /// The file (canonical where it exists).
    pub file: PathBuf,
    /// 1-based line; 0: the file as a whole.
    pub line: u32,
    /// 1-based column, when known.
    pub column: Option<u32>,
    /// Error or warning.
    pub severity: Severity,
    /// What is wrong and what to do (without the location).
    pub message: String,
}

/// The messages of a failed build; one without a real file is put on `fallback` (the file
/// the editor opened), line 0.
pub fn of_build_error(e: &BuildError, fallback: &Path) -> Vec<Found> {
    match e {
        BuildError::Compile(c) => of_diagnostics(&c.diagnostics, fallback),
        BuildError::Scene(s) => of_scene_error(s, fallback),
        other => of_text(&other.to_string(), fallback),
    }
}

/// The messages of a scene (assembly, preset, project) error.
pub fn of_scene_error(e: &SceneError, fallback: &Path) -> Vec<Found> {
    match e {
        SceneError::Annotations(d) => of_diagnostics(d, fallback),
        SceneError::Many(all) => all
            .iter()
            .flat_map(|e| of_scene_error(e, fallback))
            .collect(),
        other => of_text(&other.to_string(), fallback),
    }
}

/// Mapped driver messages (warnings of a good build too).
pub fn of_diagnostics(diags: &[Diagnostic], fallback: &Path) -> Vec<Found> {
    diags
        .iter()
        .map(|d| {
            let mut message = d.message.clone();
            for note in &d.notes {
                message.push_str("\nnote: ");
                message.push_str(note);
            }
            // The target's own file is real even before it is first saved.
            let real = d.file.is_file() || d.file == fallback;
            Found {
                file: if real {
                    canonical(&d.file)
                } else {
                    fallback.to_path_buf()
                },
                line: if real { d.line } else { 0 },
                column: d.column.filter(|_| real),
                severity: d.severity,
                message: if real {
                    message
                } else {
                    format!("{}: {message}", d.file.display())
                },
            }
        })
        .collect()
}

/// Messages printed as `file:line[:column]: error: …`, one per line; a line in no such form
/// joins the message before it (or stands on `fallback`).
pub fn of_text(text: &str, fallback: &Path) -> Vec<Found> {
    static LOCATED: OnceLock<Regex> = OnceLock::new();
    let located = LOCATED.get_or_init(|| {
        Regex::new(r"^(?P<file>[^:]+?)(?::(?P<line>\d+)(?::(?P<col>\d+))?)?: (?P<sev>error|warning): (?P<msg>.*)$")
            .expect("pattern")
    });
    let mut out: Vec<Found> = Vec::new();
    for line in text.lines() {
        match located.captures(line) {
            Some(c) => {
                let file = PathBuf::from(&c["file"]);
                let real = file.is_file();
                let number = |k: &str| c.name(k).and_then(|m| m.as_str().parse().ok());
                out.push(Found {
                    file: if real {
                        canonical(&file)
                    } else {
                        fallback.to_path_buf()
                    },
                    line: if real { number("line").unwrap_or(0) } else { 0 },
                    column: if real { number("col") } else { None },
                    severity: if &c["sev"] == "warning" {
                        Severity::Warning
                    } else {
                        Severity::Error
                    },
                    message: if real {
                        c["msg"].to_string()
                    } else {
                        format!("{}: {}", file.display(), &c["msg"])
                    },
                });
            }
            None => match out.last_mut() {
                Some(last) => {
                    last.message.push('\n');
                    last.message.push_str(line.trim());
                }
                None => out.push(Found {
                    file: fallback.to_path_buf(),
                    line: 0,
                    column: None,
                    severity: Severity::Error,
                    message: line.to_string(),
                }),
            },
        }
    }
    out
}

/// Messages from warnings a good build printed (`file:line: warning: …` strings).
pub fn of_warnings(warnings: &[String], fallback: &Path) -> Vec<Found> {
    warnings.iter().flat_map(|w| of_text(w, fallback)).collect()
}

fn canonical(p: &Path) -> PathBuf {
    p.canonicalize().unwrap_or_else(|_| p.to_path_buf())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn located_text_gives_its_file_line_and_column_and_unlocated_text_joins_or_falls_back() {
        let dir = tempfile::tempdir().expect("dir");
        let file = dir.path().join("a.toml");
        std::fs::write(&file, "x").expect("write");
        let fallback = dir.path().join("opened.glsl");
        let text = format!(
            "{0}:3:7: error: unknown key `foo`\n    expected one of …\n{0}: warning: whole file\nnowhere.glsl:2: error: gone",
            file.display()
        );
        let found = of_text(&text, &fallback);
        let canonical = file.canonicalize().expect("canonical");
        assert_eq!(found.len(), 3, "{found:?}");
        assert_eq!(
            (found[0].file.clone(), found[0].line, found[0].column),
            (canonical.clone(), 3, Some(7))
        );
        assert_eq!(found[0].message, "unknown key `foo`\nexpected one of …");
        assert_eq!((found[1].line, found[1].severity), (0, Severity::Warning));
        assert_eq!((found[2].file.clone(), found[2].line), (fallback, 0));
        assert!(
            found[2].message.starts_with("nowhere.glsl: gone"),
            "{}",
            found[2].message
        );
        let lone = of_text("something odd", Path::new("/x.glsl"));
        assert_eq!(
            (lone[0].file.as_path(), lone[0].line),
            (Path::new("/x.glsl"), 0)
        );
    }
}
