//! Slider annotations on uniforms, kept valid GLSL:
//! `uniform float uHitEps = 0.001; // @slider(1e-6, 1e-1, log)`,
//! `uniform vec3 uSky = vec3(0.5, 0.7, 1.0); // @color`, `uniform bool uFog = true;`,
//! `uniform bool uFlash = false; // @event` (a button: true for one frame).
//!
//! The initializer is the default. A malformed annotation is a [`Diagnostic`] at its
//! file:line, never ignored.

use super::diagnostics::{Diagnostic, Severity};
use super::source_map::SourceMap;

/// GLSL types a slider can drive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum UniformType {
    /// `float`
    Float,
    /// `int`
    Int,
    /// `bool`
    Bool,
    /// `vec2`
    Vec2,
    /// `vec3`
    Vec3,
    /// `vec4`
    Vec4,
}

impl UniformType {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "float" => Self::Float,
            "int" => Self::Int,
            "bool" => Self::Bool,
            "vec2" => Self::Vec2,
            "vec3" => Self::Vec3,
            "vec4" => Self::Vec4,
            _ => return None,
        })
    }

    /// Number of float components.
    pub fn components(self) -> usize {
        match self {
            Self::Float | Self::Int | Self::Bool => 1,
            Self::Vec2 => 2,
            Self::Vec3 => 3,
            Self::Vec4 => 4,
        }
    }

    /// GLSL spelling.
    pub fn glsl(self) -> &'static str {
        match self {
            Self::Float => "float",
            Self::Int => "int",
            Self::Bool => "bool",
            Self::Vec2 => "vec2",
            Self::Vec3 => "vec3",
            Self::Vec4 => "vec4",
        }
    }
}

/// A uniform value; ints and bools are stored exactly, vectors as f32 components.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(untagged)]
pub enum UniformValue {
    /// `bool`
    Bool(bool),
    /// `int`
    Int(i64),
    /// `float`
    Float(f64),
    /// `vec2..4`
    Vec(Vec<f64>),
}

/// Why a text is not a value of a uniform's type (says what to write instead).
#[derive(Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ValueError(String);

impl From<String> for ValueError {
    fn from(s: String) -> Self {
        Self(s)
    }
}

impl From<&str> for ValueError {
    fn from(s: &str) -> Self {
        Self(s.to_string())
    }
}

/// Why a `uniform` line's declaration or annotation is malformed (a diagnostic's message).
#[derive(Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct AnnotationError(String);

impl From<String> for AnnotationError {
    fn from(s: String) -> Self {
        Self(s)
    }
}

impl From<&str> for AnnotationError {
    fn from(s: &str) -> Self {
        Self(s.to_string())
    }
}

impl UniformValue {
    /// Parse `text` (from a console or `--set`) as a value of type `ty`.
    pub fn parse_as(ty: UniformType, text: &str) -> Result<Self, ValueError> {
        Self::parse_text(ty, text)
    }

    fn parse_text(ty: UniformType, text: &str) -> Result<Self, ValueError> {
        let text = text.trim();
        match ty {
            UniformType::Bool => match text {
                "true" | "1" | "on" => Ok(Self::Bool(true)),
                "false" | "0" | "off" => Ok(Self::Bool(false)),
                _ => Err(format!("`{text}` is not a bool; use true or false").into()),
            },
            UniformType::Int => parse_num(text)
                .filter(|v| v.fract() == 0.0 && v.abs() <= f64::from(i32::MAX))
                .map(|v| Self::Int(v as i64))
                .ok_or_else(|| format!("`{text}` is not an int").into()),
            UniformType::Float => parse_num(text)
                .filter(|v| v.abs() <= f64::from(f32::MAX))
                .map(Self::Float)
                .ok_or_else(|| format!("`{text}` is not a finite float (within ±3.4e38)").into()),
            _ => {
                let inner = text
                    .strip_prefix(ty.glsl())
                    .map(|t| t.trim().trim_start_matches('(').trim_end_matches(')'))
                    .unwrap_or(text);
                let parts: Option<Vec<f64>> = inner
                    .split([',', ' '])
                    .filter(|s| !s.is_empty())
                    .map(|t| parse_num(t).filter(|v| v.abs() <= f64::from(f32::MAX)))
                    .collect();
                let n = ty.components();
                match parts {
                    Some(v) if v.len() == n => Ok(Self::Vec(v)),
                    Some(v) if v.len() == 1 => Ok(Self::Vec(vec![v[0]; n])),
                    _ => Err(format!("`{text}` is not a {}; write {n} numbers", ty.glsl()).into()),
                }
            }
        }
    }

