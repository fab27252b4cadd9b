//! What an export writes: a pasteable `.glsl` (the Image pass, a Common part when there is
//! one) or Shadertoy's JSON (the renderpass list with inputs and outputs, as its API gives
//! it and `import-shadertoy` reads it). A Shadertoy project exports its passes as they are.

use std::path::{Path, PathBuf};

use serde_json::{json, Value};

use super::ExportError;
use crate::channels::cubemap::CubeSource;
use crate::channels::volume::VolumeSource;
use crate::channels::{Channel, Filter, Wrap, CUBE_A};
use crate::dialects::shadertoy::project::{ProjectSpec, SETTINGS};
use crate::dialects::shadertoy::sound::SOUND;
use crate::project::Project;

/// Shadertoy's output ids of Buffer A–D, Cube A and the Image pass.
const BUFFER_IDS: [&str; 4] = ["4dXGR8", "XsXGR8", "4sXGR8", "XdfGR8"];
const CUBE_A_ID: &str = "4dX3Rr";
const IMAGE_ID: &str = "4dfGRr";
const KEYBOARD_ID: &str = "4dXGRr";
/// Shadertoy's "Forest" cubemap: what a marchlab sky is exported as (the picture differs).
const FOREST_ID: &str = "XsX3zn";
const FOREST_SRC: &str =
    "/media/a/94284d43be78f00eb6b298e6d78656a1b34e2b91b34940d02f1ca8b22310e8a0.png";
/// Shadertoy's two noise volumes, by their media files (as `import-shadertoy` knows them).
const GRAY_NOISE_SRC: &str =
    "/media/a/27012b4eadd0c3ce12498b867058e4f717ce79e460c92fb3a5ab4ffb20e9dd34.bin";
const RGBA_NOISE_SRC: &str =
    "/media/a/aea6b99da1d53055107966b59ac5444fc8bc7b3ce2d0bbb6a4a3cbae1d97f3aa.bin";

/// Which of Shadertoy's passes a pass is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PassRole {
    /// Buffer 0..3 (A..D).
    Buffer(usize),
    /// Cube A (`mainCubemap`).
    Cube,
    /// The sound pass (`mainSound`).
    Sound,
    /// The Image pass.
    Image,
}

impl PassRole {
    /// The role of a project pass's `buffer` field (`None`: the image).
    pub fn of_buffer(buffer: Option<usize>) -> Self {
        match buffer {
            Some(CUBE_A) => Self::Cube,
            Some(b) => Self::Buffer(b),
            None => Self::Image,
        }
    }

    /// Shadertoy's tab name.
    pub fn name(self) -> String {
        match self {
            Self::Buffer(b) => format!("Buffer {}", ["A", "B", "C", "D"][b.min(3)]),
            Self::Cube => "Cube A".into(),
            Self::Sound => "Sound".into(),
            Self::Image => "Image".into(),
        }
    }
}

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
    /// The Cube A pass's cubemap.
    CubePass(String),
    /// One of Shadertoy's cubemaps: its id and media path, and the filter.
    Cubemap {
        /// Shadertoy's media id (empty when only the path is known).
        id: String,
        /// Its media path.
        src: String,
        /// Filter.
        filter: String,
    },
    /// One of Shadertoy's noise volumes by its media path.
    Volume {
        /// Its media path.
        src: String,
        /// Filter.
        filter: String,
        /// Wrap.
        wrap: String,
    },
}

/// One `iChannelN`.
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    /// 0..3.
    pub channel: usize,
    /// What it reads.
    pub kind: InputKind,
}

/// Where a line of exported code came from: the user's file and 1-based line.
pub type Origin = Option<(PathBuf, u32)>;

/// One pass.
#[derive(Clone, Debug, PartialEq)]
pub struct Pass {
    /// Which pass.
    pub role: PassRole,
    /// Its GLSL.
    pub code: String,
    /// Where each line of `code` came from (`None`: written by the exporter).
    pub origins: Vec<Origin>,
    /// Its channels.
    pub inputs: Vec<Input>,
}

/// Each line of a file's `text` as coming from that line of `file`.
pub fn origins_of(file: &Path, text: &str) -> Vec<Origin> {
    (1..=text.lines().count() as u32)
        .map(|l| Some((file.to_path_buf(), l)))
        .collect()
}

impl Pass {
    /// The sampler type Shadertoy declares `iChannelN` with for this pass's inputs.
    pub fn sampler(&self, channel: usize) -> &'static str {
        match self
            .inputs
            .iter()
            .find(|i| i.channel == channel)
            .map(|i| &i.kind)
        {
            Some(InputKind::CubePass(_) | InputKind::Cubemap { .. }) => "samplerCube",
            Some(InputKind::Volume { .. }) => "sampler3D",
            _ => "sampler2D",
        }
    }
}

/// An export: passes in run order (buffers, then Image), the Common code, the notes.
#[derive(Clone, Debug, PartialEq)]
pub struct Exported {
    /// The title.
    pub title: String,
    /// Passes, the Image pass last.
    pub passes: Vec<Pass>,
    /// Code every pass starts with, and where its lines came from.
    pub common: Option<(String, Vec<Origin>)>,
    /// What the user must do when publishing (channels to fill), what was left out.
    pub notes: Vec<String>,
}

