//! Unit tests of the GLSL ES 1.00 rewrite.
use super::*;

fn down(code: &str) -> (String, BTreeSet<&'static str>) {
    let origins = vec![None; code.lines().count()];
    downlevel(code, &origins, &["uSteps".to_string()].into()).expect("downlevel")
}

#[test]
fn integer_min_max_clamp_abs_call_integer_stand_ins() {
    let cases = [
        (
            "float a = float(max(uSteps, 1));",
            "float a = float(ml_imax(uSteps, 1));",
        ),
        (
            "int n = 3; int k = min(n, clamp(n, 0, 9));",
            "int n = 3; int k = ml_imin(n, ml_iclamp(n, 0, 9));",
        ),
        (
            "float f = 1.0; float g = max(f, 1.0); float h = abs(f);",
            "float f = 1.0; float g = max(f, 1.0); float h = abs(f);",
        ),
        ("int j = abs(uSteps - 2);", "int j = abs(uSteps - 2);"),
    ];
    for (from, want) in cases {
        assert_eq!(down(from).0.trim_end(), want, "{from}");
    }
}

#[test]
fn es3_built_ins_become_es1_calls_and_members_stay() {
    let cases = [
        (
            "vec4 c = texture(uTex, uv);",
            "vec4 c = ml_texture(uTex, uv);",
        ),
        (
            "int t = m.texture; int texture = 1;",
            "int t = m.texture; int texture = 1;",
        ),
        ("p - s * round(p / s)", "p - s * ml_round(p / s)"),
        (
            "bool b = any(isnan(c)) || isinf(t);",
            "bool b = any(ml_isnan(c)) || ml_isinf(t);",
        ),
        (
            "return i % 2 == 0 ? a : -a;",
            "return ml_imod(i, 2) == 0 ? a : -a;",
        ),
        (
            "for (int i = min(iFrame, 0); i < 4; i++) {",
            "for (int i = 0; i < 4; i++) {",
        ),
        (
            "for (int i = min(iFrame, 0); i < n; i++) {",
            "for (int i = 0; i < 65536; i++) { if (!(i < n)) break;",
        ),
        (
            "float x = myround(1.0); // round(x) in a comment",
            "float x = myround(1.0); // round(x) in a comment",
        ),
    ];
    for (from, want) in cases {
        assert_eq!(down(from).0.trim_end(), want, "{from}");
    }
    let (_, used) = down("a = round(x); b = isnan(y); c = i % 3; d = texture(s, uv);");
    assert_eq!(
        used.into_iter().collect::<Vec<_>>(),
        ["ml_imod", "ml_isnan", "ml_round", "ml_texture"]
    );
}

#[test]
fn a_percent_on_an_expression_is_refused_at_the_users_line() {
    let origins = vec![None, Some((PathBuf::from("scene.glsl"), 12))];
    let err = downlevel(
        "int a = 1;\nint b = (a + 1) % 3;\n",
        &origins,
        &BTreeSet::new(),
    )
    .expect_err("refused");
    assert_eq!(
        err.to_string(),
        "scene.glsl:12: error: `%` on something other than two names or numbers: ISF's GLSL ES 1.00 has no `%`; write it as `a - b * (a / b)`"
    );
}

#[test]
fn stand_ins_cover_every_vector_size() {
    let used: BTreeSet<&str> = ["ml_round", "ml_isnan", "ml_isinf", "ml_trunc", "ml_imod"].into();
    let s = stand_ins(&used);
    for sig in [
        "vec3 ml_round(vec3 x)",
        "bvec4 ml_isnan(vec4 x)",
        "bvec2 ml_isinf(vec2 x)",
        "vec2 ml_trunc(vec2 x)",
        "int ml_imod(int a, int b)",
    ] {
        assert!(s.contains(sig), "{sig}\n{s}");
    }
}
