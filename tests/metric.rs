//! The accuracy metric on the real driver: the aliasing floor, per-ray agreement on known
//! geometry, and `sweep.csv` as a standard CSV file.

mod common;

use std::path::Path;

use marchlab_lab::image_diff::compare_rgba;
use marchlab_lab::metric::{agreement, aliasing_floor, rays, resolved};
use marchlab_scene::scene::{Project, SceneConfig};

const SIZE: (u32, u32) = (80, 60);

#[test]
fn the_floor_is_finite_and_identical_sequences_agree_exactly() {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let config = common::preset("demo1");
    engine.load(&project, &config).expect("load");
    let floor = aliasing_floor(&mut engine, &config, SIZE, 4).expect("floor");
    assert!(floor.is_finite() && floor > 10.0, "floor {floor}");
    let a = resolved(&mut engine, &config, SIZE, 4, 0).expect("a");
    let b = resolved(&mut engine, &config, SIZE, 4, 0).expect("b");
    assert!(
        compare_rgba(&a.color, &b.color).psnr_db.is_infinite(),
        "same sequence"
    );
    // A variant that is the reference: infinite PSNR and every ray agrees.
    let r = rays(&mut engine, &project, &config, SIZE).expect("rays");
    let same = agreement(&r, &r);
    assert_eq!(same.hit_miss_pct, 0.0);
    assert_eq!(same.depth_err_px_p99, 0.0);
    // One sample is pixel centres along any sequence: no floor to speak of.
    assert!(aliasing_floor(&mut engine, &config, SIZE, 1)
        .expect("floor")
        .is_infinite());
}

/// A scene seen from inside a sphere of radius `uR` around the camera: every primary ray
/// hits at t = uR exactly.
fn inside_sphere(dir: &Path) -> (Project, SceneConfig) {
    std::fs::create_dir_all(dir.join("scenes")).expect("mkdir");
    std::fs::write(
        dir.join("scenes/inside.glsl"),
        "#include \"../lib/prelude.glsl\"\n\
         uniform float uR = 5.0; // @slider(1, 10)\n\
         Hit sceneObjects(vec3 p) { return Hit(uR - length(p), mat(vec3(0.8))); }\n\
         int sceneLightCount() { return 1; }\n\
         Light sceneLight(int i) { return pointLight(vec3(0.0), vec3(1.0), 1.0); }\n\
         #include \"../lib/main.glsl\"\n",
    )
    .expect("scene");
    std::fs::write(
        dir.join("inside.toml"),
        "title = \"inside\"\nscene = \"scenes/inside.glsl\"\n[camera]\nposition = [0.0, 0.0, 0.0]\nfov = 60.0\n",
    )
    .expect("preset");
    let mut project = common::project();
    project
        .shader_roots
        .insert(0, dir.canonicalize().expect("dir"));
    // The scene includes ../lib from the temp root: point that at the library.
    std::os::unix::fs::symlink(common::root().join("shaders/lib"), dir.join("lib")).expect("link");
    let config = SceneConfig::from_preset(&dir.join("inside.toml")).expect("preset");
    (project, config)
}

#[test]
fn depth_error_in_pixel_footprints_matches_the_analytic_value() {
    let tmp = tempfile::tempdir().expect("tmp");
    let (project, reference) = inside_sphere(tmp.path());
    let (_ctx, mut engine) = common::engine();
    let r = rays(&mut engine, &project, &reference, SIZE).expect("reference rays");
    assert!(
        r.t.iter().all(|t| (*t - 5.0).abs() < 1e-4),
        "every ray hits at 5"
    );
    let mut variant = reference.clone();
    variant
        .values
        .insert("uR".into(), marchlab_shader::UniformValue::Float(5.05));
    let v = rays(&mut engine, &project, &variant, SIZE).expect("variant rays");
    let a = agreement(&v, &r);
    // |t - t_ref| = 0.05; footprint at t = 5: 5 * 2 tan(30 deg) / 60.
    let want = 0.05 / (5.0 * 2.0 * 30f64.to_radians().tan() / 60.0);
    assert_eq!(a.hit_miss_pct, 0.0);
    assert!(
        (a.depth_err_px_p50 - want).abs() < 1e-3,
        "{} vs {want}",
        a.depth_err_px_p50
    );
    assert!(
        (a.depth_err_px_p99 - want).abs() < 1e-3,
        "{} vs {want}",
        a.depth_err_px_p99
    );
    assert!(a.normal_err_deg_p99 < 0.1, "{a:?}");
}

