//! The same pixels as Shadertoy: our own single-pass shaders that lean on GLSL ES 3.00 and
//! WebGL semantics (uninitialised locals, an `out` parameter read before it is written, a
//! division by zero inside `clamp`, a `fract(sin(x) * 43758.5)` hash, a function of its own
//! named `textureCube`, `__LINE__`, NaN and Inf channels) rendered by marchlab as a project
//! and by headless Chromium wrapped as Shadertoy wraps a pass.

#[path = "common/browser.rs"]
mod browser;
mod common;

use marchlab_scene::scene::SceneConfig;

#[test]
fn shadertoy_semantics_give_the_browsers_picture() {
    let dir = tempfile::tempdir().expect("dir");
    let shaders = common::root().join("tests/browser/fidelity");
    let mut names: Vec<_> = std::fs::read_dir(&shaders)
        .expect("fidelity shaders")
        .map(|e| e.expect("entry").path())
        .collect();
    names.sort();
    assert!(names.len() >= 4, "{names:?}");
    let (_ctx, mut engine) = common::engine();
    let (mut passes, mut wants) = (Vec::new(), Vec::new());
    for file in &names {
        let name = file
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .into_owned();
        let code = std::fs::read_to_string(file).expect("read");
        let project = dir.path().join(&name);
        common::write(&project, "image.glsl", &code);
        let mut config = SceneConfig::from_project(&project);
        config.time = 1.25;
        wants.push((
            name.clone(),
            common::render(&mut engine, &config, common::W, common::H).color,
        ));
        passes.push(browser::pass(&name, &code, 1.25, &[]));
    }
    let result = browser::run_page(dir.path(), &passes);
    let psnrs = browser::psnrs(&result, &wants);
    let report = browser::report(&psnrs);
    eprintln!("{report}");
    assert!(psnrs.iter().all(|(_, db)| *db >= 40.0), "{report}");
}
