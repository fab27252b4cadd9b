//! A marchlab program's lines made a Shadertoy pass's: marchlab's host uniforms become
//! Shadertoy's or constants, annotated uniforms are baked (or kept as `#define`s), texture
//! samplers become channels, outputs become globals and `main` a function `mainImage` calls.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::sync::OnceLock;

use regex::Regex;

use marchlab_shader::{UniformSpec, UniformType, UniformValue, Widget};

use super::ExportError;

/// One line of the program and where it came from (`None`: marchlab generated it).
#[derive(Clone, Debug)]
pub struct Line {
    /// Its text.
    pub text: String,
    /// The original file and 1-based line.
    pub at: Option<(PathBuf, u32)>,
}

/// Uniforms Shadertoy itself provides: their declarations go (its wrapper declares them).
const SHADERTOY_OWN: &[&str] = &[
    "iResolution",
    "iTime",
    "iTimeDelta",
    "iFrame",
    "iMouse",
    "iDate",
    "iSampleRate",
    "iFrameRate",
    "iChannel0",
    "iChannel1",
    "iChannel2",
    "iChannel3",
    "iChannelResolution",
    "iChannelTime",
];

/// marchlab host uniforms and what a Shadertoy pass has in their place.
const HOST: &[(&str, &str)] = &[
    // A tile's offset and a sample's jitter: Shadertoy draws one sample at pixel centres.
    ("uTileOffset", "vec2(0.0)"),
    ("uJitter", "vec2(0.0)"),
    // Shadertoy's own idiom for a loop start the compiler cannot unroll.
    ("uZero", "min(iFrame, 0)"),
    ("gl_FragCoord", "mlFragCoord"),
    ("fragColor", "mlFragColor"),
    ("fragStats", "mlFragStats"),
];

/// What the rewrite needs to know.
pub struct Bake<'a> {
    /// Annotated uniforms and the values to bake.
    pub specs: &'a [UniformSpec],
    /// Values in force (the preset's, then the user's).
    pub values: &'a BTreeMap<String, UniformValue>,
    /// Sampler name → channel.
    pub channels: &'a BTreeMap<String, usize>,
    /// `#define`s instead of constants.
    pub keep_uniforms: bool,
    /// Camera declarations that replace `uCamPos`, `uCamRot`, `uCamTanHalfFov`.
    pub camera: &'a str,
    /// Uniforms the host declares itself (an ISF header's inputs): their declarations go.
    pub declared: &'a BTreeSet<String>,
}

fn patterns() -> &'static (Regex, Regex, Regex) {
    static P: OnceLock<(Regex, Regex, Regex)> = OnceLock::new();
    P.get_or_init(|| {
        let re = |s: &str| Regex::new(s).expect("pattern");
        (
            re(r"^\s*uniform\s+(?:(?:highp|mediump|lowp)\s+)?(?P<ty>\w+)\s+(?P<name>\w+)\s*(?P<rest>[^;]*);"),
            re(r"^\s*(?:layout\s*\(\s*location\s*=\s*(?P<loc>\d+)\s*\)\s*)?out\s+(?:(?:highp|mediump|lowp)\s+)?(?P<ty>\w+)\s+(?P<name>\w+)\s*;"),
            re(r"\bvoid\s+main\s*\(\s*\)"),
        )
    })
}

/// Names the export writes itself: a user's identifier of the same name would clash.
const EXPORT_OWN: &[&str] = &[
    "marchlabMain",
    "mainImage",
    "mlFragCoord",
    "mlFragColor",
    "mlFragStats",
    "mlOrbit",
];

