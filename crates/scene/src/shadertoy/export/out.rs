//! What an export writes: a pasteable `.glsl` (the Image pass, a Common part when there is
//! one) or Shadertoy's JSON (the renderpass list with inputs and outputs, as its API gives
//! it and `import-shadertoy` reads it). A Shadertoy project exports its passes as they are.

use std::path::{Path, PathBuf};

use serde_json::{json, Value};

use super::ExportError;
use crate::scene::Project;
use crate::shadertoy::project::{Channel, Filter, ProjectSpec, Wrap, SETTINGS};

/// Shadertoy's output ids of Buffer A–D and the Image pass.
const BUFFER_IDS: [&str; 4] = ["4dXGR8", "XsXGR8", "4sXGR8", "XdfGR8"];
const IMAGE_ID: &str = "4dfGRr";
const KEYBOARD_ID: &str = "4dXGRr";

/// What one channel reads.
#[derive(Clone, Debug, PartialEq)]
pub enum InputKind {
    /// Buffer 0..3 with its filter and wrap.
    Buffer(usize, String, String),
    /// A texture file (to fill from Shadertoy's media when publishing).
    Texture {
        /// The file marchlab used.
        file: PathBuf,
        /// `nearest`, `linear`, `mipmap`.
        filter: String,
        /// `clamp`, `repeat`.
        wrap: String,
        /// Rows flipped.
        vflip: bool,
    },
    /// Shadertoy's keyboard.
    Keyboard,
}

/// One `iChannelN`.
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    /// 0..3.
    pub channel: usize,
    /// What it reads.
    pub kind: InputKind,
}

/// One pass.
#[derive(Clone, Debug, PartialEq)]
pub struct Pass {
    /// `None`: the Image pass; else the buffer.
    pub buffer: Option<usize>,
    /// Its GLSL.
    pub code: String,
    /// Its channels.
    pub inputs: Vec<Input>,
}

/// An export: passes in run order (buffers, then Image), the Common code, the notes.
#[derive(Clone, Debug, PartialEq)]
pub struct Exported {
    /// The title.
    pub title: String,
    /// Passes, the Image pass last.
    pub passes: Vec<Pass>,
    /// Code every pass starts with.
    pub common: Option<String>,
    /// What the user must do when publishing (channels to fill), what was left out.
    pub notes: Vec<String>,
}

impl Exported {
    /// One Image pass.
    pub fn single(title: String, code: String, inputs: Vec<Input>, notes: Vec<String>) -> Self {
        Self {
            title,
            passes: vec![Pass {
                buffer: None,
                code,
                inputs,
            }],
            common: None,
            notes,
        }
    }

    /// The header every output starts with: what it is, its version, what to fill.
    fn header(&self) -> String {
        let mut h = format!(
            "// {} — exported by marchlab {}\n",
            self.title,
            env!("CARGO_PKG_VERSION")
        );
        for n in &self.notes {
            h.push_str(&format!("// {n}\n"));
        }
        h
    }

    /// The pasteable text: the Image pass (and the Common part before it, marked).
    pub fn glsl(&self) -> Result<String, String> {
        if self.passes.len() > 1 {
            return Err("a project with buffer passes exports as .json (Shadertoy's renderpass list); give --out FILE.json".into());
        }
        let image = self.passes.last().map_or("", |p| p.code.as_str());
        let mut text = self.header();
        if let Some(common) = &self.common {
            text.push_str("// ---- Common (paste into Shadertoy's Common tab) ----\n");
            text.push_str(common);
            text.push_str("// ---- Image ----\n");
        }
        text.push_str(image);
        Ok(text)
    }

    /// The text to write to `out`: Shadertoy's JSON for `.json`, the pass for `.glsl`.
    pub fn text_for(&self, out: &Path) -> Result<String, String> {
        match out.extension().and_then(|e| e.to_str()) {
            Some("json") => serde_json::to_string_pretty(&self.json())
                .map(|t| t + "\n")
                .map_err(|e| e.to_string()),
            Some("glsl") => self.glsl(),
            _ => Err("give FILE.json (Shadertoy's JSON, which import-shadertoy reads back) or FILE.glsl (the Image pass to paste)".into()),
        }
    }

    /// Shadertoy's JSON.
    pub fn json(&self) -> Value {
        let header = self.header();
        let mut passes: Vec<Value> = Vec::new();
        if let Some(common) = &self.common {
            passes.push(json!({"inputs": [], "outputs": [], "code": common, "name": "Common", "description": "", "type": "common"}));
        }
        for p in &self.passes {
            let (name, kind, id) = match p.buffer {
                Some(b) => (
                    format!("Buffer {}", ["A", "B", "C", "D"][b]),
                    "buffer",
                    BUFFER_IDS[b],
                ),
                None => ("Image".to_string(), "image", IMAGE_ID),
            };
            let code = if p.buffer.is_none() {
                format!("{header}{}", p.code)
            } else {
                p.code.clone()
            };
            let inputs: Vec<Value> = p.inputs.iter().map(input_json).collect();
            passes.push(json!({"inputs": inputs, "outputs": [{"id": id, "channel": 0}], "code": code, "name": name, "description": "", "type": kind}));
        }
        json!({"Shader": {"ver": "0.1", "info": {"id": "", "name": self.title, "description": self.notes.join("\n"), "tags": ["marchlab"]}, "renderpass": passes}})
    }
}

