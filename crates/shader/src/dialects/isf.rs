//! ISF (Interactive Shader Format, what VJ hosts read): the JSON header at the top of the
//! file, v1 files upgraded as the spec says, and the declarations ISF's reference renderer
//! puts before the code (GLSL ES 1.00: precision, `RENDERSIZE`, `TIME`, `TIMEDELTA`,
//! `FRAMEINDEX`, `DATE`, `PASSINDEX`, `isf_FragNormCoord`, a uniform per input). Each input
//! is declared with a marchlab annotation, so it becomes a control: a float a slider from
//! MIN to MAX, a bool a checkbox, an event a button (true for one frame), a long a slider over its VALUES, a color a colour
//! picker, a point2D two sliders. The file itself is compiled unchanged (its lines are its
//! own in every error). `PASSES` and `IMPORTED` are read in [`crate::dialects::isf_passes`]; each
//! target and imported image is a sampler too, and every sampler has its `_NAME_imgSize`.

use std::fmt::Write as _;

use serde_json::Value;

pub use crate::dialects::isf_passes::Pass;

/// The names ISF declares itself.
const BUILT_INS: [&str; 7] = [
    "PASSINDEX",
    "RENDERSIZE",
    "isf_FragNormCoord",
    "TIME",
    "TIMEDELTA",
    "FRAMEINDEX",
    "DATE",
];

/// What the header declares.
#[derive(Clone, Debug, PartialEq)]
pub struct Isf {
    /// The inputs, in order.
    pub inputs: Vec<Input>,
    /// 1 or 2 (a v1 file is read as the spec upgrades it).
    pub version: u8,
    /// The GLSL ES 1.00 put before the file (after `#version 100`).
    pub preamble: String,
    /// The header's first line.
    pub line: usize,
    /// `PASSES` in order (one into the output without it); the last draws the output.
    pub passes: Vec<Pass>,
    /// `IMPORTED`: name → path as written (beside the file).
    pub imported: Vec<(String, String)>,
}

/// One input and the control it becomes.
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    /// `NAME`.
    pub name: String,
    /// `TYPE` with what the control needs.
    pub kind: Kind,
}

/// An input's type.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// A slider (or a field without MIN/MAX).
    Float {
        /// `DEFAULT` (0 without one).
        default: f64,
        /// `MIN`, `MAX`.
        range: Option<(f64, f64)>,
    },
    /// A checkbox (`bool`).
    Bool {
        /// `DEFAULT`.
        default: bool,
    },
    /// A button (`event`): true for the one frame after a press.
    Event,
    /// An int from `VALUES` (or `MIN`..`MAX`).
    Long {
        /// `DEFAULT` (the first value without one).
        default: i64,
        /// The lowest and highest value.
        range: (i64, i64),
    },
    /// A colour picker (vec4).
    Color {
        /// `DEFAULT` (transparent black without one).
        default: [f64; 4],
    },
    /// A picture (`--image NAME=FILE`), read with `IMG_THIS_PIXEL`, `IMG_NORM_PIXEL`…
    Image,
    /// The sound in as an image one row high: the waveform (`audio`, 0.5 is silence) or the
    /// spectrum (`audioFFT`, 0 is silence), `width` columns (`MAX`, else 256).
    Audio {
        /// `audioFFT`.
        fft: bool,
        /// Samples or bins.
        width: usize,
    },
    /// Two sliders (vec2).
    Point2D {
        /// `DEFAULT`.
        default: [f64; 2],
        /// The lowest `MIN` and highest `MAX` component.
        range: Option<(f64, f64)>,
    },
}

impl Isf {
    /// The sound-in inputs: name, whether a spectrum, columns.
    pub fn audio_inputs(&self) -> Vec<(String, bool, usize)> {
        self.inputs
            .iter()
            .filter_map(|i| match i.kind {
                Kind::Audio { fft, width } => Some((i.name.clone(), fft, width)),
                _ => None,
            })
            .collect()
    }
}

/// Why a file's header cannot be run: its line (1-based) and what to do.
#[derive(Clone, Debug, PartialEq)]
pub struct IsfError {
    /// The line.
    pub line: usize,
    /// What is wrong and what to do.
    pub message: String,
}

/// The JSON of the header (`/*{ … }*/` at the top) and the line it starts on.
fn header(text: &str) -> Option<(&str, usize)> {
    let start = text.find("/*")?;
    if !text[..start].trim().is_empty() {
        return None;
    }
    let end = start + text[start..].find("*/")?;
    let line = text[..start].matches('\n').count() + 1;
    Some((&text[start + 2..end], line))
}

