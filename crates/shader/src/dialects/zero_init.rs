//! WebGL's value for what GLSL leaves undefined, for Shadertoy passes. ANGLE (so Shadertoy)
//! starts every variable declared without a value and every `out` parameter at zero, and
//! Shadertoy users rely on it without knowing (`float R; for (E *= R; R++ < 8.;)`,
//! `vec3 col; col += …`); GLSL does not promise it. Here a numeric declaration without an
//! initialiser gets `= TYPE(0)`, and a function's numeric `out` parameters are set to zero as
//! its body opens. Nothing moves to another line, so diagnostics keep their lines. Arrays and
//! structs are left as they are. A scan of the text, not a parser.

const NUMERIC: &[&str] = &[
    "float", "int", "uint", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "uvec2",
    "uvec3", "uvec4", "bvec2", "bvec3", "bvec4", "mat2", "mat3", "mat4", "mat2x2", "mat2x3",
    "mat2x4", "mat3x2", "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4",
];

fn is_ident(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The zeroing statements for a function header (`TYPE NAME(PARAMS)`), if it has any.
fn zeroing(header: &str) -> String {
    let head = header.trim_end();
    let Some(params) = head
        .strip_suffix(')')
        .and_then(|h| h.rsplit_once('('))
        .map(|(_, p)| p)
    else {
        return String::new();
    };
    let mut out = String::new();
    for param in params.split(',') {
        let words: Vec<&str> = param
            .split_whitespace()
            .filter(|w| !matches!(*w, "highp" | "mediump" | "lowp"))
            .collect();
        if let [qualifier, ty, name] = words.as_slice() {
            if *qualifier == "out" && NUMERIC.contains(ty) && is_ident(name) {
                out.push_str(&format!(" {name} = {ty}(0);"));
            }
        }
    }
    out
}

/// A declaration statement (`TYPE a, b = 1.0`, no `;`) with `= TYPE(0)` after every
/// declarator that has no value; `None` when it is no plain numeric declaration.
fn initialised(stmt: &str) -> Option<String> {
    let lead = stmt.len() - stmt.trim_start().len();
    let mut rest = stmt.trim_start();
    let mut prefix = String::new();
    for p in ["highp ", "mediump ", "lowp "] {
        if let Some(r) = rest.strip_prefix(p) {
            prefix.push_str(p);
            rest = r.trim_start();
        }
    }
    let (ty, declarators) = rest.split_once(char::is_whitespace)?;
    if !NUMERIC.contains(&ty) || declarators.contains(['(', '[', '{']) && !declarators.contains('=')
    {
        return None;
    }
    let mut parts = Vec::new();
    let mut changed = false;
    for d in split_top(declarators) {
        let name = d.trim();
        if is_ident(name) {
            parts.push(format!("{d} = {ty}(0)"));
            changed = true;
        } else if name.split('=').next().is_some_and(|n| is_ident(n.trim())) {
            parts.push(d.to_string());
        } else {
            return None;
        }
    }
    changed.then(|| format!("{}{prefix}{ty} {}", &stmt[..lead], parts.join(",")))
}

/// `text` split at the commas outside parentheses.
fn split_top(text: &str) -> Vec<&str> {
    let (mut depth, mut start, mut out) = (0i32, 0, Vec::new());
    for (i, c) in text.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&text[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&text[start..]);
    out
}

/// `body` with what GLSL leaves undefined made zero, as WebGL makes it.
pub fn zero_undefined(body: &str) -> String {
    let mut out = String::with_capacity(body.len() + 256);
    let (mut depth, mut parens) = (0i32, 0i32);
    let mut header = String::new();
    // Per open brace: whether it is a struct's body.
    let mut blocks: Vec<bool> = Vec::new();
    // Where the statement being read began in `out`, and whether it is plain code so far.
    let (mut stmt_start, mut plain) = (0usize, true);
    let mut chars = body.chars().peekable();
    let (mut line_comment, mut block_comment, mut directive, mut start_of_line) =
        (false, false, false, true);
    while let Some(c) = chars.next() {
        if line_comment || directive {
            out.push(c);
            if c == '\n' {
                line_comment = false;
                directive = false;
                start_of_line = true;
                stmt_start = out.len();
                plain = true;
            }
            continue;
        }
        if block_comment {
            out.push(c);
            if c == '*' && chars.peek() == Some(&'/') {
                out.push(chars.next().unwrap_or('/'));
                block_comment = false;
            }
            continue;
        }
        if start_of_line && c == '#' {
            directive = true;
            out.push(c);
            continue;
        }
        start_of_line = c == '\n' || (start_of_line && c.is_whitespace());
        match c {
            '/' if matches!(chars.peek(), Some('/') | Some('*')) => {
                block_comment = chars.peek() == Some(&'*');
                line_comment = !block_comment;
                plain = false;
                out.push(c);
                out.push(chars.next().unwrap_or('/'));
                continue;
            }
            '\n' => {
                out.push(c);
                if depth == 0 {
                    header.push(c);
                }
                // A statement may start on a later line; one that spans lines is left alone.
                if out[stmt_start..].trim().is_empty() {
                    stmt_start = out.len();
                } else {
                    plain = false;
                }
                continue;
            }
            '(' => parens += 1,
            ')' => parens -= 1,
            ';' if parens == 0 => {
                if plain && blocks.last() != Some(&true) {
                    if let Some(stmt) = initialised(&out[stmt_start..]) {
                        out.truncate(stmt_start);
                        out.push_str(&stmt);
                    }
                }
                out.push(c);
                header.clear();
                stmt_start = out.len();
                plain = true;
                continue;
            }
            '{' => {
                out.push(c);
                if depth == 0 {
                    out.push_str(&zeroing(&header));
                }
                // A struct's members are no variables.
                let head = out[stmt_start.min(out.len())..].trim_start();
                blocks
                    .push(head.starts_with("struct") || header.trim_start().starts_with("struct"));
                depth += 1;
                header.clear();
                stmt_start = out.len();
                plain = true;
                continue;
            }
            '}' => {
                out.push(c);
                blocks.pop();
                depth -= 1;
                header.clear();
                stmt_start = out.len();
                plain = true;
                continue;
            }
            _ => {}
        }
        if depth == 0 {
            header.push(c);
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numeric_out_parameters_are_zeroed_on_entry_and_nothing_else_moves() {
        let src = "// void f(out float x) {\nvoid f(out float x, inout vec3 y, in vec2 z,\n       out highp vec3 c) {\n    c += vec3(x);\n}\nstruct S { float a; };\nvoid g(out S s, out float a[2]) { }\nvoid mainImage(out vec4 fragColor, in vec2 fragCoord)\n{\n    fragColor += 1.0;\n}\n#define M(x) { x; }\n";
        let out = zero_undefined(src);
        assert_eq!(
            out.lines().count(),
            src.lines().count(),
            "line numbers stay"
        );
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines[0], "// void f(out float x) {");
        assert_eq!(
            lines[2],
            "       out highp vec3 c) { x = float(0); c = vec3(0);"
        );
        assert_eq!(lines[5], "struct S { float a; };");
        assert_eq!(lines[6], "void g(out S s, out float a[2]) { }");
        assert_eq!(lines[8], "{ fragColor = vec4(0);");
        assert_eq!(lines[11], "#define M(x) { x; }");
    }

    #[test]
    fn declarations_without_a_value_start_at_zero_and_others_are_untouched() {
        let src = "float g;\nuniform float u;\nvoid main() {\n    float R;\n    vec3 col, b = vec3(1.0), c;\n    highp int i;\n    float a[2];\n    S s;\n    for (float k; k < 1.0;) {}\n    float f(float);\n    float m = max(1.0, 2.0), n;\n    float p // split\n        ;\n}\n";
        let out = zero_undefined(src);
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines[0], "float g = float(0);");
        assert_eq!(lines[1], "uniform float u;");
        assert_eq!(lines[3], "    float R = float(0);");
        assert_eq!(
            lines[4],
            "    vec3 col = vec3(0), b = vec3(1.0), c = vec3(0);"
        );
        assert_eq!(lines[5], "    highp int i = int(0);");
        assert_eq!(lines[6], "    float a[2];");
        assert_eq!(lines[7], "    S s;");
        assert_eq!(lines[9], "    float f(float);");
        assert_eq!(lines[10], "    float m = max(1.0, 2.0), n = float(0);");
        assert_eq!(
            lines[11], "    float p // split",
            "a statement across lines is left alone"
        );
        assert_eq!(out.lines().count(), src.lines().count());
    }
}
