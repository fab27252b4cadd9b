//! Driver compile/link logs → [`Diagnostic`]s at the original file:line.
//!
//! Formats understood (one message per line):
//! - Mesa: `0:13(2): error: message` (string:line(column))
//! - NVIDIA: `0(13) : error C1008: message`
//! - AMD / Intel / glslang: `ERROR: 0:13: message`
//!
//! The assembler's `#line S*STRIDE+N S` makes S the file index and N the line of the next
//! line; the file is read from the line number first (Mesa loses S for some errors).
//! [`LINE_BIAS`] is what a driver adds on top; it is calibrated on llvmpipe by
//! `tests/diagnostics_gl.rs` (an error three includes deep at a known line).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use regex::Regex;

use super::source_map::SourceMap;

/// Reported line minus the original line, for `#line` as the assembler writes it.
/// Mesa (GLSL 3.30) treats `#line N` as "the next line is N", so this is 0.
pub const LINE_BIAS: i64 = 0;

/// Error or warning.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// Fails the build.
    Error,
    /// Reported, build goes on.
    Warning,
}

/// One message at an original location.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Diagnostic {
    /// Original file (or a placeholder for generated code and link errors).
    pub file: PathBuf,
    /// 1-based line; 0 when the driver gave none.
    pub line: u32,
    /// Column, when the driver gives one.
    pub column: Option<u32>,
    /// Error or warning.
    pub severity: Severity,
    /// The message.
    pub message: String,
    /// Follow-up lines the driver printed for this message (overload candidates).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

impl std::fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let sev = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        let file = display_path(&self.file);
        match (self.line, self.column) {
            (0, _) => write!(f, "{file}: {sev}: {}", self.message)?,
            (l, Some(c)) => write!(f, "{file}:{l}:{c}: {sev}: {}", self.message)?,
            (l, None) => write!(f, "{file}:{l}: {sev}: {}", self.message)?,
        }
        for note in &self.notes {
            write!(f, "\n    note: {note}")?;
        }
        Ok(())
    }
}

/// A path relative to the working directory when it lies below it.
pub fn display_path(p: &Path) -> String {
    std::env::current_dir()
        .ok()
        .and_then(|cwd| cwd.canonicalize().ok())
        .and_then(|cwd| p.strip_prefix(cwd).ok().map(|r| r.display().to_string()))
        .unwrap_or_else(|| p.display().to_string())
}

struct Patterns {
    mesa: Regex,
    nvidia: Regex,
    khronos: Regex,
}

fn patterns() -> &'static Patterns {
    static P: OnceLock<Patterns> = OnceLock::new();
    P.get_or_init(|| Patterns {
        mesa: Regex::new(r"^(\d+):(\d+)\((\d+)\):\s*(error|warning)\s*:\s*(.*)$").expect("regex"),
        nvidia: Regex::new(r"^(\d+)\((\d+)\)\s*:\s*(error|warning)\s*(?:[A-Z]\d+\s*)?:\s*(.*)$")
            .expect("regex"),
        khronos: Regex::new(r"^(ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$").expect("regex"),
    })
}

/// Parse a driver info log; `fallback` names the file for messages without a location
/// (link errors).
pub fn parse_log(log: &str, map: &SourceMap, fallback: &Path) -> Vec<Diagnostic> {
    let p = patterns();
    let mut out = Vec::new();
    for line in log.lines().map(str::trim).filter(|l| !l.is_empty()) {
        let parsed = if let Some(c) = p.mesa.captures(line) {
            Some((
                num(&c[1]),
                num(&c[2]),
                Some(num(&c[3])),
                sev(&c[4]),
                c[5].to_string(),
            ))
        } else if let Some(c) = p.nvidia.captures(line) {
            Some((num(&c[1]), num(&c[2]), None, sev(&c[3]), c[4].to_string()))
        } else {
            p.khronos
                .captures(line)
                .map(|c| (num(&c[2]), num(&c[3]), None, sev(&c[1]), c[4].to_string()))
        };
        match parsed {
            Some((string, line_no, column, severity, message)) => {
                let (file, line) = map_location(map, string, line_no);
                let column = column.filter(|c| *c > 0);
                let message = message.trim().to_string();
                // Mesa prints each overload candidate as another error at the same place.
                if let Some(prev) = out.last_mut().filter(|p: &&mut Diagnostic| {
                    p.file == file
                        && p.line == line
                        && p.column == column
                        && (p.message.ends_with("candidates are:") || !p.notes.is_empty())
                }) {
                    prev.notes.push(format!("candidate: {message}"));
                    continue;
                }
                out.push(Diagnostic {
                    file,
                    line,
                    column,
                    severity,
                    message,
                    notes: Vec::new(),
                });
            }
            None if is_summary(line) => {}
            None => out.push(Diagnostic {
                file: fallback.to_path_buf(),
                line: 0,
                column: None,
                severity: if line.to_ascii_lowercase().contains("warning") {
                    Severity::Warning
                } else {
                    Severity::Error
                },
                message: line.trim_start_matches("error:").trim().to_string(),
                notes: Vec::new(),
            }),
        }
    }
    out
}

