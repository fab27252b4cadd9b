//! `#include` resolution, effect defines, `#line` directives and Shadertoy wrapping.
//!
//! Includes resolve relative to the including file, then each shader root, and are included
//! once. The include stack is checked before the once-set, so a cycle is an error naming the
//! chain rather than a silent skip. Every resolved file must lie inside a shader root.

use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

pub use super::assemble_error::AssembleError;
use super::reads::Reads;
use super::source_map::{Loc, SourceMap, LINE_STRIDE, MAX_FILES, MAX_FILE_BYTES, MAX_FILE_LINES};

/// What to assemble with.
#[derive(Clone, Debug, Default)]
pub struct AssembleOptions {
    /// Shader roots: include search path and the boundary no include may leave.
    pub roots: Vec<PathBuf>,
    /// Effects to compile in; each becomes `#define FX_<NAME>` (upper-case).
    pub effects: Vec<String>,
    /// Extra `#define NAME VALUE` lines (marcher variants, debug views).
    pub defines: Vec<(String, String)>,
    /// A file walked before the entry (a Shadertoy project's `common.glsl`).
    pub prelude: Option<PathBuf>,
}

/// One fragment program, ready for the driver.
#[derive(Clone, Debug)]
pub struct Assembled {
    /// The full source, `#version` first.
    pub source: String,
    /// Output line / source string → original file and line.
    pub source_map: SourceMap,
    /// Every file read (canonical paths): what the watcher filters on.
    pub deps: BTreeSet<PathBuf>,
    /// The entry defined `mainImage` and no `main`, and was wrapped.
    pub shadertoy: bool,
    /// The bytes read (hashes) and the include candidates that did not exist.
    pub reads: Reads,
}

const SHADERTOY_PREAMBLE: &str = "uniform vec3 iResolution;
uniform float iTime;
uniform float iTimeDelta;
uniform int iFrame;
uniform vec4 iMouse;
uniform vec4 iDate;
uniform float iSampleRate;
uniform float iFrameRate;
uniform sampler2D iChannel0;
uniform sampler2D iChannel1;
uniform sampler2D iChannel2;
uniform sampler2D iChannel3;
uniform vec3 iChannelResolution[4];
uniform float iChannelTime[4];
uniform vec2 uTileOffset;
uniform vec2 uJitter;
layout(location = 0) out vec4 marchlab_FragColor;
layout(location = 1) out vec4 marchlab_Stats;";

const SHADERTOY_MAIN: &str = "void main() {
    vec4 color = vec4(0.0, 0.0, 0.0, 1.0);
    // One name, not an expression: a macro `mainImage(O, u)` may use `u` unparenthesised.
    vec2 marchlab_FragCoord = gl_FragCoord.xy + uTileOffset + uJitter;
    mainImage(color, marchlab_FragCoord);
    // Alpha flags NaN/Inf, as marchlab's own scenes do, so a broken pass is counted.
    marchlab_Stats = vec4(0.0, 0.0, 0.0, any(isnan(color)) || any(isinf(color)) ? 1.0 : 0.0);
#ifdef MARCHLAB_BUFFER_PASS
    marchlab_FragColor = color;
#else
    marchlab_FragColor = vec4(color.rgb, 1.0);
#endif
}";

struct Walker {
    roots: Vec<PathBuf>,
    body: String,
    map: SourceMap,
    stack: Vec<PathBuf>,
    done: BTreeSet<PathBuf>,
    version: Option<String>,
    reads: Reads,
}

/// Assemble `entry` and everything it includes into one fragment program.
pub fn assemble(entry: &Path, opts: &AssembleOptions) -> Result<Assembled, AssembleError> {
    assemble_traced(entry, opts).0
}

/// Like [`assemble`], and also what it read up to the point it stopped: on failure, the
/// files a fix may touch (a missing include's candidate paths included).
pub fn assemble_traced(
    entry: &Path,
    opts: &AssembleOptions,
) -> (Result<Assembled, AssembleError>, Reads) {
    let mut reads = Reads::default();
    let result = assemble_into(entry, opts, &mut reads);
    (result, reads)
}

