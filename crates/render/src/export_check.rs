//! An export is compiled as Shadertoy compiles it before anything calls it done: every pass
//! wrapped in Shadertoy's header and `main` ([`webgl_source`]), held to the WebGL2 rules a
//! desktop driver lets through ([`webgl_lint`]), then compiled and linked as GLSL ES 3.00 on
//! the driver. A refusal names the user's file and line (or the exported pass's line, for
//! code the exporter wrote).

use std::sync::OnceLock;

use marchlab_scene::dialects::shadertoy::export::{
    webgl_lint, webgl_source, ExportError, Exported,
};

/// Compile every pass of `exported` on the current context; the first refusal, located.
pub fn compile_export(gl: &glow::Context, exported: &Exported) -> Result<(), ExportError> {
    for pass in &exported.passes {
        let source = webgl_source(exported, pass);
        webgl_lint(&source)?;
        if let Err(log) = marchlab_gpu::check_es_fragment(gl, &source.text) {
            return Err(located(&source, &pass.role.name(), &log));
        }
    }
    Ok(())
}

/// The driver's first error in `log`, at the line it names.
fn located(
    source: &marchlab_scene::dialects::shadertoy::export::WebglSource,
    pass: &str,
    log: &str,
) -> ExportError {
    static RE: OnceLock<regex::Regex> = OnceLock::new();
    let re = RE.get_or_init(|| {
        regex::Regex::new(r"(?m)^\s*\d+:(\d+)(?:\((\d+)\))?:\s*error:\s*(.*)$").expect("pattern")
    });
    let first = re.captures(log);
    let message = first
        .as_ref()
        .map_or_else(|| log.trim().to_string(), |c| c[3].trim().to_string());
    let line = first
        .as_ref()
        .and_then(|c| c[1].parse::<usize>().ok())
        .unwrap_or(0);
    let what = format!("Shadertoy's WebGL2 (GLSL ES 3.00) refuses the exported {pass} pass: {message}; nothing was written");
    match source.lines.get(line.wrapping_sub(1)) {
        Some((Some((file, l)), _)) => ExportError::Construct {
            file: file.clone(),
            line: *l,
            what,
        },
        Some((None, own)) if *own > 0 => ExportError::Construct {
            file: format!("<exported {pass} pass>").into(),
            line: *own,
            what: format!("{what} (a line the exporter wrote: please report it)"),
        },
        _ => ExportError::Construct {
            file: format!("<Shadertoy's wrapper of the {pass} pass>").into(),
            line: line as u32,
            what,
        },
    }
}
