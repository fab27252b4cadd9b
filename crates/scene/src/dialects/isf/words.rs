//! What ISF declares and a file's own inputs, targets and imported pictures, for the
//! language server's hover.

/// (name, declaration, what it holds).
pub(super) const WORDS: &[(&str, &str, &str)] = &[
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

/// An ISF file's own input, target or imported image named `word`.
pub(super) fn isf_input(text: &str, word: &str) -> Option<String> {
    use marchlab_shader::dialects::isf::Kind;
    let isf = marchlab_shader::dialects::isf::parse(text).ok()?;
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
