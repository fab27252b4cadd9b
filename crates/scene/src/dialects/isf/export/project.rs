//! A Shadertoy project made one ISF file (`export-isf --project DIR`): each buffer an ISF
//! pass into a persistent float target (`bufferA`..`bufferD`, the output's size), the Image
//! pass last into the output. ISF runs one program per pass with `PASSINDEX`, so the passes'
//! code goes into one program: Common once, then each pass with its `mainImage` renamed (and
//! the names two passes both define), its macros undefined after it, and its channels read
//! through small functions that give Shadertoy's filter, wrap and flip on ISF's linear,
//! clamped images. Shadertoy's order is ISF's: a later pass reads this frame's target, a
//! pass reading itself or a later one the last frame's.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use serde_json::{json, Value};

use super::{es1, IsfExport, SHADERTOY_FROM_ISF};
use crate::channels::{Channel, Filter, Wrap, CUBE_A};
use crate::dialects::shadertoy::export::{origins_of, ExportError, Origin};
use crate::dialects::shadertoy::{ProjectSpec, SETTINGS};

mod names;

/// ISF's names of buffers A..D.
const TARGETS: [&str; 4] = ["bufferA", "bufferB", "bufferC", "bufferD"];

/// One way of reading a sampler: its name, filter, wrap, and whether rows are flipped.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Reader {
    sampler: String,
    nearest: bool,
    repeat: bool,
    flip: bool,
}

impl Reader {
    fn name(&self) -> String {
        format!(
            "ml_read_{}_{}{}{}",
            self.sampler,
            if self.nearest { 'n' } else { 'l' },
            if self.repeat { 'r' } else { 'c' },
            if self.flip { 'f' } else { 'u' }
        )
    }

    /// Its GLSL ES 1.00 function.
    fn glsl(&self) -> String {
        let s = &self.sampler;
        let mut body = String::from("    vec2 q = uv;\n");
        if self.repeat {
            body.push_str("    q = fract(q);\n");
        }
        if self.flip {
            body.push_str("    q.y = 1.0 - q.y;\n");
        }
        if self.nearest {
            body.push_str(&format!(
                "    q = (floor(q * IMG_SIZE({s})) + 0.5) / IMG_SIZE({s});\n"
            ));
        }
        format!(
            "vec4 {}(vec2 uv) {{\n{body}    return texture2D({s}, q);\n}}\n",
            self.name()
        )
    }
}

/// A pass's code once its channels read ISF's images.
struct PassCode {
    target: Option<&'static str>,
    file: PathBuf,
    code: String,
}