    /// Whether this value can be assigned to a uniform of type `ty`.
    pub fn fits(&self, ty: UniformType) -> bool {
        match (self, ty) {
            (Self::Bool(_), UniformType::Bool) => true,
            (Self::Int(_), UniformType::Int | UniformType::Float) => true,
            (Self::Float(_), UniformType::Float) => true,
            (Self::Vec(v), t) => v.len() == t.components() && t.components() > 1,
            _ => false,
        }
    }

    /// The components as f32 (bool → 0/1).
    pub fn as_f32s(&self) -> Vec<f32> {
        match self {
            Self::Bool(b) => vec![f32::from(u8::from(*b))],
            Self::Int(i) => vec![*i as f32],
            Self::Float(f) => vec![*f as f32],
            Self::Vec(v) => v.iter().map(|x| *x as f32).collect(),
        }
    }
}

impl std::fmt::Display for UniformValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Bool(b) => write!(f, "{b}"),
            Self::Int(i) => write!(f, "{i}"),
            Self::Float(x) => write!(f, "{x}"),
            Self::Vec(v) => {
                let parts: Vec<String> = v.iter().map(|x| x.to_string()).collect();
                write!(f, "{}", parts.join(","))
            }
        }
    }
}

/// How the UI shows a uniform.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Widget {
    /// A slider (per component for vectors).
    Slider {
        /// Lower end.
        min: f64,
        /// Upper end.
        max: f64,
        /// Logarithmic scale.
        log: bool,
    },
    /// A colour picker (vec3/vec4).
    Color,
    /// A checkbox (bool).
    Checkbox,
    /// A plain number field (initializer, no annotation).
    Field,
    /// A button (`@event` on a bool, ISF's `event`): true for the one frame after a press.
    Event,
    /// Follows the sound in (`@audio(level)`, `@audio(band, 40, 120)`, `@audio(beat)`).
    Audio(AudioBinding),
}

/// What an `@audio(…)` uniform follows, and how fast it rises and falls.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct AudioBinding {
    /// The feature.
    pub feature: AudioFeature,
    /// Seconds to rise most of the way to a louder value (`attack=`).
    pub attack_s: f64,
    /// Seconds to fall most of the way to a quieter value (`release=`).
    pub release_s: f64,
    /// `integrate`: the running sum of the smoothed value over seconds (Bonzomatic's
    /// integrated spectrum, for a band): grows with loudness, never falls back.
    pub integrate: bool,
}

/// A feature of the sound in.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum AudioFeature {
    /// The RMS of the whole signal (0..1 for full scale).
    Level,
    /// The RMS of the part of the signal between two frequencies (Hz).
    Band {
        /// Lower edge, Hz.
        low_hz: f64,
        /// Upper edge, Hz.
        high_hz: f64,
    },
    /// 1 at an onset of the low end (a kick), falling back to 0 with the release.
    Beat,
}

/// Default `attack=` of `@audio`, seconds.
pub const AUDIO_ATTACK_S: f64 = 0.01;
/// Default `release=` of `@audio`, seconds.
pub const AUDIO_RELEASE_S: f64 = 0.25;

/// One annotated uniform.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct UniformSpec {
    /// GLSL name.
    pub name: String,
    /// GLSL type.
    pub ty: UniformType,
    /// The initializer.
    pub default: UniformValue,
    /// Widget from the annotation.
    pub widget: Widget,
    /// Declaring file.
    pub file: std::path::PathBuf,
    /// Declaring line.
    pub line: u32,
}

/// Events that fired (true) in `values`, set back to false: the frame that read them has
/// been drawn. Returns their names.
pub fn settle_events(
    specs: &[UniformSpec],
    values: &mut std::collections::BTreeMap<String, UniformValue>,
) -> Vec<String> {
    let mut settled = Vec::new();
    for s in specs.iter().filter(|s| s.widget == Widget::Event) {
        if values.get(&s.name) == Some(&UniformValue::Bool(true)) {
            values.insert(s.name.clone(), UniformValue::Bool(false));
            settled.push(s.name.clone());
        }
    }
    settled
}

/// All uniforms with an initializer or annotation in an assembled source, plus the
/// diagnostics for malformed ones. Declarations in `#if` branches the defines switch off
/// are left out: the program does not have them.
pub fn parse_uniforms(source: &str, map: &SourceMap) -> (Vec<UniformSpec>, Vec<Diagnostic>) {
    parse_uniforms_in(&super::preprocess::active_lines(source), map)
}

/// The names of annotated uniforms that `#if` branches compile out of this source.
pub fn compiled_out(source: &str, map: &SourceMap) -> Vec<String> {
    let active: Vec<String> = parse_uniforms(source, map)
        .0
        .into_iter()
        .map(|s| s.name)
        .collect();
    let mut out: Vec<String> = parse_uniforms_in(source, map)
        .0
        .into_iter()
        .map(|s| s.name)
        .filter(|n| !active.contains(n))
        .collect();
    out.dedup();
    out
}

