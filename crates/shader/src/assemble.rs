//! `#include` resolution, effect defines, `#line` directives and Shadertoy wrapping
//! (the wrapper itself is in `shadertoy_wrap.rs`).
//!
//! Includes resolve relative to the including file, then each shader root, and are included
//! once. The include stack is checked before the once-set, so a cycle is an error naming the
//! chain rather than a silent skip. Every resolved file must lie inside a shader root.

use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

pub use super::assemble_error::AssembleError;
use super::glsl_scan::{defines_fn, mentions_ident};
use super::reads::Reads;
use super::source_map::{Loc, SourceMap, LINE_STRIDE, MAX_FILES, MAX_FILE_BYTES, MAX_FILE_LINES};
use crate::dialects::shadertoy_wrap;

/// The first lines of a Shadertoy pass without a `#version` of its own: GLSL ES 3.00 with
/// Shadertoy's precisions.
pub const SHADERTOY_VERSION: &str =
    "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision mediump sampler3D;";

/// What to assemble with.
#[derive(Clone, Debug, Default)]
pub struct AssembleOptions {
    /// Shader roots: include search path and the boundary no include may leave.
    pub roots: Vec<PathBuf>,
    /// Effects to compile in; each becomes `#define FX_<NAME>` (upper-case).
    pub effects: Vec<String>,
    /// Extra `#define NAME VALUE` lines (marcher variants, debug views).
    pub defines: Vec<(String, String)>,
    /// The numbers the library and the host share (`VIEW_LIPSCHITZ`, `STOP_HIT`, …), as
    /// `#define`s before `defines`; left out of a Shadertoy pass, whose names are its own.
    pub shared_defines: Vec<(String, String)>,
    /// A file walked before the entry (a Shadertoy project's `common.glsl`).
    pub prelude: Option<PathBuf>,
    /// Declarations a dialect's home puts before the file (ISF's), after the defines. With
    /// one, the file's `IMG_SIZE(NAME)` reads `_NAME_imgSize` ([`crate::dialects::isf::expand_img_size`]).
    pub preamble: Option<String>,
    /// Texts an editor has not saved, read in place of those files.
    pub unsaved: super::Unsaved,
    /// A Shadertoy pass's `iChannel0..3` sampler types (from its bindings).
    pub channel_samplers: [super::ChannelSampler; 4],
    /// The VS Code Shader Toy extension's directives (`#iChannelN`, `#iKeyboard`,
    /// `#iUniform`) are read in every file: each line is replaced by what it declares
    /// ([`crate::dialects::vscode::rewrite_line`]), on the same line.
    pub vscode_directives: bool,
    /// The `#version` a program without one gets instead of marchlab's GLSL 3.30 (a
    /// glslCanvas shader: GLSL ES 1.00, as WebGL 1 compiles it). Not for Shadertoy passes.
    pub version: Option<String>,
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
    /// A vertex stage of the file's own (an ISF `.vs`) and its map; None: marchlab's.
    pub vertex: Option<(String, SourceMap)>,
}

