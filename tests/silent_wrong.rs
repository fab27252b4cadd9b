//! Inputs that used to give a silent wrong result on the Shadertoy surfaces (issue 19), run
//! through the real binary on real files and the real driver.

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

use cli::marchlab_in;
use marchlab_render::engine::RenderRequest;

fn write(dir: &Path, files: &[(&str, &str)]) {
    std::fs::create_dir_all(dir).expect("mkdir");
    for (name, text) in files {
        std::fs::write(dir.join(name), text).expect("write");
    }
}

fn ok(dir: &Path, args: &[&str]) -> String {
    let (code, text) = marchlab_in(dir, args, &[]);
    assert_eq!(code, Some(0), "marchlab {}: {text}", args.join(" "));
    text
}

fn fails(dir: &Path, args: &[&str]) -> String {
    let (code, text) = marchlab_in(dir, args, &[]);
    assert_eq!(code, Some(1), "marchlab {}: {text}", args.join(" "));
    text
}

fn pixel(png: &Path, x: u32, y: u32) -> [u8; 4] {
    image::open(png).expect("png").to_rgba8().get_pixel(x, y).0
}

const COPY0: &str =
    "void mainImage(out vec4 o, in vec2 p) { o = texelFetch(iChannel0, ivec2(p), 0); }\n";

#[test]
fn buffers_listed_out_of_order_run_in_shadertoy_order() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    let input = |id: &str| serde_json::json!({"id": id, "src": "/media/previz/buffer00.png", "ctype": "buffer", "channel": 0});
    let red = "void mainImage(out vec4 o, in vec2 p) { o = vec4(1.0, 0.0, 0.0, 1.0); }\n";
    let json = serde_json::json!({"Shader": {"renderpass": [
        {"type": "buffer", "name": "Buf B", "code": COPY0, "inputs": [input("idA")], "outputs": [{"id": "idB"}]},
        {"type": "image", "name": "Image", "code": COPY0, "inputs": [input("idB")], "outputs": []},
        {"type": "buffer", "name": "Buf A", "code": red, "inputs": [], "outputs": [{"id": "idA"}]},
    ]}});
    std::fs::write(d.join("s.json"), json.to_string()).expect("json");
    ok(d, &["import-shadertoy", "s.json", "--out", "p"]);
    ok(
        d,
        &[
            "render",
            "--project",
            "p",
            "--size",
            "8x8",
            "--out",
            "f0.png",
        ],
    );
    assert_eq!(
        pixel(&d.join("f0.png"), 3, 3),
        [255, 0, 0, 255],
        "frame 0 reads A through B"
    );
}

#[test]
fn project_errors_come_all_at_once_and_at_the_real_line() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("p");
    write(
        &p,
        &[
            (
                "image.glsl",
                "void mainImage(out vec4 o, in vec2 p) {\n  o = vec4(imageMissing);\n}\n",
            ),
            (
                "buffer_a.glsl",
                "#line 500\nvoid mainImage(out vec4 o, in vec2 p) {\n  o = vec4(aMissing);\n}\n",
            ),
            (
                "buffer_b.glsl",
                "void mainImage(out vec4 o, in vec2 p) {\n\n  o = vec4(bMissing);\n}\n",
            ),
        ],
    );
    let text = fails(tmp.path(), &["check", "--project", "p"]);
    for want in ["image.glsl:2:", "buffer_a.glsl:3:", "buffer_b.glsl:3:"] {
        assert!(text.contains(want), "{want}: {text}");
    }
    assert!(!text.contains("marchlab generated"), "{text}");
    std::fs::create_dir(p.join("shadertoy.toml")).expect("mkdir");
    let text = fails(tmp.path(), &["check", "--project", "p"]);
    assert!(text.contains("shadertoy.toml must be a file"), "{text}");
}

