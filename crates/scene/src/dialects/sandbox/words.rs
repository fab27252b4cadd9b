//! What GLSL Sandbox declares, for the language server's hover.

/// (name, declaration, what it holds).
pub(super) const WORDS: &[(&str, &str, &str)] = &[
    (
        "time",
        "uniform float time;",
        "seconds since the start (the scene's time)",
    ),
    (
        "resolution",
        "uniform vec2 resolution;",
        "the image's size in pixels",
    ),
    (
        "mouse",
        "uniform vec2 mouse;",
        "the mouse, 0..1 from the bottom-left; 0.5, 0.5 until it moves",
    ),
    (
        "surfaceSize",
        "uniform vec2 surfaceSize;",
        "the surface: (aspect, 1)",
    ),
    (
        "surfacePosition",
        "varying vec2 surfacePosition;",
        "-aspect/2..aspect/2 by -1/2..1/2 across the image",
    ),
    (
        "backbuffer",
        "uniform sampler2D backbuffer;",
        "the last frame (8 bits, clamped, nearest)",
    ),
];
