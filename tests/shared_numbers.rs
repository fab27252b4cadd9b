//! The numbers GLSL and Rust share are written once (`marchlab_scene::codes`): no shader
//! compares a view, a stop reason or a ray kind with a bare number, and every `VIEW_`,
//! `STOP_` and `TRACE_` name a shader uses is one the host defines.

use std::path::{Path, PathBuf};

use regex::Regex;

/// The text without `//` and `/* */` comments (a comment may name a number freely).
fn without_comments(text: &str) -> String {
    let block = Regex::new(r"(?s)/\*.*?\*/").expect("regex");
    let line = Regex::new(r"//[^\n]*").expect("regex");
    line.replace_all(&block.replace_all(text, ""), "")
        .into_owned()
}

/// The first argument of each call of `f` in `code` (up to its top-level comma).
fn first_arguments<'a>(code: &'a str, f: &str) -> Vec<&'a str> {
    let mut out = Vec::new();
    for (at, _) in code.match_indices(&format!("{f}(")) {
        let start = at + f.len() + 1;
        let mut depth = 0;
        let end = code[start..]
            .char_indices()
            .find(|&(_, c)| {
                match c {
                    '(' => depth += 1,
                    ')' if depth == 0 => return true,
                    ')' => depth -= 1,
                    ',' if depth == 0 => return true,
                    _ => {}
                }
                false
            })
            .map_or(code.len(), |(i, _)| start + i);
        out.push(&code[start..end]);
    }
    out
}

/// What in `text` (one GLSL file) uses a shared number bare.
fn bare_numbers(text: &str) -> Vec<String> {
    let code = without_comments(text);
    // An integer literal: digits not part of a float (`0.0`, `1e3`) or a name (`vec3`).
    let int = Regex::new(r"(^|[^\w.])\d+($|[^\w.])").expect("regex");
    let compared = Regex::new(
        r"(VIEW_MODE|gTraceKind)\s*(==|!=|<=|>=|<|>|=)\s*\d+\b|\b\d+\s*(==|!=)\s*VIEW_MODE|#define\s+VIEW_MODE\s+\d",
    )
    .expect("regex");
    let mut found: Vec<String> = compared
        .find_iter(&code)
        .map(|m| m.as_str().to_string())
        .collect();
    for f in ["traceEnd", "traceBegin"] {
        for arg in first_arguments(&code, f) {
            if int.is_match(arg) {
                found.push(format!("{f}({arg}, …)"));
            }
        }
    }
    found
}

fn glsl_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("shader folder").flatten() {
        let path = entry.path();
        if path.is_dir() {
            glsl_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "glsl") {
            out.push(path);
        }
    }
}

#[test]
fn the_checker_finds_each_kind_of_bare_number_and_passes_the_names() {
    let bad = "#if VIEW_MODE == 6\n#endif\ntraceEnd(s.hit ? 4 : STOP_FAR, t, 0.0);\ntraceBegin(4, j, ro, rd, t);\nif (gTraceKind == 2) x();\n#define VIEW_MODE 0\n";
    assert_eq!(bare_numbers(bad).len(), 5, "{:?}", bare_numbers(bad));
    let good = "#if VIEW_MODE == VIEW_LIPSCHITZ // was 6\n#endif\ntraceEnd(s.hit ? STOP_HIT : STOP_FAR, t, 1.0);\ntraceBegin(TRACE_SHADOW, j, ro, rd, t);\n/* traceEnd(3, */ float v = vec3(2.0).x;\n";
    assert_eq!(bare_numbers(good), Vec::<String>::new());
}

#[test]
fn no_shader_compares_a_shared_enumeration_with_a_bare_number() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut files = Vec::new();
    glsl_files(&root, &mut files);
    assert!(files.len() > 20, "{} shader files", files.len());
    let defined: Vec<String> = marchlab_scene::codes::shared_defines()
        .into_iter()
        .map(|(name, _)| name)
        .collect();
    let shared_name = Regex::new(r"\b(VIEW|STOP|TRACE)_[A-Z_]+\b").expect("regex");
    let mut problems = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).expect("read");
        for found in bare_numbers(&text) {
            problems.push(format!("{}: {found}", file.display()));
        }
        for name in shared_name.find_iter(&without_comments(&text)) {
            if !defined.iter().any(|d| d == name.as_str()) && name.as_str() != "VIEW_MODE" {
                problems.push(format!(
                    "{}: {} is not a shared define",
                    file.display(),
                    name.as_str()
                ));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
