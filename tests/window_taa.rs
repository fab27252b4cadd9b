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
