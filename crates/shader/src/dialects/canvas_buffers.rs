//! glslCanvas's and glslViewer's passes in one file: a `#ifdef BUFFER_N` (or `#if
//! defined(BUFFER_N)`, `#elif defined(BUFFER_N)`) makes glslCanvas draw the file once more
//! with `#define BUFFER_N` before it, into `u_bufferN`; glslViewer's `DOUBLE_BUFFER_N` (its
//! `#ifdef`, or a `uniform sampler2D u_doubleBufferN` declaration, as glslViewer looks for
//! it) does the same into a ping-pong pair `u_doubleBufferN`. GL-free: the scene crate makes
//! them passes, the render crate draws them.

use std::sync::OnceLock;

use regex::Regex;

/// Which host's kind of buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferKind {
    /// glslCanvas's `BUFFER_N`: every program reads it as the last frame left it.
    Buffer,
    /// glslViewer's `DOUBLE_BUFFER_N`: its own pass reads its last frame, the main
    /// program this frame's.
    Double,
}

/// One buffer a file asks for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CanvasBuffer {
    /// Its kind.
    pub kind: BufferKind,
    /// N.
    pub number: u32,
    /// The line (from 1) that first asks for it.
    pub line: usize,
}

impl CanvasBuffer {
    /// The define its pass is compiled with (`BUFFER_0`, `DOUBLE_BUFFER_0`).
    pub fn define(&self) -> String {
        match self.kind {
            BufferKind::Buffer => format!("BUFFER_{}", self.number),
            BufferKind::Double => format!("DOUBLE_BUFFER_{}", self.number),
        }
    }

    /// The sampler every program reads it through (`u_buffer0`, `u_doubleBuffer0`).
    pub fn sampler(&self) -> String {
        match self.kind {
            BufferKind::Buffer => format!("u_buffer{}", self.number),
            BufferKind::Double => format!("u_doubleBuffer{}", self.number),
        }
    }
}

fn buffer_markers() -> &'static Regex {
    static R: OnceLock<Regex> = OnceLock::new();
    // glslCanvas 0.2's own expression (`getBuffers`), in Rust's syntax.
    R.get_or_init(|| {
        Regex::new(
            r"(?m)^\s*(?:(?:#if|#elif)\s*defined\s*\(\s*BUFFER_(\d+)\s*\)|#ifdef\s*BUFFER_(\d+))",
        )
        .expect("pattern")
    })
}

fn double_markers() -> &'static Regex {
    static R: OnceLock<Regex> = OnceLock::new();
    R.get_or_init(|| {
        Regex::new(r"(?m)^\s*(?:(?:#if|#elif)\s*defined\s*\(\s*DOUBLE_BUFFER_(\d+)\s*\)|#ifdef\s*DOUBLE_BUFFER_(\d+)|uniform\s+(?:(?:lowp|mediump|highp)\s+)?sampler2D\s+u_doubleBuffer(\d+)\b)")
            .expect("pattern")
    })
}

/// The buffers `text` asks for: glslCanvas's in the order their markers first appear (the
/// order it draws them), then glslViewer's double buffers in theirs.
pub fn canvas_buffers(text: &str) -> Vec<CanvasBuffer> {
    let mut out: Vec<CanvasBuffer> = Vec::new();
    for (kind, re) in [
        (BufferKind::Buffer, buffer_markers()),
        (BufferKind::Double, double_markers()),
    ] {
        for c in re.captures_iter(text) {
            let Some(n) = c.iter().skip(1).flatten().next() else {
                continue;
            };
            let Ok(number) = n.as_str().parse::<u32>() else {
                continue;
            };
            if out.iter().any(|b| b.kind == kind && b.number == number) {
                continue;
            }
            let line = text[..n.start()].matches('\n').count() + 1;
            out.push(CanvasBuffer { kind, number, line });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A buffer as the table writes it: kind, number, line.
    type Found = (BufferKind, u32, usize);

    fn found(text: &str) -> Vec<Found> {
        canvas_buffers(text)
            .into_iter()
            .map(|b| (b.kind, b.number, b.line))
            .collect()
    }

    #[test]
    fn markers_as_glslcanvas_and_glslviewer_read_them() {
        use BufferKind::{Buffer, Double};
        let table: &[(&str, Vec<Found>)] = &[
            ("void main() {}\n", vec![]),
            ("#ifdef BUFFER_0\n#else\n#endif\n", vec![(Buffer, 0, 1)]),
            // In the order they appear, each once; `#if defined` and `#elif defined` too.
            (
                "#if defined( BUFFER_1 )\n#elif defined(BUFFER_0)\n#endif\n#ifdef BUFFER_1\n",
                vec![(Buffer, 1, 1), (Buffer, 0, 2)],
            ),
            ("  #ifdef BUFFER_12\n", vec![(Buffer, 12, 1)]),
            // Near misses: not at a line's start, another name, `#ifndef`, no number.
            ("x; #ifdef BUFFER_0\n", vec![]),
            ("#ifdef BUFFERS\n#ifndef BUFFER_0\n#ifdef BUFFER_\n", vec![]),
            ("#if BUFFER_0\n", vec![]),
            // glslViewer's double buffers: the marker or the sampler's declaration.
            (
                "uniform sampler2D u_doubleBuffer0; // 512x512\n#ifdef BUFFER_0\n#elif defined(DOUBLE_BUFFER_0)\n",
                vec![(Buffer, 0, 2), (Double, 0, 1)],
            ),
            ("uniform highp sampler2D u_doubleBuffer3;\n", vec![(Double, 3, 1)]),
            ("uniform sampler2D u_doubleBuffer0x;\n", vec![]),
            ("#ifdef DOUBLE_BUFFER_0\n", vec![(Double, 0, 1)]),
        ];
        for (text, want) in table {
            assert_eq!(&found(text), want, "{text:?}");
        }
    }

    #[test]
    fn each_buffer_names_its_define_and_sampler() {
        let b = &canvas_buffers("#ifdef BUFFER_2\n#ifdef DOUBLE_BUFFER_1\n");
        assert_eq!(
            (b[0].define(), b[0].sampler()),
            ("BUFFER_2".into(), "u_buffer2".into())
        );
        assert_eq!(
            (b[1].define(), b[1].sampler()),
            ("DOUBLE_BUFFER_1".into(), "u_doubleBuffer1".into())
        );
    }

    #[test]
    fn a_number_too_long_is_no_buffer_not_a_panic() {
        assert!(canvas_buffers("#ifdef BUFFER_99999999999999999999\n").is_empty());
    }
}
