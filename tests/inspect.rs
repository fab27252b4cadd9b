//! The ray inspector (`marchlab inspect`): a pixel's primary ray replayed on the driver with
//! the scene's own program, checked against sphere tracing done analytically in f64 and
//! against the depth the same program renders for that pixel.

#[path = "common/cli.rs"]
mod cli;
mod common;

use cli::marchlab_in;
use glam::DVec3;

fn steps(json: &serde_json::Value) -> Vec<(f64, f64)> {
    json["steps"]
        .as_array()
        .expect("steps")
        .iter()
        .map(|s| (s["t"].as_f64().expect("t"), s["d"].as_f64().expect("d")))
        .collect()
}

#[test]
fn a_sphere_straight_ahead_steps_as_sphere_tracing_does_and_ends_at_the_rendered_depth() {
    let dir = tempfile::tempdir().expect("tmp");
    let shader = dir.path().join("sphere.glsl");
    std::fs::write(
        &shader,
        common::scene_shader("return Hit(sdSphere(p - vec3(0.0, 1.0, 0.0), 1.0), mat(vec3(0.8)));"),
    )
    .expect("write");
    let shaders = common::root().join("shaders").display().to_string();
    let (w, h, x, y) = (160u32, 120u32, 93u32, 51u32);
    let args = [
        "--shaders",
        &shaders,
        "inspect",
        "--shader",
        &shader.display().to_string(),
        "--size",
        "160x120",
        "--pixel",
        "93,51",
        "--out",
        "out",
    ];
    let (code, out) = marchlab_in(dir.path(), &args, &[]);
    assert_eq!(code, Some(0), "{out}");
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("out/steps.json")).expect("json"),
    )
    .expect("parse");
    assert_eq!(json["stop"], "hit");
    assert!(std::fs::read_to_string(dir.path().join("out/steps.csv"))
        .expect("csv")
        .starts_with("k,t,d,step,omega,evals,resumed\n"));
    // The same ray in f64: camera (0, 1, 5) looking down -Z, fov 60, the pixel's centre.
    let tan = (30f64).to_radians().tan();
    let fc = (f64::from(x) + 0.5, f64::from(h - 1 - y) + 0.5);
    let uv = (
        (2.0 * fc.0 - f64::from(w)) / f64::from(h),
        (2.0 * fc.1 - f64::from(h)) / f64::from(h),
    );
    let rd = DVec3::new(uv.0 * tan, uv.1 * tan, -1.0).normalize();
    let ro = DVec3::new(0.0, 1.0, 5.0);
    let mut want = Vec::new();
    let mut t = 0.0;
    loop {
        let d = (ro + rd * t - DVec3::Y).length() - 1.0;
        want.push((t, d));
        if d < 1e-3 {
            break;
        }
        t += d;
    }
    let got = steps(&json);
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
    for (k, (g, e)) in got.iter().zip(&want).enumerate() {
        assert!(
            (g.0 - e.0).abs() < 1e-5 && (g.1 - e.1).abs() < 1e-5,
            "step {k}: {g:?} vs f64 {e:?}"
        );
    }
    // The slice (field on the plane through the ray) shows the hit on its zero contour.
    let slice = image::open(dir.path().join("out/slice.png"))
        .expect("slice")
        .to_rgba8();
    assert_eq!(slice.dimensions(), (640, 400));
    let at_hit = slice.get_pixel((1.1 / 1.2 * 640.0) as u32, 200).0;
    assert!(
        at_hit[0] < 60 && at_hit[1] < 60 && at_hit[2] < 60,
        "the hit lies on the zero contour: {at_hit:?}"
    );
    let svg = std::fs::read_to_string(dir.path().join("out/slice.svg")).expect("svg");
    assert_eq!(
        svg.matches("<g id=\"step-").count(),
        got.len(),
        "one circle per step"
    );
    assert!(svg.contains("fill=\"red\"><title>hit at t = "), "{svg}");
    // The inspected end is that pixel's rendered depth.
    let (_ctx, mut engine) = common::engine();
    let mut project = common::project();
    project.shader_roots = vec![common::root().join("shaders").canonicalize().expect("root")];
    let config = marchlab_scene::scene::SceneConfig::from_shader(&shader);
    let rays = marchlab_lab::metric::rays(&mut engine, &project, &config, (w, h)).expect("rays");
    let rendered = f64::from(rays.t[(y * w + x) as usize]);
    let end = json["end_t"].as_f64().expect("end");
    assert!(
        (rendered - end).abs() < 1e-5,
        "rendered depth {rendered}, inspected {end}"
    );
}

