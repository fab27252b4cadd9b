//! The VS Code "Shader Toy" extension's in-file directives, GL-free: `#iChannelN "…"` with
//! its `::MinFilter` / `::MagFilter` / `::WrapMode`, `#iKeyboard`, `#iUniform` and
//! `#StrictCompatibility` (`#include` is marchlab's own). [`directives`] reads them with
//! their lines (an error names the line and what to write); [`rewrite_line`] is what the
//! assembler puts in each directive's place, on the same line, so every later line keeps
//! its number: nothing for a channel, the keyboard functions and `Key_*` constants for
//! `#iKeyboard`, an annotated uniform (a marchlab slider) for `#iUniform`.

use std::fmt::Write as _;

/// One directive.
#[derive(Clone, Debug, PartialEq)]
pub enum Directive {
    /// `#iChannelN "source"`.
    Channel {
        /// N (0..3: the channels a Shadertoy pass has).
        index: usize,
        /// What it reads.
        source: Source,
    },
    /// `#iChannelN::MinFilter|MagFilter|WrapMode "value"`, as written.
    Parameter {
        /// N.
        index: usize,
        /// `MinFilter`, `MagFilter` or `WrapMode`.
        name: String,
        /// Its value.
        value: String,
    },
    /// `#iKeyboard`: `isKeyDown` & co. and the `Key_*` constants.
    Keyboard,
    /// `#iUniform`.
    Uniform(Uniform),
    /// `#StrictCompatibility` (nothing to do: marchlab compiles as Shadertoy does).
    Strict,
}

/// What a channel reads.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// `"self"`: the pass's own last frame.
    Itself,
    /// A file, relative to the shader (`file://` taken off).
    File(String),
}

/// `#iUniform TYPE NAME [= DEFAULT] [in { MIN, MAX }] [step S]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Uniform {
    /// `float`, `int`, `vec2..4`, `ivec2..4` or `color3`.
    pub ty: String,
    /// Its name.
    pub name: String,
    /// The default's components (zero without one).
    pub default: Vec<f64>,
    /// The lowest and highest of the range's components.
    pub range: Option<(f64, f64)>,
}

impl Uniform {
    /// Components of the GLSL type.
    fn width(&self) -> usize {
        match self.ty.as_str() {
            "color3" => 3,
            t => t
                .chars()
                .last()
                .and_then(|c| c.to_digit(10))
                .map_or(1, |d| d as usize),
        }
    }

    fn glsl_type(&self) -> &str {
        if self.ty == "color3" {
            "vec3"
        } else {
            &self.ty
        }
    }

    /// The declaration marchlab reads as a control (one line).
    pub fn declaration(&self) -> String {
        let int = self.ty.starts_with('i');
        let num = |x: f64| {
            if int {
                format!("{}", x.round() as i64)
            } else {
                let s = format!("{x}");
                if s.contains(['.', 'e']) {
                    s
                } else {
                    format!("{s}.0")
                }
            }
        };
        let n = self.width();
        let mut values: Vec<f64> = self.default.clone();
        let last = values.last().copied().unwrap_or(0.0);
        values.resize(n, last);
        let init = if n == 1 {
            num(values[0])
        } else {
            let parts: Vec<String> = values.iter().map(|v| num(*v)).collect();
            format!("{}({})", self.glsl_type(), parts.join(", "))
        };
        let mut line = format!("uniform {} {} = {init};", self.glsl_type(), self.name);
        if self.ty == "color3" {
            line.push_str(" // @color");
        } else if let Some((lo, hi)) = self.range {
            let _ = write!(line, " // @slider({}, {})", num(lo), num(hi));
        }
        line
    }
}

/// Why a directive cannot be run: its line (1-based) and what to do.
#[derive(Clone, Debug, PartialEq)]
pub struct DirectiveError {
    /// The line.
    pub line: usize,
    /// What is wrong, what to write.
    pub message: String,
}

/// Whether `line` is one of the extension's directives (not `#include`).
pub fn is_directive(line: &str) -> bool {
    let t = line.trim_start();
    [
        "#iChannel",
        "#iKeyboard",
        "#iUniform",
        "#StrictCompatibility",
        "#iVertex",
        "#iFirstPersonControls",
    ]
    .iter()
    .any(|d| t.starts_with(d))
}

