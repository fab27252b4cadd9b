//! Each kind of Shadertoy pass has one entry point with one signature; a pass that lacks
//! it, spells it nearly right, or gives it the wrong types is told so at its own file and
//! line, naming the signature Shadertoy calls — before the driver's log could point into
//! the generated wrapper instead. GL-free.

use std::path::Path;
use std::sync::OnceLock;

use regex::Regex;

use crate::error::ProjectError;

/// Which entry a pass must define.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EntryKind {
    /// Image and buffer passes.
    Image,
    /// The Cube A pass.
    Cube,
    /// The sound pass.
    Sound,
}

impl EntryKind {
    fn name(self) -> &'static str {
        match self {
            Self::Image => "mainImage",
            Self::Cube => "mainCubemap",
            Self::Sound => "mainSound",
        }
    }

    /// The signature as Shadertoy documents it.
    pub fn signature(self) -> &'static str {
        match self {
            Self::Image => "void mainImage(out vec4 fragColor, in vec2 fragCoord)",
            Self::Cube => "void mainCubemap(out vec4 fragColor, in vec2 fragCoord, in vec3 rayOri, in vec3 rayDir)",
            Self::Sound => "vec2 mainSound(int samp, float time)",
        }
    }

    /// Whether a definition's return type and parameter types are one Shadertoy calls.
    fn fits(self, ret: &str, params: &[String]) -> bool {
        let p: Vec<&str> = params.iter().map(String::as_str).collect();
        match self {
            Self::Image => ret == "void" && p == ["out vec4", "vec2"],
            Self::Cube => ret == "void" && p == ["out vec4", "vec2", "vec3", "vec3"],
            Self::Sound => ret == "vec2" && (p == ["int", "float"] || p == ["float"]),
        }
    }
}

/// Check that `text` (the pass's own file) defines `kind`'s entry as Shadertoy calls it.
/// A macro named like the entry (golfed passes) is left to the compiler.
pub fn check_entry(file: &Path, text: &str, kind: EntryKind) -> Result<(), ProjectError> {
    let code = marchlab_shader::strip_comments(text);
    let err = |line: usize, message: String| ProjectError::Syntax {
        file: file.to_path_buf(),
        line,
        message,
    };
    let macro_at = Regex::new(&format!(r"(?m)^[ \t]*#\s*define\s+{}\b", kind.name()))
        .ok()
        .and_then(|r| {
            r.find(&code)
                .map(|m| code[..m.start()].matches('\n').count() + 1)
        });
    if let Some(line) = macro_at {
        // marchlab's image wrapper calls a golfed `mainImage(O, u)` macro with plain names;
        // the sound and cube wrappers pass expressions a macro cannot take.
        if kind == EntryKind::Image {
            return Ok(());
        }
        return Err(err(line, format!("a macro named `{}`: marchlab and Shadertoy call it after your code; define the function `{}` instead", kind.name(), kind.signature())));
    }
    let defs = functions(&code);
    if let Some(d) = defs.iter().find(|d| d.name == kind.name()) {
        if kind.fits(&d.ret, &d.params) {
            return Ok(());
        }
        return Err(err(
            d.line,
            format!(
                "`{} {}({})` is not the entry Shadertoy calls: define `{}`",
                d.ret,
                d.name,
                d.params.join(", "),
                kind.signature()
            ),
        ));
    }
    if let Some(d) = defs.iter().find(|d| d.name == "main") {
        return Err(err(d.line, format!("a project pass defines `void main()`; marchlab calls each pass as Shadertoy does, so define `{}` instead", kind.signature())));
    }
    match near_miss(file, &code, kind) {
        Some(e) => Err(e),
        None => Err(err(
            1,
            format!(
                "defines no `{}`; Shadertoy calls that for this pass (add it)",
                kind.signature()
            ),
        )),
    }
}

/// A function in `text` named nearly as `kind`'s entry (`mainImag`, `mainSond`): the
/// question whether it was meant, at its line.
pub fn near_miss(file: &Path, text: &str, kind: EntryKind) -> Option<ProjectError> {
    let code = marchlab_shader::strip_comments(text);
    let d = functions(&code).into_iter().find(|d| {
        d.name != kind.name() && d.name != "main" && distance(&d.name, kind.name()) <= 2
    })?;
    Some(ProjectError::Syntax {
        file: file.to_path_buf(),
        line: d.line,
        message: format!(
            "`{}` is not `{}`: did you mean `{}`?",
            d.name,
            kind.name(),
            kind.signature()
        ),
    })
}

