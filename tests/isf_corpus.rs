//! Public ISF files, not ours: every `.fs` that ISF's reference renderer ships
//! (interactive-shader-format 2.9.0 from npm: its examples, VIDVOX's, and its test assets),
//! run by marchlab as the file is, with its DEFAULTs and a given test image for every image
//! input (the package's own `tycho.png`, scaled down), against the reference renderer in
//! headless Chromium on the same driver at two times. The one file the package ships broken
//! (`bad-metadata.fs`, a missing comma) is refused by both, marchlab at its line.
//!
//! `MARCHLAB_CORPUS=DIR` adds every `.fs` there (with its `.vs`), as a user has them (VIDVOX's
//! library is not in any package CI can fetch), and a count; files that need sound or the
//! `IMPORTED` pictures they name (when those are not beside them) are set aside and named.

#[path = "common/browser.rs"]
mod browser;
mod common;

use std::path::{Path, PathBuf};

use marchlab_render::engine::{FrameClock, RenderRequest};
use marchlab_scene::scene::SceneConfig;
use marchlab_shader::dialects::isf::{parse, Kind};
use serde_json::json;

/// The package's folder in the checkout (installed by `.ci/run`).
fn package() -> PathBuf {
    let dir = common::root().join("node_modules/interactive-shader-format");
    assert!(
        dir.join("package.json").is_file(),
        "{}: install ISF's reference renderer as .ci/run does (npm install interactive-shader-format@2.9.0)",
        dir.display()
    );
    dir
}

/// Every `.fs` the package ships, sorted.
fn corpus(package: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for sub in ["examples", "tests/assets"] {
        files.extend(fs_files(&package.join(sub)));
    }
    files.sort();
    files
}

/// The `.fs` files in `dir`, sorted.
fn fs_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("a folder")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "fs"))
        .collect();
    files.sort();
    files
}

/// Why a file of `MARCHLAB_CORPUS` is not drawn here, if it is not.
fn set_aside(file: &Path, header: &marchlab_shader::dialects::isf::Isf) -> Option<String> {
    if header
        .inputs
        .iter()
        .any(|i| matches!(i.kind, Kind::Audio { .. }))
    {
        return Some("needs sound".into());
    }
    let dir = file.parent()?;
    let missing: Vec<&str> = header
        .imported
        .iter()
        .filter(|(_, path)| !dir.join(path).is_file())
        .map(|(name, _)| name.as_str())
        .collect();
    (!missing.is_empty()).then(|| format!("its IMPORTED pictures are not beside it: {missing:?}"))
}

/// The package's picture scaled to 160 x 102 (its aspect) and laid over a gradient, opaque:
/// a PNG for marchlab, its bytes (top row first) for the page. Opaque because the page hands
/// a picture over through a 2D canvas, which keeps colour premultiplied: where the picture is
/// transparent its colour would be lost there (and only there; an ISF host loading the PNG
/// keeps it), and a filter reading `rgb` alone would see another picture.
fn test_image(package: &Path, dir: &Path) -> (PathBuf, serde_json::Value) {
    let mut img = image::open(package.join("examples/tycho.png"))
        .expect("tycho.png")
        .resize_exact(160, 102, image::imageops::FilterType::Triangle)
        .to_rgba8();
    for (x, y, p) in img.enumerate_pixels_mut() {
        let a = u32::from(p[3]);
        let under = [x * 255 / 159, 90, y * 255 / 101];
        for c in 0..3 {
            p[c] = ((u32::from(p[c]) * a + under[c] * (255 - a)) / 255) as u8;
        }
        p[3] = 255;
    }
    let path = dir.join("tycho_small.png");
    img.save(&path).expect("png");
    let page =
        json!({"width": img.width(), "height": img.height(), "pixels": browser::hex(img.as_raw())});
    (path, page)
}