fn assemble_into(
    entry: &Path,
    opts: &AssembleOptions,
    reads: &mut Reads,
) -> Result<Assembled, AssembleError> {
    let entry = match canonical(entry) {
        Ok(e) => e,
        Err(e) => {
            reads.missing(&normalize(
                &std::path::absolute(entry).unwrap_or(entry.into()),
            ));
            return Err(e);
        }
    };
    let mut roots: Vec<PathBuf> = opts
        .roots
        .iter()
        .filter_map(|r| r.canonicalize().ok())
        .collect();
    if let Some(dir) = entry.parent() {
        if !roots.iter().any(|r| entry.starts_with(r)) {
            roots.push(dir.to_path_buf());
        }
    }
    let mut w = Walker {
        roots,
        body: String::new(),
        map: SourceMap::new(),
        stack: Vec::new(),
        done: BTreeSet::new(),
        version: None,
        reads: Reads::default(),
    };
    let walked = match &opts.prelude {
        Some(prelude) => canonical(prelude).and_then(|p| {
            if let Some(dir) = p.parent() {
                if !w.roots.iter().any(|r| p.starts_with(r)) {
                    w.roots.push(dir.to_path_buf());
                }
            }
            w.walk(&p)
        }),
        None => Ok(()),
    }
    .and_then(|()| w.walk(&entry));
    reads.merge(std::mem::take(&mut w.reads));
    walked?;
    // Shadertoy wraps every pass without `main`; golfed ones define `mainImage` as a macro.
    let shadertoy = !defines_fn(&w.body, "main") && mentions_ident(&w.body, "mainImage");

    let mut header = String::new();
    let version = w
        .version
        .clone()
        .unwrap_or_else(|| "#version 330 core".into());
    header.push_str(&version);
    header.push('\n');
    for fx in &opts.effects {
        let _ = writeln!(header, "#define FX_{}", fx.to_ascii_uppercase());
    }
    for (name, value) in &opts.defines {
        let _ = writeln!(header, "#define {name} {value}");
    }
    if shadertoy {
        // Declare only what the file does not: a shader that declares `iChannel0` itself
        // runs on Shadertoy too.
        let own = declared_uniforms(&w.body);
        for l in SHADERTOY_PREAMBLE.lines() {
            let name = l
                .trim_end_matches(';')
                .split_whitespace()
                .last()
                .unwrap_or("");
            let name = name.split('[').next().unwrap_or(name);
            if !(l.starts_with("uniform ") && own.contains(name)) {
                header.push_str(l);
                header.push('\n');
            }
        }
    }
    let header_lines = header.lines().count() as u32;
    let mut lines: Vec<Loc> = (1..=header_lines)
        .map(|line| Loc { file: 0, line })
        .collect();
    lines.append(&mut w.map.lines);
    let mut source = header;
    source.push_str(&w.body);
    if shadertoy {
        let start = lines.len() as u32 + 2;
        let _ = writeln!(source, "#line {start} 0");
        lines.push(Loc {
            file: 0,
            line: start - 1,
        });
        for (i, l) in SHADERTOY_MAIN.lines().enumerate() {
            source.push_str(l);
            source.push('\n');
            lines.push(Loc {
                file: 0,
                line: start + i as u32,
            });
        }
    }
    w.map.lines = lines;
    Ok(Assembled {
        source,
        source_map: w.map,
        deps: w.done,
        shadertoy,
        reads: reads.clone(),
    })
}

