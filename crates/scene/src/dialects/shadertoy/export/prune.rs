//! Only what the program reaches: every function that `mainImage` (or a global, a macro)
//! calls, directly or through others, is kept; the rest of the library goes, with the
//! comment lines right above it. A rough line scan of top-level definitions, not a parser.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::OnceLock;

use regex::Regex;

use super::rewrite::Line;

/// A top-level function definition: its name and lines (comment lines above included).
#[derive(Debug, PartialEq)]
struct Span {
    name: String,
    first: usize,
    last: usize,
}

fn header() -> &'static Regex {
    static H: OnceLock<Regex> = OnceLock::new();
    H.get_or_init(|| {
        Regex::new(r"^\s*(?:(?:highp|mediump|lowp|const|in|out|inout)\s+)*(?P<ty>[A-Za-z_]\w*)\s+(?P<name>[A-Za-z_]\w*)\s*\(").expect("pattern")
    })
}

fn calls() -> &'static Regex {
    static C: OnceLock<Regex> = OnceLock::new();
    C.get_or_init(|| Regex::new(r"\b([A-Za-z_]\w*)\s*\(").expect("pattern"))
}

/// Each line's code with comments removed (block comments may span lines).
fn code_lines(lines: &[Line]) -> Vec<String> {
    let mut in_block = false;
    lines
        .iter()
        .map(|l| {
            let mut code = String::new();
            let mut rest = l.text.as_str();
            loop {
                if in_block {
                    match rest.find("*/") {
                        Some(e) => {
                            rest = &rest[e + 2..];
                            in_block = false;
                        }
                        None => break,
                    }
                } else {
                    let line_c = rest.find("//");
                    let block_c = rest.find("/*");
                    match (line_c, block_c) {
                        (Some(a), Some(b)) if b < a => {
                            code.push_str(&rest[..b]);
                            rest = &rest[b + 2..];
                            in_block = true;
                        }
                        (None, Some(b)) => {
                            code.push_str(&rest[..b]);
                            rest = &rest[b + 2..];
                            in_block = true;
                        }
                        (Some(a), _) => {
                            code.push_str(&rest[..a]);
                            break;
                        }
                        (None, None) => {
                            code.push_str(rest);
                            break;
                        }
                    }
                }
            }
            code
        })
        .collect()
}

fn spans(lines: &[Line], code: &[String]) -> Vec<Span> {
    let mut out = Vec::new();
    let mut depth = 0i64;
    let mut open: Option<(String, usize)> = None;
    for (i, c) in code.iter().enumerate() {
        if depth == 0 && open.is_none() {
            if let Some(h) = header().captures(c) {
                if !matches!(
                    &h["ty"],
                    "return" | "else" | "struct" | "if" | "while" | "for"
                ) {
                    open = Some((h["name"].to_string(), i));
                }
            }
        }
        let mut opened = false;
        for ch in c.chars() {
            match ch {
                '{' => {
                    depth += 1;
                    opened = true;
                }
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        if let Some((name, start)) = open.take() {
                            let mut first = start;
                            while first > 0 && lines[first - 1].text.trim_start().starts_with("//")
                            {
                                first -= 1;
                            }
                            out.push(Span {
                                name,
                                first,
                                last: i,
                            });
                        }
                    }
                }
                ';' if depth == 0 && !opened => {
                    open = None; // a prototype or a global initialiser
                }
                _ => {}
            }
        }
    }
    out
}

/// Blank every function `roots` do not reach; the names kept.
pub fn prune(lines: &mut [Line], roots: &[&str]) -> BTreeSet<String> {
    let code = code_lines(lines);
    let spans = spans(lines, &code);
    let mut inside = vec![false; lines.len()];
    let mut bodies: BTreeMap<&str, Vec<&Span>> = BTreeMap::new();
    for s in &spans {
        inside[s.first..=s.last].iter_mut().for_each(|b| *b = true);
        bodies.entry(s.name.as_str()).or_default().push(s);
    }
    let called = |text: &str| -> Vec<String> {
        calls()
            .captures_iter(text)
            .map(|c| c[1].to_string())
            .collect()
    };
    let mut todo: Vec<String> = roots.iter().map(|r| r.to_string()).collect();
    // Globals and macros may call functions too.
    for (i, c) in code.iter().enumerate() {
        if !inside[i] {
            todo.extend(called(c));
        }
    }
    let mut kept = BTreeSet::new();
    while let Some(name) = todo.pop() {
        if !bodies.contains_key(name.as_str()) || !kept.insert(name.clone()) {
            continue;
        }
        for s in &bodies[name.as_str()] {
            for c in &code[s.first..=s.last] {
                todo.extend(called(c).into_iter().filter(|n| *n != name));
            }
        }
    }
    for s in spans.iter().filter(|s| !kept.contains(&s.name)) {
        for l in &mut lines[s.first..=s.last] {
            l.text.clear();
            l.at = None;
        }
    }
    kept
}

