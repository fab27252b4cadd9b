//! An exported pass's GLSL ES 3.00 made the GLSL ES 1.00 ISF hosts compile (the reference
//! renderer's WebGL1, VDMX's GL2): `texture` becomes `texture2D`, the built-ins ES 1.00 lacks
//! (`round`, `trunc`, `isnan`, `isinf`, integer `%`) call stand-ins written here, and the
//! Shadertoy idiom `min(iFrame, 0)` (an int `min` ES 1.00 has not) becomes `0`. What cannot
//! be carried over is left for the driver's compile, which names the user's line.

use std::collections::BTreeSet;
use std::path::PathBuf;
use std::sync::OnceLock;

use regex::Regex;

use crate::dialects::shadertoy::export::{ExportError, Origin};

use super::es1_loops;

/// The built-ins ES 1.00 lacks and the stand-ins' names.
const STAND_INS: &[(&str, &str)] = &[
    ("round", "ml_round"),
    ("trunc", "ml_trunc"),
    ("isnan", "ml_isnan"),
    ("isinf", "ml_isinf"),
    ("texture", "ml_texture"),
];

/// Integer forms of built-ins ES 1.00 has for floats only.
const INT_FORMS: &[(&str, &str)] = &[
    ("min", "ml_imin"),
    ("max", "ml_imax"),
    ("clamp", "ml_iclamp"),
    ("abs", "ml_iabs"),
    ("sign", "ml_isign"),
];

/// `code`'s lines rewritten for GLSL ES 1.00; the stand-ins they call (to put before them).
/// `host_ints` are int uniforms the header declares (the code does not).
pub fn downlevel(
    code: &str,
    origins: &[Origin],
    host_ints: &BTreeSet<String>,
) -> Result<(String, BTreeSet<&'static str>), ExportError> {
    let ints = int_names(code, host_ints);
    let mut used = BTreeSet::new();
    let mut out = String::with_capacity(code.len());
    for (i, line) in code.lines().enumerate() {
        let (text, comment) = split_comment(line);
        let refused = |what: String| {
            let (file, line) = origin(origins, i);
            ExportError::Construct { file, line, what }
        };
        let mut text = text.replace("min(iFrame, 0)", "0");
        if let Some(rewritten) = es1_loops::rewrite_loop(&text)
            .map_err(|e| refused(format!("{e} (ISF's GLSL ES 1.00, as WebGL1 checks it)")))?
        {
            text = rewritten;
        }
        // Inside out: an integer stand-in makes the call around it an integer one.
        for _ in 0..4 {
            let before = text.clone();
            for (from, to) in INT_FORMS {
                let next = int_calls(&text, from, to, &ints);
                if next != text {
                    used.insert(*to);
                }
                text = next;
            }
            if text == before {
                break;
            }
        }
        for (from, to) in STAND_INS {
            let next = call_renamed(&text, from, to);
            if next != text {
                used.insert(*to);
            }
            text = next;
        }
        let text = integer_mod(&text).ok_or_else(|| refused("`%` on something other than two names or numbers: ISF's GLSL ES 1.00 has no `%`; write it as `a - b * (a / b)`".into()))?;
        if text.contains("ml_imod(") {
            used.insert("ml_imod");
        }
        out.push_str(&text);
        out.push_str(comment);
        out.push('\n');
    }
    Ok((out, used))
}

fn origin(origins: &[Origin], i: usize) -> (PathBuf, u32) {
    origins
        .get(i)
        .cloned()
        .flatten()
        .unwrap_or_else(|| (PathBuf::from("<marchlab generated>"), i as u32 + 1))
}

/// The line's code and its `//` comment.
fn split_comment(line: &str) -> (&str, &str) {
    match line.find("//") {
        Some(at) => line.split_at(at),
        None => (line, ""),
    }
}

/// Calls of `from` (a name followed by `(`, not a member) renamed `to`.
fn call_renamed(text: &str, from: &str, to: &str) -> String {
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut last = 0;
    for (at, _) in text.match_indices(from) {
        let before = at.checked_sub(1).map(|i| b[i]);
        let rest = text[at + from.len()..].trim_start();
        let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_' || c == b'.';
        if before.is_some_and(ident) || !rest.starts_with('(') {
            continue;
        }
        let after = b.get(at + from.len()).copied();
        if after.is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_') {
            continue;
        }
        out.push_str(&text[last..at]);
        out.push_str(to);
        last = at + from.len();
    }
    out.push_str(&text[last..]);
    out
}

/// `a % b` with names or numbers as operands made `ml_imod(a, b)`; `None` for any other `%`.
fn integer_mod(text: &str) -> Option<String> {
    static RE: OnceLock<Regex> = OnceLock::new();
    let re = RE.get_or_init(|| {
        Regex::new(r"([A-Za-z_][\w.]*|\d+)\s*%\s*([A-Za-z_][\w.]*|\d+)").expect("pattern")
    });
    let out = re.replace_all(text, "ml_imod($1, $2)").into_owned();
    (!out.contains('%')).then_some(out)
}

