//! Every export that says "exported" compiles in a real browser's WebGL2 (headless
//! Chromium, ANGLE on this machine's Mesa), and what WebGL2 refuses is refused before it is
//! written: at the user's file and line, naming the rule, with nothing written — and the
//! browser refuses that same source, so each refusal is a real one.
//!
//! The passes are wrapped here as Shadertoy wraps them (tests/browser/pass_header.glsl with
//! each channel declared as its input's sampler type, the Common code, the pass, Shadertoy's
//! `main` for its kind), independently of marchlab's own wrapper.

#[path = "common/browser.rs"]
mod browser;
#[path = "common/cli.rs"]
mod cli;
mod common;

use std::path::Path;

use serde_json::{json, Value};

const IMAGE: &str =
    "void mainImage(out vec4 o, in vec2 u) {\n    o = vec4(u / iResolution.xy, 0.5, 1.0);\n}\n";
const CUBE: &str = "void mainCubemap(out vec4 o, in vec2 u, in vec3 ro, in vec3 rd) {\n    o = vec4(rd * 0.5 + 0.5, 1.0);\n}\n";
const READ_CUBE: &str = "void mainImage(out vec4 o, in vec2 u) {\n    o = texture(iChannel0, vec3(u / iResolution.xy - 0.5, 1.0));\n}\n";
const READ_CUBE_SELF: &str = "void mainCubemap(out vec4 o, in vec2 u, in vec3 ro, in vec3 rd) {\n    o = 0.5 * texture(iChannel0, rd) + vec4(rd * 0.25, 0.5);\n}\n";
const SOUND: &str = "vec2 mainSound(int samp, float time) {\n    return vec2(sin(6.2831 * 440.0 * time) * exp(-time));\n}\n";
const READ_VOLUME_SKY: &str = "void mainImage(out vec4 o, in vec2 u) {\n    vec2 p = u / iResolution.xy;\n    o = texture(iChannel0, vec3(p, 0.5)) + texture(iChannel1, vec3(p - 0.5, 1.0));\n}\n";

fn project(dir: &Path, files: &[(&str, &str)]) {
    std::fs::create_dir_all(dir).expect("mkdir");
    for (name, text) in files {
        std::fs::write(dir.join(name), text).expect("write");
    }
}

/// Shadertoy's `main` for a pass of `kind` (as its page writes them).
fn footer(kind: &str, code: &str) -> String {
    match kind {
        "cubemap" => "uniform vec4 unViewport;\nuniform vec3 unCorners[5];\nout vec4 outColor;\nvoid main() {\n    vec4 color = vec4(1e20);\n    vec3 ro = unCorners[4];\n    vec2 uv = (gl_FragCoord.xy - unViewport.xy) / unViewport.zw;\n    vec3 rd = normalize(mix(mix(unCorners[0], unCorners[1], uv.x), mix(unCorners[3], unCorners[2], uv.x), uv.y) - ro);\n    mainCubemap(color, gl_FragCoord.xy - unViewport.xy, ro, rd);\n    outColor = color;\n}\n".into(),
        "sound" => {
            let call = if code.contains("mainSound(float") || code.contains("mainSound( float") {
                "mainSound(t)"
            } else {
                "mainSound(int(t * iSampleRate), t)"
            };
            format!("uniform float iBlockOffset;\nout vec4 outColor;\nvoid main() {{\n    float t = iBlockOffset + ((gl_FragCoord.x - 0.5) + (gl_FragCoord.y - 0.5) * 512.0) / iSampleRate;\n    vec2 y = {call};\n    vec2 v = floor((0.5 + 0.5 * y) * 65536.0);\n    outColor = vec4(mod(v, 256.0) / 255.0, floor(v / 256.0) / 255.0);\n}}\n")
        }
        _ => std::fs::read_to_string(common::root().join("tests/browser/pass_footer.glsl"))
            .expect("footer"),
    }
}

/// Every pass of an exported Shadertoy JSON, wrapped as Shadertoy wraps it.
fn wrapped_passes(name: &str, json: &Value) -> Vec<Value> {
    let header = std::fs::read_to_string(common::root().join("tests/browser/pass_header.glsl"))
        .expect("header");
    let passes = json["Shader"]["renderpass"].as_array().expect("renderpass");
    let common_code = passes
        .iter()
        .find(|p| p["type"] == "common")
        .and_then(|p| p["code"].as_str())
        .unwrap_or("");
    let mut out = Vec::new();
    for p in passes.iter().filter(|p| p["type"] != "common") {
        let mut head = header.clone();
        for input in p["inputs"].as_array().expect("inputs") {
            let c = input["channel"].as_u64().expect("channel");
            let ty = match input["type"].as_str() {
                Some("cubemap") => "samplerCube",
                Some("volume") => "sampler3D",
                _ => "sampler2D",
            };
            head = head.replace(
                &format!("uniform sampler2D iChannel{c};"),
                &format!("uniform {ty} iChannel{c};"),
            );
        }
        let kind = p["type"].as_str().expect("type");
        let code = p["code"].as_str().expect("code");
        out.push(json!({
            "name": format!("{name} / {}", p["name"].as_str().unwrap_or(kind)),
            "fragment": format!("{head}{common_code}\n{code}\n{}", footer(kind, code)),
        }));
    }
    out
}