/// Every directive of `text` with its line.
pub fn directives(text: &str) -> Result<Vec<(usize, Directive)>, DirectiveError> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if !is_directive(line) {
            continue;
        }
        let d = directive(line.trim()).map_err(|message| DirectiveError {
            line: i + 1,
            message,
        })?;
        out.push((i + 1, d));
    }
    Ok(out)
}

/// What the assembler compiles in place of directive `line` (None: not a directive).
pub fn rewrite_line(line: &str) -> Option<String> {
    if !is_directive(line) {
        return None;
    }
    Some(match directive(line.trim()) {
        Ok(Directive::Keyboard) => crate::dialects::vscode_keys::keyboard(),
        Ok(Directive::Uniform(u)) => u.declaration(),
        _ => String::new(),
    })
}

/// The extension's keyboard functions and key codes, on one line, reading marchlab's
/// keyboard texture `iKeyboard` (rows: down, pressed this frame, toggled, released this
/// frame).
/// `line` up to a `//` outside quotes.
fn without_comment(line: &str) -> &str {
    let mut quoted = false;
    let bytes = line.as_bytes();
    for i in 0..bytes.len() {
        match bytes[i] {
            b'"' => quoted = !quoted,
            b'/' if !quoted && bytes.get(i + 1) == Some(&b'/') => return &line[..i],
            _ => {}
        }
    }
    line
}

/// The quoted string at the start of `s` and what follows it.
fn quoted(s: &str) -> Option<(&str, &str)> {
    let s = s.trim_start().strip_prefix('"')?;
    let end = s.find('"')?;
    Some((&s[..end], &s[end + 1..]))
}

fn directive(line: &str) -> Result<Directive, String> {
    let code = without_comment(line).trim_end();
    if code == "#iKeyboard" {
        return Ok(Directive::Keyboard);
    }
    if code == "#StrictCompatibility" {
        return Ok(Directive::Strict);
    }
    if code.starts_with("#iVertex") {
        return Err("`#iVertex` (a vertex shader of your own) is not run here; draw the full-screen pass in the fragment shader".into());
    }
    if code.starts_with("#iFirstPersonControls") {
        return Err("`#iFirstPersonControls` is not run here; move a camera with iMouse, or use a marchlab scene with its orbit camera".into());
    }
    if let Some(rest) = code.strip_prefix("#iUniform") {
        return uniform(rest).map(Directive::Uniform);
    }
    let rest = code
        .strip_prefix("#iChannel")
        .ok_or_else(|| format!("`{code}` is not a directive of the extension"))?;
    let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
    let index: usize = digits
        .parse()
        .map_err(|_| format!("`{code}`: write #iChannel0..3 followed by a quoted source"))?;
    if index > 3 {
        return Err(format!(
            "`#iChannel{index}`: marchlab runs Shadertoy's four channels, iChannel0..3; move this input to a free one"
        ));
    }
    let rest = &rest[digits.len()..];
    if let Some(param) = rest.strip_prefix("::") {
        let name: String = param
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric())
            .collect();
        let (value, _) = quoted(&param[name.len()..])
            .ok_or_else(|| format!("`{code}`: write #iChannel{index}::{name} \"VALUE\""))?;
        let ok: &[&str] = match name.as_str() {
            "MinFilter" => &["Nearest", "Linear", "NearestMipMapNearest", "NearestMipMapLinear", "LinearMipMapNearest", "LinearMipMapLinear"],
            "MagFilter" => &["Nearest", "Linear"],
            "WrapMode" => &["Clamp", "Repeat", "Mirror"],
            "Type" => return Err(format!("`{code}`: cube maps through directives are not run here; bind one in a Shadertoy project's shadertoy.toml (docs/shadertoy.md)")),
            _ => return Err(format!("`{code}`: the settings are MinFilter, MagFilter and WrapMode")),
        };
        if !ok.contains(&value) {
            return Err(format!("`{code}`: {name} is one of {}", ok.join(", ")));
        }
        return Ok(Directive::Parameter {
            index,
            name,
            value: value.to_string(),
        });
    }
    let (source, _) = quoted(rest)
        .ok_or_else(|| format!("`{code}`: write #iChannel{index} \"file://FILE\" or \"self\""))?;
    if source == "self" {
        return Ok(Directive::Channel {
            index,
            source: Source::Itself,
        });
    }
    if source.starts_with("http://") || source.starts_with("https://") {
        return Err(format!("`{code}`: marchlab reads no network; download the file beside the shader and write #iChannel{index} \"file://NAME\""));
    }
    let path = source.strip_prefix("file://").unwrap_or(source);
    if path.is_empty() {
        return Err(format!(
            "`{code}`: the file is missing; write #iChannel{index} \"file://FILE\""
        ));
    }
    Ok(Directive::Channel {
        index,
        source: Source::File(path.to_string()),
    })
}