#[test]
fn the_reference_renderers_own_files_give_its_picture() {
    let package = package();
    let files = corpus(&package);
    assert!(files.len() >= 15, "{files:?}");
    let ours = files.len();
    let mut files = files;
    if let Ok(folder) = std::env::var("MARCHLAB_CORPUS") {
        let more = fs_files(Path::new(&folder));
        assert!(!more.is_empty(), "no .fs files in {folder}");
        files.extend(more);
    }
    let dir = tempfile::tempdir().expect("dir");
    let (picture, picture_page) = test_image(&package, dir.path());
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let (mut shaders, mut wants) = (Vec::new(), Vec::new());
    // (stem, code, what marchlab said, from MARCHLAB_CORPUS)
    let mut refused: Vec<(String, String, String, bool)> = Vec::new();
    let mut corpus_pictures = Vec::new();
    'files: for (index, file) in files.iter().enumerate() {
        let from_corpus = index >= ours;
        let stem = file
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .into_owned();
        let code = std::fs::read_to_string(file).expect("read");
        let vertex = std::fs::read_to_string(file.with_extension("vs")).ok();
        let mut config = SceneConfig::from_shader(file);
        let header = match parse(&code) {
            Ok(h) => h,
            Err(e) => {
                // Refused before anything is drawn, at its line: the page must refuse it too.
                let said = config
                    .assemble(&project)
                    .expect_err("a broken header")
                    .to_string();
                assert!(said.contains(&format!("{stem}.fs:{}:", e.line)), "{said}");
                refused.push((stem.clone(), code.clone(), said, from_corpus));
                continue;
            }
        };
        if from_corpus {
            if let Some(why) = set_aside(file, &header) {
                eprintln!("{stem}: set aside: {why}");
                continue;
            }
        }
        let mut images = serde_json::Map::new();
        for input in &header.inputs {
            if matches!(input.kind, Kind::Image) {
                config.images.push((input.name.clone(), picture.clone()));
                images.insert(input.name.clone(), picture_page.clone());
            }
        }
        // A file with passes: the reference renderer shows marchlab's frame N at its N+1.
        let draws = if header.passes.len() > 1 { 2 } else { 1 };
        for time in [0.6, 2.3] {
            let name = format!("{stem} at {time} s");
            config.time = time;
            match engine.load(&project, &config) {
                // A corpus file marchlab will not compile is refused at its line, as a header
                // that is not JSON is: the reference renderer must refuse it too.
                Err(e) if from_corpus => {
                    let said = e.to_string();
                    assert!(
                        said.contains(&format!("{stem}.fs:"))
                            || said.contains(&format!("{stem}.vs:")),
                        "{said}"
                    );
                    refused.push((stem.clone(), code.clone(), said, true));
                    continue 'files;
                }
                loaded => {
                    loaded.expect(&name);
                }
            }
            let request = RenderRequest::new(common::W, common::H).clock(FrameClock {
                date: Some(common::HELD_DATE_S),
                ..FrameClock::of_sequence(0, 60.0)
            });
            let image = engine.render(&config, &request).expect(&name);
            wants.push((name.clone(), image.color));
            if from_corpus {
                corpus_pictures.push(name.clone());
            }
            shaders.push(json!({"name": name, "code": code, "width": common::W, "height": common::H, "time": time, "images": images, "draws": draws, "vertex": vertex}));
        }
    }
    let package_refused: Vec<&str> = refused
        .iter()
        .filter(|r| !r.3)
        .map(|r| r.0.as_str())
        .collect();
    assert_eq!(
        package_refused,
        ["bad-metadata"],
        "the package ships one broken file"
    );
    for (stem, code, _, _) in &refused {
        shaders.push(json!({"name": stem, "code": code, "width": 8, "height": 8, "time": 0.0}));
    }
    let result = browser::run_isf(dir.path(), &shaders);
    let theirs = result["results"].as_array().expect("results");
    for (stem, _, said, _) in &refused {
        let r = theirs
            .iter()
            .find(|r| r["name"] == stem.as_str())
            .expect(stem);
        assert!(
            r["error"].is_string(),
            "{stem}: the reference renderer drew it; marchlab said {said}"
        );
        let first = said.lines().next().unwrap_or("");
        eprintln!("{stem}: refused by both; marchlab: {first}");
    }
    let mut drawn: Vec<serde_json::Value> = theirs
        .iter()
        .filter(|r| !refused.iter().any(|(s, ..)| r["name"] == s.as_str()))
        .cloned()
        .collect();
    // A file of the corpus the reference renderer refuses (WebGL 1 holds GLSL ES 1.00 to its
    // appendix A's limits, which desktop ISF hosts do not) while marchlab draws it is named,
    // not compared; every file the package ships must be drawn by both.
    let mut only_ours = Vec::new();
    drawn.retain(|r| {
        let name = r["name"].as_str().unwrap_or("");
        match r["error"].as_str() {
            Some(e) if corpus_pictures.iter().any(|n| n == name) => {
                only_ours.push(format!(
                    "{name}: drawn by marchlab, refused by the reference renderer: {}",
                    e.lines().next().unwrap_or("")
                ));
                false
            }
            _ => true,
        }
    });
    for line in &only_ours {
        eprintln!("{line}");
    }
    wants.retain(|w| drawn.iter().any(|r| r["name"] == w.0.as_str()));
    if std::env::var_os("MARCHLAB_DUMP").is_some() {
        for (name, ours) in &wants {
            let r = drawn
                .iter()
                .find(|r| r["name"] == name.as_str())
                .expect("drawn");
            let theirs = browser::unhex(r["pixels"].as_str().unwrap_or(""));
            for (what, px) in [("ours", ours.clone()), ("theirs", theirs)] {
                if let Some(img) = image::RgbaImage::from_raw(common::W, common::H, px) {
                    img.save(format!("/tmp/dump_{}_{what}.png", name.replace(' ', "_")))
                        .expect("dump");
                }
            }
        }
    }
    let result = json!({"webgl2": result["webgl2"], "results": drawn});
    let psnrs = browser::psnrs(&result, &wants);
    let good = psnrs.iter().filter(|(_, db)| *db >= 40.0).count();
    eprintln!(
        "{good} of {} pictures at >= 40 dB; {} files refused by both; {} pictures drawn by marchlab only",
        psnrs.len(),
        refused.len(),
        only_ours.len()
    );
    browser::assert_same_pictures(&result, &wants);
}
