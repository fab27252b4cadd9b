//! `for` loops as GLSL ES 1.00's Appendix A allows them (WebGL1, so ISF's reference
//! renderer, enforces it): the index compared with a constant. A loop whose condition reads
//! anything else runs to a constant limit and breaks when its own condition fails; one that
//! starts at a non-constant runs a counter of its own from which its index is computed.

use std::sync::OnceLock;

use regex::Regex;

/// The most iterations a rewritten loop may run (marchlab's largest step budget is 4096).
const LIMIT: i64 = 65536;

fn loop_header() -> &'static Regex {
    static RE: OnceLock<Regex> = OnceLock::new();
    RE.get_or_init(|| {
        Regex::new(r"^(?P<lead>.*?)\bfor\s*\(\s*int\s+(?P<v>\w+)\s*=\s*(?P<init>[^;]+?)\s*;\s*(?P<cond>[^;]+?)\s*;\s*(?P<inc>[^)]+?)\s*\)\s*(?P<rest>.*)$").expect("pattern")
    })
}

/// The loop on `line` rewritten (`Ok(None)`: nothing to do); `Err` says why it cannot be.
pub fn rewrite_loop(line: &str) -> Result<Option<String>, String> {
    let Some(c) = loop_header().captures(line) else {
        return Ok(None);
    };
    let (v, init, cond, inc, rest) = (&c["v"], &c["init"], &c["cond"], &c["inc"], &c["rest"]);
    let constant = |s: &str| s.trim().parse::<i64>().is_ok();
    let step = step_of(v, inc).ok_or_else(|| format!("a loop stepping `{inc}`: write it `{v}++`, `{v}--` or `{v} += N` so GLSL ES 1.00 can bound it"))?;
    let simple =
        Regex::new(&format!(r"^{v}\s*(<|<=|>|>=|!=)\s*-?\d+$")).map_err(|e| e.to_string())?;
    if constant(init) && simple.is_match(cond.trim()) {
        return Ok(None);
    }
    let guard = format!("if (!({cond})) break;");
    let body = if let Some(after) = rest.strip_prefix('{') {
        format!("{{ {guard}{after}")
    } else if rest.trim_end().ends_with(';') && !rest.trim().is_empty() {
        format!("{{ {guard} {rest} }}")
    } else {
        return Err(
            "a loop whose body starts on the next line without `{`: put its `{` on the `for` line"
                .into(),
        );
    };
    let lead = &c["lead"];
    if constant(init) {
        let start: i64 = init.trim().parse().unwrap_or(0);
        let bound = if step > 0 {
            format!("{v} < {}", start + LIMIT)
        } else {
            format!("{v} > {}", start - LIMIT)
        };
        return Ok(Some(format!(
            "{lead}for (int {v} = {start}; {bound}; {inc}) {body}"
        )));
    }
    // A non-constant start: a counter of its own is the loop index.
    let body = body.replacen('{', &format!("{{ int {v} = ({init}) + ml_k * ({step});"), 1);
    Ok(Some(format!(
        "{lead}for (int ml_k = 0; ml_k < {LIMIT}; ml_k++) {body}"
    )))
}

/// The step of `inc` on `v`: `v++` → 1, `v -= 2` → -2.
fn step_of(v: &str, inc: &str) -> Option<i64> {
    let inc: String = inc.chars().filter(|c| !c.is_whitespace()).collect();
    if inc == format!("{v}++") || inc == format!("++{v}") {
        return Some(1);
    }
    if inc == format!("{v}--") || inc == format!("--{v}") {
        return Some(-1);
    }
    if let Some(n) = inc.strip_prefix(&format!("{v}+=")) {
        return n.parse().ok().filter(|n: &i64| *n > 0);
    }
    if let Some(n) = inc.strip_prefix(&format!("{v}-=")) {
        return n.parse::<i64>().ok().filter(|n| *n > 0).map(|n| -n);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loops_get_a_constant_bound_and_break_on_their_own_condition() {
        let cases = [
            ("for (int i = 0; i < 5; i++) {", None),
            ("    for (int i = 0; i < uMaxSteps && !s.done; i++) {", Some("    for (int i = 0; i < 65536; i++) { if (!(i < uMaxSteps && !s.done)) break;")),
            ("for (int i = 1; i <= n; ++i) {", Some("for (int i = 1; i < 65537; ++i) { if (!(i <= n)) break;")),
            ("for (int i = 9; i >= k; i--) {", Some("for (int i = 9; i > -65527; i--) { if (!(i >= k)) break;")),
            ("for (int i = begin; i <= end; ++i) d = max(d, f(i));", Some("for (int ml_k = 0; ml_k < 65536; ml_k++) { int i = (begin) + ml_k * (1); if (!(i <= end)) break; d = max(d, f(i)); }")),
        ];
        for (from, want) in cases {
            assert_eq!(
                rewrite_loop(from).expect("rewritten").as_deref(),
                want,
                "{from}"
            );
        }
        assert!(rewrite_loop("for (int i = 0; i < n; i *= 2) {").is_err());
        assert!(
            rewrite_loop("for (int i = 1; i < 64; i *= 2) {").is_err(),
            "a constant bound, a step WebGL1 refuses"
        );
        assert!(
            rewrite_loop("for (int i = 0; i < n; i++)").is_err(),
            "a body on the next line"
        );
    }
}
