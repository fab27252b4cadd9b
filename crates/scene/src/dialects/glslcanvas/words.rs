//! What glslCanvas declares and the buffers a file draws, for the language server's hover.

/// (name, declaration, what it holds).
pub(super) const WORDS: &[(&str, &str, &str)] = &[
    (
        "u_resolution",
        "uniform vec2 u_resolution;",
        "the image's size in pixels",
    ),
    (
        "u_time",
        "uniform float u_time;",
        "seconds since the start (the scene's time)",
    ),
    (
        "u_delta",
        "uniform float u_delta;",
        "seconds since the last frame",
    ),
    (
        "u_mouse",
        "uniform vec2 u_mouse;",
        "the mouse in pixels from the bottom-left; 0, 0 until it moves",
    ),
    (
        "u_date",
        "uniform vec4 u_date;",
        "year, month (from 0), day, seconds into the day",
    ),
    (
        "v_texcoord",
        "varying vec2 v_texcoord;",
        "0..1 across the image",
    ),
];

/// A glslCanvas / glslViewer buffer the file draws (`u_buffer0`, `u_doubleBuffer0`).
pub(super) fn canvas_buffer(text: &str, word: &str) -> Option<String> {
    use marchlab_shader::dialects::canvas_buffers::{canvas_buffers, BufferKind};
    let b = canvas_buffers(text)
        .into_iter()
        .find(|b| b.sampler() == word)?;
    let what = match b.kind {
        BufferKind::Buffer => format!("the file drawn with `#define {}` (line {}), as the last frame left it (glslCanvas's timing: every program reads it a frame late)", b.define(), b.line),
        BufferKind::Double => format!("the file drawn with `#define {}` (line {}) into a ping-pong pair: its own pass reads its last frame, the main program this frame's (glslViewer)", b.define(), b.line),
    };
    Some(format!(
        "```glsl\nuniform sampler2D {word};\n```\n{}: {what}",
        marchlab_shader::dialects::Dialect::GlslCanvas.title()
    ))
}
