//! How many copies of a function the driver compiles. GLSL has no recursion and drivers
//! (Mesa among them) inline every call, so a function is compiled once per path of call
//! sites from `main`. `bench-compile` reports this for the scene SDF (`sceneObjects`): the
//! number that compile time grows with.

use std::collections::HashMap;

use super::preprocess::active_lines;
use super::uniforms::strip_comments;

/// Functions of one program and the call sites in each body.
#[derive(Debug, Default)]
pub struct CallGraph {
    /// Function name (overloads merged) → callee name → number of call sites.
    calls: HashMap<String, HashMap<String, u64>>,
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// The identifier that ends right before byte `end` (skipping spaces).
fn ident_before(code: &str, end: usize) -> Option<&str> {
    let b = code.as_bytes();
    let mut e = end;
    while e > 0 && b[e - 1].is_ascii_whitespace() {
        e -= 1;
    }
    let mut s = e;
    while s > 0 && is_ident(b[s - 1]) {
        s -= 1;
    }
    (s < e).then(|| &code[s..e])
}

impl CallGraph {
    /// Build from an assembled source (preprocessor branches and comments honoured).
    pub fn of(source: &str) -> Self {
        let code = strip_comments(&active_lines(source));
        let b = code.as_bytes();
        let mut g = Self::default();
        let mut i = 0;
        while i < b.len() {
            if b[i] != b'{' {
                i += 1;
                continue;
            }
            let end = matching_brace(b, i);
            // `NAME(params) {`: the last `)` before the brace closes the parameter list.
            let head = code[..i].trim_end();
            if head.ends_with(')') {
                if let Some(open) = matching_paren_back(head.as_bytes(), head.len() - 1) {
                    if let Some(name) = ident_before(head, open) {
                        let body = &code[i..end];
                        let callees = g.calls.entry(name.to_string()).or_default();
                        for (callee, n) in calls_in(body) {
                            *callees.entry(callee).or_default() += n;
                        }
                    }
                }
            }
            i = end + 1;
        }
        let defined: Vec<String> = g.calls.keys().cloned().collect();
        for callees in g.calls.values_mut() {
            callees.retain(|c, _| defined.contains(c));
        }
        g
    }

    /// Copies of `name` compiled into `main` (0 when unreachable or absent).
    pub fn copies(&self, name: &str) -> u64 {
        let mut memo = HashMap::new();
        self.copies_from("main", name, &mut memo, 0)
    }

    /// How many inlined copies of `target` one copy of `f` contains.
    fn copies_from(
        &self,
        f: &str,
        target: &str,
        memo: &mut HashMap<String, u64>,
        depth: u32,
    ) -> u64 {
        if f == target {
            return 1;
        }
        if let Some(v) = memo.get(f) {
            return *v;
        }
        if depth > 256 {
            return 0;
        }
        let v = self.calls.get(f).map_or(0, |callees| {
            callees
                .iter()
                .map(|(c, n)| n.saturating_mul(self.copies_from(c, target, memo, depth + 1)))
                .fold(0u64, u64::saturating_add)
        });
        memo.insert(f.to_string(), v);
        v
    }
}

fn matching_brace(b: &[u8], open: usize) -> usize {
    let mut depth = 0i64;
    for (k, c) in b.iter().enumerate().skip(open) {
        match c {
            b'{' => depth += 1,
            b'}' => {
                depth -= 1;
                if depth == 0 {
                    return k;
                }
            }
            _ => {}
        }
    }
    b.len().saturating_sub(1)
}

fn matching_paren_back(b: &[u8], close: usize) -> Option<usize> {
    let mut depth = 0i64;
    for k in (0..=close).rev() {
        match b[k] {
            b')' => depth += 1,
            b'(' => {
                depth -= 1;
                if depth == 0 {
                    return Some(k);
                }
            }
            b';' | b'}' => return None,
            _ => {}
        }
    }
    None
}

/// `name(` occurrences in a body, by name.
fn calls_in(body: &str) -> HashMap<String, u64> {
    let b = body.as_bytes();
    let mut out: HashMap<String, u64> = HashMap::new();
    for (k, c) in b.iter().enumerate() {
        if *c == b'(' {
            if let Some(name) = ident_before(body, k) {
                if !name.as_bytes()[0].is_ascii_digit() {
                    *out.entry(name.to_string()).or_default() += 1;
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn copies_multiply_along_call_paths() {
        let src = "float f(vec3 p) { return p.x; }\n\
                   float g(vec3 p) { return f(p) + f(p + 1.0); }\n\
                   float h(vec3 p) {\n#ifdef NO\n return g(p) + f(p);\n#else\n return g(p);\n#endif\n}\n\
                   // f(p) in a comment\n\
                   struct S { float x; };\n\
                   void main() { float a = g(vec3(0)) + h(vec3(1)); for (int i = 0; i < 4; i++) a += f(vec3(i)); }\n";
        let g = CallGraph::of(src);
        // main: g (2 f) + h -> g (2 f) + the loop's f: 5 copies.
        assert_eq!(g.copies("f"), 5);
        assert_eq!(g.copies("g"), 2);
        assert_eq!(g.copies("nothing"), 0);
    }
}