struct FnDef {
    name: String,
    ret: String,
    params: Vec<String>,
    line: usize,
}

/// Function definitions (and prototypes) at the start of a line: return type, name and
/// parameter types (qualifiers `in`, `const` and precisions dropped; `out`/`inout` kept).
fn functions(code: &str) -> Vec<FnDef> {
    static RE: OnceLock<Regex> = OnceLock::new();
    let re = RE.get_or_init(|| {
        Regex::new(r"(?m)^[ \t]*(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*\(([^)]*)\)")
            .expect("pattern")
    });
    re.captures_iter(code)
        .filter(|c| !["return", "else", "if", "while", "for", "switch"].contains(&&c[1]))
        .map(|c| {
            let at = c.get(0).map_or(0, |m| m.start());
            let params = c[3]
                .split(',')
                .map(param_type)
                .filter(|p| !p.is_empty() && p != "void")
                .collect();
            FnDef {
                name: c[2].to_string(),
                ret: c[1].to_string(),
                params,
                line: code[..at].matches('\n').count() + 1,
            }
        })
        .collect()
}

/// `in highp vec2 fragCoord` → `vec2`; `out vec4 c` → `out vec4`.
fn param_type(p: &str) -> String {
    let words: Vec<&str> = p
        .split_whitespace()
        .filter(|w| !["in", "const", "highp", "mediump", "lowp"].contains(w))
        .collect();
    match words.as_slice() {
        [q @ ("out" | "inout"), ty, ..] => format!("{q} {ty}"),
        [ty, ..] => ty.to_string(),
        [] => String::new(),
    }
}

/// Levenshtein distance (names are short).
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_pass_kind_is_held_to_its_entry_at_the_users_line() {
        use EntryKind::*;
        let f = Path::new("p.glsl");
        for (kind, text, want) in [
            (Sound, "vec2 mainSound(int s, float t) { return vec2(0.0); }", None),
            (Sound, "vec2 mainSound( in float time ) { return vec2(0.0); }", None),
            (Sound, "\nvoid main() {}\n", Some("p.glsl:2: error: a project pass defines `void main()`; marchlab calls each pass as Shadertoy does, so define `vec2 mainSound(int samp, float time)` instead")),
            (Sound, "// x\nvec2 mainSond(int s, float t) { return vec2(0.0); }", Some("p.glsl:2: error: `mainSond` is not `mainSound`: did you mean `vec2 mainSound(int samp, float time)`?")),
            (Sound, "float mainSound(int s, float t) { return 0.0; }", Some("p.glsl:1: error: `float mainSound(int, float)` is not the entry")),
            (Sound, "vec3 mainSound(float t) { return vec3(0.0); }", Some("p.glsl:1: error: `vec3 mainSound(float)`")),
            (Cube, "void mainCubemap(out vec4 c, in vec2 f, in vec3 o, in vec3 d) {}", None),
            (Cube, "void mainCubemap(out vec4 c, in vec2 f) {}", Some("p.glsl:1: error: `void mainCubemap(out vec4, vec2)` is not the entry Shadertoy calls: define `void mainCubemap(out vec4 fragColor, in vec2 fragCoord, in vec3 rayOri, in vec3 rayDir)`")),
            (Image, "void mainImag(out vec4 c, in vec2 f) {}", Some("p.glsl:1: error: `mainImag` is not `mainImage`: did you mean `void mainImage(out vec4 fragColor, in vec2 fragCoord)`?")),
            (Image, "#define mainImage(o, u) void mainImage(out vec4 o, vec2 u)\nmainImage(O, U) { O = vec4(1); }", None),
            (Image, "float x;", Some("p.glsl:1: error: defines no `void mainImage(out vec4 fragColor, in vec2 fragCoord)`")),
            (Sound, "// golfed\n#define mainSound(s, t) vec2 mainSound(int s, float t)\nmainSound(a, b) { return vec2(0.0); }", Some("p.glsl:2: error: a macro named `mainSound`")),
        ] {
            let got = check_entry(f, text, kind).err().map(|e| e.to_string());
            match (want, got) {
                (None, None) => {}
                (Some(w), Some(g)) => assert!(g.starts_with(w), "{text}: {g}"),
                (w, g) => panic!("{text}: want {w:?}, got {g:?}"),
            }
        }
    }
}
