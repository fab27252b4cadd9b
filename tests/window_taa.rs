//! The window's temporal reprojection from the console: `taa on|off|weight|nofill` switch
//! it (the fps line says which), the weight view shows the history's weight instead of the
//! scene, and a bad mode is named.

mod common;

#[path = "common/xvfb.rs"]
mod xvfb;

#[path = "common/app.rs"]
mod app;

use app::App;

#[test]
fn taa_switches_from_the_console_and_shows_its_weight() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let mut app = App::start(&x.display, &common::root().join("shaders"), "basic");
    // On by default, llvmpipe included (it gains 3.5 dB there for ~10 % of the frame rate).
    assert!(app.cmd("fps").ends_with("taa=on"), "starts with it");
    assert_eq!(app.cmd("taa off"), "ok");
    assert!(app.cmd("fps").ends_with("taa=off"));
    assert_eq!(app.cmd("taa nofill"), "ok");
    assert!(app.cmd("fps").ends_with("taa=nofill"));
    assert_eq!(app.cmd("taa on"), "ok");
    assert!(app.cmd("fps").ends_with("taa=on"));
    assert_eq!(app.cmd("pause"), "ok");
    // Moving frames through the history, then its weight.
    for k in 0..6 {
        assert_eq!(
            app.cmd(&format!("camera {} 1 5 0 -10", 0.02 * f64::from(k))),
            "ok"
        );
        assert!(app.cmd("wait-frames 1").starts_with("ok"));
    }
    assert_eq!(app.cmd("taa weight"), "ok");
    assert_eq!(app.cmd("camera 0.2 1 5 0 -10"), "ok");
    let shot = tmp.path().join("weight.png");
    let bytes = app.screenshot(&shot);
    assert!(!bytes.is_empty());
    let img = image::open(&shot).expect("png").to_rgba8();
    // The weight palette: red and green grow together (w, w^2), blue falls; the scene's
    // checkerboard and sky are grey and blue-white, which it never is.
    let palette = img.pixels().filter(|p| {
        let [r, g, b, _] = p.0;
        let w = f64::from(r) / 255.0;
        (f64::from(g) / 255.0 - w * w).abs() < 0.03
            && (f64::from(b) / 255.0 - (0.25 + 0.5 * (1.0 - w))).abs() < 0.03
    });
    let share = palette.count() as f64 / f64::from(img.width() * img.height());
    assert!(
        share > 0.95,
        "{:.0} % of the pixels show the weight palette",
        share * 100.0
    );
    assert!(app
        .cmd("taa sometimes")
        .starts_with("error: `sometimes`: use on, off, weight or nofill"));
    assert_eq!(app.cmd("taa off"), "ok");
    assert!(app.cmd("fps").ends_with("taa=off"));
    app.cmd("quit");
}

/// A Shadertoy pass that flies its own camera through a field of spheres with `iTime`.
const FLY: &str = "float map(vec3 p) {
    vec3 q = mod(p + 1.0, 2.0) - 1.0;
    return length(q) - 0.35;
}
void mainImage(out vec4 o, in vec2 f) {
    vec2 uv = (2.0 * f - iResolution.xy) / iResolution.y;
    // y = 1 lies midway between rows of spheres: the camera is never inside one (at
    // iTime near 0, y = 0.2 was, and the image was one flat colour).
    vec3 ro = vec3(0.3 * sin(iTime), 1.0, 2.0 * iTime);
    vec3 rd = normalize(vec3(uv, 1.6));
    float t = 0.0;
    for (int i = 0; i < 64; i++) {
        float d = map(ro + rd * t);
        if (d < 1e-3 || t > 20.0) break;
        t += d;
    }
    vec3 p = ro + rd * t;
    vec3 c = 0.5 + 0.5 * cos(vec3(0.0, 2.0, 4.0) + floor(p.z + 1.0) + p);
    o = vec4(c * exp(-0.12 * t), 1.0);
}
";

#[test]
fn a_playing_shadertoy_pass_is_as_good_as_the_plain_upscale_of_the_same_time() {
    let x = xvfb::Xvfb::start();
    let tmp = tempfile::tempdir().expect("tmp");
    let pass = common::write(tmp.path(), "fly.glsl", FLY);
    let size = format!("{}x{}", common::W, common::H);
    let mut app = App::spawn(
        &x.display,
        &[
            "run",
            "--shader",
            pass.to_str().expect("utf-8"),
            "--size",
            &size,
        ],
        &[],
    );
    // Time plays and the camera is the shader's: every frame is a moving one, at 1/2.
    assert_eq!(app.cmd("scale 0.5"), "ok");
    let (_ctx, mut engine) = common::engine();
    let targets = common::window_targets(&engine.gl.clone(), 0.5);
    let mut rows = Vec::new();
    for k in 0..3 {
        assert!(app.cmd("wait-frames 2").starts_with("ok frames="));
        let shot = tmp.path().join(format!("moving{k}.png"));
        let window = app.screenshot(&shot);
        let config = marchlab_capture::capture::RenderParams::from_png(&shot)
            .and_then(|p| p.to_config())
            .expect("the screenshot's parameters");
        assert!(config.time > 0.0, "time plays: {}", config.time);
        engine
            .load(&common::project(), &config)
            .expect("the pass builds");
        let full = engine
            .render(
                &config,
                &marchlab_render::engine::RenderRequest::new(common::W, common::H),
            )
            .expect("full render")
            .color;
        let plain = common::upscaled(&mut engine, &targets, &config, 0.5);
        let shown = marchlab_lab::image_diff::compare_rgba(&window, &full).psnr_db;
        let upscaled = marchlab_lab::image_diff::compare_rgba(&plain, &full).psnr_db;
        rows.push(format!(
            "t={:.3}: window {shown:.2} dB, plain {upscaled:.2} dB",
            config.time
        ));
        assert!(shown >= upscaled - 0.01, "{}", rows.join("; "));
        assert!(
            upscaled < 60.0,
            "a moving frame at 1/2 differs from the full render"
        );
    }
    eprintln!("{}", rows.join("\n"));
    assert_eq!(app.cmd("quit"), "ok");
}