#[test]
fn sweep_csv_is_a_standard_csv_from_its_first_line() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("sweep");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args([
            "sweep",
            "--preset",
            "basic",
            "--param",
            "uShadowK=4..16:2",
            "--size",
            "48x32",
            "--frames",
            "1",
            "--samples",
            "2",
            "--out",
        ])
        .arg(&out)
        .output()
        .expect("sweep");
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    // Read it as any CSV reader would (the `csv` crate: RFC 4180, header row first).
    let mut reader = csv::Reader::from_path(out.join("sweep.csv")).expect("csv");
    let header = reader.headers().expect("header").clone();
    let rows: Vec<std::collections::HashMap<String, String>> = reader
        .records()
        .map(|r| {
            let r = r.expect("record");
            header
                .iter()
                .map(String::from)
                .zip(r.iter().map(String::from))
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 3, "{rows:?}");
    for r in &rows {
        for k in [
            "samples",
            "floor_db",
            "hit_miss_pct",
            "depth_err_px_p50",
            "depth_err_px_p99",
            "normal_err_deg_p99",
            "psnr_db",
        ] {
            assert!(r.contains_key(k), "{k} missing: {r:?}");
        }
    }
    assert_eq!(rows[0]["param"], "reference", "{:?}", rows[0]);
    assert_eq!(rows[0]["psnr_db"], "inf", "{:?}", rows[0]);
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("sweep.json")).expect("json"))
            .expect("parse");
    assert!(json["header"].as_array().is_some_and(|h| !h.is_empty()));
    assert_eq!(json["rows"].as_array().map(Vec::len), Some(3));
}

#[test]
fn the_cone_prepass_keeps_every_preset_within_the_aliasing_floor() {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let size = (64, 48);
    let samples = 8;
    let mut report = Vec::new();
    for name in common::preset_names() {
        let without = common::preset(&name);
        let mut with = without.clone();
        with.marcher
            .push(marchlab_scene::scene::Marcher::ConePrepass);
        engine.load(&project, &without).expect("load");
        let floor = aliasing_floor(&mut engine, &without, size, samples).expect("floor");
        let a = resolved(&mut engine, &without, size, samples, 0).expect("without");
        engine.load(&project, &with).expect("load with");
        let b = resolved(&mut engine, &with, size, samples, 0).expect("with");
        let psnr = compare_rgba(&b.color, &a.color).psnr_db;
        report.push(format!("{name}: {psnr:.1} dB (floor {floor:.1})"));
        assert!(psnr >= floor - 0.5, "{}", report.join("; "));
    }
    eprintln!("{}", report.join("\n"));
}

/// Every preset refined (80x60, 8 samples) without and with `feature`: the PSNR between
/// them, the floor, and (evaluations, steps) per pixel without and with, by preset name.
type Compared = Vec<(String, f64, f64, [(f64, f64); 2])>;

fn with_and_without(feature: marchlab_scene::scene::Marcher) -> Compared {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let (size, samples) = ((80, 60), 8);
    let mut out = Vec::new();
    for name in common::preset_names() {
        let without = common::preset(&name);
        let mut with = without.clone();
        with.marcher.push(feature);
        engine.load(&project, &without).expect("load");
        let floor = aliasing_floor(&mut engine, &without, size, samples).expect("floor");
        let a = resolved(&mut engine, &without, size, samples, 0).expect("without");
        engine.load(&project, &with).expect("load with");
        let b = resolved(&mut engine, &with, size, samples, 0).expect("with");
        let psnr = compare_rgba(&b.color, &a.color).psnr_db;
        let work = |r: &marchlab_gpu::Readback| (r.stat_mean(0), r.stat_mean(1));
        out.push((name, psnr, floor, [work(&a), work(&b)]));
    }
    out
}