fn uniform(rest: &str) -> Result<Uniform, String> {
    let usage = "write #iUniform TYPE NAME = DEFAULT in { MIN, MAX } (TYPE float, int, vec2..4, ivec2..4 or color3)";
    let mut words = rest.split_whitespace();
    let ty = words.next().ok_or(usage)?.to_string();
    let types = [
        "float", "int", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "color3",
    ];
    if !types.contains(&ty.as_str()) {
        return Err(format!("#iUniform: `{ty}` is not a type it takes; {usage}"));
    }
    let after_ty = rest.trim_start()[ty.len()..].trim_start();
    let name: String = after_ty
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    if name.is_empty() || name.starts_with(|c: char| c.is_ascii_digit()) {
        return Err(format!("#iUniform {ty}: the name is missing; {usage}"));
    }
    let mut tail = after_ty[name.len()..].trim();
    let mut default = Vec::new();
    if let Some(t) = tail.strip_prefix('=') {
        let (vals, left) =
            value(t.trim_start()).map_err(|e| format!("#iUniform {name}: {e}; {usage}"))?;
        default = vals;
        tail = left.trim();
    }
    let mut range = None;
    if let Some(t) = tail.strip_prefix("in") {
        let t = t.trim_start();
        let close = match t.chars().next() {
            Some('{') => '}',
            Some('[') => ']',
            _ => {
                return Err(format!(
                    "#iUniform {name}: a range is written in {{ MIN, MAX }}"
                ))
            }
        };
        let end = t
            .rfind(close)
            .ok_or_else(|| format!("#iUniform {name}: the range's `{close}` is missing"))?;
        let inner = &t[1..end];
        let (lo, left) = value(inner.trim_start()).map_err(|e| format!("#iUniform {name}: {e}"))?;
        let left = left
            .trim_start()
            .strip_prefix(',')
            .ok_or_else(|| format!("#iUniform {name}: a range is two values, {{ MIN, MAX }}"))?;
        let (hi, left) = value(left.trim_start()).map_err(|e| format!("#iUniform {name}: {e}"))?;
        if !left.trim().is_empty() {
            return Err(format!(
                "#iUniform {name}: a range is two values, {{ MIN, MAX }}"
            ));
        }
        let lo = lo.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = hi.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if lo < hi {
            range = Some((lo, hi));
        }
        tail = t[end + 1..].trim();
    }
    if let Some(t) = tail.strip_prefix("step") {
        value(t.trim_start()).map_err(|e| format!("#iUniform {name}: step: {e}"))?;
        tail = "";
    }
    if !tail.is_empty() {
        return Err(format!(
            "#iUniform {name}: `{tail}` is not understood; {usage}"
        ));
    }
    Ok(Uniform {
        ty,
        name,
        default,
        range,
    })
}

/// A number, `vecN(a, b…)` or `{a, b…}` at the start of `s`: its components and the rest.
fn value(s: &str) -> Result<(Vec<f64>, &str), String> {
    let list = |inner: &str| -> Result<Vec<f64>, String> {
        inner
            .split(',')
            .map(|x| {
                x.trim()
                    .parse::<f64>()
                    .map_err(|_| format!("`{}` is not a number", x.trim()))
            })
            .collect()
    };
    for (open, close) in [("(", ')'), ("{", '}'), ("[", ']')] {
        let body = if open == "(" {
            let ty: String = s
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric())
                .collect();
            if ty.is_empty() {
                continue;
            }
            s[ty.len()..].trim_start().strip_prefix(open)
        } else {
            s.strip_prefix(open)
        };
        if let Some(body) = body {
            let end = body
                .find(close)
                .ok_or_else(|| format!("`{close}` is missing"))?;
            return Ok((list(&body[..end])?, &body[end + 1..]));
        }
    }
    let end = s
        .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E')))
        .unwrap_or(s.len());
    let x: f64 = s[..end].parse().map_err(|_| {
        format!(
            "`{}` is not a value",
            s.split_whitespace().next().unwrap_or(s)
        )
    })?;
    Ok((vec![x], &s[end..]))
}

#[cfg(test)]
#[path = "vscode_tests.rs"]
mod tests;