fn export(args: &[&str], out: &Path) -> (Option<i32>, String) {
    let mut all = vec!["export-shadertoy"];
    all.extend(args);
    all.extend(["--out", out.to_str().expect("utf-8")]);
    cli::marchlab_in(&common::root(), &all, &[])
}

#[test]
fn every_export_compiles_in_the_browsers_webgl2() {
    let tmp = tempfile::tempdir().expect("tmp");
    let t = tmp.path();
    let mut sources: Vec<(String, Vec<String>)> = Vec::new();
    for name in common::preset_names() {
        for extra in [None, Some("--mouse-orbit"), Some("--keep-uniforms")] {
            let mut args = vec!["--preset".to_string(), name.clone()];
            args.extend(extra.map(str::to_string));
            sources.push((format!("{name} {}", extra.unwrap_or("plain")), args));
        }
    }
    let shader = |file: &str, text: &str| {
        std::fs::write(t.join(file), text).expect("write");
        vec![
            "--shader".to_string(),
            t.join(file).to_string_lossy().into_owned(),
        ]
    };
    let dir_of = |name: &str, files: &[(&str, &str)]| {
        project(&t.join(name), files);
        vec![
            "--project".to_string(),
            t.join(name).to_string_lossy().into_owned(),
        ]
    };
    sources.extend([
        ("main with outColor".into(), shader("out_color.glsl", "out vec4 outColor;\nvoid main() {\n    outColor = vec4(gl_FragCoord.xy / 100.0, 0.0, 1.0);\n}\n")),
        ("main with fragColor".into(), shader("frag_color.glsl", "out vec4 fragColor;\nvoid main() {\n    fragColor = vec4(gl_FragCoord.xy / 100.0, 0.0, 1.0);\n}\n")),
        ("GL_ES branch".into(), shader("gl_es.glsl", "#ifdef GL_ES\nprecision highp float;\n#define T float\n#else\n#define T double\n#endif\nvoid mainImage(out vec4 o, in vec2 u) {\n    T x = T(u.x) / 100.0;\n    o = vec4(float(x), 0.0, 0.0, 1.0);\n}\n")),
        ("shadertoy pass".into(), shader("pass.glsl", IMAGE)),
        ("cube unread".into(), dir_of("cube_unread", &[("image.glsl", IMAGE), ("cube_a.glsl", CUBE)])),
        ("cube read".into(), dir_of("cube_read", &[("image.glsl", READ_CUBE), ("cube_a.glsl", CUBE), ("shadertoy.toml", "[image]\niChannel0 = { cubemap = \"cube_a\" }\n")])),
        ("cube self".into(), dir_of("cube_self", &[("image.glsl", READ_CUBE), ("cube_a.glsl", READ_CUBE_SELF), ("shadertoy.toml", "[image]\niChannel0 = { cubemap = \"cube_a\" }\n[cube_a]\niChannel0 = { cubemap = \"cube_a\" }\n")])),
        ("sound".into(), dir_of("sound", &[("image.glsl", IMAGE), ("sound.glsl", SOUND), ("common.glsl", "float gain() { return 0.5; }\n")])),
        ("volume and sky".into(), dir_of("volume_sky", &[("image.glsl", READ_VOLUME_SKY), ("shadertoy.toml", "[image]\niChannel0 = { volume = \"noise_gray\" }\niChannel1 = { cubemap = \"sky\" }\n")])),
    ]);
    let mut pages = Vec::new();
    let mut said = Vec::new();
    for (i, (name, args)) in sources.iter().enumerate() {
        let out = t.join(format!("export{i}.json"));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, text) = export(&args, &out);
        assert_eq!(code, Some(0), "{name}: {text}");
        assert!(text.contains("exported"), "{name}: {text}");
        let json: Value =
            serde_json::from_str(&std::fs::read_to_string(&out).expect("read")).expect("json");
        said.push(format!("{name}: {}", text.lines().last().unwrap_or("")));
        pages.extend(wrapped_passes(name, &json));
    }
    assert!(sources.len() >= 30, "{} exports", sources.len());
    let result = browser::run_page(t, &pages);
    assert_eq!(result["webgl2"], true, "{result}");
    let results = result["results"].as_array().expect("results");
    assert_eq!(results.len(), pages.len());
    let failed: Vec<String> = results
        .iter()
        .filter(|r| r["compiled"] != true)
        .map(|r| format!("{}: {}", r["name"], r["error"]))
        .collect();
    assert!(failed.is_empty(), "WebGL2 refused:\n{}", failed.join("\n"));
    eprintln!(
        "{} exports, {} passes compiled in WebGL2:\n{}",
        sources.len(),
        pages.len(),
        said.join("\n")
    );
}