fn report(rows: &Compared) -> String {
    rows.iter()
        .map(|(name, psnr, floor, [a, b])| {
            format!(
                "{name}: {psnr:.1} dB (floor {floor:.1}), evaluations {:.2} -> {:.2}, steps {:.2} -> {:.2} per pixel",
                a.0, b.0, a.1, b.1
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn depth_reuse_keeps_every_preset_within_the_aliasing_floor_and_costs_less() {
    let rows = with_and_without(marchlab_scene::scene::Marcher::DepthReuse);
    let report = report(&rows);
    eprintln!("{report}");
    for (_, psnr, floor, [a, b]) in &rows {
        assert!(*psnr >= floor - 0.5, "{report}");
        // The first sample marches from the camera, the later ones start near their hits:
        // never more steps.
        assert!(b.1 <= a.1 + 1e-3, "{report}");
    }
    // Primary rays that march far save most: the thesis's Fractal (80x60, 8 samples: the
    // later seven save about a third of their steps).
    let fractal = rows
        .iter()
        .find(|r| r.0 == "fractal")
        .expect("the fractal preset");
    let [(_, plain), (_, reused)] = fractal.3;
    assert!(reused < 0.85 * plain, "{report}");
}

/// The Fractal with the cost table's marcher up to `depth_reuse` (the cone pre-pass on).
fn fractal_reusing() -> SceneConfig {
    use marchlab_scene::scene::Marcher;
    let mut config = common::preset("fractal");
    config.marcher = vec![
        Marcher::RelativeEps,
        Marcher::AutoRelax,
        Marcher::Bounding,
        Marcher::ConePrepass,
        Marcher::DepthReuse,
    ];
    config
}

/// A refinement's samples 0..n into `target`, with `between` drawn after the first one.
fn refine_with(
    engine: &mut marchlab_render::engine::Engine,
    target: &marchlab_gpu::Target,
    config: &SceneConfig,
    samples: u32,
    between: impl Fn(&mut marchlab_render::engine::Engine),
) -> Vec<u8> {
    use marchlab_render::engine::passes::sample_clock;
    let (w, h) = (target.width, target.height);
    for n in 0..samples {
        let clock = sample_clock(Default::default(), n, samples);
        engine.draw(target, config, clock, [w, h], [0, 0]);
        if n == 0 {
            between(engine);
        }
    }
    target.read(&engine.gl).color
}

/// A later refinement sample reads the first sample's cone pre-pass again (the same
/// camera, time and field give the same starts) rather than drawing it: the pre-pass is
/// drawn once per refinement. A pre-pass drawn in between for another camera is not taken
/// for the first's: the next sample draws it again and the image is the same bit for bit.
#[test]
fn later_samples_read_the_first_samples_cone_prepass_unless_another_was_drawn() {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let config = fractal_reusing();
    engine.load(&project, &config).expect("load");
    let target =
        marchlab_gpu::Target::with(&engine.gl, 80, 60, marchlab_gpu::ColorFormat::Rgba32F, true)
            .expect("target");
    let draws = |e: &marchlab_render::engine::Engine| e.loaded().expect("loaded").cone_draws;
    let before = draws(&engine);
    let alone = refine_with(&mut engine, &target, &config, 6, |_| {});
    assert_eq!(draws(&engine) - before, 1, "one pre-pass for six samples");
    let mut moved = config.clone();
    moved.camera.position.x += 1.3;
    moved.camera.yaw += 20.0;
    let other =
        marchlab_gpu::Target::with(&engine.gl, 80, 60, marchlab_gpu::ColorFormat::Rgba8, true)
            .expect("other target");
    let before = draws(&engine);
    let interrupted = refine_with(&mut engine, &target, &config, 6, |e| {
        e.draw(&other, &moved, Default::default(), [80, 60], [0, 0]);
    });
    assert!(
        alone == interrupted,
        "the same image with a draw in between"
    );
    assert_eq!(
        draws(&engine) - before,
        3,
        "the first sample's, the other camera's, then this camera's again"
    );
}

/// `forward_normals` changes the estimator, not the surface: every preset's refined image
/// stays within the aliasing floor of the tetrahedron's, for fewer evaluations.
#[test]
fn forward_normals_keep_every_preset_within_the_aliasing_floor_for_fewer_evaluations() {
    let rows = with_and_without(marchlab_scene::scene::Marcher::ForwardNormals);
    let report = report(&rows);
    eprintln!("{report}");
    for (_, psnr, floor, [a, b]) in &rows {
        assert!(*psnr >= floor - 0.5, "{report}");
        assert!(b.0 <= a.0 + 1e-3, "{report}");
    }
}
