use super::*;

#[test]
fn inputs_become_annotated_uniforms() {
    let text = r#"/*{
  "ISFVSN": "2",
  "INPUTS": [
    { "NAME": "level", "TYPE": "float", "DEFAULT": 0.5, "MIN": 0, "MAX": 2 },
    { "NAME": "free", "TYPE": "float" },
    { "NAME": "on", "TYPE": "bool", "DEFAULT": true },
    { "NAME": "flash", "TYPE": "event" },
    { "NAME": "mode", "TYPE": "long", "VALUES": [0, 1, 2], "LABELS": ["a", "b", "c"], "DEFAULT": 1 },
    { "NAME": "tint", "TYPE": "color", "DEFAULT": [1, 0.5, 0, 1] },
    { "NAME": "at", "TYPE": "point2D", "DEFAULT": [0.25, 0.75], "MIN": [0, 0], "MAX": [1, 1] }
  ]
}*/
void main() { gl_FragColor = tint * level; }
"#;
    let isf = parse(text).expect("an ISF header");
    assert_eq!(isf.version, 2);
    assert_eq!(isf.inputs.len(), 7);
    for line in [
        "uniform float level = 0.5; // @slider(0.0, 2.0)",
        "uniform float free = 0.0;",
        "uniform bool on = true;",
        "uniform bool flash = false; // @event",
        "uniform int mode = 1; // @slider(0, 2)",
        "uniform vec4 tint = vec4(1.0, 0.5, 0.0, 1.0); // @color",
        "uniform vec2 at = vec2(0.25, 0.75); // @slider(0.0, 1.0)",
        "uniform vec2 RENDERSIZE;",
        "uniform int FRAMEINDEX;",
        "varying vec2 isf_FragNormCoord;",
    ] {
        assert!(
            isf.preamble.lines().any(|l| l == line),
            "{line} in\n{}",
            isf.preamble
        );
    }
    // The preamble's uniforms parse as marchlab controls.
    let (specs, diags) = crate::parse_uniforms(&isf.preamble, &crate::SourceMap::new());
    assert!(diags.is_empty(), "{diags:?}");
    assert_eq!(specs.len(), 7, "{specs:?}");
}

#[test]
fn a_v1_file_is_upgraded() {
    let text =
        "/*{ \"INPUTS\": [] }*/\nvoid main() { gl_FragColor = vec4(vv_FragNormCoord, 0.0, 1.0); }";
    let isf = parse(text).expect("an ISF header");
    assert_eq!(isf.version, 1);
    assert!(isf
        .preamble
        .contains("#define vv_FragNormCoord isf_FragNormCoord"));
}