impl Walker {
    fn walk(&mut self, file: &Path) -> Result<(), AssembleError> {
        let io = |source| AssembleError::Io {
            file: file.to_path_buf(),
            source,
        };
        let too_large = |what: String| AssembleError::TooLarge {
            file: file.to_path_buf(),
            what,
        };
        if self.map.files.len() > MAX_FILES {
            return Err(too_large(format!(
                "the program reads more than {MAX_FILES} files; include fewer"
            )));
        }
        let bytes = match std::fs::read(file) {
            Ok(b) => b,
            Err(e) => {
                self.reads.missing(file);
                return Err(io(e));
            }
        };
        self.reads.read(file, &bytes);
        if bytes.len() as u64 > MAX_FILE_BYTES {
            return Err(too_large(format!(
                "{} bytes; marchlab reads shader files of at most {} MiB; split it into included files",
                bytes.len(),
                MAX_FILE_BYTES >> 20
            )));
        }
        let text = String::from_utf8(bytes).map_err(|_| {
            io(std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                "stream did not contain valid UTF-8",
            ))
        })?;
        // Editors on Windows write a byte-order mark; the driver would see a stray token.
        let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
        if text.lines().count() > MAX_FILE_LINES {
            return Err(too_large(format!(
                "{} lines; marchlab maps errors for files of at most {MAX_FILE_LINES} lines; split it into included files",
                text.lines().count()
            )));
        }
        self.stack.push(file.to_path_buf());
        self.done.insert(file.to_path_buf());
        let idx = self.map.file_index(file);
        self.directive_line(1, idx);
        for (i, raw) in text.lines().enumerate() {
            let line = i as u32 + 1;
            if let Some(col) = raw.find('\0') {
                return Err(AssembleError::Nul {
                    file: file.to_path_buf(),
                    line,
                    column: raw[..col].chars().count() as u32 + 1,
                });
            }
            let trimmed = raw.trim_start();
            if is_line_directive(trimmed) {
                // marchlab's own `#line`s map errors to this file's real lines; a file's own
                // would send them to a line that is not there.
                self.push_line("", idx, line);
                continue;
            }
            if let Some(rest) = trimmed.strip_prefix("#include") {
                let name = parse_include(rest).ok_or_else(|| AssembleError::Malformed {
                    file: file.to_path_buf(),
                    line,
                    text: raw.trim().to_string(),
                })?;
                let target = self.resolve(file, line, &name)?;
                if self.stack.contains(&target) {
                    let mut chain: Vec<String> = self
                        .stack
                        .iter()
                        .skip_while(|f| **f != target)
                        .map(|f| short(f))
                        .collect();
                    chain.push(short(&target));
                    return Err(AssembleError::Cycle {
                        file: file.to_path_buf(),
                        line,
                        chain: chain.join(" -> "),
                    });
                }
                if self.done.contains(&target) {
                    self.push_line("", idx, line);
                    continue;
                }
                self.walk(&target)?;
                self.directive_line(line + 1, idx);
            } else if trimmed.starts_with("#version") {
                let words: Vec<&str> = trimmed.split_whitespace().collect();
                let desktop = words
                    .get(1)
                    .and_then(|v| v.parse::<u32>().ok())
                    .is_some_and(|v| v >= 330)
                    && words
                        .get(2)
                        .is_none_or(|p| *p == "core" || p.starts_with("//"));
                if !desktop {
                    return Err(AssembleError::Version {
                        file: file.to_path_buf(),
                        line,
                        text: trimmed.trim_end().to_string(),
                    });
                }
                if self.stack.len() == 1 && self.version.is_none() {
                    self.version = Some(trimmed.trim_end().to_string());
                }
                self.push_line("", idx, line);
            } else {
                self.push_line(raw, idx, line);
            }
        }
        self.stack.pop();
        Ok(())
    }

    fn push_line(&mut self, text: &str, file: u32, line: u32) {
        self.body.push_str(text);
        self.body.push('\n');
        self.map.lines.push(Loc { file, line });
    }

    /// `#line S*LINE_STRIDE+N S`: the next line is line N of file S. The file is encoded in
    /// the line number too, because Mesa reports some errors with source string 0.
    /// The directive line itself maps to the line before.
    fn directive_line(&mut self, next_line: u32, file: u32) {
        let _ = writeln!(self.body, "#line {} {file}", file * LINE_STRIDE + next_line);
        self.map.lines.push(Loc {
            file,
            line: next_line.saturating_sub(1),
        });
    }

    fn resolve(&mut self, from: &Path, line: u32, name: &str) -> Result<PathBuf, AssembleError> {
        let here = from.parent().map(|d| d.join(name));
        let candidates = here
            .into_iter()
            .chain(self.roots.iter().map(|r| r.join(name)));
        for cand in candidates {
            if let Ok(real) = cand.canonicalize() {
                if !real.is_file() {
                    continue;
                }
                if !self.roots.iter().any(|r| real.starts_with(r)) {
                    return Err(AssembleError::OutsideRoots {
                        file: from.to_path_buf(),
                        line,
                        name: name.to_string(),
                        resolved: real,
                    });
                }
                return Ok(real);
            }
        }
        // Creating any of these would change the outcome: the reload watches them.
        let here = from.parent().map(|d| d.join(name));
        for cand in here
            .into_iter()
            .chain(self.roots.iter().map(|r| r.join(name)))
        {
            self.reads.missing(&normalize(&cand));
        }
        Err(AssembleError::MissingInclude {
            file: from.to_path_buf(),
            line,
            name: name.to_string(),
            searched: self
                .roots
                .iter()
                .map(|r| r.display().to_string())
                .collect::<Vec<_>>()
                .join(", "),
        })
    }
}