struct Walker {
    roots: Vec<PathBuf>,
    body: String,
    map: SourceMap,
    stack: Vec<PathBuf>,
    done: BTreeSet<PathBuf>,
    version: Option<String>,
    reads: Reads,
    unsaved: super::Unsaved,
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
            let absolute = normalize(&std::path::absolute(entry).unwrap_or(entry.into()));
            // A file an editor opened and has not saved yet is built from its text.
            if opts.unsaved.get(&absolute).is_none() {
                reads.missing(&absolute);
                return Err(e);
            }
            absolute
        }
    };
    let mut w = Walker {
        roots: opts
            .roots
            .iter()
            .filter_map(|r| r.canonicalize().ok())
            .collect(),
        body: String::new(),
        map: SourceMap::new(),
        stack: Vec::new(),
        done: BTreeSet::new(),
        version: None,
        reads: Reads::default(),
        unsaved: opts.unsaved.clone(),
    };
    w.add_root_of(&entry);
    let walked = match &opts.prelude {
        Some(prelude) => canonical(prelude).and_then(|p| {
            w.add_root_of(&p);
            w.walk(&p)
        }),
        None => Ok(()),
    }
    .and_then(|()| w.walk(&entry));
    reads.merge(std::mem::take(&mut w.reads));
    walked?;
    if opts.vscode_directives {
        w.body = w
            .body
            .split('\n')
            .map(|l| crate::dialects::vscode::rewrite_line(l).unwrap_or_else(|| l.to_string()))
            .collect::<Vec<_>>()
            .join("\n");
    }
    // Shadertoy wraps every pass without `main`; golfed ones define `mainImage` as a macro.
    let shadertoy = !defines_fn(&w.body, "main")
        && ["mainImage", "mainCubemap", "mainSound"]
            .iter()
            .any(|f| mentions_ident(&w.body, f));
    if shadertoy {
        // WebGL's semantics: what GLSL leaves undefined starts at zero; ES 1.00's built-in
        // names are free in ES 3.00.
        w.body = crate::dialects::zero_init::zero_undefined(&w.body);
        w.body = crate::dialects::es1_names::rename_shadowing(&w.body);
        let prelude = opts.prelude.as_deref().and_then(|p| canonical(p).ok());
        w.body = shadertoy_line_numbers(&w.body, &w.map, prelude.as_deref(), &entry);
    }
    if opts.preamble.is_some() {
        w.body = crate::dialects::isf::expand_img_size(&w.body);
    }
    if opts.version.as_deref() == Some("#version 100") {
        w.body = crate::dialects::es1_globals::defer_global_initializers(&w.body);
    }
    let (body, extensions) = crate::extensions::hoist(&w.body);
    w.body = body;
    let header = header(&w, opts, shadertoy, &extensions);
    let mut lines: Vec<Loc> = (1..=header.lines().count() as u32)
        .map(|line| Loc { file: 0, line })
        .collect();
    // A moved `#extension` (just after `#version`) keeps the line it came from.
    for (k, h) in extensions.iter().enumerate() {
        if let (Some(to), Some(from)) = (lines.get_mut(1 + k), w.map.lines.get(h.from)) {
            *to = *from;
        }
    }
    lines.append(&mut w.map.lines);
    let mut source = header;
    source.push_str(&w.body);
    if shadertoy {
        shadertoy_wrap::append_main(&mut source, &mut lines);
    }
    w.map.lines = lines;
    Ok(Assembled {
        source,
        source_map: w.map,
        deps: w.done,
        shadertoy,
        reads: reads.clone(),
        vertex: None,
    })
}

/// The lines before the first file: `#version`, the file's `#extension`s, the effects' and
/// options' defines and, for a Shadertoy pass, the uniforms it does not declare itself.
fn header(
    w: &Walker,
    opts: &AssembleOptions,
    shadertoy: bool,
    extensions: &[crate::extensions::Hoisted],
) -> String {
    // A Shadertoy pass is GLSL ES 3.00, as WebGL compiles it (`marchlab_gpu` falls back to
    // 3.30 core on a driver without GL_ARB_ES3_compatibility).
    let default = match &opts.version {
        _ if shadertoy => SHADERTOY_VERSION,
        Some(v) => v.as_str(),
        None => "#version 330 core",
    };
    let mut header = w.version.clone().unwrap_or_else(|| default.into());
    header.push('\n');
    let es1 = header.trim_end() == "#version 100";
    for h in extensions {
        header.push_str(&h.line);
        header.push('\n');
    }
    if es1 {
        // ES 1.00 makes a fragment shader's ints mediump, which Mesa's ES 2 path carries at
        // a cost (an int loop drew ~15 % slower); WebGL through ANGLE on desktop GL runs
        // them as 32-bit ints anyway. A file's own `precision mediump int;` still wins.
        header.push_str("precision highp int;\n");
    }
    for fx in &opts.effects {
        let _ = writeln!(header, "#define FX_{}", fx.to_ascii_uppercase());
    }
    let shared = opts.shared_defines.iter().filter(|_| !shadertoy);
    for (name, value) in shared.chain(&opts.defines) {
        let _ = writeln!(header, "#define {name} {value}");
    }
    if shadertoy {
        header.push_str(&shadertoy_wrap::preamble(&w.body, &opts.channel_samplers));
    }
    if let Some(p) = &opts.preamble {
        header.push_str(p);
    }
    header
}

impl Walker {
    /// A file outside every root still finds its neighbours: its folder becomes a root.
    fn add_root_of(&mut self, file: &Path) {
        if let Some(dir) = file.parent() {
            if !self.roots.iter().any(|r| file.starts_with(r)) {
                self.roots.push(dir.to_path_buf());
            }
        }
    }

