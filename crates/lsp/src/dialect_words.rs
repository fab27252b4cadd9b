//! Hover text for what a dialect's home declares (glslCanvas's `u_time`, GLSL Sandbox's
//! `surfacePosition`, ISF's `RENDERSIZE` and a file's own inputs, the VS Code Shader Toy
//! extension's key functions): the declaration and what marchlab sets it to, as the home does.

use marchlab_shader::dialect::Dialect;

/// (name, declaration, what it holds) per dialect.
const GLSLCANVAS: &[(&str, &str, &str)] = &[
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

const GLSL_SANDBOX: &[(&str, &str, &str)] = &[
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

const ISF: &[(&str, &str, &str)] = &[
    (
        "RENDERSIZE",
        "uniform vec2 RENDERSIZE;",
        "the pass's size in pixels (the output's in the last pass)",
    ),
    (
        "TIME",
        "uniform float TIME;",
        "seconds since the start (the scene's time)",
    ),
    (
        "TIMEDELTA",
        "uniform float TIMEDELTA;",
        "seconds since the last frame",
    ),
    (
        "FRAMEINDEX",
        "uniform int FRAMEINDEX;",
        "frames drawn since the start",
    ),
    (
        "DATE",
        "uniform vec4 DATE;",
        "year, month, day, seconds into the day",
    ),
    (
        "PASSINDEX",
        "uniform int PASSINDEX;",
        "the pass being drawn, from 0",
    ),
    (
        "isf_FragNormCoord",
        "varying vec2 isf_FragNormCoord;",
        "0..1 across the pass",
    ),
    (
        "IMG_THIS_PIXEL",
        "vec4 IMG_THIS_PIXEL(sampler2D image)",
        "the image at this pixel's place",
    ),
    (
        "IMG_THIS_NORM_PIXEL",
        "vec4 IMG_THIS_NORM_PIXEL(sampler2D image)",
        "the image at this pixel's place",
    ),
    (
        "IMG_NORM_PIXEL",
        "vec4 IMG_NORM_PIXEL(sampler2D image, vec2 uv)",
        "the image at uv (0..1)",
    ),
    (
        "IMG_PIXEL",
        "vec4 IMG_PIXEL(sampler2D image, vec2 pixel)",
        "the image at a pixel (divided by RENDERSIZE, as the reference renderer does)",
    ),
    (
        "IMG_SIZE",
        "vec2 IMG_SIZE(sampler2D image)",
        "the image's size in pixels",
    ),
];

const VSCODE: &[(&str, &str, &str)] = &[
    (
        "isKeyDown",
        "bool isKeyDown(int key)",
        "the key is held (#iKeyboard)",
    ),
    (
        "isKeyPressed",
        "bool isKeyPressed(int key)",
        "the key went down this frame (#iKeyboard)",
    ),
    (
        "isKeyToggled",
        "bool isKeyToggled(int key)",
        "an odd number of presses so far (#iKeyboard)",
    ),
    (
        "isKeyReleased",
        "bool isKeyReleased(int key)",
        "the key went up this frame (#iKeyboard)",
    ),
];

/// What `word` is in a file of `dialect` whose text is `text`, for a hover.
pub fn hover(dialect: Dialect, text: &str, word: &str) -> Option<String> {
    let table = match dialect {
        Dialect::GlslCanvas => GLSLCANVAS,
        Dialect::GlslSandbox => GLSL_SANDBOX,
        Dialect::Isf => ISF,
        Dialect::VsCodeShaderToy => VSCODE,
        _ => &[],
    };
    if let Some((_, decl, what)) = table.iter().find(|(n, _, _)| *n == word) {
        return Some(format!("```glsl\n{decl}\n```\n{}: {what}", dialect.title()));
    }
    if dialect == Dialect::VsCodeShaderToy && word.starts_with("Key_") {
        return Some(format!("```glsl\nconst int {word};\n```\nVS Code Shader Toy: a key code for the #iKeyboard functions"));
    }
    if dialect == Dialect::Isf {
        return isf_input(text, word);
    }
    if dialect == Dialect::GlslCanvas {
        return canvas_buffer(text, word);
    }
    None
}

/// A glslCanvas / glslViewer buffer the file draws (`u_buffer0`, `u_doubleBuffer0`).
fn canvas_buffer(text: &str, word: &str) -> Option<String> {
    use marchlab_shader::canvas_buffers::{canvas_buffers, BufferKind};
    let b = canvas_buffers(text)
        .into_iter()
        .find(|b| b.sampler() == word)?;
    let what = match b.kind {
        BufferKind::Buffer => format!("the file drawn with `#define {}` (line {}), as the last frame left it (glslCanvas's timing: every program reads it a frame late)", b.define(), b.line),
        BufferKind::Double => format!("the file drawn with `#define {}` (line {}) into a ping-pong pair: its own pass reads its last frame, the main program this frame's (glslViewer)", b.define(), b.line),
    };
    Some(format!(
        "```glsl\nuniform sampler2D {word};\n```\n{}: {what}",
        Dialect::GlslCanvas.title()
    ))
}

/// An ISF file's own input, target or imported image named `word`.
fn isf_input(text: &str, word: &str) -> Option<String> {
    use marchlab_shader::isf::Kind;
    let isf = marchlab_shader::isf::parse(text).ok()?;
    if let Some(i) = isf.inputs.iter().find(|i| i.name == word) {
        let what = match &i.kind {
            Kind::Float {
                default,
                range: Some((lo, hi)),
            } => format!("float, a slider {lo}..{hi}, default {default}"),
            Kind::Float {
                default,
                range: None,
            } => format!("float, a number field, default {default}"),
            Kind::Bool { default } => format!("bool, a checkbox, default {default}"),
            Kind::Event => "bool, a button: true for the one frame after a press".into(),
            Kind::Long { default, range } => {
                format!("int, {}..{}, default {default}", range.0, range.1)
            }
            Kind::Color { default } => format!("vec4, a colour picker, default {default:?}"),
            Kind::Point2D { default, .. } => format!("vec2, two sliders, default {default:?}"),
            Kind::Image => "sampler2D, a picture given with --image".into(),
            Kind::Audio { fft, width } => format!(
                "sampler2D, the sound in as {} over {width} columns",
                if *fft { "its spectrum" } else { "its waveform" }
            ),
        };
        return Some(format!("ISF input `{word}`: {what}"));
    }
    if let Some((k, p)) = isf
        .passes
        .iter()
        .enumerate()
        .find(|(_, p)| p.target.as_deref() == Some(word))
    {
        return Some(format!(
            "```glsl\nuniform sampler2D {word};\n```\nISF: pass {}'s target ({} x {}{}{})",
            k + 1,
            p.width,
            p.height,
            if p.persistent { ", persistent" } else { "" },
            if p.float { ", float" } else { "" }
        ));
    }
    let (_, path) = isf.imported.iter().find(|(n, _)| n == word)?;
    Some(format!(
        "```glsl\nuniform sampler2D {word};\n```\nISF: the imported picture {path}"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_homes_words_and_an_isf_files_own() {
        let isf = "/*{ \"INPUTS\": [ { \"NAME\": \"level\", \"TYPE\": \"float\", \"DEFAULT\": 0.5, \"MIN\": 0, \"MAX\": 1 } ], \"PASSES\": [ { \"TARGET\": \"trail\", \"PERSISTENT\": true }, {} ] }*/\nvoid main() { gl_FragColor = IMG_THIS_PIXEL(trail) * level; }";
        for (dialect, text, word, says) in [
            (
                Dialect::GlslCanvas,
                "",
                "u_mouse",
                "pixels from the bottom-left",
            ),
            (
                Dialect::GlslSandbox,
                "",
                "mouse",
                "0..1 from the bottom-left",
            ),
            (Dialect::Isf, isf, "RENDERSIZE", "the pass's size"),
            (
                Dialect::GlslCanvas,
                "uniform sampler2D u_buffer0;\n#ifdef BUFFER_0\n#endif\n",
                "u_buffer0",
                "`#define BUFFER_0` (line 2), as the last frame left it",
            ),
            (
                Dialect::GlslCanvas,
                "uniform sampler2D u_doubleBuffer1;\n",
                "u_doubleBuffer1",
                "its own pass reads its last frame, the main program this frame's",
            ),
            (Dialect::Isf, isf, "level", "a slider 0..1, default 0.5"),
            (
                Dialect::Isf,
                isf,
                "trail",
                "pass 1's target ($WIDTH x $HEIGHT, persistent)",
            ),
            (
                Dialect::VsCodeShaderToy,
                "",
                "isKeyReleased",
                "went up this frame",
            ),
            (Dialect::VsCodeShaderToy, "", "Key_A", "a key code"),
        ] {
            let h = hover(dialect, text, word).unwrap_or_default();
            assert!(h.contains(says), "{word}: {h}");
        }
        assert_eq!(hover(Dialect::Marchlab, "", "u_time"), None);
        assert_eq!(hover(Dialect::GlslCanvas, "", "time"), None);
    }
}