#[test]
fn what_webgl2_refuses_is_refused_at_the_users_line_and_nothing_is_written() {
    let tmp = tempfile::tempdir().expect("tmp");
    let t = tmp.path();
    let main = "void mainImage(out vec4 o, in vec2 u) {\n    o = vec4(f(u));\n}\n";
    let cases: &[(&str, &str, &str)] = &[
        ("es1_texture", "vec4 f(vec2 u) {\n    return texture2D(iChannel0, u);\n}\n", ":2: error: `texture2D` is a GLSL ES 1.00 built-in"),
        ("struct_macro", "struct H { float d; };\n#define PICK(a, b) (a.d < b.d ? a : b)\nH g(H a, H b) {\n    return PICK(a, b);\n}\nvec4 f(vec2 u) {\n    return vec4(g(H(u.x), H(u.y)).d);\n}\n", ":4: error: `?:` choosing between structs"),
        ("array_of_arrays", "float k[2][2];\nvec4 f(vec2 u) {\n    return vec4(k[0][1]);\n}\n", ":1: error: arrays of arrays"),
        ("second_output", "out vec4 extra;\nvec4 f(vec2 u) {\n    return vec4(u, 0.0, 1.0);\n}\n", ":1: error: a pass may not declare its own output"),
        ("implicit_int", "vec4 f(vec2 u) {\n    float x = 1;\n    return vec4(x);\n}\n", ":2: error: Shadertoy's WebGL2 (GLSL ES 3.00) refuses"),
        ("global_init", "float g = sin(iTime);\nvec4 f(vec2 u) {\n    return vec4(g);\n}\n", ":1: error: Shadertoy's WebGL2 (GLSL ES 3.00) refuses"),
        ("fn_named_itime", "float iTime() {\n    return 1.0;\n}\nvec4 f(vec2 u) {\n    return vec4(iTime());\n}\n", ":1: error: Shadertoy's WebGL2 (GLSL ES 3.00) refuses"),
        ("redeclared_channel", "uniform sampler2D iChannel0;\nvec4 f(vec2 u) {\n    return texture(iChannel0, u);\n}\n", "error: Shadertoy's WebGL2 (GLSL ES 3.00) refuses"),
        ("frag_color", "vec4 f(vec2 u) {\n    gl_FragColor = vec4(1.0);\n    return vec4(u, 0.0, 1.0);\n}\n", ":2: error: Shadertoy's WebGL2 (GLSL ES 3.00) refuses"),
    ];
    let header = std::fs::read_to_string(common::root().join("tests/browser/pass_header.glsl"))
        .expect("header");
    let mut pages = Vec::new();
    for (name, code, want) in cases {
        let file = t.join(format!("{name}.glsl"));
        let text = format!("{code}{main}");
        std::fs::write(&file, &text).expect("write");
        for (how, args) in [
            (
                "shader",
                vec!["--shader".to_string(), file.to_string_lossy().into_owned()],
            ),
            ("project", {
                let dir = t.join(format!("{name}_project"));
                project(&dir, &[("image.glsl", &text)]);
                vec!["--project".to_string(), dir.to_string_lossy().into_owned()]
            }),
        ] {
            let out = t.join(format!("{name}-{how}.json"));
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            let (code, said) = export(&args, &out);
            assert_eq!(code, Some(1), "{name} {how}: {said}");
            assert!(said.contains(want), "{name} {how}: want `{want}` in {said}");
            assert!(
                said.contains(".glsl:"),
                "{name} {how}: names no file: {said}"
            );
            assert!(!out.exists(), "{name} {how}: something was written");
        }
        pages.push(
            json!({"name": name, "fragment": format!("{header}{text}\n{}", footer("image", ""))}),
        );
    }
    // The browser refuses each of them too: every rule is one WebGL2 holds.
    let result = browser::run_page(t, &pages);
    assert_eq!(result["webgl2"], true, "{result}");
    for r in result["results"].as_array().expect("results") {
        assert!(r["compiled"] != true, "{}: WebGL2 compiled it", r["name"]);
    }
}