#[test]
fn nan_in_a_buffer_is_named_and_debug_views_are_refused() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("p");
    write(&p, &[
        ("buffer_a.glsl", "void mainImage(out vec4 o, in vec2 p) { float z = 0.0; o = vec4(z / z, 1.0 / z, 0.0, 1.0); }\n"),
        ("image.glsl", COPY0),
        ("shadertoy.toml", "[image]\niChannel0 = { buffer = \"a\" }\n"),
    ]);
    let text = ok(
        tmp.path(),
        &[
            "render",
            "--project",
            "p",
            "--size",
            "8x8",
            "--out",
            "n.png",
        ],
    );
    assert!(
        text.contains("buffer_a.glsl: wrote NaN/Inf in 64 pixels at frame 0"),
        "{text}"
    );
    assert!(
        text.contains("64 pixels are NaN/Inf in the image pass"),
        "{text}"
    );
    for view in ["nan", "steps"] {
        let text = fails(
            tmp.path(),
            &[
                "render",
                "--project",
                "p",
                "--size",
                "8x8",
                "--view",
                view,
                "--out",
                "v.png",
            ],
        );
        assert!(
            text.contains("a Shadertoy project shows its image pass"),
            "{text}"
        );
    }
}

#[test]
fn only_the_documented_pattern_numbers_frames() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    write(
        d,
        &[(
            "ok.glsl",
            "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n",
        )],
    );
    for (out, want) in [
        ("f_%i.png", "`%i` is not a frame number"),
        ("d%x/f_%04d.png", "2 `%` signs"),
        ("d%02d/f.png", "lies in a folder name"),
        // Several frames into one .png are an APNG now; another extension is refused.
        ("f.tga", "not an animation format for --frames 3"),
    ] {
        let text = fails(
            d,
            &[
                "render", "--shader", "ok.glsl", "--size", "4x4", "--frames", "3", "--out", out,
            ],
        );
        assert!(text.contains(want), "{out}: {text}");
    }
    let left: Vec<_> = std::fs::read_dir(d)
        .expect("dir")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name())
        .collect();
    assert_eq!(left.len(), 1, "nothing written: {left:?}");
}

#[test]
fn a_frame_re_renders_as_that_frame() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("p");
    write(&p, &[
        ("buffer_a.glsl", "void mainImage(out vec4 o, in vec2 p) { o = iFrame == 0 ? vec4(0.0) : texelFetch(iChannel0, ivec2(p), 0) + vec4(0.25); }\n"),
        ("image.glsl", COPY0),
        ("shadertoy.toml", "[buffer_a]\niChannel0 = { buffer = \"a\" }\n[image]\niChannel0 = { buffer = \"a\" }\n"),
    ]);
    let d = tmp.path();
    ok(
        d,
        &[
            "render",
            "--project",
            "p",
            "--size",
            "4x4",
            "--frames",
            "3",
            "--fps",
            "60",
            "--out",
            "f_%d.png",
        ],
    );
    assert_eq!(
        pixel(&d.join("f_2.png"), 1, 1)[0],
        128,
        "frame 2: two steps of 0.25"
    );
    ok(
        d,
        &["render", "--from-png", "f_2.png", "--out", "again.png"],
    );
    let a = image::open(d.join("f_2.png")).expect("a").to_rgba8();
    let b = image::open(d.join("again.png")).expect("b").to_rgba8();
    assert_eq!(a.as_raw(), b.as_raw(), "frame 2 re-rendered as frame 2");
}

#[test]
fn shaders_shadertoy_runs_run_here() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    write(d, &[
        ("own.glsl", "uniform sampler2D iChannel0;\nuniform vec3 iResolution;\nvoid mainImage(out vec4 o, in vec2 u) { o = vec4(u / iResolution.xy, texture(iChannel0, u).b, 1.0); }\n"),
        ("golf.glsl", "#define mainImage(O,u) O = vec4(u/iResolution.xy, 0, 1)\n"),
    ]);
    ok(
        d,
        &[
            "render", "--shader", "own.glsl", "--size", "8x8", "--out", "own.png",
        ],
    );
    ok(
        d,
        &[
            "render",
            "--shader",
            "golf.glsl",
            "--size",
            "8x8",
            "--out",
            "golf.png",
        ],
    );
    // u / iResolution.xy with u the whole pixel centre: red rises left to right.
    let g = |x| pixel(&d.join("golf.png"), x, 0)[0];
    assert!(g(0) < 30 && g(7) > 220, "{} {}", g(0), g(7));
    let p = d.join("p");
    write(&p, &[
        ("common.glsl", "#define mainImage(O,u) O = texelFetch(iChannel0, ivec2(u), 0) + vec4(0.5, 0.0, 0.0, 1.0)\n"),
        ("buffer_a.glsl", ""),
        ("image.glsl", ""),
        ("shadertoy.toml", "[image]\niChannel0 = { buffer = \"a\" }\n"),
    ]);
    ok(
        d,
        &[
            "render",
            "--project",
            "p",
            "--size",
            "4x4",
            "--out",
            "m.png",
        ],
    );
    assert_eq!(
        pixel(&d.join("m.png"), 1, 1)[0],
        255,
        "A's 0.5 plus the image's 0.5"
    );
}