/// Rewrite `lines` in place; the name of the colour output (location 0, or the one output
/// without a location), which `mainImage` hands to Shadertoy. An error names the line
/// that cannot be carried over.
pub fn rewrite(lines: &mut [Line], bake: &Bake) -> Result<String, ExportError> {
    let (uniform, output, main) = patterns();
    if let Some((l, name)) = lines.iter().find_map(|l| {
        let code = l.text.split("//").next().unwrap_or("");
        EXPORT_OWN
            .iter()
            .find(|n| replace_word(code, n, "") != code)
            .map(|n| (l, n))
    }) {
        return Err(refusal(
            l,
            &format!("`{name}` is a name the Shadertoy export writes itself; rename yours"),
        ));
    }
    let mut colour: Option<String> = None;
    let mut camera_done = false;
    let mut dropped = false;
    for line in lines.iter_mut() {
        // A comment continued below a dropped declaration goes with it.
        let continued =
            line.text.starts_with("        ") && line.text.trim_start().starts_with("//");
        if dropped && continued {
            line.text.clear();
            continue;
        }
        dropped = false;
        if let Some(c) = uniform.captures(&line.text) {
            let (ty, name, rest) = (
                c["ty"].to_string(),
                c["name"].to_string(),
                c["rest"].to_string(),
            );
            line.text = if SHADERTOY_OWN.contains(&name.as_str())
                || HOST.iter().any(|(h, _)| *h == name)
                || bake.declared.contains(&name)
            {
                dropped = true;
                String::new()
            } else if ["uCamPos", "uCamRot", "uCamTanHalfFov"].contains(&name.as_str()) {
                if camera_done {
                    String::new()
                } else {
                    camera_done = true;
                    bake.camera.to_string()
                }
            } else if let Some(ch) = bake.channels.get(&name) {
                format!("#define {name} iChannel{ch}")
            } else if let Some(spec) = bake.specs.iter().find(|s| s.name == name) {
                baked(spec, bake)
            } else {
                let _ = (ty, rest);
                return Err(refusal(line, &format!("uniform `{name}` has no value to carry to Shadertoy; give it an initializer (it is baked as a constant) or bind it as a texture in the preset")));
            };
            continue;
        }
        if let Some(c) = output.captures(&line.text) {
            // Shadertoy owns the pass's one output: marchlab's outputs become globals.
            let first = c.name("loc").is_none_or(|l| l.as_str().parse() == Ok(0));
            let name = replace_words(&c["name"]);
            if first && colour.is_none() && c["ty"] == *"vec4" {
                colour = Some(name.clone());
            }
            line.text = format!("{} {name};", &c["ty"]);
            continue;
        }
        line.text = main.replace(&line.text, "void marchlabMain()").into_owned();
        line.text = replace_words(&line.text);
    }
    colour.ok_or_else(|| ExportError::Construct {
        file: lines
            .iter()
            .find_map(|l| l.at.as_ref().map(|(f, _)| f.clone()))
            .unwrap_or_else(|| PathBuf::from("<marchlab generated>")),
        line: 0,
        what: "declares no `out vec4` colour for `main` to write; add `out vec4 fragColor;` and write the pixel's colour to it".into(),
    })
}

fn refusal(line: &Line, what: &str) -> ExportError {
    let (file, line) = line
        .at
        .clone()
        .unwrap_or_else(|| (PathBuf::from("<marchlab generated>"), 0));
    ExportError::Construct {
        file,
        line,
        what: what.to_string(),
    }
}

/// An annotated uniform as a constant at its value, or a `#define` with its range.
fn baked(spec: &UniformSpec, bake: &Bake) -> String {
    let value = bake
        .values
        .get(&spec.name)
        .filter(|v| v.fits(spec.ty))
        .unwrap_or(&spec.default);
    let text = literal(spec.ty, value);
    let name = &spec.name;
    if bake.keep_uniforms {
        let range = match &spec.widget {
            Widget::Slider { min, max, log } => {
                format!("slider {min} .. {max}{}", if *log { " (log)" } else { "" })
            }
            Widget::Color => "colour".into(),
            Widget::Checkbox => "checkbox".into(),
            Widget::Event => "event (false on Shadertoy: it has no button)".into(),
            Widget::Field => "number".into(),
            Widget::Audio(_) => "sound in (marchlab only; Shadertoy has none)".into(),
        };
        format!(
            "#define {name} {text} // {} {range}, marchlab default {}",
            spec.ty.glsl(),
            literal(spec.ty, &spec.default)
        )
    } else {
        format!("const {} {name} = {text};", spec.ty.glsl())
    }
}

/// `value` as a GLSL literal of `ty`, each float as the f32 the GPU would get.
pub fn literal(ty: UniformType, value: &UniformValue) -> String {
    match (ty, value) {
        (UniformType::Bool, UniformValue::Bool(b)) => b.to_string(),
        (UniformType::Int, UniformValue::Int(i)) => i.to_string(),
        (UniformType::Int, UniformValue::Float(x)) => (*x as i64).to_string(),
        (_, UniformValue::Float(x)) => float(*x as f32),
        (_, UniformValue::Vec(v)) => {
            let parts: Vec<String> = v.iter().map(|x| float(*x as f32)).collect();
            format!("{}({})", ty.glsl(), parts.join(", "))
        }
        (_, UniformValue::Int(i)) => float(*i as f32),
        (_, UniformValue::Bool(b)) => b.to_string(),
    }
}

/// The shortest decimal that reads back as exactly `x`, always with a point or exponent.
pub fn float(x: f32) -> String {
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'E']) {
        s
    } else {
        format!("{s}.0")
    }
}

/// Host identifiers replaced as whole words (comments too: harmless).
fn replace_words(text: &str) -> String {
    let mut out = text.to_string();
    for (from, to) in HOST {
        if out.contains(from) {
            out = replace_word(&out, from, to);
        }
    }
    out
}

fn replace_word(text: &str, from: &str, to: &str) -> String {
    marchlab_shader::glsl_scan::replace_ident(text, from, to)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_read_back_exactly_and_words_are_replaced_whole() {
        assert_eq!(float(0.35), "0.35");
        assert_eq!(float(3.0), "3.0");
        assert_eq!(float(1e-6), "1e-6");
        for x in [0.1f32, 1.0 / 3.0, 123456.79, -2.5e-12] {
            assert_eq!(float(x).parse::<f32>().expect("parses"), x);
        }
        assert_eq!(
            replace_words("vec4 fragColor; fragColorX = gl_FragCoord.xy + uJitter;"),
            "vec4 mlFragColor; fragColorX = mlFragCoord.xy + vec2(0.0);"
        );
    }
}