/// Whether a file's `.fs` or `.vs` text uses version 1's names (`vv_FragNormCoord`,
/// `vv_vertShaderInit`): either makes the file version 1, as the reference renderer infers it.
pub fn uses_v1_names(text: &str) -> bool {
    text.contains("vv_FragNormCoord") || text.contains("vv_vertShaderInit")
}

/// Read `text`'s header; the error names the header's line.
pub fn parse(text: &str) -> Result<Isf, IsfError> {
    let (json, line) = header(text).ok_or(IsfError {
        line: 1,
        message: "an ISF file opens with its JSON header, /*{ … }*/".into(),
    })?;
    let err = |message: String| IsfError { line, message };
    let meta: Value = serde_json::from_str(json).map_err(|e| {
        err(format!(
            "the ISF header is not JSON: {e} (line {} of the header)",
            e.line()
        ))
    })?;
    let version = if meta.get("PERSISTENT_BUFFERS").is_some() || uses_v1_names(text) {
        1
    } else {
        2
    };
    let inputs: Vec<Input> = match meta.get("INPUTS") {
        None => Vec::new(),
        Some(Value::Array(list)) => list
            .iter()
            .map(input)
            .collect::<Result<_, _>>()
            .map_err(err)?,
        Some(_) => return Err(err("INPUTS must be a list of inputs".into())),
    };
    for (k, i) in inputs.iter().enumerate() {
        if let Some(e) = crate::dialects::isf_passes::reserved(&i.name) {
            return Err(err(format!("input {e}")));
        }
        if BUILT_INS.contains(&i.name.as_str()) {
            return Err(err(format!(
                "input `{}` has the name of one of ISF's own uniforms ({}); rename it",
                i.name,
                BUILT_INS.join(", ")
            )));
        }
        if inputs[..k].iter().any(|o| o.name == i.name) {
            return Err(err(format!(
                "two inputs are named `{}`; rename one",
                i.name
            )));
        }
    }
    let mut passes = crate::dialects::isf_passes::passes(&meta).map_err(err)?;
    if version == 1 {
        crate::dialects::isf_passes::upgrade_v1_persistent(&meta, &mut passes);
    }
    let imported = crate::dialects::isf_passes::imported(&meta).map_err(err)?;
    let code = crate::strip_comments(text);
    let body = &code[code.find("*/").map_or(0, |e| e + 2)..];
    let targets: Vec<&str> = passes.iter().filter_map(|p| p.target.as_deref()).collect();
    let mut samplers: Vec<&str> = Vec::new();
    for name in targets
        .iter()
        .copied()
        .chain(imported.iter().map(|(n, _)| n.as_str()))
    {
        if let Some(e) = crate::dialects::isf_passes::reserved(name) {
            return Err(err(format!("TARGET or IMPORTED {e}")));
        }
        if BUILT_INS.contains(&name)
            || inputs.iter().any(|i| i.name == name)
            || samplers.contains(&name)
        {
            return Err(err(format!(
                "`{name}` names two things (an input, a TARGET, an IMPORTED image or one of ISF's own uniforms); rename one"
            )));
        }
        samplers.push(name);
    }
    let last = passes.len() - 1;
    for (i, p) in passes.iter().enumerate() {
        let Some(t) = &p.target else { continue };
        if i < last && !mentions(body, t) {
            return Err(err(format!(
                "pass {}: TARGET `{t}` is never read; read it in the code (IMG_THIS_PIXEL({t}), IMG_NORM_PIXEL({t}, …)) or take the pass out",
                i + 1
            )));
        }
    }
    // Each pass's size evaluates with the inputs' defaults (checked again every frame).
    let defaults = |n: &str| inputs.iter().find(|i| i.name == n).and_then(Input::number);
    for (i, p) in passes.iter().enumerate() {
        p.size([640, 360], &defaults)
            .map_err(|e| err(format!("pass {}: {e}", i + 1)))?;
    }
    let mut preamble = preamble(&inputs, version);
    for name in &samplers {
        let _ = writeln!(preamble, "uniform sampler2D {name};");
    }
    for name in inputs
        .iter()
        .filter(|i| matches!(i.kind, Kind::Image | Kind::Audio { .. }))
        .map(|i| i.name.as_str())
        .chain(samplers.iter().copied())
    {
        let _ = writeln!(preamble, "uniform vec2 _{name}_imgSize;");
    }
    Ok(Isf {
        inputs,
        version,
        preamble,
        line,
        passes,
        imported,
    })
}