/// Buffers the driver cannot make (wider than GL_MAX_TEXTURE_SIZE, the image drawn in two
/// tiles that fit) skip the buffer passes with a warning naming the pass, never silently.
#[test]
fn buffers_that_cannot_be_made_are_a_warning_not_silence() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("p");
    write(
        &p,
        &[
            (
                "buffer_a.glsl",
                "void mainImage(out vec4 o, in vec2 p) { o = vec4(1.0); }\n",
            ),
            ("image.glsl", COPY0),
            (
                "shadertoy.toml",
                "[image]\niChannel0 = { buffer = \"a\" }\n",
            ),
        ],
    );
    let ctx = marchlab_gpu::HeadlessContext::new().expect("context");
    let mut engine = marchlab_render::engine::Engine::new(ctx.gl.clone()).expect("engine");
    let project = marchlab_scene::scene::Project {
        shader_roots: vec![],
        presets_dir: tmp.path().to_path_buf(),
        fallback_presets: None,
    };
    let config = marchlab_scene::scene::SceneConfig::from_project(&p);
    engine.load(&project, &config).expect("load");
    use glow::HasContext;
    // SAFETY: an integer query on the current context.
    let max = unsafe { ctx.gl.get_parameter_i32(glow::MAX_TEXTURE_SIZE) } as u32;
    engine
        .render(&config, &RenderRequest::new(4, 2))
        .expect("small");
    assert!(engine.take_warnings().is_empty());
    engine
        .render(&config, &RenderRequest::new(max + 2, 1).tiles((2, 1)))
        .expect("two tiles");
    let warnings: Vec<String> = engine
        .take_warnings()
        .iter()
        .map(|w| w.to_string())
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains("buffer_a.glsl: warning: buffer passes skipped"),
        "{warnings:?}"
    );
}

/// The one rule for what a project cannot take holds for the window's view menu too (it
/// sets the config and builds): the build fails naming the project, never ignores it.
#[test]
fn a_debug_view_of_a_project_is_refused_by_the_build_itself() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("p");
    write(&p, &[("image.glsl", COPY0)]);
    let project = marchlab_scene::scene::Project {
        shader_roots: vec![],
        presets_dir: tmp.path().to_path_buf(),
        fallback_presets: None,
    };
    let mut config = marchlab_scene::scene::SceneConfig::from_project(&p);
    assert!(config.assemble(&project).is_ok());
    config.view = marchlab_scene::scene::View::Steps;
    let e = config.assemble(&project).expect_err("refused").to_string();
    assert!(
        e.contains("p: error: view `steps`: a Shadertoy project shows its image pass"),
        "{e}"
    );
    config.view = marchlab_scene::scene::View::Color;
    config.effects = vec![marchlab_scene::scene::Effect::Ao];
    let e = config.assemble(&project).expect_err("refused").to_string();
    assert!(e.contains("effects [ao] / marcher []"), "{e}");
}

#[test]
fn hw_performance_is_1_so_a_pass_takes_its_desktop_branch() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    // iq's idiom: the mobile branch of a pass is compiled only where HW_PERFORMANCE is 0.
    let pass = "#if HW_PERFORMANCE==0\n#error mobile branch taken\n#endif\nvoid mainImage(out vec4 o, in vec2 p) { o = vec4(float(HW_PERFORMANCE), 0.0, 0.0, 1.0); }\n";
    write(d, &[("st.glsl", pass)]);
    ok(
        d,
        &[
            "render", "--shader", "st.glsl", "--size", "8x8", "--out", "st.png",
        ],
    );
    assert_eq!(pixel(&d.join("st.png"), 3, 3), [255, 0, 0, 255]);
    write(&d.join("p"), &[("image.glsl", pass)]);
    ok(
        d,
        &[
            "render",
            "--project",
            "p",
            "--size",
            "8x8",
            "--out",
            "p.png",
        ],
    );
    assert_eq!(pixel(&d.join("p.png"), 3, 3), [255, 0, 0, 255]);
}