fn canonical(p: &Path) -> Result<PathBuf, AssembleError> {
    p.canonicalize().map_err(|source| AssembleError::Io {
        file: p.to_path_buf(),
        source,
    })
}

/// `a/b/../c` → `a/c` without touching the disk (the path may not exist yet).
fn normalize(p: &Path) -> PathBuf {
    use std::path::Component;
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

fn short(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.display().to_string())
}

/// `  "name.glsl"  // comment` → `name.glsl`.
fn parse_include(rest: &str) -> Option<String> {
    let rest = rest.trim_start();
    let rest = rest.strip_prefix('"')?;
    let end = rest.find('"')?;
    let name = &rest[..end];
    let tail = rest[end + 1..].trim();
    if name.is_empty() || !(tail.is_empty() || tail.starts_with("//")) {
        return None;
    }
    Some(name.to_string())
}

/// Whether the identifier `name` occurs in `src` (comments stripped).
fn mentions_ident(src: &str, name: &str) -> bool {
    let code = super::uniforms::strip_comments(src);
    let bytes = code.as_bytes();
    code.match_indices(name).any(|(at, _)| {
        let before = at.checked_sub(1).map(|i| bytes[i]);
        let after = bytes.get(at + name.len()).copied();
        !before.is_some_and(is_ident) && !after.is_some_and(is_ident)
    })
}

/// Names of the uniforms `src` declares (`uniform TYPE a, b[2] = …;`).
fn declared_uniforms(src: &str) -> BTreeSet<String> {
    let code = super::uniforms::strip_comments(src);
    let mut out = BTreeSet::new();
    let mut rest = code.as_str();
    while let Some(at) = rest.find("uniform") {
        let boundary = at == 0 || !is_ident(rest.as_bytes()[at - 1]);
        rest = &rest[at + "uniform".len()..];
        if !boundary || !rest.starts_with(char::is_whitespace) {
            continue;
        }
        let decl = rest.split(';').next().unwrap_or("");
        for (i, part) in decl.split(',').enumerate() {
            let part = part.split(['=', '[']).next().unwrap_or("");
            let words: Vec<&str> = part.split_whitespace().collect();
            let name = if i == 0 { words.last() } else { words.first() };
            if let Some(n) = name {
                out.insert((*n).to_string());
            }
        }
    }
    out
}

/// `#line N` (with any spacing after `#`).
fn is_line_directive(trimmed: &str) -> bool {
    trimmed.strip_prefix('#').is_some_and(|r| {
        r.trim_start()
            .strip_prefix("line")
            .is_some_and(|t| t.starts_with(char::is_whitespace))
    })
}

/// Whether `src` defines a function `void NAME(` (comments stripped, roughly).
pub fn defines_fn(src: &str, name: &str) -> bool {
    let code = super::uniforms::strip_comments(src);
    let mut rest = code.as_str();
    while let Some(pos) = rest.find("void") {
        let after = rest[pos + 4..].trim_start();
        let boundary = pos == 0 || !is_ident(rest.as_bytes()[pos - 1]);
        if boundary {
            if let Some(tail) = after.strip_prefix(name) {
                if tail.trim_start().starts_with('(') {
                    return true;
                }
            }
        }
        rest = &rest[pos + 4..];
    }
    false
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

#[cfg(test)]
#[path = "assemble_tests.rs"]
mod tests;
