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
        .starts_with("k,t,d,step,omega,evals\n"));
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
    let config = marchlab::scene::SceneConfig::from_shader(&shader);
    let rays = marchlab::metric::rays(&mut engine, &project, &config, (w, h)).expect("rays");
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
