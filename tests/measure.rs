//! bench / sweep / cost output, tiles, PNG parameters and debug views, on the real driver.
//! No test here asserts a wall-clock time.

mod common;

use std::process::Command;

use common::*;
use marchlab_capture::capture::RenderParams;
use marchlab_scene::scene::{Named, View};

fn marchlab(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("run marchlab");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn bench_json_has_the_contract_fields() {
    let (ok, out, err) = marchlab(&[
        "bench",
        "--presets",
        "basic,smooth_blend",
        "--sizes",
        "64x48,32x24",
        "--frames",
        "2",
        "--format",
        "json",
    ]);
    assert!(ok, "{err}");
    let rows: serde_json::Value = serde_json::from_str(&out).expect("bench --format json is JSON");
    let rows = rows.as_array().expect("array");
    assert_eq!(rows.len(), 4);
    for r in rows {
        for key in [
            "preset",
            "width",
            "height",
            "frames",
            "median_ms",
            "fps_median",
            "fps_low",
            "evals_per_pixel",
            "steps_per_pixel",
        ] {
            assert!(r.get(key).is_some(), "missing {key} in {r}");
        }
        assert!(r["evals_per_pixel"].as_f64().expect("number") > 1.0);
        assert!(
            r["fps_median"].as_f64().expect("number") >= r["fps_low"].as_f64().expect("number")
        );
    }
    let (ok, md, _) = marchlab(&[
        "bench",
        "--presets",
        "basic",
        "--sizes",
        "32x24",
        "--frames",
        "2",
    ]);
    assert!(ok);
    assert!(
        md.starts_with("GL: "),
        "report starts with the GL strings: {md}"
    );
    assert!(md.contains("| preset | width | height |"));
}

#[test]
fn sweep_reference_is_exact_and_error_falls_as_accuracy_rises() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().to_string_lossy().into_owned();
    // Fewer marching steps = less accurate: PSNR must rise with uMaxSteps.
    let (ok, _, err) = marchlab(&[
        "sweep",
        "--preset",
        "basic",
        "--param",
        "uMaxSteps=4..128:log:4",
        "--size",
        "80x60",
        "--frames",
        "1",
        "--out",
        &out,
        "--reference",
        "uShadowSteps=64",
    ]);
    assert!(ok, "{err}");
    assert!(
        err.contains("reference: "),
        "reference settings printed: {err}"
    );
    let csv = std::fs::read_to_string(dir.path().join("sweep.csv")).expect("sweep.csv");
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    for col in [
        "param",
        "value",
        "median_ms",
        "evals_per_pixel",
        "psnr_db",
        "rmse",
    ] {
        assert!(header.contains(&col), "column {col} in {header:?}");
    }
    let col = |name: &str| header.iter().position(|h| *h == name).expect("col");
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    assert_eq!(rows[0][col("param")], "reference");
    assert_eq!(rows[0][col("psnr_db")], "inf");
    let psnr: Vec<f64> = rows[1..]
        .iter()
        .map(|r| r[col("psnr_db")].parse::<f64>().unwrap_or(f64::INFINITY))
        .collect();
    assert_eq!(psnr.len(), 4);
    for w in psnr.windows(2) {
        assert!(w[1] > w[0], "PSNR must rise with max steps: {psnr:?}");
    }
    for f in [
        "sweep.md",
        "sweep.svg",
        "reference.png",
        "reference.json",
        "uMaxSteps_4.png",
    ] {
        assert!(dir.path().join(f).is_file(), "{f} written");
    }
    let svg = std::fs::read_to_string(dir.path().join("sweep.svg")).expect("svg");
    assert!(svg.contains("<svg") && svg.contains("Pareto front"));
}

#[test]
fn cost_json_lists_effects_then_variants_plain_first() {
    let (ok, out, err) = marchlab(&[
        "cost", "--preset", "basic", "--size", "64x48", "--frames", "1", "--format", "json",
    ]);
    assert!(ok, "{err}");
    let rows: serde_json::Value = serde_json::from_str(&out).expect("json");
    let rows = rows.as_array().expect("array");
    let effects: Vec<&str> = rows
        .iter()
        .filter_map(|r| r.get("effect")?.as_str())
        .collect();
    assert_eq!(effects, vec!["(all)", "soft_shadows", "ao"]);
    let variants: Vec<&str> = rows
        .iter()
        .filter_map(|r| r.get("variant")?.as_str())
        .collect();
    assert_eq!(variants.first(), Some(&"plain"));
    assert_eq!(
        variants,
        vec![
            "plain",
            "relative_eps",
            "overrelax",
            "bounding",
            "analytic_planes",
            "shadow_exit",
            "ao_exit",
            "auto_relax",
            "cone_prepass",
            "depth_reuse",
            "forward_normals"
        ]
    );
    for r in rows {
        for key in [
            "median_ms",
            "evals_per_pixel",
            "psnr_db",
            "samples",
            "floor_db",
            "hit_miss_pct",
            "depth_err_px_p50",
            "depth_err_px_p99",
            "normal_err_deg_p99",
            "time_ratio",
        ] {
            assert!(r.get(key).is_some(), "missing {key} in {r}");
        }
    }
}

#[test]
fn tiled_render_is_bit_identical_to_untiled() {
    let (_ctx, mut engine) = engine();
    let config = preset("demo1");
    engine.load(&project(), &config).expect("load");
    let (w, h) = (161, 121);
    let whole = engine
        .render(&config, &marchlab_render::engine::RenderRequest::new(w, h))
        .expect("whole");
    let tiled = engine
        .render(
            &config,
            &marchlab_render::engine::RenderRequest::new(w, h).tiles((3, 2)),
        )
        .expect("tiled");
    assert!(
        whole.color == tiled.color,
        "tiles differ from the untiled image"
    );
    assert!(whole.stats == tiled.stats);
}