#[test]
fn an_input_of_a_pass_the_json_lacks_reads_black_with_a_warning_and_so_does_an_unbound_one() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    // A white texture on iChannel0 sits on texture unit 0: a channel left unbound must not
    // read it.
    image::RgbaImage::from_pixel(4, 4, image::Rgba([255, 255, 255, 255]))
        .save(d.join("white.png"))
        .expect("white");
    let code = "void mainImage(out vec4 o, in vec2 p) { vec2 uv = p / iResolution.xy; o = vec4(texture(iChannel0, uv).r, texture(iChannel1, uv).g + iChannelResolution[1].x, texture(iChannel2, uv).b, 1.0); }";
    let json = serde_json::json!({"Shader": {"renderpass": [
        {"type": "image", "name": "Image", "code": code, "outputs": [], "inputs": [
            {"id": "t", "src": "/media/a/white.png", "ctype": "texture", "channel": 0},
            {"id": "gone", "src": "/media/previz/buffer02.png", "ctype": "buffer", "channel": 1},
        ]},
    ]}});
    std::fs::write(d.join("s.json"), json.to_string()).expect("json");
    let text = ok(d, &["import-shadertoy", "s.json", "--out", "p"]);
    assert!(
        text.contains("warning: Image iChannel1 reads Buffer C, which this JSON has no pass for"),
        "{text}"
    );
    ok(
        d,
        &[
            "render",
            "--project",
            "p",
            "--size",
            "8x8",
            "--out",
            "p.png",
        ],
    );
    assert_eq!(
        pixel(&d.join("p.png"), 3, 3),
        [255, 0, 0, 255],
        "white from iChannel0; iChannel1 (empty) and iChannel2 (unbound) black, size 0"
    );
    let check = ok(d, &["check", "--project", "p"]);
    assert!(
        check.contains(
            "warning: [image] iChannel1 is empty (Buffer C was not in the imported JSON)"
        ),
        "{check}"
    );
}