/// Names declared `int` (and never as anything else) in `code`, and `host_ints`.
fn int_names(code: &str, host_ints: &BTreeSet<String>) -> BTreeSet<String> {
    static RE: OnceLock<Regex> = OnceLock::new();
    let re = RE.get_or_init(|| {
        Regex::new(
            r"\b(int|float|bool|[biu]?vec[234]|mat[234]|[A-Z]\w*)\s+([A-Za-z_]\w*)\s*[;=,)\[]",
        )
        .expect("pattern")
    });
    let (mut ints, mut others) = (host_ints.clone(), BTreeSet::new());
    for line in code.lines() {
        let text = split_comment(line).0;
        for c in re.captures_iter(text) {
            if &c[1] == "int" {
                ints.insert(c[2].to_string());
            } else {
                others.insert(c[2].to_string());
            }
        }
    }
    ints.retain(|n| !others.contains(n));
    ints
}

/// Calls of `from` whose every argument is an int (a literal, a name in `ints`, `int(…)`
/// or another integer stand-in) renamed `to`.
fn int_calls(text: &str, from: &str, to: &str, ints: &BTreeSet<String>) -> String {
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut last = 0;
    for (at, _) in text.match_indices(from) {
        let before = at.checked_sub(1).map(|i| b[i]);
        if at < last || before.is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_' || c == b'.')
        {
            continue;
        }
        let open = at + from.len();
        if b.get(open) != Some(&b'(') {
            continue;
        }
        let Some(args) = arguments(&text[open + 1..]) else {
            continue;
        };
        let int_like = |a: &str| {
            let a = a.trim();
            a.parse::<i64>().is_ok()
                || ints.contains(a)
                || (a.starts_with("int(") && a.ends_with(')'))
                || INT_FORMS
                    .iter()
                    .any(|(_, f)| a.starts_with(&format!("{f}(")))
        };
        if args.iter().all(|a| int_like(a)) {
            out.push_str(&text[last..at]);
            out.push_str(to);
            last = open;
        }
    }
    out.push_str(&text[last..]);
    out
}

/// The top-level arguments of a call whose `(` came just before `rest`.
fn arguments(rest: &str) -> Option<Vec<&str>> {
    let (mut depth, mut start, mut args) = (0i32, 0, Vec::new());
    for (i, c) in rest.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' if depth > 0 => depth -= 1,
            ')' => {
                args.push(&rest[start..i]);
                return Some(args);
            }
            ',' if depth == 0 => {
                args.push(&rest[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    None
}

/// The stand-ins `used` calls, as GLSL ES 1.00.
pub fn stand_ins(used: &BTreeSet<&'static str>) -> String {
    let mut s = String::new();
    let each = |f: &str| -> String {
        ["vec2", "vec3", "vec4"]
            .iter()
            .zip(["bvec2", "bvec3", "bvec4"])
            .map(|(v, b)| {
                let n = v[3..].parse::<usize>().unwrap_or(2);
                let parts: Vec<String> = ["x", "y", "z", "w"][..n]
                    .iter()
                    .map(|c| format!("{f}(x.{c})"))
                    .collect();
                let ret = if f.starts_with("ml_is") { b } else { v };
                format!(
                    "{ret} {f}({v} x) {{ return {ret}({}); }}\n",
                    parts.join(", ")
                )
            })
            .collect()
    };
    if used.contains("ml_round") {
        // Mesa's round, as marchlab runs it: halves go to the even neighbour.
        s.push_str("float ml_round(float x) { float r = floor(x + 0.5); return (r - x == 0.5 && mod(r, 2.0) != 0.0) ? r - 1.0 : r; }\n");
        s.push_str(&each("ml_round"));
    }
    if used.contains("ml_trunc") {
        s.push_str("float ml_trunc(float x) { return x < 0.0 ? -floor(-x) : floor(x); }\n");
        s.push_str(&each("ml_trunc"));
    }
    if used.contains("ml_isnan") {
        s.push_str("bool ml_isnan(float x) { return !(x < 0.0 || 0.0 < x || x == 0.0); }\n");
        s.push_str(&each("ml_isnan"));
    }
    if used.contains("ml_isinf") {
        // Only 0 and the infinities are their own half; NaN equals nothing.
        s.push_str("bool ml_isinf(float x) { return x != 0.0 && x * 0.5 == x; }\n");
        s.push_str(&each("ml_isinf"));
    }
    if used.contains("ml_texture") {
        // marchlab's textures repeat with their top row at v = 0; ISF hosts upload an
        // IMPORTED picture with its top row at v = 1 and clamp it.
        s.push_str("vec4 ml_texture(sampler2D s, vec2 uv) { return texture2D(s, vec2(fract(uv.x), 1.0 - fract(uv.y))); }\n");
    }
    if used.contains("ml_imod") {
        s.push_str("int ml_imod(int a, int b) { return a - b * (a / b); }\n");
    }
    let ints = [
        (
            "ml_imin",
            "int ml_imin(int a, int b) { return a < b ? a : b; }",
        ),
        (
            "ml_imax",
            "int ml_imax(int a, int b) { return a > b ? a : b; }",
        ),
        (
            "ml_iclamp",
            "int ml_iclamp(int x, int lo, int hi) { return x < lo ? lo : x > hi ? hi : x; }",
        ),
        ("ml_iabs", "int ml_iabs(int x) { return x < 0 ? -x : x; }"),
        (
            "ml_isign",
            "int ml_isign(int x) { return x < 0 ? -1 : x > 0 ? 1 : 0; }",
        ),
    ];
    for (name, code) in ints {
        if used.contains(name) {
            s.push_str(code);
            s.push('\n');
        }
    }
    s
}

#[cfg(test)]
#[path = "es1_tests.rs"]
mod tests;
