//! Why a set of files could not be assembled: each names the file (and line) to fix.

use std::path::{Path, PathBuf};

/// Why a set of files could not be assembled.
#[derive(Debug, thiserror::Error)]
pub enum AssembleError {
    /// A file could not be read.
    #[error("{}: error: cannot read: {source}; check the path", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// An include names a file that exists nowhere on the search path.
    #[error("{}:{line}: error: include \"{name}\" not found (searched next to the file and in: {searched}); fix the name or add a shader root with --shaders", file.display())]
    MissingInclude {
        /// Including file.
        file: PathBuf,
        /// Line of the directive.
        line: u32,
        /// The name as written.
        name: String,
        /// Roots searched, joined.
        searched: String,
    },
    /// Files include each other in a loop.
    #[error("{}:{line}: error: include cycle: {chain}; remove one of these includes", file.display())]
    Cycle {
        /// Including file.
        file: PathBuf,
        /// Line of the directive that closes the loop.
        line: u32,
        /// The chain, `a.glsl -> b.glsl -> a.glsl`.
        chain: String,
    },
    /// An include resolves to a file outside every shader root.
    #[error("{}:{line}: error: include \"{name}\" resolves to {} outside the shader roots; move the file into a root or add its folder with --shaders", file.display(), resolved.display())]
    OutsideRoots {
        /// Including file.
        file: PathBuf,
        /// Line of the directive.
        line: u32,
        /// The name as written.
        name: String,
        /// Where it resolved.
        resolved: PathBuf,
    },
    /// The program defines neither entry point (an empty file, a library file).
    #[error("{}: error: defines neither `void mainImage(out vec4 fragColor, in vec2 fragCoord)` nor `void main()`; add one (an empty file too)", file.display())]
    NoEntry {
        /// The entry file.
        file: PathBuf,
    },
    /// A Shadertoy project pass that defines `main()` instead of `mainImage`.
    #[error("{}:{line}: error: a project pass defines `void main()`; marchlab calls each pass as Shadertoy does, so define `void mainImage(out vec4 fragColor, in vec2 fragCoord)` instead", file.display())]
    PassMain {
        /// The pass's file.
        file: PathBuf,
        /// Line of `main`.
        line: u32,
    },
    /// A NUL byte, which no GLSL source may hold (the driver would cut the source there).
    #[error("{}:{line}: error: a NUL byte at column {column}; GLSL source cannot hold one: delete it", file.display())]
    Nul {
        /// The file.
        file: PathBuf,
        /// 1-based line.
        line: u32,
        /// 1-based column.
        column: u32,
    },
    /// A file beyond what the source map can encode.
    #[error("{}: error: {what}", file.display())]
    TooLarge {
        /// The file.
        file: PathBuf,
        /// What is too large, the limit and what to do.
        what: String,
    },
    /// A `#version` line marchlab cannot keep (it writes `#version 330 core` itself).
    #[error("{}:{line}: error: `{text}`: marchlab compiles desktop GLSL and writes `#version 330 core` itself; delete this line", file.display())]
    Version {
        /// The file.
        file: PathBuf,
        /// Line of the directive.
        line: u32,
        /// The directive as written.
        text: String,
    },
    /// An `#include` line that is not `#include "name"`.
    #[error("{}:{line}: error: malformed include `{text}`; write #include \"file.glsl\"", file.display())]
    Malformed {
        /// Including file.
        file: PathBuf,
        /// Line of the directive.
        line: u32,
        /// The directive as written.
        text: String,
    },
}

impl AssembleError {
    /// The file and line the error points at.
    pub fn location(&self) -> (&Path, u32) {
        match self {
            Self::Io { file, .. } | Self::TooLarge { file, .. } | Self::NoEntry { file } => {
                (file, 0)
            }
            Self::MissingInclude { file, line, .. }
            | Self::Cycle { file, line, .. }
            | Self::OutsideRoots { file, line, .. }
            | Self::Version { file, line, .. }
            | Self::PassMain { file, line }
            | Self::Nul { file, line, .. }
            | Self::Malformed { file, line, .. } => (file, *line),
        }
    }
}