/// `IMG_SIZE(NAME)` written as the uniform it reads, `_NAME_imgSize`, in place (the line
/// stays the line): the reference renderer expands it so, and GLSL ES has no `##` to let a
/// macro do it.
pub fn expand_img_size(code: &str) -> String {
    const KEY: &str = "IMG_SIZE";
    let mut out = String::with_capacity(code.len());
    let mut rest = code;
    while let Some(at) = rest.find(KEY) {
        let before_ok = !rest[..at]
            .chars()
            .next_back()
            .is_some_and(|c| c.is_ascii_alphanumeric() || c == '_');
        let after = &rest[at + KEY.len()..];
        let call = after.trim_start().strip_prefix('(').and_then(|a| {
            let close = a.find(')')?;
            let name = a[..close].trim();
            crate::dialects::isf_passes::is_name(name)
                .then(|| (name, after.len() - a.len() + close + 1))
        });
        match call {
            Some((name, len)) if before_ok => {
                out.push_str(&rest[..at]);
                out.push_str(&format!("_{name}_imgSize"));
                rest = &after[len..];
            }
            _ => {
                out.push_str(&rest[..at + KEY.len()]);
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// Whether `code` uses `name` as a word.
fn mentions(code: &str, name: &str) -> bool {
    code.split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
        .any(|w| w == name)
}

impl Input {
    /// Its value as a number for a size expression (its default).
    pub fn number(&self) -> Option<f64> {
        match self.kind {
            Kind::Float { default, .. } => Some(default),
            Kind::Long { default, .. } => Some(default as f64),
            Kind::Bool { default } => Some(f64::from(u8::from(default))),
            _ => None,
        }
    }
}

/// A number of the header as GLSL can hold it: past a `float`'s range, its largest.
fn num(v: Option<&Value>) -> Option<f64> {
    let big = f64::from(f32::MAX);
    v.and_then(Value::as_f64)
        .filter(|x| x.is_finite())
        .map(|x| x.clamp(-big, big))
}

fn nums<const N: usize>(v: Option<&Value>) -> Option<[f64; N]> {
    let list = v?.as_array()?;
    let mut out = [0.0; N];
    for (o, x) in out.iter_mut().zip(list) {
        *o = num(Some(x))?;
    }
    (list.len() >= N).then_some(out)
}

fn input(v: &Value) -> Result<Input, String> {
    let name = v
        .get("NAME")
        .and_then(Value::as_str)
        .filter(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'))
        .ok_or("every input needs a NAME that is a GLSL name")?
        .to_string();
    let ty = v.get("TYPE").and_then(Value::as_str).unwrap_or("");
    let range = match (num(v.get("MIN")), num(v.get("MAX"))) {
        (Some(a), Some(b)) if a < b => Some((a, b)),
        _ => None,
    };
    // A DEFAULT outside MIN..MAX is used as given, as the reference renderer does (VIDVOX's
    // Twirl: 5 in 0..1); the control's range widens to reach it.
    let widen = |range: Option<(f64, f64)>, at: &[f64]| {
        range.map(|(lo, hi)| {
            at.iter()
                .fold((lo, hi), |(lo, hi), x| (lo.min(*x), hi.max(*x)))
        })
    };
    let kind = match ty {
        "float" => {
            let default = num(v.get("DEFAULT")).unwrap_or(0.0);
            Kind::Float {
                default,
                range: widen(range, &[default]),
            }
        }
        "event" => Kind::Event,
        "bool" => Kind::Bool {
            default: v.get("DEFAULT").is_some_and(|d| d.as_bool().unwrap_or(d.as_f64().unwrap_or(0.0) != 0.0)),
        },
        "long" => long(v, range).ok_or_else(|| format!("input `{name}`: a long needs VALUES (or MIN and MAX)"))?,
        "color" => Kind::Color {
            default: nums::<4>(v.get("DEFAULT")).unwrap_or([0.0; 4]),
        },
        "point2D" => {
            let (lo, hi) = (nums::<2>(v.get("MIN")), nums::<2>(v.get("MAX")));
            let default = nums::<2>(v.get("DEFAULT")).unwrap_or([0.0; 2]);
            let range = lo.zip(hi).map(|(lo, hi)| (lo[0].min(lo[1]), hi[0].max(hi[1]))).filter(|(a, b)| a < b);
            Kind::Point2D {
                default,
                range: widen(range, &default),
            }
        }
        "image" => Kind::Image,
        "audio" | "audioFFT" => Kind::Audio {
            fft: ty == "audioFFT",
            width: num(v.get("MAX"))
                .map_or(256, |m| m as usize)
                .clamp(1, 512),
        },
        other => return Err(format!("input `{name}`: unknown TYPE `{other}`; ISF's are float, bool, event, long, color, point2D, image, audio, audioFFT")),
    };
    Ok(Input { name, kind })
}

fn long(v: &Value, range: Option<(f64, f64)>) -> Option<Kind> {
    let values: Vec<i64> = v
        .get("VALUES")
        .and_then(Value::as_array)
        .map(|l| l.iter().filter_map(|x| num(Some(x))).map(int).collect())
        .unwrap_or_default();
    let (lo, hi) = match (values.iter().min(), values.iter().max()) {
        (Some(lo), Some(hi)) => (*lo, *hi),
        _ => range.map(|(a, b)| (int(a), int(b)))?,
    };
    let default = num(v.get("DEFAULT")).map_or(values.first().copied().unwrap_or(lo), int);
    let (lo, hi) = (lo.min(default), hi.max(default));
    Some(Kind::Long {
        default,
        range: (lo, hi.max(lo.saturating_add(1))),
    })
}

/// A `long`'s number as GLSL's `int` holds it (past its range, its largest).
fn int(x: f64) -> i64 {
    x.clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i64
}

/// A float as GLSL writes it (always with a point).
fn f(x: f64) -> String {
    let s = format!("{x}");
    if s.contains(['.', 'e', 'E', 'n', 'i']) {
        s
    } else {
        format!("{s}.0")
    }
}

/// The declarations before the file, as the reference renderer writes them, each input
/// with its marchlab annotation (its initializer is the control's default; GLSL ES 1.00
/// has none, so marchlab takes it out and sets the value).
fn preamble(inputs: &[Input], version: u8) -> String {
    let mut p = String::from(
        "precision highp float;\nprecision highp int;\nuniform int PASSINDEX;\nuniform vec2 RENDERSIZE;\nvarying vec2 isf_FragNormCoord;\nuniform float TIME;\nuniform float TIMEDELTA;\nuniform int FRAMEINDEX;\nuniform vec4 DATE;\n",
    );
    for i in inputs {
        let n = &i.name;
        let _ = match &i.kind {
            Kind::Float { default, range } => match range {
                Some((lo, hi)) => writeln!(
                    p,
                    "uniform float {n} = {}; // @slider({}, {})",
                    f(*default),
                    f(*lo),
                    f(*hi)
                ),
                None => writeln!(p, "uniform float {n} = {};", f(*default)),
            },
            Kind::Bool { default } => writeln!(p, "uniform bool {n} = {default};"),
            Kind::Event => writeln!(p, "uniform bool {n} = false; // @event"),
            Kind::Image | Kind::Audio { .. } => writeln!(p, "uniform sampler2D {n};"),
            Kind::Long { default, range } => {
                writeln!(
                    p,
                    "uniform int {n} = {default}; // @slider({}, {})",
                    range.0, range.1
                )
            }
            Kind::Color {
                default: [r, g, b, a],
            } => writeln!(
                p,
                "uniform vec4 {n} = vec4({}, {}, {}, {}); // @color",
                f(*r),
                f(*g),
                f(*b),
                f(*a)
            ),
            Kind::Point2D {
                default: [x, y],
                range,
            } => match range {
                Some((lo, hi)) => writeln!(
                    p,
                    "uniform vec2 {n} = vec2({}, {}); // @slider({}, {})",
                    f(*x),
                    f(*y),
                    f(*lo),
                    f(*hi)
                ),
                None => writeln!(p, "uniform vec2 {n} = vec2({}, {});", f(*x), f(*y)),
            },
        };
    }
    if version == 1 {
        p.push_str("#define vv_FragNormCoord isf_FragNormCoord\n");
    }
    // The image functions as the reference renderer expands them, for images uploaded whole
    // (their rect 0,0,1,1, not flipped): IMG_PIXEL divides by RENDERSIZE, as it does.
    p.push_str("#define IMG_THIS_PIXEL(s) texture2D(s, isf_FragNormCoord)\n#define IMG_THIS_NORM_PIXEL(s) texture2D(s, isf_FragNormCoord)\n#define IMG_NORM_PIXEL(s, c) texture2D(s, c)\n#define IMG_PIXEL(s, c) texture2D(s, (c) / RENDERSIZE)\n");
    p
}

#[cfg(test)]
#[path = "isf_tests.rs"]
mod tests;
