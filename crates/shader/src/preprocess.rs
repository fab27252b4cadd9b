//! A small GLSL preprocessor for what marchlab's sources use: `#define NAME [VALUE]`,
//! `#undef`, `#ifdef` / `#ifndef` / `#if EXPR` / `#elif` / `#else` / `#endif`, where EXPR has
//! `defined(X)`, `!`, `&&`, `||`, parentheses, integers, macro names and `== != < > <= >=`.
//! Lines in disabled branches become empty, so line numbers stay put. Macro *uses* in code
//! are not expanded: this serves static analysis (which functions are compiled in), not the
//! driver, which preprocesses the real source itself.

use std::collections::HashMap;

/// `source` with the lines of inactive branches blanked (directives blanked too).
pub fn active_lines(source: &str) -> String {
    resolve(source, false, &[])
}

/// `source` with its conditionals resolved: inactive branches and every directive blanked
/// but the active `#define` / `#undef` lines (code still uses the macros). What an exported
/// program keeps.
pub fn resolve_conditionals(source: &str) -> String {
    resolve(source, true, &[])
}

/// Like [`resolve_conditionals`], with `predefined` macros defined before the first line
/// (as a target compiler defines `GL_ES`).
pub fn resolve_conditionals_with(source: &str, predefined: &[(&str, &str)]) -> String {
    resolve(source, true, predefined)
}

fn resolve(source: &str, keep_defines: bool, predefined: &[(&str, &str)]) -> String {
    let mut defines: HashMap<String, String> = predefined
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    // Per nesting level: (this branch active, some branch of the group was taken, parent active).
    let mut stack: Vec<(bool, bool, bool)> = Vec::new();
    let mut out = String::with_capacity(source.len());
    for line in source.lines() {
        let t = line.trim_start();
        let active = stack.last().is_none_or(|s| s.0);
        if let Some(d) = t.strip_prefix('#') {
            let d = d.trim_start();
            let (word, rest) = d.split_once(char::is_whitespace).unwrap_or((d, ""));
            let rest = strip_comment(rest).trim();
            match word {
                "ifdef" | "ifndef" | "if" => {
                    let cond = match word {
                        "ifdef" => defines.contains_key(rest),
                        "ifndef" => !defines.contains_key(rest),
                        _ => eval(rest, &defines) != 0,
                    };
                    stack.push((active && cond, cond, active));
                }
                "elif" => {
                    if let Some(top) = stack.last_mut() {
                        let cond = !top.1 && eval(rest, &defines) != 0;
                        top.0 = top.2 && cond;
                        top.1 |= cond;
                    }
                }
                "else" => {
                    if let Some(top) = stack.last_mut() {
                        top.0 = top.2 && !top.1;
                        top.1 = true;
                    }
                }
                "endif" => {
                    stack.pop();
                }
                "define" if active => {
                    let (name, value) = rest.split_once(char::is_whitespace).unwrap_or((rest, ""));
                    let name = name.split('(').next().unwrap_or(name);
                    defines.insert(name.to_string(), value.trim().to_string());
                }
                "undef" if active => {
                    defines.remove(rest);
                }
                _ => {}
            }
            if keep_defines && active && matches!(word, "define" | "undef") {
                out.push_str(line);
            }
            out.push('\n');
            continue;
        }
        if active {
            out.push_str(line);
        }
        out.push('\n');
    }
    out
}

fn strip_comment(s: &str) -> &str {
    s.find("//").map_or(s, |i| &s[..i])
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(i64),
    Ident(String),
    Op(&'static str),
}

fn tokens(expr: &str) -> Vec<Tok> {
    let b = expr.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if c.is_ascii_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() {
            let s = i;
            while i < b.len() && b[i].is_ascii_alphanumeric() {
                i += 1;
            }
            let text = expr[s..i].trim_end_matches(['u', 'U', 'l', 'L']);
            out.push(Tok::Num(text.parse().unwrap_or(0)));
        } else if c.is_ascii_alphabetic() || c == b'_' {
            let s = i;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
            out.push(Tok::Ident(expr[s..i].to_string()));
        } else {
            let two = expr.get(i..i + 2).unwrap_or("");
            let op = ["&&", "||", "==", "!=", "<=", ">="]
                .into_iter()
                .find(|o| *o == two);
            if let Some(o) = op {
                out.push(Tok::Op(o));
                i += 2;
            } else {
                let o = ["!", "(", ")", "<", ">"]
                    .into_iter()
                    .find(|o| o.as_bytes()[0] == c);
                if let Some(o) = o {
                    out.push(Tok::Op(o));
                }
                i += 1;
            }
        }
    }
    out
}

/// Evaluate a `#if` expression (unknown names are 0, as in C).
pub fn eval(expr: &str, defines: &HashMap<String, String>) -> i64 {
    let toks = tokens(expr);
    let mut p = Parser {
        toks: &toks,
        pos: 0,
        defines,
        depth: 0,
    };
    p.or()
}

