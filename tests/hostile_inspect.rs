//! The inspector and the numerics check under hostile input (issue 33): programs without
//! marchlab's marcher are refused by name and write nothing; NaN and Inf fields are unsafe
//! and reported as JSON numbers or null; every target keeps its row; a sky ray's slice
//! shows the ray; analytic-plane hits and refraction exits are recorded as they happened.
//! Real binary, real files, the real driver.

#[path = "common/cli.rs"]
mod cli;
mod common;

use std::path::Path;

use cli::marchlab_in;

const SHADERTOY: &str =
    "void mainImage(out vec4 o, in vec2 p) { o = vec4(p.x / iResolution.x, 0.0, 0.0, 1.0); }\n";
const OWN_MAIN: &str =
    "#version 330 core\nout vec4 color;\nvoid main() { color = vec4(1.0, 0.0, 0.0, 1.0); }\n";

/// A marchlab scene whose objects' field is `field` (of `p`).
fn scene(field: &str) -> String {
    format!(
        "#include \"lib/prelude.glsl\"\nHit sceneObjects(vec3 p) {{ return Hit({field}, mat(vec3(0.8))); }}\nint sceneLightCount() {{ return 1; }}\nLight sceneLight(int i) {{ return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0); }}\n#include \"lib/main.glsl\"\n"
    )
}

fn shaders() -> String {
    common::root().join("shaders").display().to_string()
}

fn run(dir: &Path, args: &[&str]) -> (Option<i32>, String) {
    let roots = shaders();
    let mut all = vec!["--shaders", roots.as_str()];
    all.extend(args);
    marchlab_in(dir, &all, &[])
}

#[test]
fn programs_without_marchlabs_marcher_are_refused_by_name_and_write_nothing() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    std::fs::write(d.join("st.glsl"), SHADERTOY).expect("st");
    std::fs::write(d.join("own.glsl"), OWN_MAIN).expect("own");
    for (file, why) in [
        ("st.glsl", "a Shadertoy mainImage"),
        ("own.glsl", "it defines its own main"),
    ] {
        let (code, text) = run(
            d,
            &[
                "inspect", "--shader", file, "--size", "64x48", "--pixel", "5,5", "--out", "o",
            ],
        );
        assert_eq!(code, Some(1), "{file}: {text}");
        assert!(
            text.contains(&format!("{file}: has no marchlab marcher ({why})")),
            "{file}: {text}"
        );
        assert!(!text.contains("wrote"), "{file}: claims a file: {text}");
        assert!(!d.join("o").exists(), "{file}: wrote the folder");
        let (code, text) = run(d, &["check", "--numerics", file, "--size", "64x48"]);
        assert_eq!(code, Some(1), "{file}: {text}");
        assert!(text.contains("has no marchlab marcher"), "{file}: {text}");
        assert!(
            !text.contains("36864") && !text.contains("| 0 |"),
            "{file}: figures: {text}"
        );
    }
}

/// `check --numerics ITEMS --format json` rows, and the exit code.
fn numerics(dir: &Path, items: &[&str]) -> (Option<i32>, Vec<serde_json::Value>, String) {
    let mut args = vec!["check", "--numerics", "--size", "48x36", "--format", "json"];
    args.extend(items);
    let (code, text) = run(dir, &args);
    let start = text
        .find("[\n")
        .unwrap_or_else(|| panic!("no JSON: {text}"));
    let end = text.rfind(']').expect("end") + 1;
    let rows: Vec<serde_json::Value> = serde_json::from_str(&text[start..end]).expect("json");
    (code, rows, text)
}

#[test]
fn nan_and_inf_fields_are_unsafe_with_json_numbers_or_null_and_every_target_keeps_its_row() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    std::fs::write(d.join("nan.glsl"), scene("sqrt(-1.0 - abs(p.x))")).expect("nan");
    std::fs::write(d.join("inf.glsl"), scene("1e38 * 1e38 * (1.0 + abs(p.x))")).expect("inf");
    std::fs::write(d.join("ok.glsl"), scene("length(p) - 1.0")).expect("ok");
    let (code, rows, text) = numerics(d, &["nan.glsl", "inf.glsl", "missing.glsl", "ok.glsl"]);
    assert_eq!(code, Some(1), "{text}");
    let names: Vec<&str> = rows
        .iter()
        .map(|r| r["scene"].as_str().expect("scene"))
        .collect();
    assert_eq!(
        names,
        ["nan.glsl", "inf.glsl", "missing.glsl", "ok.glsl"],
        "{text}"
    );
    for row in &rows {
        for (k, v) in row.as_object().expect("row") {
            assert!(
                !v.is_string() || ["scene", "worst", "error"].contains(&k.as_str()),
                "{k} = {v} is a string: {text}"
            );
        }
    }
    assert!(
        rows[0]["max_slope"].is_null() && rows[0]["safe_factor"].is_null(),
        "{}",
        rows[0]
    );
    assert!(rows[0]["nan_pixels"].as_u64().expect("count") > 0);
    assert!(
        rows[1]["nan_pixels"].as_u64().expect("count") > 0,
        "{}",
        rows[1]
    );
    assert!(
        rows[2]["error"]
            .as_str()
            .expect("why")
            .contains("missing.glsl"),
        "{}",
        rows[2]
    );
    assert_eq!(rows[3]["overshoot_pixels"], 0);
    assert_eq!(rows[3]["nan_pixels"], 0);
    assert!(
        rows[3]["max_slope"].as_f64().expect("slope") <= 1.001,
        "{}",
        rows[3]
    );
    let (code, _, text) = numerics(d, &["ok.glsl"]);
    assert_eq!(code, Some(0), "a safe field alone passes: {text}");
}