fn parse_uniforms_in(source: &str, map: &SourceMap) -> (Vec<UniformSpec>, Vec<Diagnostic>) {
    let mut specs = Vec::new();
    let mut diags = Vec::new();
    for (i, raw) in source.lines().enumerate() {
        let Some(rest) = raw.trim_start().strip_prefix("uniform ") else {
            continue;
        };
        let (file, line) = map
            .output_line(i as u32 + 1)
            .map(|(f, l)| (f.to_path_buf(), l))
            .unwrap_or_else(|| ("<source>".into(), i as u32 + 1));
        let diag = |message: String| Diagnostic {
            file: file.clone(),
            line,
            column: None,
            severity: Severity::Error,
            message,
            notes: Vec::new(),
        };
        match parse_decl(rest) {
            Ok(Some((name, ty, default, widget))) => specs.push(UniformSpec {
                name,
                ty,
                default,
                widget,
                file: file.clone(),
                line,
            }),
            Ok(None) => {}
            Err(msg) => diags.push(diag(msg.to_string())),
        }
    }
    (specs, diags)
}

type Decl = (String, UniformType, UniformValue, Widget);

fn parse_decl(rest: &str) -> Result<Option<Decl>, AnnotationError> {
    let (code, comment) = match rest.find("//") {
        Some(p) => (&rest[..p], Some(rest[p + 2..].trim())),
        None => (rest, None),
    };
    let annotation = comment.and_then(|c| c.strip_prefix('@').map(str::trim));
    let code = code.trim().trim_end_matches(';').trim();
    let (decl, init) = match code.split_once('=') {
        Some((d, i)) => (d.trim(), Some(i.trim())),
        None => (code, None),
    };
    let mut words = decl.split_whitespace();
    let (Some(ty_word), Some(name)) = (words.next(), words.next()) else {
        return if annotation.is_some() {
            Err("annotated uniform is not `uniform TYPE NAME = VALUE;`".into())
        } else {
            Ok(None)
        };
    };
    let Some(ty) = UniformType::parse(ty_word) else {
        return match annotation {
            Some(_) => Err(format!(
                "`{ty_word}` cannot carry an annotation; use float, int, bool or vec2/3/4"
            )
            .into()),
            None => Ok(None),
        };
    };
    let audio = annotation.is_some_and(|a| a.starts_with("audio"));
    let Some(init) = init.or(audio.then_some("0.0")) else {
        return match annotation {
            Some(_) => Err(format!(
                "annotated uniform `{name}` needs an initializer (`= value`) as its default"
            )
            .into()),
            None => Ok(None),
        };
    };
    let default = UniformValue::parse_text(ty, init)
        .map_err(|e| format!("uniform `{name}`: initializer {e}"))?;
    let widget = match annotation {
        None if ty == UniformType::Bool => Widget::Checkbox,
        None => Widget::Field,
        Some(a) => {
            parse_annotation(a, ty, &default).map_err(|e| format!("uniform `{name}`: {e}"))?
        }
    };
    Ok(Some((name.to_string(), ty, default, widget)))
}