/// A file from another home used to compile as marchlab's own and draw a NaN image with
/// exit 0. A glslCanvas file (The Book of Shaders) now runs as glslCanvas runs it (its
/// picture: tests/glslcanvas.rs) and says so in one line, as does an ISF file
/// (tests/isf.rs), and a GLSL Sandbox file with its backbuffer; what is missing (an ISF image
/// input without a picture, a VS Code Shader Toy channel's missing file) is refused by
/// `render` and `check` at the line that shows it,
/// saying how to port it, and nothing is written.
#[test]
fn a_shader_of_another_home_runs_as_glslcanvas_or_is_refused_at_its_line() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    write(d, &[("book.frag", "#ifdef GL_ES\nprecision mediump float;\n#endif\n\nuniform vec2 u_resolution;\nuniform float u_time;\n\nvoid main() {\n    vec2 st = gl_FragCoord.xy / u_resolution.xy;\n    gl_FragColor = vec4(st.x, st.y, abs(sin(u_time)), 1.0);\n}\n")]);
    let out = ok(
        d,
        &[
            "render",
            "--shader",
            "book.frag",
            "--size",
            "32x24",
            "--time",
            "0.5",
            "--out",
            "book.png",
        ],
    );
    assert!(
        out.contains("book.frag:5: note: read as glslCanvas / The Book of Shaders"),
        "{out}"
    );
    assert!(!out.contains("NaN"), "{out}");
    // Bottom-left dark, top-right red and green: st runs across the image; blue sin(0.5).
    let (bl, tr) = (
        pixel(&d.join("book.png"), 0, 23),
        pixel(&d.join("book.png"), 31, 0),
    );
    assert!(
        bl[0] < 8 && bl[1] < 8 && tr[0] > 245 && tr[1] > 235,
        "{bl:?} {tr:?}"
    );
    assert!((i32::from(bl[2]) - 122).abs() <= 2, "{bl:?}");
    assert!(ok(d, &["check", "book.frag"]).contains("ok book.frag"));
    // A single-pass ISF generator runs, its input a control set from the command line.
    write(d, &[("gen.fs", "/*{\n  \"ISFVSN\": \"2\",\n  \"INPUTS\": [ { \"NAME\": \"level\", \"TYPE\": \"float\", \"DEFAULT\": 0.5, \"MIN\": 0, \"MAX\": 1 } ]\n}*/\nvoid main() { gl_FragColor = vec4(isf_FragNormCoord * level, level, 1.0); }\n")]);
    let out = ok(
        d,
        &[
            "render", "--shader", "gen.fs", "--size", "32x24", "--set", "level=1", "--out",
            "gen.png",
        ],
    );
    assert!(
        out.contains("gen.fs:1: note: read as ISF (Interactive Shader Format)"),
        "{out}"
    );
    assert!(!out.contains("also looks like"), "{out}");
    let tr = pixel(&d.join("gen.png"), 31, 0);
    assert!(tr[0] > 245 && tr[1] > 245 && tr[2] == 255, "{tr:?}");
    assert!(ok(d, &["check", "gen.fs"]).contains("ok gen.fs"));
    // A filter checks with its picture given as render takes it.
    write(d, &[("pass.fs", "/*{ \"INPUTS\": [ { \"NAME\": \"inputImage\", \"TYPE\": \"image\" } ] }*/\nvoid main() { gl_FragColor = IMG_THIS_PIXEL(inputImage); }\n")]);
    assert!(ok(d, &["check", "pass.fs", "--image", "inputImage=gen.png"]).contains("ok pass.fs"));
    // GLSL Sandbox's backbuffer runs: two frames of a feedback that adds a quarter each.
    write(d, &[("feedback.frag", "precision mediump float;\nuniform float time;\nuniform vec2 resolution;\nuniform sampler2D backbuffer;\nvoid main() { gl_FragColor = texture2D(backbuffer, gl_FragCoord.xy / resolution) + vec4(0.25, 0.0, 0.0, 1.0); }\n")]);
    let out = ok(
        d,
        &[
            "render",
            "--shader",
            "feedback.frag",
            "--size",
            "8x6",
            "--frames",
            "2",
            "--out",
            "fb_%d.png",
        ],
    );
    assert!(out.contains("note: read as GLSL Sandbox"), "{out}");
    for (f, want) in [(0, 64), (1, 128)] {
        let p = pixel(&d.join(format!("fb_{f}.png")), 4, 3);
        assert!((i32::from(p[0]) - want).abs() <= 1, "frame {f}: {p:?}");
    }
    let cases: [(&str, &str, &str, &str); 3] = [
        (
            "tex.frag",
            "precision mediump float;\nuniform vec2 u_resolution;\nuniform sampler2D u_tex0; // gone.png\nvoid main() { gl_FragColor = texture2D(u_tex0, gl_FragCoord.xy / u_resolution); }\n",
            "tex.frag:3: error: `u_tex0` reads",
            "--image u_tex0=FILE",
        ),
        (
            "filter.fs",
            "/*{\n  \"ISFVSN\": \"2\",\n  \"INPUTS\": [ { \"NAME\": \"inputImage\", \"TYPE\": \"image\" } ]\n}*/\nvoid main() { gl_FragColor = IMG_THIS_PIXEL(inputImage); }\n",
            "filter.fs:1: error: input `inputImage` is an image and none is given",
            "--image inputImage=FILE",
        ),
        (
            "vscode.glsl",
            "// from the VS Code extension\n#iChannel0 \"file://tex.png\"\nvoid mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, p / iResolution.xy); }\n",
            "vscode.glsl:2: error: `tex.png`:",
            "put the file beside the shader",
        ),
    ];
    for (name, text, said, hint) in cases {
        write(d, &[(name, text)]);
        for cmd in ["render", "check"] {
            let args = if cmd == "render" {
                vec![cmd, "--shader", name, "--size", "32x24", "--out", "out.png"]
            } else {
                vec![cmd, name]
            };
            let out = fails(d, &args);
            assert!(out.contains(said), "{name} {cmd}: {out}");
            assert!(out.contains(hint), "{name} {cmd}: {out}");
            assert!(!d.join("out.png").exists(), "{name}: nothing written");
        }
    }
}

