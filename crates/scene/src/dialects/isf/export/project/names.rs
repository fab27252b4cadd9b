//! The names a project's passes declare, and their code rewritten to share one program:
//! the top-level functions, globals and macros each pass defines, a rename that leaves
//! member access (`.g`) alone, and a channel's reads made calls of ISF's images.

use std::collections::BTreeSet;
use std::sync::OnceLock;

use regex::Regex;

/// Shadertoy's tab name of a pass by its ISF target (None: the Image pass).
pub fn pass_name(target: Option<&str>) -> String {
    match target {
        Some(t) => format!("Buffer {}", t.trim_start_matches("buffer")),
        None => "Image".into(),
    }
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// `code` with every whole identifier `from` that is not a member (after a `.`) renamed `to`.
pub fn rename(code: &str, from: &str, to: &str) -> String {
    marchlab_shader::glsl_scan::rename_ident(code, from, to)
}

/// The macros `code` defines (`#define NAME`).
pub fn macros(code: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for line in marchlab_shader::strip_comments(code).lines() {
        let Some(rest) = line.trim_start().strip_prefix('#') else {
            continue;
        };
        let Some(rest) = rest.trim_start().strip_prefix("define") else {
            continue;
        };
        let name: String = rest
            .trim_start()
            .bytes()
            .take_while(|c| is_ident(*c))
            .map(char::from)
            .collect();
        if !name.is_empty() && !out.contains(&name) {
            out.push(name);
        }
    }
    out
}

/// The last identifier in `text`.
fn last_ident(text: &str) -> Option<String> {
    let t = text.trim_end();
    let start = t
        .char_indices()
        .rev()
        .take_while(|(_, c)| c.is_ascii_alphanumeric() || *c == '_')
        .last()
        .map(|(i, _)| i)?;
    let name = &t[start..];
    (!name.starts_with(|c: char| c.is_ascii_digit())).then(|| name.to_string())
}

/// The names declared by one top-level statement (without its `;`).
fn declared(statement: &str, out: &mut BTreeSet<String>) {
    let s = statement.trim();
    let first = s.split_whitespace().next().unwrap_or("");
    if ["precision", "uniform", "in", "out", "layout"].contains(&first) || s.is_empty() {
        return;
    }
    let mut depth = 0i32;
    let mut parts = vec![String::new()];
    for c in s.chars() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(String::new());
                continue;
            }
            _ => {}
        }
        if let Some(p) = parts.last_mut() {
            p.push(c);
        }
    }
    for (i, part) in parts.iter().enumerate() {
        let head = part.split('=').next().unwrap_or("");
        // A prototype: the name before its parameters.
        let head = match head.find('(') {
            Some(open) if i == 0 => &head[..open],
            Some(_) => continue,
            None => head.split('[').next().unwrap_or(""),
        };
        if let Some(n) = last_ident(head) {
            out.insert(n);
        }
    }
}

/// The functions, globals and structs `code` declares at the top level (its macros apart).
pub fn top_level(code: &str) -> BTreeSet<String> {
    let code = marchlab_shader::strip_comments(code);
    let code: String = code
        .lines()
        .filter(|l| !l.trim_start().starts_with('#'))
        .collect::<Vec<_>>()
        .join("\n");
    let mut out = BTreeSet::new();
    let mut statement = String::new();
    let mut depth = 0usize;
    for c in code.chars() {
        match (c, depth) {
            ('{', 0) => {
                let head = statement.trim();
                if let Some(open) = head.rfind(')').and_then(|_| head.find('(')) {
                    if let Some(n) = last_ident(&head[..open]) {
                        out.insert(n);
                    }
                } else if let Some(n) = head.strip_prefix("struct").and_then(last_ident) {
                    out.insert(n);
                }
                statement.clear();
                depth = 1;
            }
            ('{', _) => depth += 1,
            ('}', 1) => {
                depth = 0;
                // `struct S { … } s;` goes on to its variables.
                statement.clear();
            }
            ('}', _) => depth = depth.saturating_sub(1),
            (';', 0) => {
                declared(&statement, &mut out);
                statement.clear();
            }
            (_, 0) => statement.push(c),
            _ => {}
        }
    }
    out.retain(|n| n != "main" && n != "mainImage");
    out
}

