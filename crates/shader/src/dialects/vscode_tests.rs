#![allow(clippy::unwrap_used)]

use super::*;

#[test]
fn directives_are_read_with_their_lines() {
    let text = "#include \"common.glsl\"\n#iChannel0 \"file://./tex.png\"\n#iChannel1 \"self\"\n#iChannel2 \"file://buffer_a.glsl\" // a pass\n#iChannel0::MinFilter \"Nearest\"\n#iChannel0::WrapMode \"Repeat\"\n#iKeyboard\n#StrictCompatibility\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(0.0); }\n";
    let d = directives(text).unwrap();
    assert_eq!(
        d,
        vec![
            (
                2,
                Directive::Channel {
                    index: 0,
                    source: Source::File("./tex.png".into())
                }
            ),
            (
                3,
                Directive::Channel {
                    index: 1,
                    source: Source::Itself
                }
            ),
            (
                4,
                Directive::Channel {
                    index: 2,
                    source: Source::File("buffer_a.glsl".into())
                }
            ),
            (
                5,
                Directive::Parameter {
                    index: 0,
                    name: "MinFilter".into(),
                    value: "Nearest".into()
                }
            ),
            (
                6,
                Directive::Parameter {
                    index: 0,
                    name: "WrapMode".into(),
                    value: "Repeat".into()
                }
            ),
            (7, Directive::Keyboard),
            (8, Directive::Strict),
        ]
    );
}

#[test]
fn uniforms_become_annotated_declarations_on_their_own_line() {
    for (line, want) in [
        (
            "#iUniform float speed = 1.0 in { 0.0, 4.0 }",
            "uniform float speed = 1.0; // @slider(0.0, 4.0)",
        ),
        ("#iUniform float gain = 2", "uniform float gain = 2.0;"),
        (
            "#iUniform int count = 3 in { 1, 8 } step 1",
            "uniform int count = 3; // @slider(1, 8)",
        ),
        (
            "#iUniform vec2 at = vec2(0.25, 0.5) in [ vec2(0.0, 0.0), vec2(1.0, 2.0) ]",
            "uniform vec2 at = vec2(0.25, 0.5); // @slider(0.0, 2.0)",
        ),
        (
            "#iUniform vec3 tint = { 1.0, 0.5, 0.0 }",
            "uniform vec3 tint = vec3(1.0, 0.5, 0.0);",
        ),
        (
            "#iUniform color3 sky = color3(0.2, 0.4, 0.9)",
            "uniform vec3 sky = vec3(0.2, 0.4, 0.9); // @color",
        ),
        ("#iUniform float free", "uniform float free = 0.0;"),
        (
            "#iUniform vec4 v = 0.5 in { -1.0, 1.0 }",
            "uniform vec4 v = vec4(0.5, 0.5, 0.5, 0.5); // @slider(-1.0, 1.0)",
        ),
    ] {
        assert_eq!(rewrite_line(line).as_deref(), Some(want), "{line}");
    }
    assert_eq!(rewrite_line("#iChannel0 \"self\"").as_deref(), Some(""));
    assert_eq!(rewrite_line("  float x = 1.0;"), None);
    assert_eq!(rewrite_line("#include \"a.glsl\""), None);
    let keys = rewrite_line("#iKeyboard").unwrap();
    assert!(
        !keys.contains('\n')
            && keys.contains("bool isKeyReleased(int k)")
            && keys.contains("Key_A = 65")
    );
}

#[test]
fn broken_directives_say_what_to_write_at_their_line() {
    for (text, line, says) in [
        ("\n#iChannel7 \"file://a.png\"", 2, "iChannel0..3"),
        ("#iChannel0 \"https://x.org/a.png\"", 1, "reads no network"),
        (
            "#iChannel0 file://a.png",
            1,
            "write #iChannel0 \"file://FILE\"",
        ),
        ("#iChannel0 \"file://\"", 1, "the file is missing"),
        (
            "#iChannel1::MinFilter \"Blurry\"",
            1,
            "MinFilter is one of Nearest, Linear",
        ),
        (
            "#iChannel1::Anisotropy \"4\"",
            1,
            "MinFilter, MagFilter and WrapMode",
        ),
        ("#iChannel1::Type \"CubeMap\"", 1, "cube maps"),
        ("#iChannelX \"self\"", 1, "write #iChannel0..3"),
        ("#iUniform mat3 m", 1, "`mat3` is not a type"),
        ("#iUniform float", 1, "the name is missing"),
        ("#iUniform float s = abc", 1, "`abc` is not a value"),
        (
            "#iUniform float s = 1 in 0, 1",
            1,
            "written in { MIN, MAX }",
        ),
        ("#iUniform float s = 1 in { 0 }", 1, "two values"),
        (
            "#iUniform float s = 1 wobble",
            1,
            "`wobble` is not understood",
        ),
        ("#iVertex \"file://v.glsl\"", 1, "#iVertex"),
        ("#iFirstPersonControls", 1, "#iFirstPersonControls"),
    ] {
        let e = directives(text).expect_err(text);
        assert_eq!(e.line, line, "{text}");
        assert!(e.message.contains(says), "{text}: {}", e.message);
    }
}

#[test]
fn hostile_lines_are_errors_or_nothing_never_a_panic() {
    for line in [
        "#iChannel",
        "#iChannel0",
        "#iChannel0::",
        "#iChannel0::MinFilter",
        "#iChannel0 \"",
        "#iChannel0 \"é€\"",
        "#iChannel99999999999999999999 \"self\"",
        "#iUniform",
        "#iUniform float é = 1",
        "#iUniform float s = vec2(",
        "#iUniform float s = 1 in {",
        "#iUniform float s = 1 in { é, 2 }",
        "#iUniform vec3 s = { 1, 2, 3 } in [ 0, 1 ] step",
        "#iKeyboard // é",
        "#iUniform float s = 1e999 in { -1e999, 1e999 }",
    ] {
        let _ = directives(line);
        let _ = rewrite_line(line);
    }
    let _ = crate::dialects::es1_globals::defer_global_initializers(
        "vec2 é = vec2(1.0);\nvoid main() { /* unclosed",
    );
    let _ = crate::dialects::isf::expand_img_size("IMG_SIZE(é) IMG_SIZE( IMG_SIZE");
    let none = |_: &str| None;
    for expr in [
        "",
        "(",
        ")",
        "$",
        "$é",
        "é",
        "1/",
        "--1",
        "max()",
        "floor(1,2)",
    ] {
        let _ = crate::dialects::isf_passes::eval(expr, [1, 1], &none);
    }
}
