//! A preset or shader file made an ISF generator (`export-isf`): the Shadertoy export's one
//! flattened, pruned Image pass, its annotated uniforms ISF `INPUTS` at the values in force,
//! its textures `IMPORTED` images written beside it, Shadertoy's uniforms read from ISF's
//! (`TIME`, `RENDERSIZE`, …), the camera fixed at the preset's time, and the GLSL ES 3.00
//! made GLSL ES 1.00 ([`es1`]). GL-free: the command compiles the written file as marchlab
//! runs an ISF file before it calls it done.

mod es1;
mod es1_loops;
mod inputs;
pub mod project;

use std::path::{Path, PathBuf};

use serde_json::{json, Value};

pub use inputs::declares;

use crate::dialects::shadertoy::export::{image_pass, ExportError, ExportOptions, Host, Origin};
use crate::scene::{Assembly, SceneConfig};

/// An ISF file and the pictures it imports.
#[derive(Clone, Debug)]
pub struct IsfExport {
    /// The `.fs` text.
    pub text: String,
    /// Where each of its lines came from (`None`: the exporter wrote it).
    pub origins: Vec<Origin>,
    /// `IMPORTED` pictures: the file name written beside the `.fs`, and the file to copy.
    pub images: Vec<(String, PathBuf)>,
    /// What was left out or changed, for the user.
    pub notes: Vec<String>,
}

/// Shadertoy's uniforms, which the exported pass reads, from ISF's (ISF counts months from 1
/// where `iDate` counts them from 0; its seconds are whole, so their fraction is lost).
const SHADERTOY_FROM_ISF: &str = "#define iResolution vec3(RENDERSIZE, 1.0)
#define iTime TIME
#define iTimeDelta TIMEDELTA
#define iFrame FRAMEINDEX
#define iDate vec4(DATE.x, DATE.y - 1.0, DATE.zw)
#define iMouse vec4(0.0)
";

/// What `config` renders (a preset or a shader file) as one ISF generator, from its
/// `assembly` as [`crate::dialects::shadertoy::export::for_export`] set it up.
pub fn export_assembly(
    config: &SceneConfig,
    assembly: &Assembly,
    notes: Vec<String>,
) -> Result<IsfExport, ExportError> {
    let pass = image_pass(config, assembly, notes, ExportOptions::default(), Host::Isf)?;
    let mut notes = pass.exported.notes.clone();
    let image = pass
        .exported
        .passes
        .last()
        .ok_or_else(|| ExportError::Construct {
            file: pass.entry.clone(),
            line: 0,
            what: "nothing to export".into(),
        })?;
    if pass.shadertoy {
        refuse_channels(&image.code, &image.origins)?;
    }
    let mut inputs: Vec<Value> = Vec::new();
    let mut code = image.code.clone();
    for spec in &pass.specs {
        let value = pass.values.get(&spec.name).unwrap_or(&spec.default);
        match inputs::input(spec, value) {
            Some((input, note)) => {
                inputs.push(input);
                notes.extend(note);
                if inputs::reads_rgb(spec) {
                    code = marchlab_shader::glsl_scan::replace_ident(
                        &code,
                        &spec.name,
                        &format!("{}.rgb", spec.name),
                    );
                }
            }
            None if !pass.shadertoy => notes.push(format!(
                "`{}` ({} {}) baked at {value}: ISF has no input for it",
                spec.name,
                spec.ty.glsl(),
                widget_name(&spec.widget)
            )),
            None => {}
        }
    }
    let (images, imported) = imported(&pass.textures)?;
    let host_ints = pass
        .specs
        .iter()
        .filter(|s| s.ty == marchlab_shader::UniformType::Int && declares(s))
        .map(|s| s.name.clone())
        .collect();
    let (body, used) = es1::downlevel(&code, &image.origins, &host_ints)?;
    let header = header(
        &format!(
            "{} — exported by marchlab {}",
            pass.exported.title,
            env!("CARGO_PKG_VERSION")
        ),
        &inputs,
        &imported,
    );
    let before = format!(
        "/*{}*/\n// GLSL ES 1.00, as ISF hosts compile it; Shadertoy's uniforms from ISF's.\n{SHADERTOY_FROM_ISF}{}",
        header,
        es1::stand_ins(&used)
    );
    let after = "\n// ISF's entry: the pass's mainImage for this pixel.\nvoid main() {\n    mainImage(gl_FragColor, gl_FragCoord.xy);\n}\n";
    let mut origins: Vec<Origin> = vec![None; before.lines().count()];
    origins.extend(image.origins.iter().cloned());
    origins.extend(std::iter::repeat_n(None, after.lines().count()));
    Ok(IsfExport {
        text: format!("{before}{body}{after}"),
        origins,
        images,
        notes,
    })
}

/// The JSON header, one input a line.
fn header(description: &str, inputs: &[Value], imported: &Value) -> String {
    let one = |v: &Value| serde_json::to_string(v).unwrap_or_default();
    let inputs: Vec<String> = inputs.iter().map(|i| format!("    {}", one(i))).collect();
    format!(
        "{{\n  \"ISFVSN\": \"2\",\n  \"DESCRIPTION\": {},\n  \"CREDIT\": \"marchlab\",\n  \"CATEGORIES\": [\"Generator\"],\n  \"INPUTS\": [\n{}\n  ],\n  \"IMPORTED\": {}\n}}",
        one(&json!(description)),
        inputs.join(",\n"),
        one(imported)
    )
}

fn widget_name(w: &marchlab_shader::Widget) -> &'static str {
    use marchlab_shader::Widget;
    match w {
        Widget::Slider { .. } => "slider",
        Widget::Color => "colour",
        Widget::Checkbox => "checkbox",
        Widget::Field => "number",
        Widget::Event => "event",
        Widget::Audio(_) => "sound in",
    }
}

/// The textures as `IMPORTED` (name → the file beside the `.fs`), each file name once.
fn imported(
    textures: &[(String, PathBuf)],
) -> Result<(Vec<(String, PathBuf)>, Value), ExportError> {
    let mut images: Vec<(String, PathBuf)> = Vec::new();
    let mut imported = serde_json::Map::new();
    for (sampler, file) in textures {
        let name = file_name(file);
        let name = match images.iter().find(|(n, _)| *n == name) {
            Some((_, f)) if f == file => name,
            Some(_) => format!("{sampler}_{name}"),
            None => name,
        };
        if !images.iter().any(|(n, _)| *n == name) {
            images.push((name.clone(), file.clone()));
        }
        imported.insert(sampler.clone(), json!({ "PATH": name }));
    }
    Ok((images, Value::Object(imported)))
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "image.png".into())
}

/// A Shadertoy pass that reads a channel: ISF has no channels to bind it to.
fn refuse_channels(code: &str, origins: &[Origin]) -> Result<(), ExportError> {
    for (i, line) in code.lines().enumerate() {
        let text = line.split("//").next().unwrap_or("");
        if let Some(ch) = (0..4).find(|c| {
            marchlab_shader::glsl_scan::replace_ident(text, &format!("iChannel{c}"), "") != text
        }) {
            let (file, line) = origins
                .get(i)
                .cloned()
                .flatten()
                .unwrap_or_else(|| (PathBuf::from("<marchlab generated>"), i as u32 + 1));
            return Err(ExportError::Construct {
                file,
                line,
                what: format!("`iChannel{ch}`: an exported Shadertoy pass has no channels in ISF; read the picture through a marchlab sampler uniform bound in a preset instead"),
            });
        }
    }
    Ok(())
}
