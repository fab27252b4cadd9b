//! GLSL ES 3.00 no longer has ES 1.00's texture built-ins (`texture2D`, `textureCube`, …),
//! so a Shadertoy pass may define functions of those names — WebGL2 compiles them. A
//! desktop driver keeps the old built-ins in its ES 3.00 front end and refuses the
//! redefinition; a pass that defines one gets it renamed, every use with it, at the same
//! lines and columns but the name's own length.

use std::sync::OnceLock;

use regex::Regex;

/// The ES 1.00-only built-ins a driver may still know in ES 3.00.
const ES1_ONLY: &[&str] = &[
    "texture2D",
    "texture2DLod",
    "texture2DProj",
    "texture2DProjLod",
    "textureCube",
    "textureCubeLod",
    "texture2DLodEXT",
    "texture2DProjLodEXT",
    "textureCubeLodEXT",
    "texture2DGradEXT",
    "texture2DProjGradEXT",
    "textureCubeGradEXT",
    "shadow2D",
    "shadow2DProj",
    "shadow2DEXT",
    "shadow2DProjEXT",
];

/// The prefix a renamed function gets.
pub const RENAMED_PREFIX: &str = "marchlab_es1_";

/// `body` with each ES 1.00-only built-in that it defines as a function renamed.
pub fn rename_shadowing(body: &str) -> String {
    static DEF: OnceLock<Regex> = OnceLock::new();
    let def = DEF.get_or_init(|| {
        Regex::new(r"(?m)^[ \t]*(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*\(").expect("pattern")
    });
    let code = crate::uniforms::strip_comments(body);
    // `return texture2D(…)` is a call, not a definition.
    let keyword = |w: &str| ["return", "else", "case", "in", "out", "inout", "const"].contains(&w);
    let defined: Vec<&str> = ES1_ONLY
        .iter()
        .copied()
        .filter(|name| {
            def.captures_iter(&code)
                .any(|c| &c[2] == *name && !keyword(&c[1]))
        })
        .collect();
    let mut out = body.to_string();
    for name in defined {
        out = crate::glsl_scan::replace_ident(&out, name, &format!("{RENAMED_PREFIX}{name}"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_defined_es1_name_is_renamed_with_its_uses_and_an_undefined_one_is_not() {
        let body = "vec4 textureCube(vec2 p) { return vec4(p, 0.0, 1.0); }\nvoid mainImage(out vec4 o, in vec2 u) {\n    o = textureCube(u) + texture2D(iChannel0, u) + vec4(my_textureCube);\n}\n";
        let got = rename_shadowing(body);
        assert!(
            got.starts_with("vec4 marchlab_es1_textureCube(vec2 p)"),
            "{got}"
        );
        assert!(
            got.contains(
                "o = marchlab_es1_textureCube(u) + texture2D(iChannel0, u) + vec4(my_textureCube);"
            ),
            "{got}"
        );
        assert_eq!(got.lines().count(), body.lines().count());
        let untouched = "void f() { texture2D(iChannel0, vec2(0.0)); }\n// vec4 textureCube(vec2 p) in a comment\nvec4 g() {\n    return textureCube(iChannel1, vec3(1.0));\n}\n";
        assert_eq!(rename_shadowing(untouched), untouched);
    }
}
