//! Shadertoy's host in a real browser: headless Chromium loads tests/browser/page.html with
//! passes filled in, wraps each as Shadertoy does, draws it once and reports its pixels.
#![allow(dead_code)]

use std::path::Path;
use std::process::Command;

use serde_json::{json, Value};

pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

pub fn unhex(s: &str) -> Vec<u8> {
    (0..s.len() / 2)
        .map(|i| u8::from_str_radix(&s[2 * i..2 * i + 2], 16).expect("hex"))
        .collect()
}

/// One pass for the page: its code, size, time and textures (RGBA, as marchlab samples them).
pub fn pass(name: &str, code: &str, time: f64, textures: &[(usize, &Path)]) -> Value {
    let textures: Vec<Value> = textures
        .iter()
        .map(|(channel, file)| {
            let img = image::open(file).expect("texture").to_rgba8();
            json!({"channel": channel, "width": img.width(), "height": img.height(), "rgba": hex(img.as_raw()), "filter": "mipmap", "wrap": "repeat", "vflip": false})
        })
        .collect();
    json!({"name": name, "code": code, "width": super::common::W, "height": super::common::H, "time": time, "textures": textures})
}

/// Load the page with `passes` in headless Chromium; what `#result` says.
pub fn run_page(dir: &Path, passes: &[Value]) -> Value {
    let root = super::common::root().join("tests/browser");
    let read = |n: &str| std::fs::read_to_string(root.join(n)).expect(n);
    let page = read("page.html")
        .replace(
            "/*HEADER*/\"\"",
            &serde_json::to_string(&read("pass_header.glsl")).expect("json"),
        )
        .replace(
            "/*FOOTER*/\"\"",
            &serde_json::to_string(&read("pass_footer.glsl")).expect("json"),
        )
        .replace(
            "/*PASSES*/[]",
            &serde_json::to_string(passes).expect("json"),
        );
    run_html(dir, &page)
}

/// glslCanvas (from the checkout's node_modules, which `.ci/run` fills from npm) drawing
/// each of `shaders` (`{name, code, width, height, time}`) in headless Chromium: its
/// `#result`.
pub fn run_glslcanvas(dir: &Path, shaders: &[Value]) -> Value {
    let root = super::common::root();
    let lib = root.join("node_modules/glslCanvas/dist/GlslCanvas.js");
    let lib = std::fs::read_to_string(&lib).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; install The Book of Shaders' host with `npm install --no-save --no-package-lock glslCanvas@0.2.6` in the checkout (.ci/run does)",
            lib.display()
        )
    });
    let page = std::fs::read_to_string(root.join("tests/browser/glslcanvas.html"))
        .expect("glslcanvas.html")
        .replace("/*GLSLCANVAS*/", &lib.replace("</script>", "<\\/script>"))
        .replace(
            "/*SHADERS*/[]",
            &serde_json::to_string(shaders).expect("json"),
        );
    run_html(dir, &page)
}

/// ISF's reference renderer (interactive-shader-format 2.9.0, bundled into the checkout's
/// node_modules by `.ci/run`) drawing each of `shaders` (`{name, code, width, height, time,
/// values}`) in headless Chromium: its `#result`.
pub fn run_isf(dir: &Path, shaders: &[Value]) -> Value {
    let root = super::common::root();
    let lib = root.join("node_modules/.marchlab/isf.global.js");
    let lib = std::fs::read_to_string(&lib).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; bundle ISF's reference renderer as .ci/run does (npm install interactive-shader-format@2.9.0 esbuild, then esbuild its global.js)",
            lib.display()
        )
    });
    let page = std::fs::read_to_string(root.join("tests/browser/isf.html"))
        .expect("isf.html")
        .replace("/*ISF*/", &lib.replace("</script>", "<\\/script>"))
        .replace(
            "/*SHADERS*/[]",
            &serde_json::to_string(shaders).expect("json"),
        );
    run_html(dir, &page)
}