#[test]
fn sizes_beyond_the_driver_limit_need_tiles() {
    let (_ctx, engine) = engine();
    let max = marchlab_gpu::max_size(&engine.gl);
    drop(engine);
    let dir = tempfile::tempdir().expect("tmp");
    let png = dir.path().join("wide.png").to_string_lossy().into_owned();
    let size = format!("{}x4", max + 1);
    let (ok, _, err) = marchlab(&[
        "render",
        "--preset",
        "smooth_blend",
        "--size",
        &size,
        "--out",
        &png,
    ]);
    assert!(!ok, "an untiled render beyond the limit must fail");
    assert!(
        err.contains("--tiles") && err.contains(&max.to_string()),
        "{err}"
    );
    let (ok, _, err) = marchlab(&[
        "render",
        "--preset",
        "smooth_blend",
        "--size",
        &size,
        "--tiles",
        "2x1",
        "--out",
        &png,
    ]);
    assert!(ok, "{err}");
    let img = image::open(&png).expect("png").to_rgba8();
    assert_eq!(img.dimensions(), (max + 1, 4));
}

#[test]
fn png_parameters_round_trip_through_from_png() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = dir.path().join("a.png").to_string_lossy().into_owned();
    let b = dir.path().join("b.png").to_string_lossy().into_owned();
    let (ok, _, err) = marchlab(&[
        "render",
        "--preset",
        "demo1",
        "--size",
        "80x60",
        "--time",
        "2.5",
        "--set",
        "uTwist=-2.0",
        "--set",
        "uMaxSteps=100",
        "--out",
        &a,
    ]);
    assert!(ok, "{err}");
    let params = RenderParams::from_png(std::path::Path::new(&a)).expect("params");
    assert_eq!(params.time, 2.5);
    assert_eq!(params.size, (80, 60));
    assert_eq!(params.uniforms["uTwist"].to_string(), "-2");
    assert_eq!(params.uniforms["uMaxSteps"].to_string(), "100");
    assert!(!params.renderer.is_empty(), "the GL renderer is recorded");
    let chunks =
        marchlab_capture::capture::read_png_text(std::path::Path::new(&a)).expect("chunks");
    for key in [
        "marchlab:preset",
        "marchlab:camera",
        "marchlab:time",
        "marchlab:uniforms",
        "marchlab:effects",
        "marchlab:renderer",
    ] {
        assert!(chunks.iter().any(|(k, _)| k == key), "chunk {key}");
    }
    let (ok, _, err) = marchlab(&["render", "--from-png", &a, "--out", &b]);
    assert!(ok, "{err}");
    let (ia, ib) = (
        image::open(&a).expect("a").to_rgba8(),
        image::open(&b).expect("b").to_rgba8(),
    );
    assert!(ia == ib, "re-render from PNG parameters differs");
    // And it is not the default render: the stored settings mattered.
    let c = dir.path().join("c.png").to_string_lossy().into_owned();
    let (ok, _, _) = marchlab(&[
        "render", "--preset", "demo1", "--size", "80x60", "--out", &c,
    ]);
    assert!(ok);
    assert!(image::open(&c).expect("c").to_rgba8() != ia);
}

#[test]
fn each_debug_view_renders() {
    let (_ctx, mut engine) = engine();
    let mut images = Vec::new();
    for view in View::ALL {
        let mut config = preset("basic");
        config.view = *view;
        let img = render(&mut engine, &config, W, H);
        if *view == View::Nan {
            // No NaN in basic: every pixel is the neutral grey.
            assert!(
                img.color
                    .chunks_exact(4)
                    .all(|p| p[0] == p[1] && p[1] == p[2] && (127..=128).contains(&p[0])),
                "nan view of a clean scene"
            );
        } else {
            assert!(luminance_spread(&img) > 2.0, "view {view} looks constant");
        }
        images.push(img.color);
    }
    for i in 0..images.len() {
        for j in i + 1..images.len() {
            assert!(
                images[i] != images[j],
                "views {} and {} render the same",
                View::ALL[i].name(),
                View::ALL[j].name()
            );
        }
    }
}

#[test]
fn frame_sequences_advance_time() {
    let dir = tempfile::tempdir().expect("tmp");
    let pattern = dir
        .path()
        .join("seq/frame_%04d.png")
        .to_string_lossy()
        .into_owned();
    let (ok, _, err) = marchlab(&[
        "render", "--preset", "demo1", "--size", "64x48", "--frames", "3", "--fps", "2", "--out",
        &pattern,
    ]);
    assert!(ok, "{err}");
    let frames: Vec<RenderParams> = (0..3)
        .map(|i| {
            RenderParams::from_png(&dir.path().join(format!("seq/frame_{i:04}.png")))
                .expect("frame")
        })
        .collect();
    let times: Vec<f64> = frames.iter().map(|p| p.time).collect();
    assert_eq!(
        times,
        vec![1.0, 1.5, 2.0],
        "demo1 starts at time 1.0, 2 fps"
    );
    // Demo 1's light colours change with time, so the frames differ.
    let a = image::open(dir.path().join("seq/frame_0000.png"))
        .expect("a")
        .to_rgba8();
    let b = image::open(dir.path().join("seq/frame_0002.png"))
        .expect("b")
        .to_rgba8();
    assert!(a != b);
    // Without a pattern, several frames need an animation format (x.png would be an APNG).
    let (ok, _, err) = marchlab(&[
        "render", "--preset", "demo1", "--frames", "3", "--out", "x.bmp",
    ]);
    assert!(
        !ok && err.contains("pattern like out/frame_%04d.png"),
        "{err}"
    );
}