fn input_json(i: &Input) -> Value {
    let sampler = |filter: &str, wrap: &str, vflip: bool| json!({"filter": filter, "wrap": wrap, "vflip": vflip.to_string(), "srgb": "false", "internal": "byte"});
    match &i.kind {
        InputKind::Buffer(b, filter, wrap) => {
            json!({"id": BUFFER_IDS[*b], "channel": i.channel, "type": "buffer", "src": format!("/media/previz/buffer{b:02}.png"), "sampler": sampler(filter, wrap, true)})
        }
        InputKind::Texture {
            file,
            filter,
            wrap,
            vflip,
        } => {
            let name = file
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            json!({"id": "", "channel": i.channel, "type": "texture", "src": format!("/media/a/{name}"), "sampler": sampler(filter, wrap, *vflip)})
        }
        InputKind::Keyboard => {
            json!({"id": KEYBOARD_ID, "channel": i.channel, "type": "keyboard", "src": "/presets/tex00.jpg", "sampler": sampler("nearest", "clamp", false)})
        }
    }
}

/// A Shadertoy project folder as it is: its passes' files, `common.glsl`, its bindings.
pub fn export_project(dir: &Path, _project: &Project) -> Result<Exported, ExportError> {
    let settings = std::fs::read_to_string(dir.join(SETTINGS)).ok();
    let spec =
        ProjectSpec::parse(dir, settings.as_deref()).map_err(crate::error::SceneError::from)?;
    let read = |f: &Path| {
        std::fs::read_to_string(f).map_err(|e| ExportError::Construct {
            file: f.to_path_buf(),
            line: 0,
            what: format!("cannot read: {e}"),
        })
    };
    let mut notes = Vec::new();
    let mut passes = Vec::new();
    for pass in &spec.passes {
        let mut inputs = Vec::new();
        for (channel, c) in pass.channels.iter().enumerate() {
            let kind = match c {
                None => continue,
                Some(Channel::Buffer {
                    index,
                    filter,
                    wrap,
                }) => {
                    InputKind::Buffer(*index, filter_word(*filter).into(), wrap_word(*wrap).into())
                }
                Some(Channel::Texture {
                    file,
                    filter,
                    wrap,
                    vflip,
                    ..
                }) => {
                    notes.push(format!("{} iChannel{channel}: fill with a texture from Shadertoy's media (marchlab read {})", pass_name(pass.buffer), file.display()));
                    InputKind::Texture {
                        file: file.clone(),
                        filter: filter_word(*filter).into(),
                        wrap: wrap_word(*wrap).into(),
                        vflip: *vflip,
                    }
                }
                Some(Channel::Keyboard) => InputKind::Keyboard,
                Some(Channel::Video { source, .. }) => {
                    notes.push(format!("{} iChannel{channel}: bind a video on Shadertoy (marchlab reads {source:?})", pass_name(pass.buffer)));
                    continue;
                }
                Some(Channel::Music { file, .. }) => {
                    notes.push(format!(
                        "{} iChannel{channel}: bind a music input on Shadertoy (marchlab plays {})",
                        pass_name(pass.buffer),
                        file.display()
                    ));
                    continue;
                }
                Some(Channel::Cubemap { source, .. }) => {
                    notes.push(format!("{} iChannel{channel}: bind a cubemap from Shadertoy's media (marchlab reads {source})", pass_name(pass.buffer)));
                    continue;
                }
                Some(Channel::Volume { source, .. }) => {
                    notes.push(format!("{} iChannel{channel}: bind {} from Shadertoy's media (marchlab reads {source})", pass_name(pass.buffer), match source {
                        crate::shadertoy::volume::VolumeSource::GrayNoise => "Gray Noise 3D",
                        _ => "RGBA Noise 3D",
                    }));
                    continue;
                }
                Some(Channel::Empty { was }) => {
                    notes.push(format!("{} iChannel{channel}: empty (the imported JSON named {was}, which it had no pass for)", pass_name(pass.buffer)));
                    continue;
                }
            };
            inputs.push(Input { channel, kind });
        }
        passes.push(super::Pass {
            buffer: pass.buffer,
            code: read(&pass.file)?,
            inputs,
        });
    }
    let common = spec.common.as_deref().map(read).transpose()?;
    let title = format!(
        "{} (marchlab project)",
        dir.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    );
    Ok(Exported {
        title,
        passes,
        common,
        notes,
    })
}

fn pass_name(buffer: Option<usize>) -> String {
    buffer.map_or("Image".into(), |b| {
        format!("Buffer {}", ["A", "B", "C", "D"][b])
    })
}

fn filter_word(f: Filter) -> &'static str {
    match f {
        Filter::Nearest => "nearest",
        Filter::Linear => "linear",
        Filter::Mipmap => "mipmap",
    }
}

fn wrap_word(w: Wrap) -> &'static str {
    match w {
        Wrap::Clamp => "clamp",
        Wrap::Repeat => "repeat",
    }
}