fn steps_json(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("o/steps.json")).expect("json"))
        .expect("parse")
}

fn inspect(dir: &Path, preset: &str, pixel: &str, extra: &[&str]) -> String {
    let file = if preset.ends_with(".toml") {
        preset.to_string()
    } else {
        common::root()
            .join(format!("presets/{preset}.toml"))
            .display()
            .to_string()
    };
    let mut args = vec![
        "inspect", "--preset", &file, "--size", "80x60", "--pixel", pixel, "--out", "o",
    ];
    args.extend(extra);
    let (code, text) = run(dir, &args);
    assert_eq!(code, Some(0), "{preset} {pixel}: {text}");
    text
}

#[test]
fn a_sky_ray_slice_spans_the_ray_and_the_plane_fallback_is_said() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    // The top row of the basic scene looks at the sky.
    let text = inspect(d, "basic", "40,0", &["--plane", "normal"]);
    assert!(
        text.contains("--plane normal: the ray hit nothing"),
        "{text}"
    );
    assert!(
        !text.contains("e29") && !text.contains("00000000000000"),
        "a sentinel printed as a distance: {text}"
    );
    let json = steps_json(d);
    let steps = json["steps"].as_array().expect("steps");
    let far = steps
        .iter()
        .map(|s| s["t"].as_f64().expect("t"))
        .fold(0.0, f64::max);
    let window = json["slice"]["window"].as_array().expect("window");
    let (u0, u1) = (
        window[0].as_f64().expect("u0"),
        window[2].as_f64().expect("u1"),
    );
    assert!(
        u1 >= far && u1 - u0 < 3.0 * far,
        "window {u0}..{u1} for a ray to t = {far}"
    );
    assert_eq!(json["slice"]["plane"], "up");
    let svg = std::fs::read_to_string(d.join("o/slice.svg")).expect("svg");
    for r in svg.split(" r=\"").skip(1) {
        let r: f64 = r.split('"').next().expect("r").parse().expect("radius");
        assert!(r <= 4.0 * 640.0, "a circle of r = {r} px");
    }
}

#[test]
fn an_analytic_plane_hit_is_the_last_row_of_steps_csv() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    // The basic scene with its ground plane intersected analytically; the bottom row
    // looks at the plane.
    let basic = std::fs::read_to_string(common::root().join("presets/basic.toml")).expect("basic");
    let text = basic.replace(
        "marcher = [\"relative_eps\"]",
        "marcher = [\"relative_eps\", \"analytic_planes\"]",
    );
    assert_ne!(text, basic);
    std::fs::write(d.join("ap.toml"), text).expect("preset");
    let text = inspect(d, "ap.toml", "40,59", &[]);
    let json = steps_json(d);
    assert_eq!(json["stop"], "analytic plane", "{text}");
    let end = json["end_t"].as_f64().expect("end_t");
    let csv = std::fs::read_to_string(d.join("o/steps.csv")).expect("csv");
    let last: Vec<f64> = csv
        .lines()
        .last()
        .expect("a row")
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    assert!(
        (last[1] - end).abs() < 1e-6,
        "last t {} vs end t {end}",
        last[1]
    );
    assert!(
        last[2].abs() < 1e-3,
        "the plane's distance at its hit: {}",
        last[2]
    );
}

#[test]
fn a_normal_record_carries_a_material_only_where_the_shading_read_one() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    // The middle of the refraction scene looks through its glass.
    inspect(d, "refraction", "40,30", &[]);
    let json = steps_json(d);
    let normals: Vec<&serde_json::Value> = json["rays"]
        .as_array()
        .expect("rays")
        .iter()
        .filter(|r| r["kind"] == "normal")
        .collect();
    assert!(
        normals.len() >= 2,
        "entry and exit normals: {}",
        normals.len()
    );
    assert!(
        normals.iter().any(|r| r["material"].is_null()),
        "the exit reads no material"
    );
    for r in normals.iter().filter(|r| !r["material"].is_null()) {
        assert!(
            r["material"]["ior"].as_f64().expect("ior") >= 1.0,
            "{}",
            r["material"]
        );
    }
}