/// Export the project in `dir`.
pub fn export_project(dir: &Path) -> Result<IsfExport, ExportError> {
    let settings = std::fs::read_to_string(dir.join(SETTINGS)).ok();
    let spec =
        ProjectSpec::parse(dir, settings.as_deref()).map_err(crate::error::SceneError::from)?;
    let mut notes = Vec::new();
    let mut readers: BTreeSet<Reader> = BTreeSet::new();
    let mut fetches: BTreeSet<String> = BTreeSet::new();
    let mut imported: BTreeMap<String, (String, PathBuf)> = BTreeMap::new();
    let mut passes = Vec::new();
    for pass in &spec.passes {
        let target = match pass.buffer {
            None => None,
            Some(CUBE_A) => {
                return Err(refusal(
                    &pass.file,
                    1,
                    "Cube A: ISF has no cubemap pass; export a project without cube_a.glsl",
                ));
            }
            Some(b) => Some(TARGETS[b.min(3)]),
        };
        let mut code = read(&pass.file)?;
        for (n, channel) in pass.channels.iter().enumerate() {
            let Some(channel) = channel else { continue };
            let (sampler, filter, wrap, flip) = match channel {
                Channel::Buffer {
                    index,
                    filter,
                    wrap,
                } => (TARGETS[(*index).min(3)].to_string(), *filter, *wrap, false),
                Channel::Texture {
                    file,
                    filter,
                    wrap,
                    vflip,
                    ..
                } => {
                    let name = format!("{}Channel{n}", target.unwrap_or("image"));
                    imported.insert(name.clone(), (picture_name(file, &imported), file.clone()));
                    (name, *filter, *wrap, !*vflip)
                }
                other => {
                    let line = first_use(&code, n);
                    return Err(refusal(
                        &pass.file,
                        line,
                        &format!("`iChannel{n}` reads {}: ISF carries buffers and pictures only; unbind it or read a picture instead", what(other)),
                    ));
                }
            };
            if filter == Filter::Mipmap {
                notes.push(format!("{} iChannel{n}: ISF images have no mipmaps; sampled linearly (the picture differs where it is minified)", names::pass_name(target)));
            }
            let reader = Reader {
                sampler: sampler.clone(),
                nearest: filter == Filter::Nearest,
                repeat: wrap == Wrap::Repeat,
                flip,
            };
            code = names::channel_reads(&code, n, &reader.name(), &sampler, &mut fetches);
            readers.insert(reader);
        }
        passes.push(PassCode {
            target,
            file: pass.file.clone(),
            code,
        });
    }
    if dir.join(crate::dialects::shadertoy::sound::SOUND).is_file() {
        notes.push("sound.glsl is not exported: ISF draws pictures".into());
    }
    let (body, origins) = program(&spec, &mut passes)?;
    let (body, used) = es1::downlevel(&body, &origins, &BTreeSet::new())?;
    let mut stand_ins = es1::stand_ins(&used);
    for r in &readers {
        stand_ins.push_str(&r.glsl());
    }
    for s in &fetches {
        stand_ins.push_str(&format!("vec4 ml_fetch_{s}(ivec2 p, int lod) {{ return texture2D({s}, (vec2(p) + 0.5) / IMG_SIZE({s})); }}\n"));
    }
    let header = header(&spec, &passes, &imported);
    let before = format!(
        "/*{header}*/\n// GLSL ES 1.00, as ISF hosts compile it; Shadertoy's uniforms from ISF's.\n{SHADERTOY_FROM_ISF}{stand_ins}"
    );
    let after = main_fn(&passes);
    let mut all: Vec<Origin> = vec![None; before.lines().count()];
    all.extend(origins);
    all.extend(std::iter::repeat_n(None, after.lines().count()));
    notes.push("iMouse reads 0: ISF has no mouse".into());
    Ok(IsfExport {
        text: format!("{before}{body}{after}"),
        origins: all,
        images: imported.into_values().collect(),
        notes,
    })
}

/// Common, then each pass (renamed where two define one name), and where each line came from.
fn program(
    spec: &ProjectSpec,
    passes: &mut [PassCode],
) -> Result<(String, Vec<Origin>), ExportError> {
    let mut body = String::new();
    let mut origins: Vec<Origin> = Vec::new();
    let mut push = |text: &str, from: Vec<Origin>| {
        body.push_str(text);
        if !text.ends_with('\n') && !text.is_empty() {
            body.push('\n');
        }
        origins.extend(from);
    };
    if let Some(common) = &spec.common {
        let text = read(common)?;
        push("// ---- Common ----\n", vec![None]);
        let o = origins_of(common, &text);
        push(&text, o);
    }
    let defined: Vec<BTreeSet<String>> = passes.iter().map(|p| names::top_level(&p.code)).collect();
    for (i, pass) in passes.iter_mut().enumerate() {
        let Some(target) = pass.target else { continue };
        pass.code = marchlab_shader::glsl_scan::replace_ident(
            &pass.code,
            "mainImage",
            &format!("ml_mainImage_{target}"),
        );
        for name in &defined[i] {
            if defined
                .iter()
                .enumerate()
                .any(|(j, d)| j != i && d.contains(name))
            {
                pass.code = names::rename(&pass.code, name, &format!("{name}_{target}"));
            }
        }
    }
    for pass in passes.iter() {
        push(
            &format!("// ---- {} ----\n", names::pass_name(pass.target)),
            vec![None],
        );
        let o = origins_of(&pass.file, &pass.code);
        push(&pass.code, o);
        let macros = names::macros(&pass.code);
        if !macros.is_empty() && pass.target.is_some() {
            let undefs: String = macros.iter().map(|m| format!("#undef {m}\n")).collect();
            let n = undefs.lines().count();
            push(&undefs, vec![None; n]);
        }
    }
    Ok((body, origins))
}

