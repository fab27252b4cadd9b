//! The files the bad-input cases read, and the table of cases.

use std::path::Path;

use super::Case;

const OK_SCENE: &str = "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n";

/// Write every file the cases name into `d`.
pub fn setup(d: &Path) {
    let w = |name: &str, bytes: &[u8]| {
        let p = d.join(name);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent).expect("mkdir");
        }
        std::fs::write(p, bytes).expect("write");
    };
    // Shaders.
    w("ok.glsl", OK_SCENE.as_bytes());
    w(
        "syntax.glsl",
        b"void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(1.0)\n  c.r = 0.5;\n}\n",
    );
    w(
        "undeclared.glsl",
        b"void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(nothere);\n}\n",
    );
    w(
        "lib/broken.glsl",
        b"float helper(float x) {\n  return x +;\n}\n",
    );
    w("uses_lib.glsl", b"#include \"broken.glsl\"\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(helper(1.0)); }\n");
    w(
        "deep1.glsl",
        b"#include \"deep2.glsl\"\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(d3(1.0)); }\n",
    );
    w("deep2.glsl", b"#include \"deep3.glsl\"\n");
    w("deep3.glsl", b"#include \"deep4.glsl\"\n");
    w(
        "deep4.glsl",
        b"// deepest\nfloat d3(float x) { return x * undefinedDeep; }\n",
    );
    w(
        "missing_inc.glsl",
        b"#include \"nope.glsl\"\nvoid main() {}\n",
    );
    w(
        "cycle_a.glsl",
        b"#include \"cycle_b.glsl\"\nvoid main() {}\n",
    );
    w("cycle_b.glsl", b"\n#include \"cycle_a.glsl\"\n");
    w(
        "self_inc.glsl",
        b"\n\n#include \"self_inc.glsl\"\nvoid main() {}\n",
    );
    w("outside/evil.glsl", b"float evil() { return 1.0; }\n");
    w("root/escape.glsl", b"#include \"../outside/evil.glsl\"\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n");
    w(
        "malformed_inc.glsl",
        b"#include <ok.glsl>\nvoid main() {}\n",
    );
    w("empty.glsl", b"");
    w("blank.glsl", b"   \n\t\n  \n");
    w("latin1.glsl", b"// caf\xe9\nvoid main() {}\n");
    w("binary.glsl", &[0u8, 159, 146, 150, 0, 1, 2, 255, 254, 0]);
    w("crlf.glsl", b"void mainImage(out vec4 c, in vec2 p) {\r\n  c = vec4(1.0);\r\n  c.r = crlfMissing;\r\n}\r\n");
    w(
        "bom_ok.glsl",
        b"\xef\xbb\xbfvoid mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n",
    );
    w(
        "bom_err.glsl",
        b"\xef\xbb\xbfvoid mainImage(out vec4 c, in vec2 p) {\n  c = vec4(bomMissing);\n}\n",
    );
    w("both_mains.glsl", b"out vec4 o;\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\nvoid main() { o = vec4(1.0); }\n");
    w(
        "two_mains.glsl",
        b"out vec4 o;\nvoid main() { o = vec4(1.0); }\nvoid main() { o = vec4(0.0); }\n",
    );
    w("es.glsl", b"#version 300 es\nprecision highp float;\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n");
    w(
        "old_version.glsl",
        b"#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n",
    );
    w(
        "candidates.glsl",
        b"void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(mix(1.0));\n}\n",
    );
    w("no_main.glsl", b"float f(float x) { return x; }\n");
    let long_expr = format!(
        "void mainImage(out vec4 c, in vec2 p) {{ float x = 1.0{}; c = vec4(x); }}\n",
        "+1.0".repeat(250_000)
    );
    w("long_expr.glsl", long_expr.as_bytes());
    let mut far = "\n".repeat(150_000);
    far.push_str("void mainImage(out vec4 c, in vec2 p) { c = vec4(farMissing); }\n");
    w("far_error.glsl", far.as_bytes());
    w("too_many_lines.glsl", "\n".repeat(1_000_001).as_bytes());
    let mut huge = OK_SCENE.to_string();
    huge.push_str(&format!("// {}\n", "x".repeat(17 << 20)));
    w("huge.glsl", huge.as_bytes());
    // Annotations.
    let ann = |a: &str| {
        format!("uniform float uK = 0.5; // {a}\nvoid mainImage(out vec4 c, in vec2 p) {{ c = vec4(uK); }}\n")
    };
    w("ann_noparen.glsl", ann("@slider 0 1").as_bytes());
    w("ann_order.glsl", ann("@slider(1, 0)").as_bytes());
    w("ann_log.glsl", ann("@slider(0, 1, log)").as_bytes());
    w("ann_range.glsl", ann("@slider(-1e300, 1e300)").as_bytes());
    w("ann_color.glsl", ann("@color").as_bytes());
    w("ann_unknown.glsl", ann("@knob(1)").as_bytes());
    w("ann_outside.glsl", ann("@slider(2, 3)").as_bytes());
    w("ann_scale.glsl", ann("@slider(0, 1, exp)").as_bytes());
    w("ann_noinit.glsl", b"uniform float uK; // @slider(0, 1)\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(uK); }\n");
    w("ann_bool.glsl", b"uniform bool uB = true; // @slider(0, 1)\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(float(uB)); }\n");
    w("ann_mat.glsl", b"uniform mat3 uM = mat3(1.0); // @slider(0, 1)\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(uM[0], 1.0); }\n");
    // Presets, all next to a scene in their folder.
    w("p/scene.glsl", b"uniform float uK = 0.5; // @slider(0, 1)\nuniform sampler2D uTex;\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(uK) + texture(uTex, p); }\n");
    w("p/tex.png", &png_bytes(2, 2));
    w("p/corrupt.png", b"\x89PNG\r\n\x1a\nnot really a png at all");
    w("p/zero.png", b"");
    w("p/huge.png", &png_header_only(16000, 16000));
    let preset = |body: &str| format!("title = \"T\"\nscene = \"scene.glsl\"\n{body}");
    let presets: &[(&str, String)] = &[
        ("ok.toml", preset("")),
        (
            "unclosed.toml",
            "title = \"T\"\nscene = \"scene.glsl\"\neffects = [\"ao\"\nmarcher = []\n".into(),
        ),
        ("lots.toml", preset("[uniforms]\nuK = \"lots\"\n")),
        ("unknown_key.toml", preset("colour = 1\n")),
        ("unknown_effect.toml", preset("effects = [\"warp\"]\n")),
        ("unknown_marcher.toml", preset("marcher = [\"fast\"]\n")),
        (
            "fov.toml",
            preset("[camera]\nposition = [0.0, 1.0, 2.0]\nfov = 500.0\n"),
        ),
        (
            "nan_camera.toml",
            preset("[camera]\nposition = [nan, 1.0, 2.0]\n"),
        ),
        ("inf_time.toml", preset("time = inf\n")),
        (
            "escape.toml",
            "title = \"T\"\nscene = \"../../../../../../etc/hostname\"\n".into(),
        ),
        (
            "missing_scene.toml",
            "title = \"T\"\nscene = \"nowhere.glsl\"\n".into(),
        ),
        (
            "tex_missing.toml",
            preset("[textures]\nuTex = \"gone.png\"\n"),
        ),
        (
            "tex_escape.toml",
            preset("[textures]\nuTex = \"../../../../../../etc/hostname\"\n"),
        ),
        (
            "tex_corrupt.toml",
            preset("[textures]\nuTex = \"corrupt.png\"\n"),
        ),
        ("tex_zero.toml", preset("[textures]\nuTex = \"zero.png\"\n")),
        ("tex_huge.toml", preset("[textures]\nuTex = \"huge.png\"\n")),
        (
            "tex_unknown_sampler.toml",
            preset("[textures]\nuTex = \"tex.png\"\nuOther = \"tex.png\"\n"),
        ),
        ("uniform_unknown.toml", preset("[uniforms]\nuNope = 1.0\n")),
        ("uniform_type.toml", preset("[uniforms]\nuK = [1.0, 2.0]\n")),
        ("uniform_huge.toml", preset("[uniforms]\nuK = 1e300\n")),
        ("samples.toml", preset("samples = 0\n")),
        ("view.toml", preset("view = \"xray\"\n")),
        ("period.toml", preset("period = -1.0\n")),
        ("empty.toml", String::new()),
        ("bom.toml", format!("\u{feff}{}", preset(""))),
    ];
    for (name, text) in presets {
        w(&format!("p/{name}"), text.as_bytes());
    }
    w(
        "p/latin1.toml",
        b"title = \"caf\xe9\"\nscene = \"scene.glsl\"\n",
    );
    w("not_png.png", b"hello");
    // Shadertoy projects (issue 19).
    w("proj_ok/image.glsl", OK_SCENE.as_bytes());
    w(
        "proj_jpg/image.glsl",
        b"void mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, p); }\n",
    );
    w("proj_jpg/bad.jpg", b"\xff\xd8\xff\xe0 not really a JPEG");
    w(
        "proj_jpg/shadertoy.toml",
        b"[image]\niChannel0 = { texture = \"bad.jpg\" }\n",
    );
    w("proj_main/image.glsl", OK_SCENE.as_bytes());
    w(
        "proj_main/buffer_a.glsl",
        b"out vec4 o;\nvoid main() { o = vec4(1.0); }\n",
    );
    w(
        "proj_nul/image.glsl",
        b"void mainImage(out vec4 c, in vec2 p) {\n c = vec4(1.0);\0\n}\n",
    );
    w("plain.png", &png_bytes(4, 4));
    std::fs::create_dir_all(d.join("a_dir.png")).expect("dir");
}

