//! The call-site restructuring of the shader library (fewer inlined copies of the scene,
//! faster compiles) changes no image and no evaluation count: every preset rendered with
//! today's library and with the one before it (bench/shaders-v0.tar.gz) agrees to >= 50 dB, with
//! the same SDF evaluations and marching steps per pixel.

mod common;

use common::*;
use marchlab_scene::scene::{Project, SceneConfig};

/// The frozen library, unpacked for as long as the returned guard lives.
fn baseline() -> (Project, marchlab_lab::baseline::Baseline) {
    let b = marchlab_lab::baseline::Baseline::open(&root().join("bench/shaders-v0.tar.gz"))
        .expect("bench/shaders-v0.tar.gz");
    let project = Project {
        shader_roots: vec![b.root().to_path_buf()],
        presets_dir: root().join("presets"),
        fallback_presets: None,
    };
    (project, b)
}

#[test]
fn the_restructured_library_keeps_every_image_and_evaluation_count() {
    let (_ctx, mut engine) = engine();
    let (before, _unpacked) = baseline();
    let now = project();
    let mut report = Vec::new();
    for (name, file) in now.preset_files() {
        let config = SceneConfig::from_preset(&file).expect("preset");
        // Presets added after the frozen library (the library preset) have no scene there.
        let scene = config
            .preset()
            .map(|(_, p)| p.scene.clone())
            .expect("a preset");
        if !before.shader_roots[0].join(&scene).is_file() {
            report.push(format!(
                "{name}: not in the library before ({})",
                scene.display()
            ));
            continue;
        }
        let mut draw = |p: &Project| {
            engine
                .load(p, &config)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            engine
                .render(&config, &marchlab_render::engine::RenderRequest::new(W, H))
                .expect("render")
        };
        let (a, b) = (draw(&now), draw(&before));
        let e = marchlab_lab::image_diff::compare(&a, &b);
        let (evals, evals_before) = (a.stat_mean(0), b.stat_mean(0));
        let (steps, steps_before) = (a.stat_mean(1), b.stat_mean(1));
        report.push(format!(
            "{name}: {:.1} dB, evals {evals:.2} (before {evals_before:.2}), steps {steps:.2} (before {steps_before:.2})",
            e.psnr_db
        ));
        assert!(
            e.psnr_db >= 50.0,
            "{name}: {:.2} dB against the library before",
            e.psnr_db
        );
        assert!(
            evals <= evals_before + 1e-6,
            "{name}: evaluations rose: {evals} > {evals_before}"
        );
        assert!(
            steps <= steps_before + 1e-6,
            "{name}: steps rose: {steps} > {steps_before}"
        );
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
fn the_scene_is_inlined_once_per_kind_of_query() {
    // Demo 2 uses every ray kind (primary, reflection, refraction inside, Fresnel, shadow,
    // AO): the restructured renderer traces them all through one call.
    let config = preset("demo2");
    let now = config.assemble(&project()).expect("assemble");
    let (lib, _unpacked) = baseline();
    let before = config.assemble(&lib).expect("assemble");
    let copies = |s: &str| marchlab_shader::callgraph::CallGraph::of(s).copies("sceneObjects");
    assert_eq!(copies(&before.assembled.source), 45);
    assert_eq!(copies(&now.assembled.source), 5);
}

#[test]
fn the_program_cache_reuses_programs_and_frees_what_it_evicts() {
    use glow::HasContext;
    let (_ctx, mut engine) = engine();
    let dir = tempfile::tempdir().expect("tmp");
    let file = dir.path().join("toy.glsl");
    let toy = |i: usize| {
        format!("void mainImage(out vec4 c, in vec2 f) {{ c = vec4({i}.0 / 255.0); }}\n")
    };
    let config = SceneConfig::from_shader(&file);
    let load = |engine: &mut marchlab_render::engine::Engine, i: usize| {
        std::fs::write(&file, toy(i)).expect("write");
        engine.load(&project(), &config).expect("load").program.raw
    };
    let first = load(&mut engine, 0);
    let second = load(&mut engine, 1);
    assert_ne!(first, second, "a real change builds a new program");
    assert_eq!(
        load(&mut engine, 0),
        first,
        "undoing the edit reuses the first program"
    );
    assert_eq!(load(&mut engine, 1), second);
    // Fill the cache past its bound: the least recently used programs are deleted.
    let mut raws = vec![first, second];
    for i in 2..(marchlab_render::engine::CACHE_PROGRAMS + 4) {
        raws.push(load(&mut engine, i));
    }
    assert_eq!(
        engine.cached_programs(),
        marchlab_render::engine::CACHE_PROGRAMS
    );
    let gl = engine.gl.clone();
    // SAFETY: querying program names on the current context.
    let live = |r: &glow::Program| unsafe { gl.is_program(*r) };
    let alive = raws.iter().filter(|r| live(r)).count();
    assert_eq!(
        alive,
        marchlab_render::engine::CACHE_PROGRAMS + 1,
        "cache + the one in use"
    );
    assert!(!live(&first), "the oldest was evicted and deleted");
    assert!(live(raws.last().expect("last")), "the one in use is alive");
}