fn pattern(p: &str) -> Regex {
    Regex::new(p).expect("pattern")
}

/// `code` with channel `n`'s reads made ISF's: `texture(iChannelN, uv)` a call of `reader`,
/// `texelFetch(iChannelN, p, l)` of `ml_fetch_SAMPLER` (added to `fetches`),
/// `iChannelResolution[N]` the image's size, and every other `iChannelN` the sampler.
pub fn channel_reads(
    code: &str,
    n: usize,
    reader: &str,
    sampler: &str,
    fetches: &mut BTreeSet<String>,
) -> String {
    static CACHE: OnceLock<Vec<[Regex; 3]>> = OnceLock::new();
    let res = CACHE.get_or_init(|| {
        (0..4)
            .map(|n| {
                [
                    pattern(&format!(r"\btexture\s*\(\s*iChannel{n}\s*,")),
                    pattern(&format!(r"\btexelFetch\s*\(\s*iChannel{n}\s*,")),
                    pattern(&format!(r"\biChannelResolution\s*\[\s*{n}\s*\]")),
                ]
            })
            .collect()
    });
    let Some([tex, fetch, res]) = res.get(n) else {
        return code.to_string();
    };
    let code = tex.replace_all(code, format!("{reader}(").as_str());
    if fetch.is_match(&code) {
        fetches.insert(sampler.to_string());
    }
    let code = fetch.replace_all(&code, format!("ml_fetch_{sampler}(").as_str());
    let code = res.replace_all(&code, format!("vec3(IMG_SIZE({sampler}), 1.0)").as_str());
    marchlab_shader::glsl_scan::replace_ident(&code, &format!("iChannel{n}"), sampler)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn top_level_names_are_functions_globals_and_structs() {
        let code = "#define K 2.0\nconst float PI = 3.14, TAU = 6.28;\nvec3 g[2];\nfloat hash(vec2 p);\nfloat hash(vec2 p) { float inner = 1.0; return inner; }\nstruct Hit { float d; };\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(0.0); }\nuniform float u;\n";
        let names: Vec<String> = top_level(code).into_iter().collect();
        assert_eq!(names, ["Hit", "PI", "TAU", "g", "hash"]);
        assert_eq!(macros(code), ["K"]);
    }

    #[test]
    fn hostile_code_gives_names_or_nothing_never_a_panic() {
        for code in [
            "",
            "}}}{{{",
            "float é(vec2 p) { return 1.0; }",
            "const float = ;",
            "#define\n#define é 1\nvec3 g[",
            "struct { float a; } s;",
            "float f(vec2 p",
            "void mainImage(out vec4 c, in vec2 p) {",
            ",,,;;;==",
            "uniform;in;out;precision;",
            "float a = b(c, d), e[3], 9x;",
        ] {
            let _ = top_level(code);
            let _ = macros(code);
            let _ = rename(code, "g", "g_x");
            let mut fetches = BTreeSet::new();
            let _ = channel_reads(code, 0, "r", "s", &mut fetches);
            let _ = channel_reads(code, 7, "r", "s", &mut fetches);
        }
        assert_eq!(
            top_level("float a = b(c, d), e[3], 9x;")
                .into_iter()
                .collect::<Vec<_>>(),
            ["a", "e"]
        );
    }

    #[test]
    fn a_rename_leaves_members_alone() {
        assert_eq!(
            rename("vec3 g = c.g + g; s. g; gg;", "g", "g_bufferA"),
            "vec3 g_bufferA = c.g + g_bufferA; s. g; gg;"
        );
    }

    #[test]
    fn channel_reads_become_isfs() {
        let mut fetches = BTreeSet::new();
        let code = "vec4 a = texture( iChannel0 , uv) + texelFetch(iChannel0, ivec2(p), 0);\nvec2 r = iChannelResolution[0].xy; f(iChannel0); texture(iChannel1, uv);\n";
        let got = channel_reads(code, 0, "ml_read_bufferA_lcu", "bufferA", &mut fetches);
        assert_eq!(got, "vec4 a = ml_read_bufferA_lcu( uv) + ml_fetch_bufferA( ivec2(p), 0);\nvec2 r = vec3(IMG_SIZE(bufferA), 1.0).xy; f(bufferA); texture(iChannel1, uv);\n");
        assert!(fetches.contains("bufferA"));
    }
}