/// A real RGBA8 PNG of `w`x`h` grey pixels.
fn png_bytes(w: u32, h: u32) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgba);
        let mut wr = enc.write_header().expect("png header");
        wr.write_image_data(&vec![128u8; (w * h * 4) as usize])
            .expect("png data");
    }
    out
}

/// A PNG signature and header claiming `w`x`h`, with no image data: enough to read the size.
fn png_header_only(w: u32, h: u32) -> Vec<u8> {
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 6, 0, 0, 0]);
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut chunk = |kind: &[u8], data: &[u8]| {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        out.extend_from_slice(&body);
        out.extend_from_slice(&crc32(&body).to_be_bytes());
    };
    chunk(b"IHDR", &ihdr);
    // The start of a zlib stream: the decoder knows the size once image data begins.
    chunk(b"IDAT", &[0x78, 0x9c, 0x63, 0x60]);
    chunk(b"IEND", &[]);
    out
}

fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xffff_ffffu32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xedb8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

macro_rules! case {
    ($name:expr, [$($a:expr),*], $rc:expr, [$($w:expr),*]) => {
        Case { name: $name, args: &[$($a),*], rc: $rc, want: &[$($w),*] }
    };
}

/// Every case: 1 is marchlab's own error exit, 2 a command line clap refused.
pub const CASES: &[Case] = &[
    // Shader sources.
    case!("syntax error in scene", ["check", "syntax.glsl"], 1, ["syntax.glsl:3:", "error: syntax error"]),
    case!("undeclared identifier", ["check", "undeclared.glsl"], 1, ["undeclared.glsl:2:", "`nothere' undeclared"]),
    case!("error in a library file", ["--shaders", "lib", "check", "uses_lib.glsl"], 1, ["lib/broken.glsl:2:"]),
    case!("error three includes deep", ["check", "deep1.glsl"], 1, ["deep4.glsl:2:", "undefinedDeep"]),
    case!("missing include", ["check", "missing_inc.glsl"], 1, ["missing_inc.glsl:1: error: include \"nope.glsl\" not found"]),
    case!("include cycle", ["check", "cycle_a.glsl"], 1, ["cycle_b.glsl:2: error: include cycle: cycle_a.glsl -> cycle_b.glsl -> cycle_a.glsl"]),
    case!("self include", ["check", "self_inc.glsl"], 1, ["self_inc.glsl:3: error: include cycle"]),
    case!("include outside the roots", ["--shaders", "root", "check", "root/escape.glsl"], 1, ["root/escape.glsl:1: error: include \"../outside/evil.glsl\" resolves to", "outside the shader roots"]),
    case!("malformed include", ["check", "malformed_inc.glsl"], 1, ["malformed_inc.glsl:1: error: malformed include"]),
    case!("empty file", ["check", "empty.glsl"], 1, ["empty.glsl: error: defines neither `void mainImage"]),
    case!("whitespace-only file", ["check", "blank.glsl"], 1, ["blank.glsl: error: defines neither"]),
    case!("not UTF-8", ["check", "latin1.glsl"], 1, ["latin1.glsl: error: cannot read: stream did not contain valid UTF-8"]),
    case!("binary file", ["check", "binary.glsl"], 1, ["binary.glsl: error: cannot read"]),
    case!("CRLF with a later error", ["check", "crlf.glsl"], 1, ["crlf.glsl:3:", "crlfMissing"]),
    case!("BOM on a valid file", ["check", "bom_ok.glsl"], 0, ["ok bom_ok.glsl"]),
    case!("BOM keeps line numbers", ["check", "bom_err.glsl"], 1, ["bom_err.glsl:2:", "bomMissing"]),
    case!("both main and mainImage", ["check", "both_mains.glsl"], 0, ["both_mains.glsl: warning: defines both `main` and `mainImage`"]),
    case!("main defined twice", ["check", "two_mains.glsl"], 1, ["two_mains.glsl:3:", "`main' redefined"]),
    case!("ES version line", ["check", "es.glsl"], 1, ["es.glsl:1: error: `#version 300 es`", "writes `#version 330 core` itself; delete this line"]),
    case!("old version line", ["check", "old_version.glsl"], 1, ["old_version.glsl:1: error: `#version 120`"]),
    case!("overload candidates fold into notes", ["check", "candidates.glsl"], 1, ["candidates.glsl:2:", "note: candidate: float mix(float, float, float)", "1 checked, 1 failed"]),
    case!("no main at all", ["check", "no_main.glsl"], 1, ["no_main.glsl: error: defines neither"]),
    case!("1 MB single-line expression", ["check", "long_expr.glsl"], 0, ["ok long_expr.glsl"]),
    case!("error past line 100000", ["check", "far_error.glsl"], 1, ["far_error.glsl:150001:", "farMissing"]),
    case!("file over the line limit", ["check", "too_many_lines.glsl"], 1, ["too_many_lines.glsl: error: 1000001 lines; marchlab maps errors for files of at most 999999 lines"]),
    case!("file over the size limit", ["check", "huge.glsl"], 1, ["huge.glsl: error:", "at most 16 MiB"]),
    case!("shader file missing", ["check", "gone.glsl"], 1, ["gone.glsl: error: shader file not found"]),
    case!("render a missing shader", ["render", "--shader", "gone.glsl", "--out", "x.png"], 1, ["gone.glsl: error: shader file not found"]),
    // Annotations.
    case!("slider without parentheses", ["check", "ann_noparen.glsl"], 1, ["ann_noparen.glsl:1: error: uniform `uK`: write @slider(min, max)"]),
    case!("slider min above max", ["check", "ann_order.glsl"], 1, ["ann_order.glsl:1: error:", "must be below max"]),
    case!("log slider from zero", ["check", "ann_log.glsl"], 1, ["ann_log.glsl:1: error:", "log scale needs min > 0"]),
    case!("slider beyond float range", ["check", "ann_range.glsl"], 1, ["ann_range.glsl:1: error:", "beyond float range"]),
    case!("color on a float", ["check", "ann_color.glsl"], 1, ["ann_color.glsl:1: error:", "@color needs vec3 or vec4"]),
    case!("unknown annotation", ["check", "ann_unknown.glsl"], 1, ["ann_unknown.glsl:1: error:", "unknown annotation `@knob(1)`"]),
    case!("default outside the slider", ["check", "ann_outside.glsl"], 1, ["ann_outside.glsl:1: error:", "lies outside @slider(2, 3)"]),
    case!("unknown slider scale", ["check", "ann_scale.glsl"], 1, ["ann_scale.glsl:1: error:", "scale `exp` is unknown"]),
    case!("annotation without initializer", ["check", "ann_noinit.glsl"], 1, ["ann_noinit.glsl:1: error:", "needs an initializer"]),
    case!("slider on a bool", ["check", "ann_bool.glsl"], 1, ["ann_bool.glsl:1: error:", "a bool is a checkbox"]),
    case!("annotation on a matrix", ["check", "ann_mat.glsl"], 1, ["ann_mat.glsl:1: error:", "`mat3` cannot carry an annotation"]),
    // Presets.
    case!("preset that works", ["check", "p/ok.toml"], 0, ["ok p/ok.toml"]),
    case!("unclosed array", ["check", "p/unclosed.toml"], 1, ["p/unclosed.toml:3:", "never closed; add the missing `]`"]),
    case!("uniform of no type", ["check", "p/lots.toml"], 1, ["p/lots.toml:4:", "a uniform value is a number, true/false, or an array of 2 to 4 numbers"]),
    case!("unknown preset key", ["check", "p/unknown_key.toml"], 1, ["p/unknown_key.toml:3:", "unknown field `colour`"]),
    case!("unknown effect", ["check", "p/unknown_effect.toml"], 1, ["p/unknown_effect.toml:3:", "unknown effect `warp`"]),
    case!("unknown marcher feature", ["check", "p/unknown_marcher.toml"], 1, ["p/unknown_marcher.toml:3:", "unknown marcher feature `fast`"]),
    case!("field of view out of range", ["check", "p/fov.toml"], 1, ["p/fov.toml:5:", "not a field of view"]),
    case!("NaN camera in a preset", ["check", "p/nan_camera.toml"], 1, ["p/nan_camera.toml:4:", "must be finite"]),
    case!("infinite time in a preset", ["check", "p/inf_time.toml"], 1, ["p/inf_time.toml:3:", "finite"]),
    case!("scene outside the roots", ["assemble", "--preset", "p/escape.toml"], 1, ["p/escape.toml:2: error: `scene`", "outside the shader roots and the preset's folder"]),
    case!("scene missing", ["check", "p/missing_scene.toml"], 1, ["p/missing_scene.toml:2: error: `scene`", "not found"]),
    case!("texture missing", ["check", "p/tex_missing.toml"], 1, ["p/tex_missing.toml:4: error: `textures.uTex`", "not found"]),
    case!("texture outside the roots", ["check", "p/tex_escape.toml"], 1, ["p/tex_escape.toml:4: error: `textures.uTex`", "outside the shader roots"]),
    case!("texture corrupt", ["check", "p/tex_corrupt.toml"], 1, ["corrupt.png: error: cannot load texture"]),
    case!("texture of zero bytes", ["check", "p/tex_zero.toml"], 1, ["zero.png: error: cannot load texture"]),
    case!("texture too large", ["check", "p/tex_huge.toml"], 1, ["huge.png: error: texture is 16000x16000; the limit is"]),
    case!("texture for an unknown sampler", ["check", "p/tex_unknown_sampler.toml"], 0, ["warning: [textures] uOther", "declares no `uniform sampler2D uOther`"]),
    case!("uniform the shader lacks", ["check", "p/uniform_unknown.toml"], 1, ["p/uniform_unknown.toml:4: error: `uniforms.uNope`", "declares no annotated uniform"]),
    case!("uniform of the wrong type", ["check", "p/uniform_type.toml"], 1, ["p/uniform_type.toml:4: error: `uniforms.uK`", "does not fit `float uK`"]),
    case!("uniform beyond float range", ["check", "p/uniform_huge.toml"], 1, ["p/uniform_huge.toml:4:", "within float range"]),
    case!("samples out of range", ["check", "p/samples.toml"], 1, ["p/samples.toml:3:", "1..4096"]),
    case!("unknown view", ["check", "p/view.toml"], 1, ["p/view.toml:3:", "unknown view `xray`"]),
    case!("negative period", ["check", "p/period.toml"], 1, ["p/period.toml:3:", "positive"]),
    case!("empty preset", ["check", "p/empty.toml"], 1, ["p/empty.toml:1:", "missing field `title`"]),
    case!("preset with a BOM", ["check", "p/bom.toml"], 0, ["ok p/bom.toml"]),
    case!("preset not UTF-8", ["check", "p/latin1.toml"], 1, ["p/latin1.toml: error: cannot read preset"]),
    case!("preset name unknown", ["render", "--preset", "nope", "--out", "x.png"], 1, ["nope.toml: error: cannot read preset", "marchlab presets"]),
    // Sizes and outputs.
    case!("size of zero", ["render", "--shader", "ok.glsl", "--size", "0x10", "--out", "x.png"], 2, ["width and height must be at least 1"]),
    case!("size not WxH", ["render", "--shader", "ok.glsl", "--size", "big", "--out", "x.png"], 2, ["`big` is not WxH"]),
    case!("size not a number", ["render", "--shader", "ok.glsl", "--size", "10xq", "--out", "x.png"], 2, ["`q` is not a height"]),
    case!("size over the pixel limit", ["render", "--shader", "ok.glsl", "--size", "100000x100000", "--out", "x.png"], 2, ["marchlab renders at most 268"]),
    case!("size the driver cannot allocate", ["render", "--shader", "ok.glsl", "--size", "16384x16384", "--out", "x.png"], 1, ["16384x16384", "render it in tiles, e.g. --tiles 4x4"]),
    case!("tiles of zero", ["render", "--shader", "ok.glsl", "--tiles", "0x1", "--out", "x.png"], 2, ["at least 1"]),
    case!("out is a directory", ["render", "--shader", "ok.glsl", "--size", "8x8", "--out", "a_dir.png"], 1, ["a_dir.png"]),
    case!("out unwritable", ["render", "--shader", "ok.glsl", "--size", "8x8", "--out", "/proc/marchlab/x.png"], 1, ["/proc/marchlab/x.png"]),
    case!("frames of zero", ["render", "--shader", "ok.glsl", "--frames", "0", "--out", "f_%d.png"], 2, ["--frames"]),
    case!("frames into no animation format", ["render", "--shader", "ok.glsl", "--size", "8x8", "--frames", "2", "--out", "x.bmp"], 1, ["--out x.bmp: not an animation format for --frames 2"]),
    case!("animation into a folder", ["render", "--shader", "ok.glsl", "--size", "8x8", "--frames", "2", "--out", "sub/"], 1, ["is a folder"]),
    case!("animation larger than the driver takes", ["render", "--shader", "ok.glsl", "--size", "20000x20000", "--frames", "2", "--out", "big.gif"], 2, ["--size", "at most 268"]),
    case!("video of an odd size", ["render", "--shader", "ok.glsl", "--size", "9x8", "--frames", "2", "--out", "x.mp4"], 1, ["even width and height", "--size 10x8"]),
    case!("fps of zero", ["render", "--shader", "ok.glsl", "--fps", "0", "--out", "x.png"], 2, ["frames per second"]),
    case!("time NaN", ["render", "--shader", "ok.glsl", "--time", "nan", "--out", "x.png"], 2, ["use a finite time"]),
    case!("time infinite", ["render", "--shader", "ok.glsl", "--time", "inf", "--out", "x.png"], 2, ["use a finite time"]),
    case!("unknown view flag", ["render", "--shader", "ok.glsl", "--view", "xray", "--out", "x.png"], 1, ["--view xray: unknown view"]),
    case!("unknown marcher flag", ["render", "--shader", "ok.glsl", "--marcher", "fast", "--out", "x.png"], 1, ["--marcher fast: unknown"]),
    case!("unknown effect flag", ["render", "--shader", "ok.glsl", "--effects", "warp", "--out", "x.png"], 1, ["--effects warp: unknown"]),
    case!("shaders folder missing", ["--shaders", "/nonexistent", "check", "ok.glsl"], 1, ["--shaders /nonexistent: not a folder"]),
    // --set.
    case!("set without =", ["render", "--preset", "p/ok.toml", "--set", "uK", "--size", "8x8", "--out", "x.png"], 1, ["--set uK: write NAME=VALUE"]),
    case!("set of an unknown uniform", ["render", "--preset", "p/ok.toml", "--set", "uNope=1", "--size", "8x8", "--out", "x.png"], 1, ["--set uNope=1: no annotated uniform `uNope`; known: uK"]),
    case!("set of the wrong type", ["render", "--preset", "p/ok.toml", "--set", "uK=abc", "--size", "8x8", "--out", "x.png"], 1, ["--set uK=abc: uK: `abc` is not a finite float"]),
    case!("set to NaN", ["render", "--preset", "p/ok.toml", "--set", "uK=nan", "--size", "8x8", "--out", "x.png"], 1, ["`nan` is not a finite float"]),
    case!("set beyond float range", ["render", "--preset", "p/ok.toml", "--set", "uK=1e300", "--size", "8x8", "--out", "x.png"], 1, ["`1e300` is not a finite float"]),
    case!("set outside the slider", ["render", "--preset", "p/ok.toml", "--set", "uK=7", "--size", "8x8", "--out", "x.png"], 0, ["warning: --set uK=7 lies outside its slider's range 0..1; applied anyway"]),
    case!("set of a compiled-out uniform", ["render", "--preset", "basic", "--effects", "ao", "--set", "uShadowK=3", "--size", "8x8", "--out", "x.png"], 0, ["warning: --set uShadowK=3: `uShadowK` is compiled out"]),
    // Shadertoy projects and frame patterns (issue 19).
    case!("project corrupt jpeg", ["render", "--project", "proj_jpg", "--size", "8x8", "--out", "x.png"], 1, ["bad.jpg: error: cannot load texture", "save it again as a PNG or JPEG file"]),
    case!("project effects", ["render", "--project", "proj_ok", "--effects", "ao", "--size", "8x8", "--out", "x.png"], 1, ["proj_ok: error: effects [ao] / marcher []: a Shadertoy project compiles no marchlab effects"]),
    case!("project debug view", ["render", "--project", "proj_ok", "--view", "steps", "--size", "8x8", "--out", "x.png"], 1, ["proj_ok: error: view `steps`: a Shadertoy project shows its image pass"]),
    case!("project pass with main", ["check", "--project", "proj_main"], 1, ["buffer_a.glsl:2: error: a project pass defines `void main()`"]),
    case!("project NUL byte", ["check", "--project", "proj_nul"], 1, ["image.glsl:2: error: a NUL byte at column 16"]),
    case!("frame pattern %i", ["render", "--shader", "ok.glsl", "--size", "4x4", "--frames", "2", "--out", "f_%i.png"], 1, ["`%i` is not a frame number"]),
    case!("frame pattern in a folder", ["render", "--shader", "ok.glsl", "--size", "4x4", "--frames", "2", "--out", "d%02d/f.png"], 1, ["lies in a folder name"]),
    case!("init name too long", ["init", "ws_long", "--name", "nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn"], 1, ["use at most 200"]),
    // --from-png.
    case!("from-png not a PNG", ["render", "--from-png", "not_png.png", "--out", "x.png"], 1, ["not_png.png"]),
    case!("from-png without parameters", ["render", "--from-png", "plain.png", "--out", "x.png"], 1, ["plain.png: no marchlab:params text chunk"]),
    case!("from-png missing", ["render", "--from-png", "gone.png", "--out", "x.png"], 1, ["gone.png"]),
    // sweep, bench, cost.
    case!("sweep count too large", ["sweep", "--preset", "basic", "--param", "uHitEps=1e-4..1e-2:99999999999"], 2, ["use 2 to 1000 values"]),
    case!("sweep malformed", ["sweep", "--preset", "basic", "--param", "uHitEps"], 2, ["write NAME=FROM..TO[:log][:COUNT]"]),
    case!("sweep log through zero", ["sweep", "--preset", "basic", "--param", "uHitEps=0..1:log"], 2, ["a log sweep needs positive ends"]),
    case!("sweep NaN end", ["sweep", "--preset", "basic", "--param", "uHitEps=nan..1"], 2, ["finite"]),
    case!("sweep unknown uniform", ["sweep", "--preset", "basic", "--param", "uNope=1..2", "--size", "8x8", "--frames", "1"], 1, ["--param uNope: preset basic has no such uniform"]),
    case!("sweep frames of zero", ["sweep", "--preset", "basic", "--param", "uHitEps=1e-4..1e-2", "--frames", "0"], 2, ["use 1 to 100000"]),
    case!("bench frames of zero", ["bench", "--frames", "0"], 2, ["use 1 to 100000"]),
    case!("bench bad size", ["bench", "--sizes", "600x"], 2, ["is not a height"]),
    case!("bench unknown preset", ["bench", "--presets", "nope", "--sizes", "8x8", "--frames", "1"], 1, ["nope.toml: error: cannot read preset"]),
    case!("cost unknown preset", ["cost", "--preset", "nope", "--size", "8x8", "--frames", "1"], 1, ["nope.toml: error: cannot read preset"]),
];