/// A file with two dialects' markers is read by the rule, which says so and names the other
/// with how to override it; `--dialect` reads it the other way, and one the source does not
/// fit is refused saying why.
#[test]
fn two_dialects_markers_are_named_and_dialect_overrides_where_the_source_fits() {
    let tmp = tempfile::tempdir().expect("tmp");
    let d = tmp.path();
    write(d, &[("both.frag", "precision mediump float;\nuniform float u_time;\nuniform float time;\nuniform vec2 resolution;\nvoid main() { gl_FragColor = vec4(gl_FragCoord.xy / resolution, sin(time + u_time), 1.0); }\n")]);
    let render = |extra: &[&str]| {
        let mut args = vec![
            "render",
            "--shader",
            "both.frag",
            "--size",
            "16x12",
            "--out",
            "b.png",
        ];
        args.extend(extra);
        args.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let args = render(&[]);
    let out = ok(d, &args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(
        out.contains(
            "both.frag:2: note: read as glslCanvas / The Book of Shaders (`uniform float u_time;`)"
        ),
        "{out}"
    );
    assert!(out.contains("it also looks like GLSL Sandbox (line 3: `uniform float time;`): --dialect glslsandbox reads it so"), "{out}");
    let args = render(&["--dialect", "glslsandbox"]);
    let out = ok(d, &args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(
        out.contains("both.frag:3: note: read as GLSL Sandbox (--dialect)"),
        "{out}"
    );
    std::fs::remove_file(d.join("b.png")).expect("rm");
    let args = render(&["--dialect", "shadertoy"]);
    let out = fails(d, &args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(
        out.contains("both.frag:1: error: --dialect shadertoy: it defines no `mainImage`"),
        "{out}"
    );
    assert!(!d.join("b.png").exists());
    let (code, out) = marchlab_in(
        d,
        &[
            "render",
            "--preset",
            "basic",
            "--dialect",
            "glslcanvas",
            "--out",
            "p.png",
        ],
        &[],
    );
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("--dialect: reads a --shader file"), "{out}");
}

#[test]
fn a_program_without_marchlabs_marcher_reports_no_counters_not_zeros() {
    let dir = tempfile::tempdir().expect("dir");
    write(
        dir.path(),
        &[
            ("toy.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(p.x / iResolution.x, 0.0, 0.0, 1.0); }\n"),
            ("gen.fs", "/*{ \"ISFVSN\": \"2\", \"INPUTS\": [] }*/\nvoid main() { gl_FragColor = vec4(isf_FragNormCoord, 0.0, 1.0); }\n"),
        ],
    );
    for file in ["toy.glsl", "gen.fs"] {
        let text = ok(
            dir.path(),
            &[
                "render", "--shader", file, "--size", "32x24", "--out", "x.png",
            ],
        );
        assert!(
            text.contains("no SDF counters: the program has no marchlab marcher"),
            "{file}: {text}"
        );
        assert!(!text.contains("SDF evaluations"), "{file}: {text}");
        // bench's table: `-` where a figure would be, as for a GPU time it cannot take.
        let table = ok(
            dir.path(),
            &[
                "bench", "--shader", file, "--sizes", "32x24", "--frames", "1",
            ],
        );
        let row = table
            .lines()
            .find(|l| l.starts_with(&format!("| {file} |")))
            .unwrap_or_else(|| panic!("no row for {file}: {table}"));
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        // | preset | width | height | frames | samples | min … fps_low | evals | steps | …
        assert_eq!((cells[12], cells[13]), ("-", "-"), "{row}");
    }
    let text = ok(
        dir.path(),
        &[
            "render", "--preset", "basic", "--size", "32x24", "--out", "y.png",
        ],
    );
    assert!(
        text.contains("SDF evaluations, ") && !text.contains("0.0 SDF evaluations"),
        "a marchlab scene counts: {text}"
    );
}
