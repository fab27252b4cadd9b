//! What Shadertoy's compiler refuses and marchlab's accepts, found before it is written:
//! desktop-only GLSL (GLSL ES 3.00 lacks it) and `?:` choosing between structs (WebGL
//! forbids it). Each is refused at its file and line. A rough scan, as the rest of the
//! exporter; the tests compile every shipped export on glslang and in a browser.

use std::collections::BTreeSet;
use std::path::PathBuf;
use std::sync::OnceLock;

use regex::Regex;

use super::rewrite::Line;
use super::ExportError;

fn desktop_only() -> &'static Regex {
    static D: OnceLock<Regex> = OnceLock::new();
    D.get_or_init(|| {
        Regex::new(r"\b(double|dvec[234]|dmat[234](?:x[234])?|sampler1D\w*|sampler2DRect\w*|samplerBuffer|isampler1D\w*|usampler1D\w*|texture1D\w*|gl_FragData|gl_ClipDistance|gl_PrimitiveID|gl_Layer|gl_SampleID|noperspective|subroutine|interpolateAt(?:Centroid|Sample|Offset)|textureQueryLevels|bitfield(?:Extract|Insert|Reverse)|bitCount|findLSB|findMSB|fma|frexp|ldexp|uaddCarry|usubBorrow|[ui]mulExtended)\b|^\s*#\s*extension\b").expect("pattern")
    })
}

fn refused(l: &Line, what: String) -> ExportError {
    let (file, line) =
        l.at.clone()
            .unwrap_or_else(|| (PathBuf::from("<marchlab generated>"), 0));
    ExportError::Construct { file, line, what }
}

/// Refuse desktop-only constructs (in the lines as assembled, with their origins).
pub fn desktop(lines: &[Line]) -> Result<(), ExportError> {
    for l in lines.iter().filter(|l| l.at.is_some()) {
        let code = l.text.split("//").next().unwrap_or("");
        if let Some(m) = desktop_only().find(code) {
            return Err(refused(l, format!("`{}` is desktop GLSL; Shadertoy compiles GLSL ES 3.00, which does not have it: rewrite this line without it", m.as_str().trim())));
        }
    }
    Ok(())
}

/// Whether `expr` has a `?` outside every parenthesis but the ones around the whole of it
/// (`(c ? a : b)`, as a macro writes it): the whole value is a choice.
fn chooses(expr: &str) -> bool {
    let mut expr = expr.trim().trim_end_matches(';').trim();
    while let Some(inner) = enclosed(expr) {
        expr = inner.trim();
    }
    let mut depth = 0i32;
    for c in expr.chars() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            '?' if depth == 0 => return true,
            _ => {}
        }
    }
    false
}

/// `inner` when `expr` is `(inner)` with those two parentheses a pair.
fn enclosed(expr: &str) -> Option<&str> {
    let inner = expr.strip_prefix('(')?.strip_suffix(')')?;
    let mut depth = 0i32;
    for c in inner.chars() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            _ => {}
        }
        if depth < 0 {
            return None;
        }
    }
    (depth == 0).then_some(inner)
}

/// Refuse `?:` whose value is a struct: `return c ? a : b;` in a function returning a
/// struct, and `S x = c ? a : b;` (resolved lines: inactive branches are blank).
pub fn struct_choice(lines: &[Line]) -> Result<(), ExportError> {
    static P: OnceLock<(Regex, Regex, Regex)> = OnceLock::new();
    let (structs_re, header, decl) = P.get_or_init(|| {
        let re = |s: &str| Regex::new(s).expect("pattern");
        (
            re(r"^\s*struct\s+(\w+)"),
            re(r"^\s*(\w+)\s+\w+\s*\("),
            re(r"^\s*(?:const\s+)?(\w+)\s+\w+\s*=\s*(.*);"),
        )
    });
    let structs: BTreeSet<String> = lines
        .iter()
        .filter_map(|l| structs_re.captures(&l.text).map(|c| c[1].to_string()))
        .collect();
    let mut returns_struct = false;
    let mut depth = 0i32;
    for l in lines {
        let code = l.text.split("//").next().unwrap_or("");
        if depth == 0 {
            if let Some(c) = header.captures(code) {
                returns_struct = structs.contains(&c[1]);
            }
        }
        let trimmed = code.trim();
        let bad = if let Some(expr) = trimmed.strip_prefix("return ") {
            returns_struct && depth > 0 && chooses(expr)
        } else {
            decl.captures(code)
                .is_some_and(|c| structs.contains(&c[1]) && chooses(&c[2]))
        };
        if bad {
            return Err(refused(l, "`?:` choosing between structs: WebGL (and so Shadertoy) refuses it; write it as `if (c) return a; return b;`".into()));
        }
        depth += code.matches('{').count() as i32 - code.matches('}').count() as i32;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(text: &str) -> Vec<Line> {
        text.lines()
            .enumerate()
            .map(|(i, t)| Line {
                text: t.into(),
                at: Some(("s.glsl".into(), i as u32 + 1)),
            })
            .collect()
    }

    #[test]
    fn a_choice_between_structs_is_refused_and_a_choice_inside_one_is_not() {
        let ok = "struct Hit { float d; };\nHit f(Hit a, Hit b) {\n    return Hit(a.d < b.d ? a.d : b.d);\n}\nfloat g(float x) { return x > 0.0 ? x : 0.0; }\nfloat h(float x) {\n    return x > 0.0 ? x : -x;\n}\n";
        assert!(struct_choice(&lines(ok)).is_ok());
        let bad =
            "struct Hit { float d; };\nHit f(Hit a, Hit b) {\n    return a.d < b.d ? a : b;\n}\n";
        let e = struct_choice(&lines(bad)).expect_err("refused").to_string();
        assert!(
            e.starts_with("s.glsl:3: error: `?:` choosing between structs"),
            "{e}"
        );
        let decl =
            "struct Hit { float d; };\nvoid m() {\n    Hit h = true ? Hit(1.0) : Hit(2.0);\n}\n";
        assert!(struct_choice(&lines(decl))
            .expect_err("refused")
            .to_string()
            .starts_with("s.glsl:3:"));
    }
}