#[test]
fn bad_inspect_arguments_are_named() {
    let dir = tempfile::tempdir().expect("tmp");
    let preset = common::root()
        .join("presets/demo1.toml")
        .display()
        .to_string();
    let (code, out) = marchlab_in(
        dir.path(),
        &[
            "inspect", "--preset", &preset, "--size", "64x48", "--pixel", "64,10", "--out", "o",
        ],
        &[],
    );
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("--pixel 64,10: outside the 64x48 image"),
        "{out}"
    );
    std::fs::write(
        dir.path().join("image.glsl"),
        "void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }\n",
    )
    .expect("write");
    let (code, out) = marchlab_in(
        dir.path(),
        &["inspect", "--project", ".", "--pixel", "1,1", "--out", "o"],
        &[],
    );
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("--project: a Shadertoy project's passes have no marchlab marcher"),
        "{out}"
    );
    assert!(!dir.path().join("o").exists(), "nothing written");
}

/// A sphere on a ground (both in the scene's objects), one point light, hard shadows, AO and
/// reflection (the sphere a mirror).
fn lit_scene(dir: &std::path::Path) -> std::path::PathBuf {
    let shader = dir.join("lit.glsl");
    std::fs::write(
        &shader,
        "#define FX_SHADOWS\n#define FX_AO\n#define FX_REFLECTION\n#include \"lib/prelude.glsl\"\n\
         Hit sceneObjects(vec3 p) { return opUnion(Hit(sdSphere(p - vec3(0.0, 1.0, 0.0), 1.0), matMirror(vec3(0.9), 0.5)), Hit(p.y, mat(vec3(0.7)))); }\n\
         int sceneLightCount() { return 1; }\n\
         Light sceneLight(int i) { return pointLight(vec3(4.0, 5.0, 0.0), vec3(1.0), 1.0); }\n\
         #include \"lib/main.glsl\"\n",
    )
    .expect("write");
    shader
}

/// The scene's field in f64.
fn lit_field(p: DVec3) -> f64 {
    ((p - DVec3::Y).length() - 1.0).min(p.y)
}

fn inspect_json(
    dir: &std::path::Path,
    shader: &std::path::Path,
    pixel: &str,
    extra: &[&str],
) -> serde_json::Value {
    let shaders = common::root().join("shaders").display().to_string();
    let shader = shader.display().to_string();
    let mut args = vec![
        "--shaders",
        &shaders,
        "inspect",
        "--shader",
        &shader,
        "--size",
        "160x120",
        "--pixel",
        pixel,
        "--out",
        "out",
    ];
    args.extend_from_slice(extra);
    let (code, out) = marchlab_in(dir, &args, &[]);
    assert_eq!(code, Some(0), "{out}");
    serde_json::from_str(&std::fs::read_to_string(dir.join("out/steps.json")).expect("json"))
        .expect("parse")
}

fn v3(v: &serde_json::Value) -> DVec3 {
    let a: Vec<f64> = v
        .as_array()
        .expect("vec")
        .iter()
        .map(|x| x.as_f64().expect("f"))
        .collect();
    DVec3::new(a[0], a[1], a[2])
}

fn ray<'a>(json: &'a serde_json::Value, kind: &str) -> &'a serde_json::Value {
    json["rays"]
        .as_array()
        .expect("rays")
        .iter()
        .find(|r| r["kind"] == kind)
        .unwrap_or_else(|| panic!("no {kind} ray in {json}"))
}

/// A hard shadow ray replayed in f64 from the recorded origin and direction (lighting.glsl:
/// start at 0.01, step h, occluded when h < 0.001 max(1, t), at most 64 steps, up to maxt).
fn shadow_f64(o: DVec3, d: DVec3, maxt: f64) -> (Vec<(f64, f64)>, bool) {
    let mut t = 0.01;
    let mut out = Vec::new();
    for _ in 0..64 {
        if t >= maxt {
            break;
        }
        let h = lit_field(o + d * t);
        out.push((t, h));
        if h < 0.001 * t.max(1.0) {
            return (out, true);
        }
        t += h;
    }
    (out, false)
}

