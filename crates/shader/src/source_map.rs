//! Where each line of an assembled shader came from.
//!
//! The assembler emits numeric `#line S*LINE_STRIDE+LINE S` directives, where S is the index
//! of the file in [`SourceMap::files`] (index 0 is the assembler's own generated code). Drivers report
//! errors as (string, line); we also keep a per-output-line table for drivers that ignore
//! `#line` and report plain output line numbers.

use std::path::{Path, PathBuf};

/// `#line` numbers are `file * LINE_STRIDE + line`, so a driver that loses the source-string
/// number (Mesa does for undeclared identifiers) still tells us the file.
/// `#line` takes a 32-bit int: 1e6 lines per file leaves room for [`MAX_FILES`] files, and
/// the assembler refuses anything beyond, so the encoding cannot collide.
pub const LINE_STRIDE: u32 = 1_000_000;

/// Most lines one file may have (line numbers must stay below [`LINE_STRIDE`]).
pub const MAX_FILE_LINES: usize = LINE_STRIDE as usize - 1;

/// Most files one program may read (`MAX_FILES * LINE_STRIDE` must fit in an `i32`).
pub const MAX_FILES: usize = 2000;

/// Largest shader file read, in bytes.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// Name used for lines the assembler generated itself (version, defines, wrappers).
pub const GENERATED: &str = "<marchlab generated>";

/// One original location: a file index into [`SourceMap::files`] and a 1-based line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Loc {
    /// Index into [`SourceMap::files`]; also the GLSL source-string number.
    pub file: u32,
    /// 1-based line in that file.
    pub line: u32,
}

/// Maps assembled output back to the files it was made of.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    /// File per source-string number; index 0 is [`GENERATED`].
    pub files: Vec<PathBuf>,
    /// Origin of each output line (index 0 = output line 1).
    pub lines: Vec<Loc>,
}

impl SourceMap {
    /// An empty map whose string 0 is the generated code.
    pub fn new() -> Self {
        Self {
            files: vec![PathBuf::from(GENERATED)],
            lines: Vec::new(),
        }
    }

    /// The string number of `file`, adding it when new.
    pub fn file_index(&mut self, file: &Path) -> u32 {
        if let Some(i) = self.files.iter().position(|f| f == file) {
            return i as u32;
        }
        self.files.push(file.to_path_buf());
        (self.files.len() - 1) as u32
    }

    /// Original (file, line) of a 1-based output line.
    pub fn output_line(&self, output_line: u32) -> Option<(&Path, u32)> {
        let loc = self.lines.get(output_line.checked_sub(1)? as usize)?;
        Some((self.files.get(loc.file as usize)?.as_path(), loc.line))
    }

    /// File of a GLSL source-string number, as set by our `#line` directives.
    pub fn string_file(&self, string: u32) -> Option<&Path> {
        self.files.get(string as usize).map(PathBuf::as_path)
    }
}
