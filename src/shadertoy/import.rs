//! Shadertoy's JSON (its API and export tools: `{"Shader": {"info", "renderpass": [...]}}`)
//! → a project folder. Buffer inputs are matched to buffer outputs by `id`, or by `src`
//! names such as `buffer00.png` when ids are absent. Media that are not available offline
//! (Shadertoy's built-in textures) are an error naming the pass, channel and file, unless
//! a file of that name lies next to the JSON, or `noise` asks for a generated stand-in.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde_json::Value;

use super::project::{buffer_index, BUFFERS, SETTINGS};

/// Side of the noise texture that stands in for unavailable media (Shadertoy's own media
/// sizes are not in the JSON).
pub const NOISE_SIZE: u32 = 256;

/// Why a JSON cannot become a project.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// Unreadable or not JSON.
    #[error("{}: error: {what}", file.display())]
    Read {
        /// The JSON file.
        file: PathBuf,
        /// What went wrong.
        what: String,
    },
    /// A pass or input marchlab cannot run.
    #[error("{}: error: pass `{pass}`{}: {what}", file.display(), channel.map(|c| format!(", iChannel{c}")).unwrap_or_default())]
    Input {
        /// The JSON file.
        file: PathBuf,
        /// The pass's name.
        pass: String,
        /// The channel, when the input is at fault.
        channel: Option<u64>,
        /// What is wrong and what to do.
        what: String,
    },
    /// The output folder.
    #[error("{}: error: {what}", dir.display())]
    Out {
        /// The folder.
        dir: PathBuf,
        /// What went wrong.
        what: String,
    },
}

/// What was written.
#[derive(Debug, Default)]
pub struct Imported {
    /// Files written, relative to the folder.
    pub files: Vec<String>,
    /// Inputs replaced by generated noise.
    pub substituted: Vec<String>,
}

struct Pass<'a> {
    name: String,
    kind: String,
    code: String,
    inputs: Vec<&'a Value>,
    outputs: Vec<&'a Value>,
}

fn id_of(v: &Value) -> Option<String> {
    match v.get("id")? {
        Value::String(s) if !s.is_empty() => Some(s.clone()),
        Value::Number(n) => Some(n.to_string()),
        _ => None,
    }
}

fn flag(v: Option<&Value>) -> Option<bool> {
    match v? {
        Value::Bool(b) => Some(*b),
        Value::String(s) => Some(s == "true"),
        _ => None,
    }
}