fn parse_annotation(
    a: &str,
    ty: UniformType,
    default: &UniformValue,
) -> Result<Widget, AnnotationError> {
    if let Some(args) = a.strip_prefix("slider") {
        if ty == UniformType::Bool {
            return Err("a bool is a checkbox; remove @slider".into());
        }
        let args = args.trim();
        let inner = args
            .strip_prefix('(')
            .and_then(|s| s.strip_suffix(')'))
            .ok_or("write @slider(min, max) or @slider(min, max, log)")?;
        let parts: Vec<&str> = inner.split(',').map(str::trim).collect();
        if parts.len() < 2 || parts.len() > 3 {
            return Err("@slider takes (min, max) or (min, max, log)".into());
        }
        let min = parse_num(parts[0])
            .ok_or_else(|| format!("@slider min `{}` is not a number", parts[0]))?;
        let max = parse_num(parts[1])
            .ok_or_else(|| format!("@slider max `{}` is not a number", parts[1]))?;
        let float_max = f64::from(f32::MAX);
        if min.abs() > float_max || max.abs() > float_max {
            return Err(format!(
                "@slider({min}, {max}) lies beyond float range (±3.4e38); use smaller ends"
            )
            .into());
        }
        let log = match parts.get(2) {
            None => false,
            Some(&"log") => true,
            Some(other) => {
                return Err(format!("@slider scale `{other}` is unknown; only `log` is").into())
            }
        };
        if min >= max {
            return Err(format!("@slider min {min} must be below max {max}").into());
        }
        if log && min <= 0.0 {
            return Err(format!("@slider log scale needs min > 0, got {min}").into());
        }
        if default.as_f32s().iter().any(|v| {
            f64::from(*v) < min - 1e-9 * min.abs() || f64::from(*v) > max + 1e-9 * max.abs()
        }) {
            return Err(format!("default {default} lies outside @slider({min}, {max})").into());
        }
        Ok(Widget::Slider { min, max, log })
    } else if let Some(args) = a.strip_prefix("audio") {
        if ty != UniformType::Float {
            return Err(format!("@audio needs a float, not {}", ty.glsl()).into());
        }
        parse_audio(args.trim()).map(Widget::Audio)
    } else if a == "event" {
        match ty {
            UniformType::Bool => Ok(Widget::Event),
            _ => Err(format!("@event needs a bool, not {}", ty.glsl()).into()),
        }
    } else if a == "color" {
        match ty {
            UniformType::Vec3 | UniformType::Vec4 => Ok(Widget::Color),
            _ => Err(format!("@color needs vec3 or vec4, not {}", ty.glsl()).into()),
        }
    } else {
        Err(format!("unknown annotation `@{a}`; use @slider(min, max[, log]), @color, @event or @audio(level|beat|band, LOW, HIGH)").into())
    }
}

const AUDIO_USAGE: &str = "write @audio(level), @audio(beat) or @audio(band, LOW_HZ, HIGH_HZ), optionally with attack=SECONDS, release=SECONDS and integrate";

/// `(level)`, `(beat)`, `(band, 40, 120)`, each optionally with `attack=…, release=…` and
/// `integrate`.
fn parse_audio(args: &str) -> Result<AudioBinding, AnnotationError> {
    let inner = args
        .strip_prefix('(')
        .and_then(|s| s.strip_suffix(')'))
        .ok_or(AUDIO_USAGE)?;
    let parts: Vec<&str> = inner.split(',').map(str::trim).collect();
    let (mut attack_s, mut release_s) = (AUDIO_ATTACK_S, AUDIO_RELEASE_S);
    let mut plain = Vec::new();
    let mut integrate = false;
    for p in &parts {
        if *p == "integrate" {
            integrate = true;
            continue;
        }
        match p.split_once('=') {
            Some((key, v)) => {
                let v = parse_num(v.trim())
                    .filter(|v| (0.0..=60.0).contains(v))
                    .ok_or_else(|| format!("@audio {p}: give seconds from 0 to 60"))?;
                match key.trim() {
                    "attack" => attack_s = v,
                    "release" => release_s = v,
                    other => {
                        return Err(format!(
                            "@audio option `{other}` is unknown; use attack= or release="
                        )
                        .into())
                    }
                }
            }
            None => plain.push(*p),
        }
    }
    let feature = match plain.as_slice() {
        ["level"] => AudioFeature::Level,
        ["beat"] => AudioFeature::Beat,
        ["band", low, high] => {
            let hz = |t: &str| {
                parse_num(t)
                    .filter(|v| (0.0..=96_000.0).contains(v))
                    .ok_or_else(|| {
                        format!("@audio band edge `{t}` is not a frequency in Hz (0 to 96000)")
                    })
            };
            let (low_hz, high_hz) = (hz(low)?, hz(high)?);
            if low_hz >= high_hz {
                return Err(format!(
                    "@audio band {low_hz}..{high_hz} Hz: the low edge must be below the high one"
                )
                .into());
            }
            AudioFeature::Band { low_hz, high_hz }
        }
        _ => return Err(AUDIO_USAGE.into()),
    };
    Ok(AudioBinding {
        feature,
        attack_s,
        release_s,
        integrate,
    })
}

fn parse_num(s: &str) -> Option<f64> {
    let s = s.trim().trim_end_matches(['f', 'F']);
    s.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// Remove `//` and `/* */` comments, keeping newlines so line numbers hold.
pub fn strip_comments(src: &str) -> String {
    let mut out = String::with_capacity(src.len());
    let mut chars = src.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '/' && chars.peek() == Some(&'/') {
            for d in chars.by_ref() {
                if d == '\n' {
                    out.push('\n');
                    break;
                }
            }
        } else if c == '/' && chars.peek() == Some(&'*') {
            chars.next();
            let mut prev = ' ';
            for d in chars.by_ref() {
                if d == '\n' {
                    out.push('\n');
                }
                if prev == '*' && d == '/' {
                    break;
                }
                prev = d;
            }
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
#[path = "uniforms_tests.rs"]
mod tests;
