//! `marchlab check --numerics` and the `lipschitz` / `overshoot` views: a field that is not a
//! distance is caught on the driver along every primary and shadow ray; the library's own
//! corrected forms and every shipped preset pass.

#[path = "common/cli.rs"]
mod cli;
mod common;

use cli::marchlab_in;

/// `check --numerics` of one shader at 160x120: exit code and its row.
fn check(dir: &std::path::Path, name: &str, body: &str) -> (Option<i32>, serde_json::Value) {
    let file = dir.join(name);
    std::fs::write(&file, common::scene_shader(body)).expect("write");
    let shaders = common::root().join("shaders").display().to_string();
    let f = file.display().to_string();
    let (code, out) = marchlab_in(
        dir,
        &[
            "--shaders",
            &shaders,
            "check",
            "--numerics",
            &f,
            "--size",
            "160x120",
            "--format",
            "json",
        ],
        &[],
    );
    let json: serde_json::Value =
        serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out}"));
    (code, json[0].clone())
}

#[test]
fn a_strong_bend_without_its_factor_is_caught_and_the_corrected_one_passes() {
    let dir = tempfile::tempdir().expect("tmp");
    let (code, raw) = check(dir.path(), "raw.glsl", "return Hit(sdBox(opCheapBend(p - vec3(0.0, 1.0, 0.0), 3.0), vec3(1.2, 0.15, 0.5)), mat(vec3(0.8)));");
    assert_eq!(code, Some(1), "an overshoot is proven: exit 1; {raw}");
    assert!(raw["max_slope"].as_f64().expect("slope") > 1.2, "{raw}");
    assert!(
        raw["overshoot_pixels"].as_u64().expect("overshoots") > 0,
        "{raw}"
    );
    let safe = raw["safe_factor"].as_f64().expect("factor");
    assert!(
        (safe - 1.0 / raw["max_slope"].as_f64().expect("slope")).abs() < 1e-3,
        "{raw}"
    );
    assert!(
        raw["worst"].as_str().expect("worst").contains(" at ("),
        "worst pixels name a world position: {raw}"
    );
    let (code, fixed) = check(
        dir.path(),
        "fixed.glsl",
        "vec3 q = p - vec3(0.0, 1.0, 0.0); return Hit(opLipschitzBounded(sdBox(opCheapBend(q, 3.0), vec3(1.2, 0.15, 0.5)), bendLipschitz(q, 3.0), q, 1.4), mat(vec3(0.8)));",
    );
    assert_eq!(code, Some(0), "{fixed}");
    assert!(
        fixed["max_slope"].as_f64().expect("slope") <= 1.0 + 1e-3,
        "{fixed}"
    );
    assert_eq!(fixed["overshoot_pixels"], 0);
    let (code, half) = check(
        dir.path(),
        "half.glsl",
        "return Hit(0.5 * sdSphere(p - vec3(0.0, 1.0, 0.0), 1.0), mat(vec3(0.8)));",
    );
    assert_eq!(code, Some(0), "{half}");
    assert!(
        half["max_slope"].as_f64().expect("slope") <= 0.5 + 1e-3,
        "a field scaled by 0.5: {half}"
    );
}

#[test]
fn every_shipped_preset_passes_the_numerics_check() {
    let dir = tempfile::tempdir().expect("tmp");
    let (code, out) = marchlab_in(
        dir.path(),
        &[
            "check",
            "--numerics",
            "--size",
            "160x120",
            "--format",
            "json",
        ],
        &[],
    );
    assert_eq!(code, Some(0), "{out}");
    let rows: serde_json::Value = serde_json::from_str(&out).expect("json");
    let rows = rows.as_array().expect("rows");
    assert_eq!(rows.len(), common::preset_names().len());
    for r in rows {
        assert!(r["max_slope"].as_f64().expect("slope") <= 1.0 + 1e-3, "{r}");
        assert_eq!(r["overshoot_pixels"], 0, "{r}");
        assert_eq!(r["nan_pixels"], 0, "{r}");
    }
}

#[test]
fn the_numerics_views_render_and_a_project_is_refused_by_name() {
    let dir = tempfile::tempdir().expect("tmp");
    let preset = common::root()
        .join("presets/demo1.toml")
        .display()
        .to_string();
    for view in ["lipschitz", "overshoot"] {
        let (code, out) = marchlab_in(
            dir.path(),
            &[
                "render",
                "--preset",
                &preset,
                "--size",
                "32x24",
                "--view",
                view,
                "--out",
                &format!("{view}.png"),
            ],
            &[],
        );
        assert_eq!(code, Some(0), "{view}: {out}");
    }
    std::fs::write(
        dir.path().join("image.glsl"),
        "void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }\n",
    )
    .expect("write");
    let (code, out) = marchlab_in(dir.path(), &["check", "--numerics", "--project", "."], &[]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("--numerics with --project"), "{out}");
}
