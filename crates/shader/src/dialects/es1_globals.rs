//! GLSL ES 1.00 globals initialised from uniforms (`vec2 center = RENDERSIZE * 0.5;`): the
//! language asks for constant initialisers, and Mesa enforces it, but WebGL's ANGLE accepts
//! them in ES 1.00 for older content and runs them at the start of `main` — so files of
//! glslCanvas, GLSL Sandbox and ISF rely on it. Here each global numeric variable's
//! initialiser moves to the opening of `main` (the declaration keeps its line, the
//! assignments go on `main`'s line), in the order declared. A scan of the text, not a parser:
//! declarations of several names at once, ones inside `#if` blocks (one of two may be the
//! live one) and files without `main` are left as they are.

const NUMERIC: &[&str] = &[
    "float", "int", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "bvec2", "bvec3",
    "bvec4", "mat2", "mat3", "mat4",
];

/// A global statement `TYPE NAME = EXPR` (no qualifier but a precision): NAME and where
/// EXPR starts after the `=`.
fn deferrable(stmt: &str) -> Option<(String, usize)> {
    let eq = top_level_eq(stmt)?;
    let head: Vec<&str> = stmt[..eq].split_whitespace().collect();
    let words: Vec<&str> = head
        .iter()
        .copied()
        .filter(|w| !matches!(*w, "highp" | "mediump" | "lowp"))
        .collect();
    match words.as_slice() {
        [ty, name]
            if NUMERIC.contains(ty)
                && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') =>
        {
            let expr = &stmt[eq + 1..];
            // `float a = 1.0, b = 2.0`: more than one name, left alone.
            let mut depth = 0i32;
            for c in expr.chars() {
                match c {
                    '(' | '[' => depth += 1,
                    ')' | ']' => depth -= 1,
                    ',' if depth == 0 => return None,
                    _ => {}
                }
            }
            Some((name.to_string(), eq + 1))
        }
        _ => None,
    }
}

/// The first `=` that is an assignment (not `==`, `<=`, `>=`, `!=`).
fn top_level_eq(stmt: &str) -> Option<usize> {
    let b = stmt.as_bytes();
    (0..b.len()).find(|&i| {
        b[i] == b'='
            && b.get(i + 1) != Some(&b'=')
            && !(i > 0 && matches!(b[i - 1], b'=' | b'<' | b'>' | b'!'))
    })
}

/// `body` with its global initialisers run at the start of `main`.
pub fn defer_global_initializers(body: &str) -> String {
    let mut out: Vec<u8> = body.as_bytes().to_vec();
    let b = body.as_bytes();
    let (mut depth, mut i, mut stmt_start) = (0i32, 0usize, 0usize);
    let mut assignments: Vec<String> = Vec::new();
    let mut main_open: Option<usize> = None;
    // Inside `#if…#endif` a declaration may be one of two: left alone.
    let mut conditional = 0i32;
    while i < b.len() {
        match b[i] {
            b'/' if matches!(b.get(i + 1), Some(b'/') | Some(b'*')) => {
                let leading = body[stmt_start..i].trim().is_empty();
                if b[i + 1] == b'/' {
                    while i < b.len() && b[i] != b'\n' {
                        i += 1;
                    }
                } else {
                    i += 2;
                    while i + 1 < b.len() && !(b[i] == b'*' && b[i + 1] == b'/') {
                        i += 1;
                    }
                    i = (i + 2).min(b.len());
                }
                // A comment before a statement is not part of it.
                if leading {
                    stmt_start = i;
                }
                continue;
            }
            b'#' if body[..i]
                .rsplit('\n')
                .next()
                .is_some_and(|l| l.trim().is_empty()) =>
            {
                let line = body[i..].lines().next().unwrap_or("");
                let word = line[1..].trim_start();
                if word.starts_with("if") {
                    conditional += 1;
                } else if word.starts_with("endif") {
                    conditional -= 1;
                }
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
                stmt_start = i;
                continue;
            }
            b'{' => {
                if depth == 0 && main_open.is_none() && is_main_header(&body[stmt_start..i]) {
                    main_open = Some(i);
                }
                depth += 1;
            }
            b'}' => {
                depth -= 1;
                if depth == 0 {
                    stmt_start = i + 1;
                }
            }
            b';' if depth == 0 => {
                let stmt = &body[stmt_start..i];
                if main_open.is_none() && conditional == 0 {
                    if let Some((name, at)) = deferrable(stmt) {
                        let expr = &stmt[at..];
                        assignments.push(format!(
                            "{name} = {};",
                            expr.split_whitespace().collect::<Vec<_>>().join(" ")
                        ));
                        // The `=` and the expression blank out; their newlines stay.
                        for c in &mut out[stmt_start + at - 1..i] {
                            if *c != b'\n' {
                                *c = b' ';
                            }
                        }
                    }
                }
                stmt_start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    let (Some(open), false) = (main_open, assignments.is_empty()) else {
        return body.to_string();
    };
    let mut text = String::from_utf8(out).unwrap_or_else(|_| body.to_string());
    text.insert_str(open + 1, &format!(" {}", assignments.join(" ")));
    text
}

fn is_main_header(s: &str) -> bool {
    let words: Vec<&str> = s
        .split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
        .filter(|w| !w.is_empty())
        .collect();
    words.as_slice() == ["void", "main"] || words.as_slice() == ["void", "main", "void"]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initialisers_move_to_mains_opening_and_every_line_stays() {
        let src = "/*{ \"INPUTS\": [] }*/ precision highp float;\nuniform vec2 RENDERSIZE;\n// the middle\nvec2 center = RENDERSIZE * 0.5;\nconst float k = 2.0;\nhighp float phase = k *\n    3.0;\nfloat plain;\nfloat f(float x) { float local = x; return local; }\nvoid main() {\n    gl_FragColor = vec4(center, phase, 1.0);\n}\n";
        let out = defer_global_initializers(src);
        assert_eq!(out.lines().count(), src.lines().count());
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(
            lines[3].split_whitespace().collect::<Vec<_>>(),
            ["vec2", "center", ";"]
        );
        assert_eq!(lines[4], "const float k = 2.0;", "a const stays");
        assert_eq!(lines[5].trim_end(), "highp float phase");
        assert_eq!(lines[6].trim(), ";");
        assert_eq!(
            lines[8],
            "float f(float x) { float local = x; return local; }"
        );
        assert_eq!(
            lines[9],
            "void main() { center = RENDERSIZE * 0.5; phase = k * 3.0;"
        );
    }

    #[test]
    fn what_is_left_alone() {
        for src in [
            "float a = 1.0, b = 2.0;\nvoid main() { gl_FragColor = vec4(a); }\n",
            "uniform float u;\nvoid main() { float x = u; gl_FragColor = vec4(x); }\n",
            "vec2 c = vec2(1.0);\n// no main\n",
            "#ifdef GL_ES\nfloat x = 1.0;\n#else\nfloat x = 2.0;\n#endif\nvoid main() { gl_FragColor = vec4(x); }\n",
            "#define K 2.0\nbool on = K >= 1.0 == true;\nvoid main() {}\n",
        ] {
            let out = defer_global_initializers(src);
            if src.contains("bool on") {
                assert!(out.contains("void main() { on = K >= 1.0 == true;}"), "{out}");
            } else {
                assert_eq!(out, src);
            }
        }
    }
}