    fn walk(&mut self, file: &Path) -> Result<(), AssembleError> {
        if self.map.files.len() > MAX_FILES {
            return Err(AssembleError::TooLarge {
                file: file.to_path_buf(),
                what: format!("the program reads more than {MAX_FILES} files; include fewer"),
            });
        }
        let text = self.read_text(file)?;
        self.stack.push(file.to_path_buf());
        self.done.insert(file.to_path_buf());
        let idx = self.map.file_index(file);
        self.directive_line(1, idx);
        for (i, raw) in text.lines().enumerate() {
            self.walk_line(file, idx, i as u32 + 1, raw)?;
        }
        self.stack.pop();
        Ok(())
    }

    /// One line of `file`: an include walked into, a directive checked, or the text kept.
    fn walk_line(
        &mut self,
        file: &Path,
        idx: u32,
        line: u32,
        raw: &str,
    ) -> Result<(), AssembleError> {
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
        } else if let Some(rest) = trimmed.strip_prefix("#include") {
            self.include(file, idx, line, raw, rest)?;
        } else if trimmed.starts_with("#version") {
            self.version_line(file, line, trimmed.trim_end())?;
            self.push_line("", idx, line);
        } else {
            self.push_line(raw, idx, line);
        }
        Ok(())
    }

    /// The file's bytes as text: within the size limits, UTF-8, without a byte-order mark.
    fn read_text(&mut self, file: &Path) -> Result<String, AssembleError> {
        let io = |source| AssembleError::Io {
            file: file.to_path_buf(),
            source,
        };
        let too_large = |what: String| AssembleError::TooLarge {
            file: file.to_path_buf(),
            what,
        };
        let bytes = match self.unsaved.read(file) {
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
        let text = match text.strip_prefix('\u{feff}') {
            Some(t) => t.to_string(),
            None => text,
        };
        let count = text.lines().count();
        if count > MAX_FILE_LINES {
            return Err(too_large(format!(
                "{count} lines; marchlab maps errors for files of at most {MAX_FILE_LINES} lines; split it into included files"
            )));
        }
        Ok(text)
    }

    /// `#include` at `line`: walked once, refused when it closes a cycle.
    fn include(
        &mut self,
        file: &Path,
        idx: u32,
        line: u32,
        raw: &str,
        rest: &str,
    ) -> Result<(), AssembleError> {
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
            return Ok(());
        }
        self.walk(&target)?;
        self.directive_line(line + 1, idx);
        Ok(())
    }

    /// `#version`: desktop 330 or later; the entry file's first one is the program's.
    fn version_line(&mut self, file: &Path, line: u32, text: &str) -> Result<(), AssembleError> {
        let words: Vec<&str> = text.split_whitespace().collect();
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
                text: text.to_string(),
            });
        }
        if self.stack.len() == 1 && self.version.is_none() {
            self.version = Some(text.to_string());
        }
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

/// `#line N` (with any spacing after `#`).
fn is_line_directive(trimmed: &str) -> bool {
    trimmed.strip_prefix('#').is_some_and(|r| {
        r.trim_start()
            .strip_prefix("line")
            .is_some_and(|t| t.starts_with(char::is_whitespace))
    })
}

#[cfg(test)]
#[path = "assemble_tests.rs"]
mod tests;

/// `__LINE__` in a Shadertoy pass as Shadertoy's WebGL2 compile numbers it: its header's
/// lines, then Common's, then the pass's (marchlab's `#line`s number by file instead).
fn shadertoy_line_numbers(
    body: &str,
    map: &SourceMap,
    prelude: Option<&Path>,
    entry: &Path,
) -> String {
    if !body.contains("__LINE__") {
        return body.to_string();
    }
    let index = |f: &Path| map.files.iter().position(|g| g == f);
    let (prelude, entry) = (prelude.and_then(index), index(entry));
    let common_lines = map
        .lines
        .iter()
        .filter(|l| Some(l.file as usize) == prelude)
        .map(|l| l.line)
        .max()
        .unwrap_or(0);
    let mut out = String::with_capacity(body.len());
    for (text, loc) in body.lines().zip(&map.lines) {
        let file = Some(loc.file as usize);
        let number = if file == prelude {
            Some(shadertoy_wrap::SHADERTOY_HEADER_LINES + loc.line)
        } else if file == entry {
            Some(shadertoy_wrap::SHADERTOY_HEADER_LINES + common_lines + loc.line)
        } else {
            None
        };
        match number {
            Some(n) if !text.trim_start().starts_with('#') || text.contains("#if") => {
                out.push_str(&text.replace("__LINE__", &n.to_string()));
            }
            _ => out.push_str(text),
        }
        out.push('\n');
    }
    out
}