/// GLSL Sandbox's conventions (tests/browser/glslsandbox.html, written from its documented
/// host: it has no package) drawing each of `shaders` in headless Chromium: its `#result`.
pub fn run_glslsandbox(dir: &Path, shaders: &[Value]) -> Value {
    let page =
        std::fs::read_to_string(super::common::root().join("tests/browser/glslsandbox.html"))
            .expect("glslsandbox.html")
            .replace(
                "/*SHADERS*/[]",
                &serde_json::to_string(shaders).expect("json"),
            );
    run_html(dir, &page)
}

/// Load `page` in headless Chromium; what its `#result` says.
fn run_html(dir: &Path, page: &str) -> Value {
    let file = dir.join("page.html");
    std::fs::write(&file, page).expect("write page");
    let out = Command::new("chromium")
        .args([
            "--headless=new",
            "--no-sandbox",
            "--use-gl=angle",
            "--use-angle=gl-egl",
            "--ignore-gpu-blocklist",
            "--no-first-run",
            "--disable-extensions",
            "--dump-dom",
        ])
        .arg(format!("--user-data-dir={}", dir.join("profile").display()))
        .arg(format!("file://{}", file.display()))
        .output()
        .expect("run chromium: install Debian's chromium package (.ci/run does)");
    let dom = String::from_utf8_lossy(&out.stdout);
    let start = dom
        .find("<pre id=\"result\">")
        .map(|i| i + "<pre id=\"result\">".len());
    let text = start
        .and_then(|s| dom[s..].find("</pre>").map(|e| &dom[s..s + e]))
        .unwrap_or_else(|| {
            panic!(
                "no result in the page; status {:?}, stderr {}",
                out.status,
                String::from_utf8_lossy(&out.stderr)
            )
        });
    let text = text
        .replace("&quot;", "\"")
        .replace("&amp;", "&")
        .replace("&lt;", "<")
        .replace("&gt;", ">");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}: {}", &text[..text.len().min(400)]))
}

/// Each page result's PSNR against marchlab's pixels of the same name, in order; a pass
/// the browser could not draw fails the test with its error.
pub fn psnrs(result: &Value, wants: &[(String, Vec<u8>)]) -> Vec<(String, f64)> {
    assert_eq!(result["webgl2"], true, "{result}");
    let results = result["results"].as_array().expect("results");
    assert_eq!(results.len(), wants.len(), "{result}");
    wants
        .iter()
        .zip(results)
        .map(|((name, want), got)| {
            let pixels = got["pixels"]
                .as_str()
                .unwrap_or_else(|| panic!("{name}: {}", got["error"]));
            let e = marchlab_lab::image_diff::compare_rgba(&unhex(pixels), want);
            if let Ok(dir) = std::env::var("MARCHLAB_DUMP_PAGES") {
                let stem = name.replace(' ', "_");
                for (tag, px) in [("page", unhex(pixels)), ("marchlab", want.clone())] {
                    let _ = image::save_buffer(
                        format!("{dir}/{stem}_{tag}.png"),
                        &px,
                        160,
                        120,
                        image::ColorType::Rgba8,
                    );
                }
            }
            (name.clone(), e.psnr_db)
        })
        .collect()
}

/// Every page image at least 40 dB from marchlab's of the same name (the report printed).
/// With `MARCHLAB_DUMP_PAGES=DIR` both pictures of each (160x120) are written there as PNGs.
pub fn assert_same_pictures(result: &Value, wants: &[(String, Vec<u8>)]) {
    let psnrs = psnrs(result, wants);
    eprintln!("{}", report(&psnrs));
    for (name, db) in &psnrs {
        assert!(*db >= 40.0, "{name}: {db:.1} dB\n{}", report(&psnrs));
    }
}

/// `name: N dB` lines.
pub fn report(psnrs: &[(String, f64)]) -> String {
    psnrs
        .iter()
        .map(|(n, db)| format!("{n}: {db:.1} dB"))
        .collect::<Vec<_>>()
        .join("\n")
}
