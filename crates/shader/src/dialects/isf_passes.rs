//! ISF's `PASSES` and `IMPORTED`: the passes a frame draws in order (each into its
//! `TARGET`, the last one into the output), their sizes as expressions of the output's
//! (`$WIDTH/2`, `floor($HEIGHT*0.25)`, an input's value as `$blur`), and the images a file
//! brings with it. GL-free: the render crate draws them.

use serde_json::Value;

/// One entry of `PASSES`.
#[derive(Clone, Debug, PartialEq)]
pub struct Pass {
    /// `TARGET`: the image this pass draws (None: the output).
    pub target: Option<String>,
    /// `PERSISTENT`: kept from frame to frame (feedback).
    pub persistent: bool,
    /// `FLOAT`: 32-bit float texels rather than 8-bit.
    pub float: bool,
    /// `WIDTH` (`$WIDTH` without one).
    pub width: String,
    /// `HEIGHT` (`$HEIGHT` without one).
    pub height: String,
    /// Sampled nearest rather than linear (not ISF's: GLSL Sandbox's `backbuffer`).
    pub nearest: bool,
}

impl Pass {
    /// Its size for an output of `output` pixels, inputs read through `value`: each side
    /// truncated to a whole pixel (as WebGL takes a size), at least 1 and at most 8192.
    pub fn size(
        &self,
        output: [u32; 2],
        value: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<[u32; 2], String> {
        let side = |expr: &str| -> Result<u32, String> {
            let v = eval(expr, output, value)?;
            Ok(if v.is_finite() {
                v.clamp(1.0, 8192.0) as u32
            } else {
                1
            })
        };
        Ok([side(&self.width)?, side(&self.height)?])
    }
}

/// A field that may be a JSON number or a string expression.
fn expr(v: Option<&Value>, default: &str) -> Result<String, String> {
    match v {
        None | Some(Value::Null) => Ok(default.to_string()),
        Some(Value::Number(n)) => Ok(n.to_string()),
        Some(Value::String(s)) => Ok(s.clone()),
        Some(other) => Err(format!(
            "a pass's size must be a number or an expression, not {other}"
        )),
    }
}

/// Read `PASSES` (absent: one pass into the output).
pub fn passes(meta: &Value) -> Result<Vec<Pass>, String> {
    let list = match meta.get("PASSES") {
        None | Some(Value::Null) => return Ok(vec![output_pass()]),
        Some(Value::Array(l)) if l.is_empty() => return Ok(vec![output_pass()]),
        Some(Value::Array(l)) => l,
        Some(_) => return Err("PASSES must be a list of passes".into()),
    };
    let mut out: Vec<Pass> = Vec::new();
    for (i, p) in list.iter().enumerate() {
        let target = match p.get("TARGET") {
            None | Some(Value::Null) => None,
            Some(Value::String(t)) if t.is_empty() => None,
            Some(Value::String(t)) if is_name(t) => Some(t.clone()),
            Some(t) => return Err(format!("pass {}: TARGET {t} is not a GLSL name", i + 1)),
        };
        if let Some(t) = &target {
            if out.iter().any(|o| o.target.as_ref() == Some(t)) {
                return Err(format!(
                    "pass {}: TARGET `{t}` is written by an earlier pass too; give each pass its own TARGET",
                    i + 1
                ));
            }
        }
        let flag = |k: &str| {
            p.get(k)
                .is_some_and(|v| v.as_bool().unwrap_or(v.as_f64().unwrap_or(0.0) != 0.0))
        };
        let pass = Pass {
            target,
            persistent: flag("PERSISTENT"),
            float: flag("FLOAT"),
            width: expr(p.get("WIDTH"), "$WIDTH").map_err(|e| format!("pass {}: {e}", i + 1))?,
            height: expr(p.get("HEIGHT"), "$HEIGHT").map_err(|e| format!("pass {}: {e}", i + 1))?,
            nearest: false,
        };
        out.push(pass);
    }
    Ok(out)
}

/// v1's `PERSISTENT_BUFFERS` (a list of names, or an object of name → size) made the
/// passes that write them persistent, as the spec's upgrade does.
pub fn upgrade_v1_persistent(meta: &Value, passes: &mut [Pass]) {
    let names: Vec<String> = match meta.get("PERSISTENT_BUFFERS") {
        Some(Value::Array(l)) => l
            .iter()
            .filter_map(Value::as_str)
            .map(String::from)
            .collect(),
        Some(Value::Object(o)) => o.keys().cloned().collect(),
        Some(Value::String(s)) => vec![s.clone()],
        _ => Vec::new(),
    };
    for p in passes {
        if p.target.as_ref().is_some_and(|t| names.contains(t)) {
            p.persistent = true;
        }
    }
}

fn output_pass() -> Pass {
    Pass {
        target: None,
        persistent: false,
        float: false,
        width: "$WIDTH".into(),
        height: "$HEIGHT".into(),
        nearest: false,
    }
}

/// GLSL Sandbox's `backbuffer` as a pass: the file draws into it (8 bits, clamped,
/// nearest, the output's size) and the output shows what it drew, reading its last frame.
pub fn sandbox_backbuffer() -> Pass {
    Pass {
        target: Some("backbuffer".into()),
        persistent: true,
        nearest: true,
        ..output_pass()
    }
}

/// GLSL ES 1.00's keywords and reserved words (its section 3.6): a name ISF declares for
/// the file cannot be one.
const RESERVED: &[&str] = &[
    "attribute",
    "const",
    "uniform",
    "varying",
    "break",
    "continue",
    "do",
    "for",
    "while",
    "if",
    "else",
    "in",
    "out",
    "inout",
    "float",
    "int",
    "void",
    "bool",
    "true",
    "false",
    "lowp",
    "mediump",
    "highp",
    "precision",
    "invariant",
    "discard",
    "return",
    "mat2",
    "mat3",
    "mat4",
    "vec2",
    "vec3",
    "vec4",
    "ivec2",
    "ivec3",
    "ivec4",
    "bvec2",
    "bvec3",
    "bvec4",
    "sampler2D",
    "samplerCube",
    "struct",
    "asm",
    "class",
    "union",
    "enum",
    "typedef",
    "template",
    "this",
    "packed",
    "goto",
    "switch",
    "default",
    "inline",
    "noinline",
    "volatile",
    "public",
    "static",
    "extern",
    "external",
    "interface",
    "flat",
    "long",
    "short",
    "double",
    "half",
    "fixed",
    "unsigned",
    "superp",
    "input",
    "output",
    "hvec2",
    "hvec3",
    "hvec4",
    "dvec2",
    "dvec3",
    "dvec4",
    "fvec2",
    "fvec3",
    "fvec4",
    "sampler1D",
    "sampler3D",
    "sampler1DShadow",
    "sampler2DShadow",
    "sampler2DRect",
    "sampler3DRect",
    "sampler2DRectShadow",
    "sizeof",
    "cast",
    "namespace",
    "using",
];

/// Why `name` cannot be declared for the file, if it cannot.
pub fn reserved(name: &str) -> Option<String> {
    (RESERVED.contains(&name) || name.starts_with("gl_") || name.contains("__")).then(|| {
        format!("`{name}` is a word GLSL ES keeps for itself (a keyword, reserved, gl_ or __); rename it")
    })
}

/// A GLSL name.
pub fn is_name(s: &str) -> bool {
    !s.is_empty()
        && !s.starts_with(|c: char| c.is_ascii_digit())
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `IMPORTED`: name → path as written (v2: an object of name → `{ "PATH": … }`; v1: a list
/// of `{ "NAME": …, "PATH": … }`).
pub fn imported(meta: &Value) -> Result<Vec<(String, String)>, String> {
    let path_of = |name: &str, v: &Value| -> Result<String, String> {
        v.get("PATH")
            .and_then(Value::as_str)
            .filter(|p| !p.is_empty())
            .map(String::from)
            .ok_or_else(|| {
                format!("IMPORTED `{name}` needs a PATH (the image file, beside the shader)")
            })
    };
    let mut out = Vec::new();
    match meta.get("IMPORTED") {
        None | Some(Value::Null) => {}
        Some(Value::Object(o)) => {
            for (name, v) in o {
                let name = v.get("NAME").and_then(Value::as_str).unwrap_or(name);
                if !is_name(name) {
                    return Err(format!("IMPORTED `{name}` is not a GLSL name"));
                }
                out.push((name.to_string(), path_of(name, v)?));
            }
        }
        Some(Value::Array(l)) => {
            for v in l {
                let name = v
                    .get("NAME")
                    .and_then(Value::as_str)
                    .filter(|n| is_name(n))
                    .ok_or("every IMPORTED image needs a NAME that is a GLSL name")?;
                out.push((name.to_string(), path_of(name, v)?));
            }
        }
        Some(_) => return Err("IMPORTED must be an object of name → { \"PATH\": … }".into()),
    }
    Ok(out)
}

/// Evaluate a size expression: numbers, `$WIDTH`, `$HEIGHT`, `$NAME` of an input, `+ - * / ^`,
/// parentheses and `floor ceil round abs sqrt min max pow` (what MathJS, the reference
/// renderer's evaluator, offers that sizes use).
pub fn eval(
    expr: &str,
    output: [u32; 2],
    value: &dyn Fn(&str) -> Option<f64>,
) -> Result<f64, String> {
    let mut p = Parser {
        s: expr.as_bytes(),
        at: 0,
        output,
        value,
    };
    let v = p.sum()?;
    p.space();
    if p.at < p.s.len() {
        return Err(format!(
            "size `{expr}` does not evaluate: unexpected `{}`",
            &expr[p.at..]
        ));
    }
    Ok(v)
}

struct Parser<'a> {
    s: &'a [u8],
    at: usize,
    output: [u32; 2],
    value: &'a dyn Fn(&str) -> Option<f64>,
}

impl Parser<'_> {
    fn space(&mut self) {
        while self.s.get(self.at).is_some_and(u8::is_ascii_whitespace) {
            self.at += 1;
        }
    }

    fn eat(&mut self, c: u8) -> bool {
        self.space();
        if self.s.get(self.at) == Some(&c) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    fn text(&self) -> String {
        String::from_utf8_lossy(self.s).into_owned()
    }

    fn sum(&mut self) -> Result<f64, String> {
        let mut v = self.product()?;
        loop {
            if self.eat(b'+') {
                v += self.product()?;
            } else if self.eat(b'-') {
                v -= self.product()?;
            } else {
                return Ok(v);
            }
        }
    }

    fn product(&mut self) -> Result<f64, String> {
        let mut v = self.power()?;
        loop {
            if self.eat(b'*') {
                v *= self.power()?;
            } else if self.eat(b'/') {
                v /= self.power()?;
            } else {
                return Ok(v);
            }
        }
    }

    fn power(&mut self) -> Result<f64, String> {
        let base = self.unary()?;
        if self.eat(b'^') {
            return Ok(base.powf(self.power()?));
        }
        Ok(base)
    }

    fn unary(&mut self) -> Result<f64, String> {
        if self.eat(b'-') {
            return Ok(-self.unary()?);
        }
        if self.eat(b'+') {
            return self.unary();
        }
        self.atom()
    }

    fn word(&mut self) -> String {
        let start = self.at;
        while self
            .s
            .get(self.at)
            .is_some_and(|c| c.is_ascii_alphanumeric() || *c == b'_')
        {
            self.at += 1;
        }
        String::from_utf8_lossy(&self.s[start..self.at]).into_owned()
    }

    fn atom(&mut self) -> Result<f64, String> {
        self.space();
        let bad = |p: &Self, what: &str| format!("size `{}` does not evaluate: {what}", p.text());
        if self.eat(b'(') {
            let v = self.sum()?;
            return if self.eat(b')') {
                Ok(v)
            } else {
                Err(bad(self, "a `(` is not closed"))
            };
        }
        if self.eat(b'$') {
            let name = self.word();
            return match name.as_str() {
                "WIDTH" => Ok(f64::from(self.output[0])),
                "HEIGHT" => Ok(f64::from(self.output[1])),
                _ => (self.value)(&name)
                    .ok_or_else(|| bad(self, &format!("`${name}` is not an input of this file"))),
            };
        }
        let start = self.at;
        while self
            .s
            .get(self.at)
            .is_some_and(|c| c.is_ascii_digit() || *c == b'.')
        {
            self.at += 1;
        }
        if self.at > start {
            let t = String::from_utf8_lossy(&self.s[start..self.at]).into_owned();
            return t
                .parse()
                .map_err(|_| bad(self, &format!("`{t}` is not a number")));
        }
        let f = self.word();
        if f.is_empty() {
            return Err(bad(self, "a value is missing"));
        }
        if !self.eat(b'(') {
            return Err(bad(
                self,
                &format!("`{f}` is not a value (an input is written `${f}`)"),
            ));
        }
        let mut args = vec![self.sum()?];
        while self.eat(b',') {
            args.push(self.sum()?);
        }
        if !self.eat(b')') {
            return Err(bad(self, "a `(` is not closed"));
        }
        let one = |g: fn(f64) -> f64| -> Result<f64, String> {
            match args.as_slice() {
                [x] => Ok(g(*x)),
                _ => Err(format!("`{f}` takes one value")),
            }
        };
        match f.as_str() {
            "floor" => one(f64::floor),
            "ceil" => one(f64::ceil),
            "round" => one(f64::round),
            "abs" => one(f64::abs),
            "sqrt" => one(f64::sqrt),
            "max" => Ok(args.iter().copied().fold(f64::NEG_INFINITY, f64::max)),
            "min" => Ok(args.iter().copied().fold(f64::INFINITY, f64::min)),
            "pow" => match args.as_slice() {
                [a, b] => Ok(a.powf(*b)),
                _ => Err(bad(self, "`pow` takes two values")),
            },
            _ => Err(bad(self, &format!("`{f}` is not a function sizes can use (floor, ceil, round, abs, sqrt, min, max, pow)"))),
        }
    }
}

#[cfg(test)]
#[path = "isf_passes_tests.rs"]
mod tests;
