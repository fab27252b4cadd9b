//! Rough scans of GLSL text (comments stripped): which identifiers, uniforms and
//! functions a source mentions. Enough to decide how to wrap it, not a parser.

use std::collections::BTreeSet;

/// Whether the identifier `name` occurs in `src` (comments stripped).
pub fn mentions_ident(src: &str, name: &str) -> bool {
    let code = crate::uniforms::strip_comments(src);
    let bytes = code.as_bytes();
    code.match_indices(name).any(|(at, _)| {
        let before = at.checked_sub(1).map(|i| bytes[i]);
        let after = bytes.get(at + name.len()).copied();
        !before.is_some_and(is_ident) && !after.is_some_and(is_ident)
    })
}

/// `text` with every whole-word `from` (not part of a longer identifier) replaced by `to`.
pub fn replace_ident(text: &str, from: &str, to: &str) -> String {
    replace_whole(text, from, to, false)
}

/// [`replace_ident`] leaving members alone: `from` right after a `.` (a swizzle such as
/// `c.g`, a struct field) is not the name.
pub fn rename_ident(text: &str, from: &str, to: &str) -> String {
    replace_whole(text, from, to, true)
}

fn replace_whole(text: &str, from: &str, to: &str, skip_members: bool) -> String {
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut last = 0;
    for (at, _) in text.match_indices(from) {
        let before = at.checked_sub(1).map(|i| b[i]);
        let after = b.get(at + from.len()).copied();
        if before.is_some_and(is_ident) || after.is_some_and(is_ident) {
            continue;
        }
        if skip_members && text[..at].trim_end().ends_with('.') {
            continue;
        }
        out.push_str(&text[last..at]);
        out.push_str(to);
        last = at + from.len();
    }
    out.push_str(&text[last..]);
    out
}

/// Names of the uniforms `src` declares (`uniform TYPE a, b[2] = …;`).
pub(crate) fn declared_uniforms(src: &str) -> BTreeSet<String> {
    let code = crate::uniforms::strip_comments(src);
    let mut out = BTreeSet::new();
    let mut rest = code.as_str();
    while let Some(at) = rest.find("uniform") {
        let boundary = at == 0 || !is_ident(rest.as_bytes()[at - 1]);
        rest = &rest[at + "uniform".len()..];
        if !boundary || !rest.starts_with(char::is_whitespace) {
            continue;
        }
        let decl = rest.split(';').next().unwrap_or("");
        for (i, part) in decl.split(',').enumerate() {
            let part = part.split(['=', '[']).next().unwrap_or("");
            let words: Vec<&str> = part.split_whitespace().collect();
            let name = if i == 0 { words.last() } else { words.first() };
            if let Some(n) = name {
                out.insert((*n).to_string());
            }
        }
    }
    out
}

/// Whether `src` defines a function `void NAME(` (comments stripped, roughly).
pub fn defines_fn(src: &str, name: &str) -> bool {
    let code = crate::uniforms::strip_comments(src);
    let mut rest = code.as_str();
    while let Some(pos) = rest.find("void") {
        let after = rest[pos + 4..].trim_start();
        let boundary = pos == 0 || !is_ident(rest.as_bytes()[pos - 1]);
        if boundary {
            if let Some(tail) = after.strip_prefix(name) {
                if tail.trim_start().starts_with('(') {
                    return true;
                }
            }
        }
        rest = &rest[pos + 4..];
    }
    false
}

pub(crate) fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}