#[test]
fn broken_headers_are_refused_at_the_headers_line_saying_what_to_do() {
    let cases = [
        (
            "/*{ \"PASSES\": [ { \"TARGET\": \"buf\" }, {} ] }*/\nvoid main() { gl_FragColor = vec4(1.0); }",
            1,
            "pass 1: TARGET `buf` is never read",
        ),
        (
            "/*{ \"INPUTS\": [ { \"NAME\": \"buf\", \"TYPE\": \"float\" } ], \"PASSES\": [ { \"TARGET\": \"buf\" }, {} ] }*/",
            1,
            "`buf` names two things",
        ),
        (
            "/*{ \"PASSES\": [ { \"TARGET\": \"b\", \"WIDTH\": \"$WIDTH/$size\" }, {} ] }*/ void main() { gl_FragColor = IMG_THIS_PIXEL(b); }",
            1,
            "pass 1: size `$WIDTH/$size` does not evaluate: `$size` is not an input",
        ),
        (
            "/*{ \"IMPORTED\": { \"pic\": { \"FILE\": \"a.png\" } } }*/",
            1,
            "IMPORTED `pic` needs a PATH",
        ),
        (
            "/*{ \"INPUTS\": [ { \"NAME\": \"x\", \"TYPE\": \"vec3\" } ] }*/",
            1,
            "unknown TYPE `vec3`",
        ),
        (
            "/*{ \"INPUTS\": [ { \"NAME\": \"x y\", \"TYPE\": \"float\" } ] }*/",
            1,
            "NAME that is a GLSL name",
        ),
        (
            "/*{ \"INPUTS\": [ { \"NAME\": \"m\", \"TYPE\": \"long\" } ] }*/",
            1,
            "VALUES",
        ),
        ("/*{ \"INPUTS\": [ , ] }*/", 1, "not JSON"),
        ("void main() {}", 1, "opens with its JSON header"),
        ("/*{ \"INPUTS\": [ { \"NAME\": \"TIME\", \"TYPE\": \"float\" } ] }*/", 1, "one of ISF's own uniforms"),
        ("/*{ \"INPUTS\": [ { \"NAME\": \"a\", \"TYPE\": \"float\" }, { \"NAME\": \"a\", \"TYPE\": \"bool\" } ] }*/", 1, "two inputs are named `a`"),
        ("/*{ \"INPUTS\": { \"NAME\": \"a\" } }*/", 1, "INPUTS must be a list"),
        ("/*{ \"INPUTS\": [ { \"NAME\": \"é\", \"TYPE\": \"float\" } ] }*/", 1, "NAME that is a GLSL name"),
        ("/*{ \"INPUTS\": [ { \"NAME\": \"a\", \"TYPE\": 7 } ] }*/", 1, "unknown TYPE"),
        ("/*{ \"INPUTS\": [", 1, "opens with its JSON header"),
        ("/*{ \"PASSES\": [ { \"TARGET\": \"half\" }, {} ] }*/ half", 1, "`half` is a word GLSL ES keeps"),
        ("/*{ \"INPUTS\": [ { \"NAME\": \"gl_x\", \"TYPE\": \"float\" } ] }*/", 1, "input `gl_x` is a word GLSL ES keeps"),
        ("", 1, "opens with its JSON header"),
    ];
    for (text, line, want) in cases {
        let e = parse(text).expect_err("refused");
        assert_eq!(e.line, line, "{text}");
        assert!(e.message.contains(want), "{text}: {}", e.message);
    }
}

#[test]
fn sound_inputs_are_samplers_with_their_widths() {
    let text = "/*{ \"INPUTS\": [ { \"NAME\": \"wave\", \"TYPE\": \"audio\" }, { \"NAME\": \"fft\", \"TYPE\": \"audioFFT\", \"MAX\": 512 } ] }*/\nvoid main() {}";
    let isf = parse(text).expect("an ISF header");
    assert_eq!(
        isf.audio_inputs(),
        vec![("wave".into(), false, 256), ("fft".into(), true, 512)]
    );
    assert!(isf.preamble.contains("uniform sampler2D fft;"));
}

#[test]
fn huge_and_wrong_typed_fields_read_as_the_nearest_sense() {
    let text = "/*{ \"INPUTS\": [ { \"NAME\": \"m\", \"TYPE\": \"long\", \"VALUES\": [1e300] }, { \"NAME\": \"f\", \"TYPE\": \"audio\", \"MAX\": -5 }, { \"NAME\": \"x\", \"TYPE\": \"float\", \"DEFAULT\": \"big\" } ] }*/";
    let isf = parse(text).expect("an ISF header");
    assert_eq!(isf.audio_inputs(), vec![("f".into(), false, 1)]);
    assert!(
        isf.preamble.contains("uniform float x = 0.0;"),
        "{}",
        isf.preamble
    );
}

#[test]
fn targets_and_imported_images_are_samplers_with_their_sizes() {
    let text = r#"/*{
  "INPUTS": [ { "NAME": "inputImage", "TYPE": "image" }, { "NAME": "blur", "TYPE": "float", "DEFAULT": 2 } ],
  "IMPORTED": { "logo": { "PATH": "logo.png" } },
  "PASSES": [ { "TARGET": "small", "WIDTH": "$WIDTH/$blur", "HEIGHT": "$HEIGHT/2", "PERSISTENT": true }, {} ]
}*/
void main() { gl_FragColor = IMG_THIS_PIXEL(small) + IMG_NORM_PIXEL(logo, vec2(0.5)) * IMG_SIZE(inputImage).x; }
"#;
    let isf = parse(text).expect("an ISF header");
    assert_eq!(isf.passes.len(), 2);
    assert_eq!(
        isf.imported,
        vec![("logo".to_string(), "logo.png".to_string())]
    );
    for line in [
        "uniform sampler2D small;",
        "uniform sampler2D logo;",
        "uniform vec2 _small_imgSize;",
        "uniform vec2 _logo_imgSize;",
        "uniform vec2 _inputImage_imgSize;",
    ] {
        assert!(
            isf.preamble.lines().any(|l| l == line),
            "{line} in\n{}",
            isf.preamble
        );
    }
    let blur = |n: &str| {
        isf.inputs
            .iter()
            .find(|i| i.name == n)
            .and_then(Input::number)
    };
    assert_eq!(isf.passes[0].size([320, 240], &blur), Ok([160, 120]));
}