/// Import `json_file` into `out` (which must not hold project files yet).
pub fn import(json_file: &Path, out: &Path, noise: bool) -> Result<Imported, ImportError> {
    let read = |what: String| ImportError::Read {
        file: json_file.to_path_buf(),
        what,
    };
    let text = std::fs::read_to_string(json_file).map_err(|e| read(format!("cannot read: {e}")))?;
    let root: Value = serde_json::from_str(&text).map_err(|e| {
        read(format!(
            "not JSON (line {}, column {}): {e}",
            e.line(),
            e.column()
        ))
    })?;
    let shader = root.get("Shader").or_else(|| root.get(0)).unwrap_or(&root);
    let passes: Vec<Pass> = shader
        .get("renderpass")
        .and_then(Value::as_array)
        .ok_or_else(|| {
            read(
                "no `renderpass` list; expected Shadertoy's {\"Shader\": {\"renderpass\": [...]}}"
                    .into(),
            )
        })?
        .iter()
        .map(|p| Pass {
            name: p
                .get("name")
                .and_then(Value::as_str)
                .unwrap_or("")
                .to_string(),
            kind: p
                .get("type")
                .and_then(Value::as_str)
                .unwrap_or("")
                .to_string(),
            code: p
                .get("code")
                .and_then(Value::as_str)
                .unwrap_or("")
                .to_string(),
            inputs: p
                .get("inputs")
                .and_then(Value::as_array)
                .map(|a| a.iter().collect())
                .unwrap_or_default(),
            outputs: p
                .get("outputs")
                .and_then(Value::as_array)
                .map(|a| a.iter().collect())
                .unwrap_or_default(),
        })
        .collect();
    let input_err = |pass: &Pass, channel: Option<u64>, what: String| ImportError::Input {
        file: json_file.to_path_buf(),
        pass: if pass.name.is_empty() {
            pass.kind.clone()
        } else {
            pass.name.clone()
        },
        channel,
        what,
    };
    // Buffers: by name ("Buffer A"), else in order of appearance.
    let mut buffer_of_pass: BTreeMap<usize, usize> = BTreeMap::new();
    let mut next = 0;
    for (i, p) in passes.iter().enumerate() {
        match p.kind.as_str() {
            "buffer" => {
                let index = buffer_index(&p.name).unwrap_or(next);
                if index >= 4 || buffer_of_pass.values().any(|b| *b == index) {
                    return Err(input_err(
                        p,
                        None,
                        "more than four buffers, or two named alike; marchlab runs Buffer A–D"
                            .into(),
                    ));
                }
                buffer_of_pass.insert(i, index);
                next = index + 1;
            }
            "image" | "common" => {}
            other => {
                return Err(input_err(
                    p,
                    None,
                    format!("`{other}` passes are not supported (only image, buffer and common)"),
                ))
            }
        }
    }
    if !passes.iter().any(|p| p.kind == "image") {
        return Err(read("no pass of type `image`".into()));
    }
    let mut buffer_of_id: BTreeMap<String, usize> = BTreeMap::new();
    for (i, b) in &buffer_of_pass {
        for o in &passes[*i].outputs {
            if let Some(id) = id_of(o) {
                buffer_of_id.insert(id, *b);
            }
        }
    }
    for name in ["image.glsl", "common.glsl", SETTINGS]
        .iter()
        .map(|s| s.to_string())
        .chain(BUFFERS.iter().map(|b| format!("{b}.glsl")))
    {
        if out.join(&name).exists() {
            return Err(ImportError::Out {
                dir: out.to_path_buf(),
                what: format!("{name} exists; import into a new folder (nothing was written)"),
            });
        }
    }
    let mut imported = Imported::default();
    let mut settings = String::from(
        "# Written by `marchlab import-shadertoy`; see README (Shadertoy projects).\n",
    );
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    for (i, p) in passes.iter().enumerate() {
        let file_stem = match p.kind.as_str() {
            "common" => {
                files.push(("common.glsl".into(), p.code.clone().into_bytes()));
                continue;
            }
            "image" => "image".to_string(),
            _ => BUFFERS[buffer_of_pass[&i]].to_string(),
        };
        files.push((format!("{file_stem}.glsl"), p.code.clone().into_bytes()));
        let mut lines = Vec::new();
        for input in &p.inputs {
            let channel = input.get("channel").and_then(Value::as_u64).unwrap_or(0);
            if channel > 3 {
                return Err(input_err(
                    p,
                    Some(channel),
                    "channel out of range 0..3".into(),
                ));
            }
            let ctype = input
                .get("ctype")
                .or_else(|| input.get("type"))
                .and_then(Value::as_str)
                .unwrap_or("");
            let src = input
                .get("src")
                .or_else(|| input.get("filepath"))
                .and_then(Value::as_str)
                .unwrap_or("");
            let sampler = input.get("sampler");
            let filter = sampler
                .and_then(|s| s.get("filter"))
                .and_then(Value::as_str)
                .unwrap_or("linear");
            let wrap = sampler
                .and_then(|s| s.get("wrap"))
                .and_then(Value::as_str)
                .unwrap_or("clamp");
            let vflip = flag(sampler.and_then(|s| s.get("vflip"))).unwrap_or(true);
            let filter = if ["nearest", "linear", "mipmap"].contains(&filter) {
                filter
            } else {
                "linear"
            };
            let wrap = if wrap == "repeat" { "repeat" } else { "clamp" };
            let binding = match ctype {
                "buffer" => {
                    let by_src = Path::new(src)
                        .file_stem()
                        .and_then(|s| s.to_str())
                        .and_then(|s| s.strip_prefix("buffer"))
                        .and_then(|n| n.parse::<usize>().ok());
                    let index = id_of(input)
                        .and_then(|id| buffer_of_id.get(&id).copied())
                        .or(by_src)
                        .filter(|b| *b < 4)
                        .ok_or_else(|| {
                            input_err(
                                p,
                                Some(channel),
                                format!(
                                    "buffer input {} matches no buffer's output",
                                    id_of(input).unwrap_or_else(|| src.to_string())
                                ),
                            )
                        })?;
                    format!(
                        "{{ buffer = \"{}\", filter = \"{filter}\", wrap = \"{wrap}\" }}",
                        ["a", "b", "c", "d"][index]
                    )
                }
                "keyboard" => "{ keyboard = true }".to_string(),
                "texture" => {
                    let base = Path::new(src)
                        .file_name()
                        .and_then(|n| n.to_str())
                        .unwrap_or("texture.png")
                        .to_string();
                    let local = json_file.parent().unwrap_or(Path::new(".")).join(&base);
                    let name = if local.is_file() {
                        let bytes = std::fs::read(&local)
                            .map_err(|e| read(format!("{}: {e}", local.display())))?;
                        files.push((base.clone(), bytes));
                        base
                    } else if noise {
                        let name = format!(
                            "noise_{}.png",
                            Path::new(&base)
                                .file_stem()
                                .and_then(|s| s.to_str())
                                .unwrap_or("tex")
                        );
                        files.push((name.clone(), noise_png(NOISE_SIZE, channel as u32 + 1)));
                        imported.substituted.push(format!("{} iChannel{channel}: {src} -> {name} ({NOISE_SIZE}x{NOISE_SIZE} noise)", p.name));
                        name
                    } else {
                        return Err(input_err(p, Some(channel), format!("texture {src} is Shadertoy media, not available offline; put {base} next to the JSON, or pass --noise to substitute a generated {NOISE_SIZE}x{NOISE_SIZE} noise texture")));
                    };
                    format!("{{ texture = \"{name}\", filter = \"{filter}\", wrap = \"{wrap}\", vflip = {vflip} }}")
                }
                other => {
                    return Err(input_err(p, Some(channel), format!("`{other}` inputs are not supported; use a buffer, a texture or the keyboard")));
                }
            };
            lines.push(format!("iChannel{channel} = {binding}"));
        }
        if !lines.is_empty() {
            let _ = writeln!(settings, "\n[{file_stem}]");
            for l in lines {
                let _ = writeln!(settings, "{l}");
            }
        }
    }
    files.push((SETTINGS.into(), settings.into_bytes()));
    std::fs::create_dir_all(out).map_err(|e| ImportError::Out {
        dir: out.to_path_buf(),
        what: format!("cannot create: {e}"),
    })?;
    for (name, bytes) in files {
        std::fs::write(out.join(&name), bytes).map_err(|e| ImportError::Out {
            dir: out.to_path_buf(),
            what: format!("cannot write {name}: {e}"),
        })?;
        imported.files.push(name);
    }
    Ok(imported)
}

/// A deterministic RGBA noise PNG.
fn noise_png(size: u32, seed: u32) -> Vec<u8> {
    let mut state = 0x9e37_79b9u32.wrapping_mul(seed);
    let pixels: Vec<u8> = (0..size * size * 4)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            (state >> 24) as u8
        })
        .collect();
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, size, size);
    enc.set_color(png::ColorType::Rgba);
    if let Ok(mut w) = enc.write_header() {
        let _ = w.write_image_data(&pixels);
    }
    out
}