impl Exported {
    /// One Image pass.
    pub fn single(
        title: String,
        (code, origins): (String, Vec<Origin>),
        inputs: Vec<Input>,
        notes: Vec<String>,
    ) -> Self {
        Self {
            title,
            passes: vec![Pass {
                role: PassRole::Image,
                code,
                origins,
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
        if let Some((common, _)) = &self.common {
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
        if let Some((common, _)) = &self.common {
            passes.push(json!({"inputs": [], "outputs": [], "code": common, "name": "Common", "description": "", "type": "common"}));
        }
        for p in &self.passes {
            let (kind, outputs) = match p.role {
                PassRole::Buffer(b) => (
                    "buffer",
                    json!([{"id": BUFFER_IDS[b.min(3)], "channel": 0}]),
                ),
                PassRole::Cube => ("cubemap", json!([{"id": CUBE_A_ID, "channel": 0}])),
                PassRole::Sound => ("sound", json!([])),
                PassRole::Image => ("image", json!([{"id": IMAGE_ID, "channel": 0}])),
            };
            let code = if p.role == PassRole::Image {
                format!("{header}{}", p.code)
            } else {
                p.code.clone()
            };
            let inputs: Vec<Value> = p.inputs.iter().map(input_json).collect();
            passes.push(json!({"inputs": inputs, "outputs": outputs, "code": code, "name": p.role.name(), "description": "", "type": kind}));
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
        InputKind::CubePass(filter) => {
            json!({"id": CUBE_A_ID, "channel": i.channel, "type": "cubemap", "src": "/media/previz/cubemap00.png", "sampler": sampler(filter, "clamp", false)})
        }
        InputKind::Cubemap { id, src, filter } => {
            json!({"id": id, "channel": i.channel, "type": "cubemap", "src": src, "sampler": sampler(filter, "clamp", false)})
        }
        InputKind::Volume { src, filter, wrap } => {
            json!({"id": "", "channel": i.channel, "type": "volume", "src": src, "sampler": sampler(filter, wrap, false)})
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
        let role = PassRole::of_buffer(pass.buffer);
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
                    notes.push(format!("{} iChannel{channel}: fill with a texture from Shadertoy's media (marchlab read {})", role.name(), file.display()));
                    InputKind::Texture {
                        file: file.clone(),
                        filter: filter_word(*filter).into(),
                        wrap: wrap_word(*wrap).into(),
                        vflip: *vflip,
                    }
                }
                Some(Channel::Keyboard) => InputKind::Keyboard,
                Some(Channel::Video { source, .. }) => {
                    notes.push(format!("{} iChannel{channel}: bind a video on Shadertoy (marchlab reads {source:?})", role.name()));
                    continue;
                }
                Some(Channel::Mic) => {
                    notes.push(format!(
                        "{} iChannel{channel}: bind Shadertoy's microphone input (marchlab reads the sound in)",
                        role.name()
                    ));
                    continue;
                }
                Some(Channel::Music { file, .. }) => {
                    notes.push(format!(
                        "{} iChannel{channel}: bind a music input on Shadertoy (marchlab plays {})",
                        role.name(),
                        file.display()
                    ));
                    continue;
                }
                Some(Channel::Cubemap {
                    source,
                    filter,
                    stand_in_for,
                }) => cube_input(
                    role,
                    channel,
                    source,
                    filter_word(*filter),
                    stand_in_for.as_deref(),
                    &mut notes,
                ),
                Some(Channel::Volume {
                    source,
                    filter,
                    wrap,
                }) => {
                    let src = match source {
                        VolumeSource::GrayNoise => GRAY_NOISE_SRC,
                        VolumeSource::RgbaNoise => RGBA_NOISE_SRC,
                        VolumeSource::File(f) => {
                            notes.push(format!("{} iChannel{channel}: Shadertoy has no volume of your own; RGBA Noise 3D is bound in place of {} (the picture differs)", role.name(), f.display()));
                            RGBA_NOISE_SRC
                        }
                    };
                    InputKind::Volume {
                        src: src.into(),
                        filter: filter_word(*filter).into(),
                        wrap: wrap_word(*wrap).into(),
                    }
                }
                Some(Channel::Empty { was }) => {
                    notes.push(format!("{} iChannel{channel}: empty (the imported JSON named {was}, which it had no pass for)", role.name()));
                    continue;
                }
            };
            inputs.push(Input { channel, kind });
        }
        let code = read(&pass.file)?;
        passes.push(super::Pass {
            role,
            origins: origins_of(&pass.file, &code),
            code,
            inputs,
        });
    }
    let sound = dir.join(SOUND);
    if sound.is_file() {
        // Shadertoy's sound pass reads no channel marchlab binds; it runs before the image.
        let image = passes.len() - 1;
        let code = read(&sound)?;
        passes.insert(
            image,
            super::Pass {
                role: PassRole::Sound,
                origins: origins_of(&sound, &code),
                code,
                inputs: Vec::new(),
            },
        );
    }
    let common = match spec.common.as_deref() {
        Some(f) => {
            let text = read(f)?;
            Some((text.clone(), origins_of(f, &text)))
        }
        None => None,
    };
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

/// A cubemap channel as Shadertoy's input: Cube A's output, or one of its cubemaps.
fn cube_input(
    role: PassRole,
    channel: usize,
    source: &CubeSource,
    filter: &str,
    stand_in_for: Option<&str>,
    notes: &mut Vec<String>,
) -> InputKind {
    if *source == CubeSource::Pass {
        return InputKind::CubePass(filter.into());
    }
    if let Some(src) = stand_in_for.filter(|s| !s.is_empty()) {
        // Imported with --noise: the media it stood in for goes back.
        return InputKind::Cubemap {
            id: String::new(),
            src: src.into(),
            filter: filter.into(),
        };
    }
    notes.push(format!("{} iChannel{channel}: Shadertoy's Forest cubemap is bound in place of {source} (the picture differs; pick another in Shadertoy's media)", role.name()));
    InputKind::Cubemap {
        id: FOREST_ID.into(),
        src: FOREST_SRC.into(),
        filter: filter.into(),
    }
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