#[test]
fn the_hit_its_shadow_ray_and_ao_samples_are_the_drivers_and_agree_with_f64() {
    let dir = tempfile::tempdir().expect("tmp");
    let shader = lit_scene(dir.path());
    let light = DVec3::new(4.0, 5.0, 0.0);
    // Ground point (-1, 0, 0) lies in the sphere's shadow; (1.5, 0, 1.5) is lit.
    for (pixel, occluded) in [("59,80", true), ("124,89", false)] {
        let json = inspect_json(dir.path(), &shader, pixel, &[]);
        let hit = &json["hit"];
        let p = v3(&hit["origin"]);
        let n = v3(&hit["direction"]);
        assert!(p.y.abs() < 2e-3, "{pixel}: on the ground: {p}");
        assert!((n - DVec3::Y).length() < 1e-3, "{pixel}: ground normal {n}");
        assert_eq!(
            hit["steps"].as_array().expect("taps").len(),
            4,
            "tetrahedron taps"
        );
        assert!((hit["material"]["color"][0].as_f64().expect("c") - 0.7).abs() < 1e-6);
        let shadow = ray(&json, "shadow");
        let (o, d) = (v3(&shadow["origin"]), v3(&shadow["direction"]));
        assert!(
            (d - (light - p).normalize()).length() < 1e-4,
            "{pixel}: towards the light: {d}"
        );
        let (want, blocked) = shadow_f64(o, d, (light - p).length());
        assert_eq!(blocked, occluded, "{pixel}: f64 reference");
        let got: Vec<(f64, f64)> = shadow["steps"]
            .as_array()
            .expect("steps")
            .iter()
            .map(|s| (s["t"].as_f64().expect("t"), s["d"].as_f64().expect("d")))
            .collect();
        assert_eq!(got.len(), want.len(), "{pixel}: {got:?} vs {want:?}");
        for (g, e) in got.iter().zip(&want) {
            assert!(
                (g.0 - e.0).abs() < 1e-4 && (g.1 - e.1).abs() < 1e-4,
                "{pixel}: {g:?} vs f64 {e:?}"
            );
        }
        let (stop, lit) = (
            shadow["stop"].as_str().expect("stop"),
            shadow["result"].as_f64().expect("r"),
        );
        if occluded {
            assert_eq!((stop, lit), ("occluded", 0.0), "{pixel}");
        } else {
            assert_eq!((stop, lit), ("reached_light", 1.0), "{pixel}");
        }
        // AO: five samples at 0.08 i along the normal, the term and the factor as in f64.
        let ao = ray(&json, "ao");
        let samples = ao["steps"].as_array().expect("samples");
        assert_eq!(samples.len(), 5);
        let mut sum = 0.0;
        for (i, s) in samples.iter().enumerate() {
            let dist = 0.4 * (i + 1) as f64 / 5.0;
            let d = lit_field(p + n * dist);
            assert!((s["t"].as_f64().expect("t") - dist).abs() < 1e-6);
            assert!(
                (s["d"].as_f64().expect("d") - d).abs() < 1e-4,
                "{pixel}: AO {i}"
            );
            sum += ((dist - d) / dist).max(0.0);
        }
        let want_ao = (1.0 - sum / 5.0).clamp(0.0, 1.0);
        assert!(
            (ao["result"].as_f64().expect("ao") - want_ao).abs() < 1e-4,
            "{pixel}: AO factor"
        );
    }
}

