//! A Shadertoy pass is GLSL ES 3.00, as WebGL compiles it; a driver without
//! GL_ARB_ES3_compatibility compiles it as 3.30 core instead, the closest it has, said once.

use std::sync::atomic::{AtomicBool, Ordering};

use glow::HasContext;

/// Whether the current context compiles `#version 300 es`.
pub fn compiles_es3(gl: &glow::Context) -> bool {
    let v = gl.version();
    v.is_embedded
        || (v.major, v.minor) >= (4, 3)
        || gl
            .supported_extensions()
            .contains("GL_ARB_ES3_compatibility")
}

/// `source` as this driver compiles it, and the warning to give (once per process) when a
/// GLSL ES 3.00 pass had to become 3.30 core.
pub fn for_driver(gl: &glow::Context, source: &str) -> (String, Option<String>) {
    static SAID: AtomicBool = AtomicBool::new(false);
    match source.strip_prefix("#version 300 es") {
        Some(rest) if !compiles_es3(gl) => {
            let first = !SAID.swap(true, Ordering::Relaxed);
            let warning = first.then(|| "this driver has no GL_ARB_ES3_compatibility: Shadertoy passes compile as GLSL 3.30 core, the closest it has (WebGL compiles GLSL ES 3.00)".to_string());
            (format!("#version 330 core{rest}"), warning)
        }
        Some(_) => (without_uniform_initialisers(source), None),
        None => (source.to_string(), None),
    }
}

/// GLSL ES has no uniform initialisers; the engine sets every uniform that has one (its
/// value is the slider's default), so the driver's copy goes without them, line for line.
fn without_uniform_initialisers(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    for line in source.lines() {
        let code_end = line.find("//").unwrap_or(line.len());
        let (code, comment) = line.split_at(code_end);
        match (
            code.trim_start().starts_with("uniform "),
            code.find('='),
            // The uniform's own statement: another on the line keeps its initialiser.
            code.find(';'),
        ) {
            (true, Some(eq), Some(semi)) if eq < semi => {
                out.push_str(code[..eq].trim_end());
                out.push_str(&code[semi..]);
                out.push_str(comment);
            }
            _ => out.push_str(line),
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_initialisers_go_and_everything_else_stays_on_its_line() {
        let src = "#version 300 es\nuniform float uK = 1.0; // @slider(0, 2)\nuniform vec3 c = vec3(1.0, 2.0, 3.0);\nfloat x = 1.0; // uniform y = 2;\nuniform int n;\nuniform float a; const float k = 8.0;\nuniform float b = 2.0; float j = 3.0;\n";
        assert_eq!(
            without_uniform_initialisers(src),
            "#version 300 es\nuniform float uK; // @slider(0, 2)\nuniform vec3 c;\nfloat x = 1.0; // uniform y = 2;\nuniform int n;\nuniform float a; const float k = 8.0;\nuniform float b; float j = 3.0;\n"
        );
    }
}
