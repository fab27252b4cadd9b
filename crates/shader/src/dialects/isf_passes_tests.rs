#![allow(clippy::unwrap_used)]

use super::*;
use serde_json::json;

fn none(_: &str) -> Option<f64> {
    None
}

#[test]
fn size_expressions_evaluate_as_the_reference_renderer_takes_them() {
    let blur = |n: &str| (n == "blur").then_some(4.0);
    for (expr, want) in [
        ("$WIDTH", 320.0),
        ("$HEIGHT", 240.0),
        ("$WIDTH/2", 160.0),
        ("floor($HEIGHT*0.3)", 72.0),
        ("ceil($WIDTH / 3)", 107.0),
        ("max($WIDTH, $HEIGHT) - 1", 319.0),
        ("min(64, $WIDTH)", 64.0),
        ("$WIDTH / $blur", 80.0),
        ("-(2 - 5) * 2 ^ 3", 24.0),
        ("pow(2, 3) + abs(-1) + sqrt(16) + round(0.6)", 14.0),
        ("128", 128.0),
    ] {
        assert_eq!(eval(expr, [320, 240], &blur), Ok(want), "{expr}");
    }
    for (expr, says) in [
        ("$WIDTH/", "a value is missing"),
        ("($WIDTH", "not closed"),
        ("$size", "`$size` is not an input"),
        ("WIDTH/2", "an input is written `$WIDTH`"),
        ("log($WIDTH)", "not a function sizes can use"),
        ("$WIDTH $HEIGHT", "unexpected `$HEIGHT`"),
        ("1..2", "is not a number"),
    ] {
        let e = eval(expr, [320, 240], &none).expect_err(expr);
        assert!(e.contains(says), "{expr}: {e}");
    }
}

#[test]
fn a_pass_size_is_whole_pixels_at_least_one() {
    let pass = |w: &str, h: &str| Pass {
        target: Some("t".into()),
        persistent: false,
        float: false,
        width: w.into(),
        height: h.into(),
        nearest: false,
    };
    assert_eq!(
        pass("$WIDTH/3", "$HEIGHT/7").size([100, 100], &none),
        Ok([33, 14])
    );
    assert_eq!(pass("0", "-5").size([100, 100], &none), Ok([1, 1]));
    assert_eq!(
        pass("1/0", "1000000000")
            .size([100, 100], &none)
            .map(|s| s[1]),
        Ok(8192)
    );
}

#[test]
fn passes_read_with_their_defaults_and_refused_when_a_target_is_written_twice() {
    assert_eq!(passes(&json!({})).unwrap(), vec![output_pass()]);
    let p = passes(&json!({"PASSES": [
        {"TARGET": "half", "WIDTH": "$WIDTH/2", "HEIGHT": 60, "FLOAT": true},
        {"TARGET": "trail", "PERSISTENT": true},
        {}
    ]}))
    .unwrap();
    assert_eq!(p.len(), 3);
    assert_eq!(p[0].target.as_deref(), Some("half"));
    assert_eq!(
        (p[0].width.as_str(), p[0].height.as_str()),
        ("$WIDTH/2", "60")
    );
    assert!(p[0].float && !p[0].persistent);
    assert!(p[1].persistent && !p[1].float);
    assert_eq!(p[1].width, "$WIDTH");
    assert_eq!(p[2], output_pass());
    let twice = passes(&json!({"PASSES": [{"TARGET": "a"}, {"TARGET": "a"}, {}]})).unwrap_err();
    assert!(
        twice.contains("pass 2: TARGET `a` is written by an earlier pass"),
        "{twice}"
    );
    let bad = passes(&json!({"PASSES": [{"TARGET": "2x"}]})).unwrap_err();
    assert!(bad.contains("not a GLSL name"), "{bad}");
    let bad = passes(&json!({"PASSES": [{"TARGET": "a", "WIDTH": [1]}]})).unwrap_err();
    assert!(
        bad.contains("pass 1: a pass's size must be a number"),
        "{bad}"
    );
    assert!(passes(&json!({"PASSES": {"TARGET": "a"}})).is_err());
}

#[test]
fn v1_persistent_buffers_make_their_passes_persistent() {
    let meta = json!({"PERSISTENT_BUFFERS": ["trail"], "PASSES": [{"TARGET": "trail"}, {"TARGET": "other"}, {}]});
    let mut p = passes(&meta).unwrap();
    upgrade_v1_persistent(&meta, &mut p);
    assert!(p[0].persistent);
    assert!(!p[1].persistent);
    let meta = json!({"PERSISTENT_BUFFERS": {"other": {"WIDTH": 10}}, "PASSES": [{"TARGET": "trail"}, {"TARGET": "other"}, {}]});
    let mut p = passes(&meta).unwrap();
    upgrade_v1_persistent(&meta, &mut p);
    assert!(!p[0].persistent && p[1].persistent);
}

#[test]
fn imported_images_in_both_forms() {
    assert_eq!(
        imported(&json!({"IMPORTED": {"logo": {"PATH": "logo.png"}}})).unwrap(),
        vec![("logo".to_string(), "logo.png".to_string())]
    );
    assert_eq!(
        imported(&json!({"IMPORTED": [{"NAME": "noise", "PATH": "n.jpg"}]})).unwrap(),
        vec![("noise".to_string(), "n.jpg".to_string())]
    );
    assert!(imported(&json!({})).unwrap().is_empty());
    let e = imported(&json!({"IMPORTED": {"logo": {}}})).unwrap_err();
    assert!(e.contains("`logo` needs a PATH"), "{e}");
    let e = imported(&json!({"IMPORTED": [{"PATH": "a.png"}]})).unwrap_err();
    assert!(e.contains("NAME"), "{e}");
    assert!(imported(&json!({"IMPORTED": "a.png"})).is_err());
}
