//! `#extension` lines go before everything that is not a preprocessor directive (GLSL ES
//! 1.00 §3.4; Mesa refuses one "in the middle of a shader"). marchlab puts declarations of
//! its own before a file (`precision highp int;`, a dialect's uniforms), so a file's
//! `#extension GL_OES_standard_derivatives : enable` — legal where it stands in the file, as
//! The Book of Shaders writes it — would follow them. Each is moved up to just after
//! `#version`, and its own line left blank, so every other line keeps its number.

/// An `#extension` line moved up, and the body line (from 0) it came from, so its errors
/// still name that line.
#[derive(Debug, PartialEq, Eq)]
pub(crate) struct Hoisted {
    pub line: String,
    pub from: usize,
}

/// The body with its `enable`/`require` `#extension` lines blanked, and those lines as they
/// go after `#version`. One inside `#if…`/`#endif` becomes `enable` (a `require` there only
/// holds where its condition does; `enable` of an extension the driver lacks is a warning);
/// one inside a `/* … */` comment is text, left where it is.
pub(crate) fn hoist(body: &str) -> (String, Vec<Hoisted>) {
    // Read with its comments taken out (their newlines kept, so the lines pair up).
    let code = crate::uniforms::strip_comments(body);
    let mut depth = 0usize;
    let mut hoisted = Vec::new();
    let mut out = Vec::new();
    for (i, (line, code)) in body.split('\n').zip(code.split('\n')).enumerate() {
        let words = directive_words(code);
        match words.first().copied() {
            Some("if" | "ifdef" | "ifndef") => depth += 1,
            Some("endif") => depth = depth.saturating_sub(1),
            Some("extension") => {
                if let Some((name, behaviour)) = extension(&words[1..]) {
                    if behaviour == "enable" || behaviour == "require" {
                        let behaviour = if depth > 0 { "enable" } else { behaviour };
                        hoisted.push(Hoisted {
                            line: format!("#extension {name} : {behaviour}"),
                            from: i,
                        });
                        out.push("");
                        continue;
                    }
                }
            }
            _ => {}
        }
        out.push(line);
    }
    (out.join("\n"), hoisted)
}

/// The words of a preprocessor line after `#` (`#  extension X:enable` → extension, X, :, enable).
fn directive_words(line: &str) -> Vec<&str> {
    let Some(rest) = line.trim_start().strip_prefix('#') else {
        return Vec::new();
    };
    rest.split(|c: char| c.is_whitespace() || c == ':')
        .filter(|w| !w.is_empty())
        .collect()
}

/// `NAME BEHAVIOUR` of an `#extension` line.
fn extension<'a>(words: &[&'a str]) -> Option<(&'a str, &'a str)> {
    match words {
        [name, behaviour] => Some((name, behaviour)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::hoist;

    #[test]
    fn extension_lines_move_up_and_leave_their_line_blank() {
        for (body, want_body, want) in [
            (
                "#extension GL_OES_standard_derivatives : enable\nvoid main() {}",
                "\nvoid main() {}",
                vec![("#extension GL_OES_standard_derivatives : enable", 0)],
            ),
            // Inside a condition: `require` there becomes `enable`.
            (
                "#ifdef GL_OES_standard_derivatives\n#extension GL_OES_standard_derivatives : require\n#endif\nx",
                "#ifdef GL_OES_standard_derivatives\n\n#endif\nx",
                vec![("#extension GL_OES_standard_derivatives : enable", 1)],
            ),
            (
                "  #  extension GL_EXT_frag_depth:require // depth\ny",
                "\ny",
                vec![("#extension GL_EXT_frag_depth : require", 0)],
            ),
            // `disable`/`warn` stay where they are; so does anything that is not one.
            (
                "#extension all : warn\n#define extension 1\nfloat extension_x;",
                "#extension all : warn\n#define extension 1\nfloat extension_x;",
                vec![],
            ),
            // Inside a block comment it is text; after the comment closes it is a line again.
            (
                "/* notes\n#extension GL_EXT_a : require\n*/ float a; /* x */\n#extension GL_EXT_b : enable",
                "/* notes\n#extension GL_EXT_a : require\n*/ float a; /* x */\n",
                vec![("#extension GL_EXT_b : enable", 3)],
            ),
            // A `/*` after `//` opens nothing.
            (
                "float b; // see /* here\n#extension GL_EXT_c : enable",
                "float b; // see /* here\n",
                vec![("#extension GL_EXT_c : enable", 1)],
            ),
        ] {
            let (body_out, hoisted) = hoist(body);
            assert_eq!(body_out, want_body, "{body}");
            let got: Vec<(&str, usize)> =
                hoisted.iter().map(|h| (h.line.as_str(), h.from)).collect();
            assert_eq!(got, want, "{body}");
            assert_eq!(body_out.split('\n').count(), body.split('\n').count());
        }
    }
}