/// Blank the host's shared `#define`s (`VIEW_*`, `STOP_*`, `TRACE_*`, `VIEW_MODE`) that no
/// other line names: an exported pass keeps only the numbers its code still compares.
pub fn drop_unused_shared_defines(lines: &mut [Line]) {
    let mut names: BTreeSet<String> = crate::codes::shared_defines()
        .into_iter()
        .map(|(n, _)| n)
        .collect();
    names.insert("VIEW_MODE".into());
    let defined = |text: &str| -> Option<String> {
        let rest = text.trim_start().strip_prefix('#')?.trim_start();
        let name = rest.strip_prefix("define")?.split_whitespace().next()?;
        Some(name.to_string())
    };
    let word = |text: &str, name: &str| {
        text.match_indices(name).any(|(i, _)| {
            let before = text[..i].chars().next_back();
            let after = text[i + name.len()..].chars().next();
            let ident = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
            !ident(before) && !ident(after)
        })
    };
    // A define may only be named by another (`VIEW_MODE VIEW_COLOR`): repeat until none goes.
    loop {
        let unused: Vec<usize> = (0..lines.len())
            .filter(|&i| {
                defined(&lines[i].text).is_some_and(|n| {
                    names.contains(&n)
                        && !lines.iter().enumerate().any(|(j, l)| {
                            let code = l.text.split("//").next().unwrap_or("");
                            j != i && word(code, &n)
                        })
                })
            })
            .collect();
        if unused.is_empty() {
            return;
        }
        for i in unused {
            lines[i].text.clear();
            lines[i].at = None;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hosts_defines_go_unless_the_code_still_names_them() {
        let mut l = lines("#define VIEW_COLOR 0\n#define VIEW_MODE VIEW_COLOR\n#define STOP_HIT 1\n#define STOP_FAR 2\n#define MINE 3\nint f() { return STOP_HIT + MINE; }\n");
        drop_unused_shared_defines(&mut l);
        let kept: Vec<&str> = l
            .iter()
            .map(|l| l.text.as_str())
            .filter(|t| !t.is_empty())
            .collect();
        assert_eq!(
            kept,
            [
                "#define STOP_HIT 1",
                "#define MINE 3",
                "int f() { return STOP_HIT + MINE; }"
            ]
        );
    }

    fn lines(text: &str) -> Vec<Line> {
        text.lines()
            .map(|t| Line {
                text: t.to_string(),
                at: None,
            })
            .collect()
    }

    #[test]
    fn unreached_functions_go_with_their_comments_and_reached_ones_stay() {
        let mut l = lines("// used by b\nfloat a(float x) { return x; }\n/* block */ float unused(float x) {\n    return a(x);\n}\n#define M(x) c(x)\nfloat c(float x) { return x; }\n// entry\nvoid mainImage(out vec4 o, in vec2 f) {\n    o = vec4(b(1.0), M(2.0));\n}\nfloat b(float y)\n{\n    return a(y);\n}\nfloat proto(float);\n");
        let kept = prune(&mut l, &["mainImage"]);
        let names: Vec<&str> = kept.iter().map(String::as_str).collect();
        assert_eq!(names, ["a", "b", "c", "mainImage"]);
        let text: Vec<&str> = l
            .iter()
            .map(|l| l.text.as_str())
            .filter(|t| !t.is_empty())
            .collect();
        assert!(
            !text
                .iter()
                .any(|t| t.contains("unused") || t.contains("return a(x)")),
            "{text:?}"
        );
        assert!(
            text.contains(&"// used by b") && text.contains(&"float proto(float);"),
            "{text:?}"
        );
    }
}