/// A define's integer value, following a define whose value is another name
/// (`#define VIEW_MODE VIEW_COLOR`); 0 for an undefined name, as the C preprocessor has it.
fn value_of(name: &str, defines: &HashMap<String, String>) -> i64 {
    let mut name = name;
    for _ in 0..16 {
        let Some(v) = defines.get(name).map(|v| v.trim()) else {
            return 0;
        };
        if let Ok(n) = v.parse::<i64>() {
            return n;
        }
        name = v;
    }
    0
}

struct Parser<'a> {
    toks: &'a [Tok],
    pos: usize,
    defines: &'a HashMap<String, String>,
    depth: u32,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos)
    }

    fn eat(&mut self, op: &str) -> bool {
        if matches!(self.peek(), Some(Tok::Op(o)) if *o == op) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn or(&mut self) -> i64 {
        let mut v = self.and();
        while self.eat("||") {
            let r = self.and();
            v = i64::from(v != 0 || r != 0);
        }
        v
    }

    fn and(&mut self) -> i64 {
        let mut v = self.cmp();
        while self.eat("&&") {
            let r = self.cmp();
            v = i64::from(v != 0 && r != 0);
        }
        v
    }

    fn cmp(&mut self) -> i64 {
        let v = self.unary();
        for (op, f) in [
            ("==", (|a, b| a == b) as fn(i64, i64) -> bool),
            ("!=", |a, b| a != b),
            ("<=", |a, b| a <= b),
            (">=", |a, b| a >= b),
            ("<", |a, b| a < b),
            (">", |a, b| a > b),
        ] {
            if self.eat(op) {
                let r = self.unary();
                return i64::from(f(v, r));
            }
        }
        v
    }

    fn unary(&mut self) -> i64 {
        self.depth += 1;
        if self.depth > 200 {
            return 0;
        }
        let v = if self.eat("!") {
            i64::from(self.unary() == 0)
        } else if self.eat("(") {
            let v = self.or();
            self.eat(")");
            v
        } else {
            match self.peek().cloned() {
                Some(Tok::Num(n)) => {
                    self.pos += 1;
                    n
                }
                Some(Tok::Ident(id)) if id == "defined" => {
                    self.pos += 1;
                    let paren = self.eat("(");
                    let v = match self.peek().cloned() {
                        Some(Tok::Ident(name)) => {
                            self.pos += 1;
                            i64::from(self.defines.contains_key(&name))
                        }
                        _ => 0,
                    };
                    if paren {
                        self.eat(")");
                    }
                    v
                }
                Some(Tok::Ident(id)) => {
                    self.pos += 1;
                    value_of(&id, self.defines)
                }
                _ => {
                    self.pos += 1;
                    0
                }
            }
        };
        self.depth -= 1;
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn branches_follow_the_defines() {
        let src = "#define A\n#define V 2\n#ifdef A\na\n#else\nnot_a\n#endif\n#if defined(B) || (defined(A) && !defined(C))\nab\n#endif\n#if V == 1\nv1\n#elif V == 2\nv2\n#else\nv3\n#endif\n#ifndef A\nx\n#endif\n";
        let out = active_lines(src);
        let kept: Vec<&str> = out.lines().filter(|l| !l.is_empty()).collect();
        assert_eq!(kept, vec!["a", "ab", "v2"]);
        assert_eq!(
            out.lines().count(),
            src.lines().count(),
            "line numbers kept"
        );
    }

    #[test]
    fn resolving_conditionals_keeps_the_active_defines_and_drops_the_rest() {
        let src =
            "#define A 1\n#ifdef A\n#define B 2\nb\n#else\n#define C 3\nc\n#endif\n#line 9 1\n";
        let out = resolve_conditionals(src);
        let kept: Vec<&str> = out.lines().filter(|l| !l.is_empty()).collect();
        assert_eq!(kept, vec!["#define A 1", "#define B 2", "b"]);
        assert_eq!(
            out.lines().count(),
            src.lines().count(),
            "line numbers kept"
        );
    }

    #[test]
    fn nested_inactive_groups_stay_inactive() {
        let src = "#ifdef NO\n#ifdef NO2\nx\n#else\ny\n#endif\n#endif\nz\n";
        let kept: Vec<String> = active_lines(src)
            .lines()
            .filter(|l| !l.is_empty())
            .map(String::from)
            .collect();
        assert_eq!(kept, vec!["z"]);
    }

    #[test]
    fn a_define_whose_value_is_a_name_compares_as_that_names_value() {
        let src = "#define VIEW_STEPS 1\n#define VIEW_NAN 5\n#define VIEW_MODE VIEW_NAN\n#if VIEW_MODE == VIEW_STEPS\nsteps\n#elif VIEW_MODE == VIEW_NAN\nnan\n#endif\n#define LOOP LOOP\n#if LOOP == 0\nundefined_is_0\n#endif\n";
        let kept: Vec<String> = active_lines(src)
            .lines()
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
            .map(String::from)
            .collect();
        assert_eq!(kept, vec!["nan", "undefined_is_0"]);
    }
}