/// ISF's `main`: the pass `PASSINDEX` names.
fn main_fn(passes: &[PassCode]) -> String {
    let mut s =
        String::from("\n// ISF's entry: this pass's mainImage for this pixel.\nvoid main() {\n");
    let mut i = 0;
    for p in passes {
        if let Some(t) = p.target {
            let kw = if i == 0 { "if" } else { "else if" };
            s.push_str(&format!(
                "    {kw} (PASSINDEX == {i}) ml_mainImage_{t}(gl_FragColor, gl_FragCoord.xy);\n"
            ));
            i += 1;
        }
    }
    let image = if i == 0 { "    " } else { "    else " };
    s.push_str(&format!(
        "{image}mainImage(gl_FragColor, gl_FragCoord.xy);\n}}\n"
    ));
    s
}

fn header(
    spec: &ProjectSpec,
    passes: &[PassCode],
    imported: &BTreeMap<String, (String, PathBuf)>,
) -> String {
    let one = |v: &Value| serde_json::to_string(v).unwrap_or_default();
    let list: Vec<String> = passes
        .iter()
        .map(|p| match p.target {
            Some(t) => format!(
                "    {}",
                one(&json!({"TARGET": t, "PERSISTENT": true, "FLOAT": true}))
            ),
            None => "    {}".to_string(),
        })
        .collect();
    let imported: serde_json::Map<String, Value> = imported
        .iter()
        .map(|(k, (file, _))| (k.clone(), json!({ "PATH": file })))
        .collect();
    let title = spec
        .dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "project".into());
    format!(
        "{{\n  \"ISFVSN\": \"2\",\n  \"DESCRIPTION\": {},\n  \"CREDIT\": \"marchlab\",\n  \"CATEGORIES\": [\"Generator\"],\n  \"INPUTS\": [],\n  \"IMPORTED\": {},\n  \"PASSES\": [\n{}\n  ]\n}}",
        one(&json!(format!("{title} (a Shadertoy project) — exported by marchlab {}", env!("CARGO_PKG_VERSION")))),
        one(&Value::Object(imported)),
        list.join(",\n")
    )
}

/// The file name a picture gets beside the `.fs` (another picture of the same name: prefixed).
fn picture_name(file: &Path, taken: &BTreeMap<String, (String, PathBuf)>) -> String {
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "image.png".into());
    match taken.values().find(|(n, _)| *n == name) {
        Some((_, f)) if f != file => format!("{}_{name}", taken.len()),
        _ => name,
    }
}

fn what(c: &Channel) -> &'static str {
    match c {
        Channel::Keyboard => "the keyboard",
        Channel::Cubemap { .. } => "a cubemap",
        Channel::Volume { .. } => "a volume",
        Channel::Music { .. } => "music",
        Channel::Video { .. } => "a video",
        Channel::Mic => "the microphone",
        Channel::Empty { .. } => {
            "nothing (an empty channel: the pass it named is not in the project)"
        }
        _ => "an input ISF has no image for",
    }
}

/// The line (from 1) where `iChannelN` is first named, else 1.
fn first_use(code: &str, n: usize) -> u32 {
    let name = format!("iChannel{n}");
    code.lines()
        .position(|l| marchlab_shader::glsl_scan::mentions_ident(l, &name))
        .map_or(1, |i| i as u32 + 1)
}

fn refusal(file: &Path, line: u32, what: &str) -> ExportError {
    ExportError::Construct {
        file: file.to_path_buf(),
        line,
        what: what.to_string(),
    }
}

fn read(f: &Path) -> Result<String, ExportError> {
    std::fs::read_to_string(f).map_err(|e| refusal(f, 0, &format!("cannot read: {e}")))
}