#[test]
fn img_size_reads_its_uniform_in_place() {
    for (code, want) in [
        (
            "vec2 s = IMG_SIZE(inputImage);",
            "vec2 s = _inputImage_imgSize;",
        ),
        (
            "IMG_SIZE( a ).x + IMG_SIZE (b).y",
            "_a_imgSize.x + _b_imgSize.y",
        ),
        (
            "MY_IMG_SIZE(a) IMG_SIZE(1a) IMG_SIZE",
            "MY_IMG_SIZE(a) IMG_SIZE(1a) IMG_SIZE",
        ),
        ("IMG_SIZE(a\n)", "_a_imgSize"),
    ] {
        assert_eq!(expand_img_size(code), want, "{code}");
    }
}

#[test]
fn version_1_names_in_a_vs_are_seen() {
    for (vs, v1) in [
        ("void main() { vv_vertShaderInit(); }", true),
        (
            "void main() { isf_vertShaderInit(); x = vv_FragNormCoord; }",
            true,
        ),
        (
            "void main() { isf_vertShaderInit(); x = isf_FragNormCoord; }",
            false,
        ),
        (
            "void main() { isf_vertShaderInit(); x = vv_FragCoord; }",
            false,
        ),
    ] {
        assert_eq!(uses_v1_names(vs), v1, "{vs}");
    }
}

#[test]
fn a_default_outside_its_range_is_kept_and_the_range_widens_to_it() {
    // VIDVOX's Twirl: radius DEFAULT 5, MAX 1; drawn with 5 by the reference renderer.
    let src = r#"/*{ "INPUTS": [
        { "NAME": "radius", "TYPE": "float", "DEFAULT": 5, "MIN": 0, "MAX": 1 },
        { "NAME": "mode", "TYPE": "long", "VALUES": [0, 1], "DEFAULT": 3 },
        { "NAME": "at", "TYPE": "point2D", "DEFAULT": [-0.5, 2], "MIN": [0, 0], "MAX": [1, 1] }
    ] }*/
void main() { gl_FragColor = vec4(radius); }
"#;
    let isf = parse(src).expect("parses");
    for line in [
        "uniform float radius = 5.0; // @slider(0.0, 5.0)",
        "uniform int mode = 3; // @slider(0, 3)",
        "uniform vec2 at = vec2(-0.5, 2.0); // @slider(-0.5, 2.0)",
    ] {
        assert!(isf.preamble.contains(line), "{line}\n{}", isf.preamble);
    }
}

#[test]
fn numbers_past_glsls_range_are_its_largest() {
    let src = r#"/*{ "INPUTS": [
        { "NAME": "r", "TYPE": "float", "DEFAULT": 1e300, "MIN": 0, "MAX": 1 },
        { "NAME": "m", "TYPE": "long", "VALUES": [0, 1], "DEFAULT": 1e300 },
        { "NAME": "p", "TYPE": "point2D", "DEFAULT": [1e39, -1e39], "MIN": [0, 0], "MAX": [1, 1] }
    ] }*/
void main() { gl_FragColor = vec4(r); }
"#;
    let isf = parse(src).expect("parses");
    for line in [
        "uniform float r = 340282346638528860000000000000000000000.0; // @slider(0.0, 340282346638528860000000000000000000000.0)",
        "uniform int m = 2147483647; // @slider(0, 2147483647)",
    ] {
        assert!(isf.preamble.contains(line), "{line}\n{}", isf.preamble);
    }
}
