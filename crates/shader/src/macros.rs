//! A small `#define` expander for scans that must see what a macro hides (a `?:` between
//! structs written as `PICK(a, b)`): object-like and function-like macros on one line,
//! expanded line by line in order, a macro never inside itself. Not a full preprocessor:
//! the driver's is the one that compiles; this only lets text scans look through macros.

use std::collections::HashMap;

struct Macro {
    params: Option<Vec<String>>,
    body: String,
}

/// `lines` with every macro defined above a line expanded in it; `#` lines stay as they are.
pub fn expand_lines(lines: &[&str]) -> Vec<String> {
    let mut macros: HashMap<String, Macro> = HashMap::new();
    let mut out = Vec::with_capacity(lines.len());
    for line in lines {
        let trimmed = line.trim_start();
        if let Some(rest) = trimmed.strip_prefix('#') {
            let rest = rest.trim_start();
            if let Some(def) = rest.strip_prefix("define") {
                if let Some((name, m)) = parse_define(def) {
                    macros.insert(name, m);
                }
            } else if let Some(name) = rest.strip_prefix("undef") {
                macros.remove(name.trim());
            }
            out.push(line.to_string());
            continue;
        }
        out.push(expand(line, &macros, &mut Vec::new()));
    }
    out
}

fn parse_define(def: &str) -> Option<(String, Macro)> {
    if !def.starts_with([' ', '\t']) {
        return None;
    }
    let def = def.trim_start();
    let end = def
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(def.len());
    let name = def[..end].to_string();
    if name.is_empty() {
        return None;
    }
    let rest = &def[end..];
    if let Some(params) = rest.strip_prefix('(') {
        let close = params.find(')')?;
        let params: Vec<String> = params[..close]
            .split(',')
            .map(|p| p.trim().to_string())
            .filter(|p| !p.is_empty())
            .collect();
        let body = params_body(&rest[close + 2..]);
        return Some((
            name,
            Macro {
                params: Some(params),
                body,
            },
        ));
    }
    Some((
        name,
        Macro {
            params: None,
            body: params_body(rest),
        },
    ))
}

fn params_body(s: &str) -> String {
    s.split("//").next().unwrap_or("").trim().to_string()
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// `text` with macros expanded; `active` holds the macros being expanded (not again).
fn expand(text: &str, macros: &HashMap<String, Macro>, active: &mut Vec<String>) -> String {
    if active.len() > 16 {
        return text.to_string();
    }
    let mut out = String::new();
    let mut rest = text;
    while let Some(start) = rest.find(|c: char| is_ident(c)) {
        out.push_str(&rest[..start]);
        let after = &rest[start..];
        let end = after.find(|c: char| !is_ident(c)).unwrap_or(after.len());
        let word = &after[..end];
        rest = &after[end..];
        let Some(m) = macros
            .get(word)
            .filter(|_| !active.iter().any(|a| a == word))
        else {
            out.push_str(word);
            continue;
        };
        let body = match &m.params {
            None => m.body.clone(),
            Some(params) => match call_args(rest) {
                Some((args, used)) => {
                    rest = &rest[used..];
                    substitute(&m.body, params, &args)
                }
                None => {
                    out.push_str(word);
                    continue;
                }
            },
        };
        active.push(word.to_string());
        out.push_str(&expand(&body, macros, active));
        active.pop();
    }
    out.push_str(rest);
    out
}

/// The arguments of a call starting at `s` (`(a, f(b, c))`) and the bytes it took.
fn call_args(s: &str) -> Option<(Vec<String>, usize)> {
    let lead = s.len() - s.trim_start().len();
    let body = s[lead..].strip_prefix('(')?;
    let mut depth = 0;
    let mut args = Vec::new();
    let mut current = String::new();
    for (i, c) in body.char_indices() {
        match c {
            '(' => depth += 1,
            ')' if depth == 0 => {
                args.push(current.trim().to_string());
                return Some((args, lead + 1 + i + 1));
            }
            ')' => depth -= 1,
            ',' if depth == 0 => {
                args.push(std::mem::take(&mut current).trim().to_string());
                continue;
            }
            _ => {}
        }
        current.push(c);
    }
    None
}

fn substitute(body: &str, params: &[String], args: &[String]) -> String {
    let mut out = String::new();
    let mut rest = body;
    while let Some(start) = rest.find(|c: char| is_ident(c)) {
        out.push_str(&rest[..start]);
        let after = &rest[start..];
        let end = after.find(|c: char| !is_ident(c)).unwrap_or(after.len());
        let word = &after[..end];
        match params.iter().position(|p| p == word) {
            Some(i) => out.push_str(args.get(i).map_or("", String::as_str)),
            None => out.push_str(word),
        }
        rest = &after[end..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn object_and_function_macros_expand_below_their_definition_and_never_in_themselves() {
        let lines = [
            "x = PICK(a, b);",
            "#define PICK(a, b) (a.d < b.d ? a : b)",
            "#define N 4",
            "#define SELF SELF + 1",
            "return PICK(f(p, q), h) + N;",
            "y = SELF;",
            "#undef N",
            "z = N; PICK;",
        ];
        let got = expand_lines(&lines);
        assert_eq!(got[0], "x = PICK(a, b);");
        assert_eq!(got[4], "return (f(p, q).d < h.d ? f(p, q) : h) + 4;");
        assert_eq!(got[5], "y = SELF + 1;");
        assert_eq!(got[7], "z = N; PICK;");
    }
}