#[test]
fn a_mirror_sphere_records_its_reflected_segment_and_the_normal_plane_slice() {
    let dir = tempfile::tempdir().expect("tmp");
    let shader = lit_scene(dir.path());
    // The sphere's centre pixel area: the camera (0, 1, 5) looks at it straight on.
    let json = inspect_json(dir.path(), &shader, "86,55", &["--plane", "normal"]);
    let primary = ray(&json, "primary");
    assert_eq!(primary["stop"], "hit");
    let rd = v3(&primary["direction"]);
    let n = v3(&json["hit"]["direction"]);
    let p = v3(&json["hit"]["origin"]);
    assert!(
        ((p - DVec3::Y).length() - 1.0).abs() < 2e-3,
        "on the sphere: {p}"
    );
    assert!(
        ((p - DVec3::Y).normalize() - n).length() < 1e-3,
        "sphere normal {n}"
    );
    let bounce = ray(&json, "bounce");
    let want = rd - 2.0 * rd.dot(n) * n;
    assert!(
        (v3(&bounce["direction"]) - want).length() < 1e-4,
        "reflect(rd, n)"
    );
    assert!(
        (v3(&bounce["origin"]) - p).length() < 0.01,
        "starts at the hit"
    );
    // The slice plane holds the ray and the normal (made orthogonal to the ray).
    let slice = &json["slice"];
    assert_eq!(slice["plane"], "normal");
    let (u, v) = (v3(&slice["u_axis"]), v3(&slice["v_axis"]));
    assert!(u.dot(v).abs() < 1e-9 && (u - rd.normalize()).length() < 1e-9);
    let w = (n - n.dot(u) * u).normalize();
    assert!((v - w).length() < 1e-9, "{v} vs {w}");
    let svg = std::fs::read_to_string(dir.path().join("out/slice.svg")).expect("svg");
    assert!(
        svg.contains("<title>bounce ray"),
        "the reflected segment is drawn"
    );
}

/// `steps.json` and `steps.csv` of `marchlab inspect` on the Fractal at 160x120, pixel
/// (80, 60), refinement sample `sample`, with `marcher`.
fn fractal_inspected(
    dir: &std::path::Path,
    name: &str,
    marcher: &str,
    sample: u32,
) -> (serde_json::Value, String) {
    let preset = std::fs::read_to_string(common::root().join("presets/fractal.toml"))
        .expect("preset")
        .replace("marcher = []", &format!("marcher = [{marcher}]"));
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, preset).expect("write");
    let shaders = common::root().join("shaders").display().to_string();
    let sample = sample.to_string();
    let args = [
        "--shaders",
        &shaders,
        "inspect",
        "--preset",
        &file.display().to_string(),
        "--size",
        "160x120",
        "--pixel",
        "80,60",
        "--sample",
        &sample,
        "--out",
        name,
    ];
    let (code, out) = marchlab_in(dir, &args, &[]);
    assert_eq!(code, Some(0), "{out}");
    let read = |f: &str| std::fs::read_to_string(dir.join(name).join(f)).expect(f);
    (
        serde_json::from_str(&read("steps.json")).expect("json"),
        read("steps.csv"),
    )
}

#[test]
fn a_later_sample_with_depth_reuse_shows_its_start_and_ends_where_the_plain_ray_does() {
    let dir = tempfile::tempdir().expect("tmp");
    let (plain, _) = fractal_inspected(dir.path(), "plain", "", 3);
    let (reused, csv) = fractal_inspected(dir.path(), "later", "\"depth_reuse\"", 3);
    let (first, first_csv) = fractal_inspected(dir.path(), "first", "\"depth_reuse\"", 0);
    let start = reused["rays"][0]["start_t"].as_f64().expect("start");
    let resumed = reused["rays"][0]["resumed_steps"]
        .as_u64()
        .expect("resumed");
    let (end, plain_end) = (
        reused["end_t"].as_f64().expect("end"),
        plain["end_t"].as_f64().expect("end"),
    );
    assert!(
        start > 0.5 * plain_end && start < plain_end,
        "start {start}, plain hit {plain_end}"
    );
    assert!(
        (end - plain_end).abs() < 1e-3 * plain_end,
        "{end} vs {plain_end}"
    );
    let steps = |j: &serde_json::Value| j["steps"].as_array().expect("steps").len();
    assert!(
        steps(&reused) < steps(&plain),
        "{} vs {}",
        steps(&reused),
        steps(&plain)
    );
    // The first row says where it started and what it resumed; the first sample starts at
    // the camera.
    let row = csv.lines().nth(1).expect("row");
    assert!(
        resumed > 0 && row.ends_with(&format!(",{resumed}")),
        "{row}"
    );
    assert!(row.starts_with(&format!("0,{start}")), "{row} vs {start}");
    assert!(first_csv.lines().nth(1).expect("row").ends_with(",0"));
    assert!(first["rays"][0]["resumed_steps"].is_null());
    let svg = |s: &str| std::fs::read_to_string(dir.path().join(s).join("slice.svg")).expect("svg");
    assert!(svg("later").contains("id=\"reuse-start\""));
    assert!(!svg("first").contains("reuse-start"));
}