/// (source string, reported line) → (original file, line).
pub fn map_location(map: &SourceMap, string: u32, reported: u32) -> (PathBuf, u32) {
    let line = (i64::from(reported) - LINE_BIAS).max(0) as u32;
    let stride = super::source_map::LINE_STRIDE;
    if line >= stride {
        if let Some(f) = map.string_file(line / stride) {
            return (f.to_path_buf(), line % stride);
        }
    }
    match map.string_file(string) {
        Some(f) if string != 0 => (f.to_path_buf(), line),
        // String 0 is generated code: its line numbers are output lines.
        _ => match map.output_line(line) {
            Some((f, l)) => (f.to_path_buf(), l),
            None => (PathBuf::from(super::source_map::GENERATED), line),
        },
    }
}

fn is_summary(line: &str) -> bool {
    line.contains("compilation errors")
        || line.starts_with("Fragment info")
        || line == "-----------"
}

fn num(s: &str) -> u32 {
    s.parse().unwrap_or(0)
}

fn sev(s: &str) -> Severity {
    if s.eq_ignore_ascii_case("warning") {
        Severity::Warning
    } else {
        Severity::Error
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source_map::Loc;

    fn map() -> SourceMap {
        let mut m = SourceMap::new();
        m.file_index(Path::new("/s/scene.glsl"));
        m.file_index(Path::new("/s/lib/sdf.glsl"));
        m.lines = (1..=20).map(|line| Loc { file: 0, line }).collect();
        m
    }

    #[test]
    fn one_real_sample_per_vendor() {
        let cases = [
            // Mesa llvmpipe 22.3
            (
                "1:1000013(2): error: `foo' undeclared",
                "/s/scene.glsl",
                13,
                Some(2),
                Severity::Error,
                "`foo' undeclared",
            ),
            (
                "2:7(10): warning: `x' used uninitialized",
                "/s/lib/sdf.glsl",
                7,
                Some(10),
                Severity::Warning,
                "`x' used uninitialized",
            ),
            // Mesa reporting string 0 for an undeclared identifier: the line still says file 2.
            (
                "0:2000003(9): error: `undefinedThing' undeclared",
                "/s/lib/sdf.glsl",
                3,
                Some(9),
                Severity::Error,
                "`undefinedThing' undeclared",
            ),
            // NVIDIA
            (
                "1(13) : error C1008: undefined variable \"foo\"",
                "/s/scene.glsl",
                13,
                None,
                Severity::Error,
                "undefined variable \"foo\"",
            ),
            (
                "2(4) : warning C7050: \"c\" might be used before being initialized",
                "/s/lib/sdf.glsl",
                4,
                None,
                Severity::Warning,
                "\"c\" might be used before being initialized",
            ),
            // AMD / Intel / glslang
            (
                "ERROR: 1:13: 'foo' : undeclared identifier",
                "/s/scene.glsl",
                13,
                None,
                Severity::Error,
                "'foo' : undeclared identifier",
            ),
            (
                "WARNING: 2:3: '#extension' : extension not supported",
                "/s/lib/sdf.glsl",
                3,
                None,
                Severity::Warning,
                "'#extension' : extension not supported",
            ),
        ];
        for (log, file, line, col, sev, msg) in cases {
            let d = parse_log(log, &map(), Path::new("/s/scene.glsl"));
            assert_eq!(d.len(), 1, "{log}");
            assert_eq!(
                (
                    d[0].file.to_str(),
                    d[0].line,
                    d[0].column,
                    d[0].severity,
                    d[0].message.as_str()
                ),
                (Some(file), line, col, sev, msg),
                "{log}"
            );
        }
    }

    #[test]
    fn summaries_skip_and_link_errors_keep_fallback() {
        let log = "ERROR: 1:1000002: 'x' : bad\nERROR: 1 compilation errors.  No code generated.\nerror: fragment shader does not write to an output\n";
        let d = parse_log(log, &map(), Path::new("/s/scene.glsl"));
        assert_eq!(d.len(), 2);
        assert_eq!(d[1].line, 0);
        assert_eq!(
            d[1].to_string(),
            "/s/scene.glsl: error: fragment shader does not write to an output"
        );
    }

    #[test]
    fn overload_candidates_fold_into_one_error() {
        let log = "1:1000001(47): error: no matching function for call to `mix(float)'; candidates are:\n1:1000001(47): error: float mix(float, float, float)\n1:1000001(47): error: vec2 mix(vec2, vec2, float)\n1:1000002(3): error: `x' undeclared\n";
        let d = parse_log(log, &map(), Path::new("/s/scene.glsl"));
        assert_eq!(d.len(), 2, "{d:?}");
        assert_eq!(
            d[0].notes,
            [
                "candidate: float mix(float, float, float)",
                "candidate: vec2 mix(vec2, vec2, float)"
            ]
        );
        assert!(d[0].to_string().contains("\n    note: candidate: vec2 mix"));
        assert_eq!(d[1].line, 2);
    }

    #[test]
    fn display_is_compiler_style() {
        let d = Diagnostic {
            file: "/x/a.glsl".into(),
            line: 4,
            column: Some(7),
            severity: Severity::Error,
            message: "boom".into(),
            notes: Vec::new(),
        };
        assert_eq!(d.to_string(), "/x/a.glsl:4:7: error: boom");
        let d = Diagnostic { column: None, ..d };
        assert_eq!(d.to_string(), "/x/a.glsl:4: error: boom");
    }
}
