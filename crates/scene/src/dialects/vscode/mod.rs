//! A file written for the VS Code "Shader Toy" extension as a Shadertoy project, GL-free:
//! the file is the image pass; each `#iChannelN "file://x.glsl"` it (or a pass it reads)
//! names is a buffer pass, numbered so a pass runs after the passes it reads (a cycle reads
//! the last frame, as on Shadertoy); `"self"` is the pass's own last frame; pictures are
//! textures (rows flipped, linear, repeating, as the extension loads them) and music files
//! the music channel. The image pass reading itself becomes a buffer too, shown by a copy
//! pass. Errors name the file and line of the directive.

mod words;

use std::path::{Path, PathBuf};

use marchlab_shader::dialects::vscode::{directives, Directive, Source};
use marchlab_shader::dialects::Dialect;
use marchlab_shader::{parse_uniforms, Reads, Unsaved};

use super::shadertoy::{PassSpec, ProjectSpec};
use crate::channels::{Channel, Filter, Wrap};
use crate::error::{ProjectError, SceneError};
use crate::project::Project;
use crate::scene::{Assembly, SceneConfig};

/// The VS Code extension's home: its file is a project of passes.
pub(crate) struct VsCode;

impl super::Home for VsCode {
    fn dialect(&self) -> Dialect {
        Dialect::VsCodeShaderToy
    }

    fn reading(&self) -> Option<&'static str> {
        Some("Shadertoy's passes with the extension's directives: each #iChannel a channel (a .glsl file a buffer pass, \"self\" the last frame), #iUniform a control, #iKeyboard its key functions")
    }

    fn project(
        &self,
        config: &SceneConfig,
        entry: &Path,
        project: &Project,
        reads: &mut Reads,
    ) -> Option<Result<Assembly, SceneError>> {
        Some(assemble_vscode(config, entry, project, reads))
    }

    fn hover(&self, _text: &str, word: &str) -> Option<String> {
        super::table_hover(self.dialect(), words::WORDS, word).or_else(|| {
            word.starts_with("Key_").then(|| format!("```glsl\nconst int {word};\n```\nVS Code Shader Toy: a key code for the #iKeyboard functions"))
        })
    }
}

/// A VS Code Shader Toy file `entry` as the project its directives describe.
fn assemble_vscode(
    config: &SceneConfig,
    entry: &Path,
    project: &Project,
    reads: &mut Reads,
) -> Result<Assembly, SceneError> {
    let spec = self::project(entry, &config.unsaved)?;
    let (spec, assembled, passes) = crate::dialects::shadertoy::assemble::assemble_spec(
        spec,
        &config.roots(project),
        &config.defines,
        &config.unsaved,
        reads,
    )?;
    let mut assembly =
        crate::dialects::shadertoy::folder::project_assembly(&spec, assembled, passes)?;
    assembly.entry = entry.canonicalize().unwrap_or_else(|_| entry.to_path_buf());
    // An #iUniform of a buffer pass is a control too.
    for p in &assembly.passes {
        let (specs, _) = parse_uniforms(&p.assembled.source, &p.assembled.source_map);
        for u in specs {
            if !assembly.specs.iter().any(|s| s.name == u.name) {
                assembly.specs.push(u);
            }
        }
    }
    Ok(assembly)
}

/// The copy pass shown when the image pass reads itself (its result is a buffer).
pub const SELF_COPY: &str =
    "void mainImage(out vec4 c, in vec2 p) { c = texelFetch(iChannel0, ivec2(p), 0); }\n";

/// What a file's channels name, before buffers are numbered.
enum Named {
    Itself,
    Pass(PathBuf),
    Picture(PathBuf),
    Music(PathBuf),
}

struct File {
    path: PathBuf,
    channels: [Option<(Named, usize)>; 4],
    /// `::MinFilter` / `::MagFilter` / `::WrapMode`, per channel.
    filter: [Option<Filter>; 4],
    wrap: [Option<Wrap>; 4],
}

fn error(file: &Path, line: usize, message: String) -> ProjectError {
    ProjectError::Syntax {
        file: file.to_path_buf(),
        line,
        message,
    }
}

fn read(path: &Path, unsaved: &Unsaved) -> Result<File, ProjectError> {
    let text = unsaved
        .read(path)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .map_err(|e| error(path, 1, format!("cannot read it ({e})")))?;
    let found = directives(&text).map_err(|e| error(path, e.line, e.message))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut file = File {
        path: path.to_path_buf(),
        channels: Default::default(),
        filter: [None; 4],
        wrap: [None; 4],
    };
    for (line, d) in found {
        match d {
            Directive::Channel { index, source } => {
                let named = match source {
                    Source::Itself => Named::Itself,
                    Source::File(name) => named(&dir.join(&name), &name)
                        .map_err(|m| error(path, line, m))?,
                };
                file.channels[index] = Some((named, line));
            }
            Directive::Parameter { index, name, value } => {
                match (name.as_str(), value.as_str()) {
                    ("WrapMode", "Clamp") => file.wrap[index] = Some(Wrap::Clamp),
                    ("WrapMode", "Repeat") => file.wrap[index] = Some(Wrap::Repeat),
                    ("WrapMode", _) => return Err(error(path, line, format!("#iChannel{index}::WrapMode \"{value}\": marchlab wraps channels Clamp or Repeat"))),
                    (_, "Nearest" | "NearestMipMapNearest") => file.filter[index] = Some(Filter::Nearest),
                    (_, "Linear") => file.filter[index] = Some(Filter::Linear),
                    _ => file.filter[index] = Some(Filter::Mipmap),
                }
            }
            Directive::Keyboard | Directive::Uniform(_) | Directive::Strict => {}
        }
    }
    Ok(file)
}

fn named(path: &Path, written: &str) -> Result<Named, String> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let kind: fn(PathBuf) -> Named = match ext.as_str() {
        "glsl" | "frag" | "fs" | "fsh" | "glslf" => Named::Pass,
        "png" | "jpg" | "jpeg" | "bmp" | "gif" | "tga" | "webp" => Named::Picture,
        "mp3" | "wav" | "ogg" | "flac" => Named::Music,
        _ => return Err(format!("`{written}`: marchlab reads a shader (.glsl), a picture (PNG, JPEG) or music (WAV, MP3, OGG, FLAC) on a channel")),
    };
    match path.canonicalize() {
        Ok(p) if p.is_file() => Ok(kind(p)),
        _ => Err(format!(
            "`{written}`: {} is not there; put the file beside the shader (paths are from the shader's folder)",
            marchlab_shader::display_path(path)
        )),
    }
}

/// The project `entry` (an image pass with the extension's directives) describes.
pub fn project(entry: &Path, unsaved: &Unsaved) -> Result<ProjectSpec, ProjectError> {
    let entry = entry
        .canonicalize()
        .map_err(|e| error(entry, 1, format!("cannot read it ({e})")))?;
    let image = read(&entry, unsaved)?;
    // Buffers in run order: each after those it reads (depth first from the image).
    let mut order: Vec<PathBuf> = Vec::new();
    let mut files: Vec<File> = Vec::new();
    let mut visiting: Vec<PathBuf> = vec![entry.clone()];
    visit(&image, unsaved, &mut visiting, &mut order, &mut files)?;
    let image_reads_itself = image
        .channels
        .iter()
        .flatten()
        .any(|(n, _)| matches!(n, Named::Itself));
    if image_reads_itself {
        order.push(entry.clone());
    }
    if order.len() > 4 {
        let (_, line) = image
            .channels
            .iter()
            .flatten()
            .last()
            .map_or((&Named::Itself, 1), |(n, l)| (n, *l));
        return Err(error(
            &entry,
            line,
            format!(
                "{} buffer passes; Shadertoy runs at most four (A..D): merge some",
                order.len()
            ),
        ));
    }
    let index_of = |p: &Path| order.iter().position(|o| o == p);
    let channels_of = |f: &File, own: Option<usize>| -> [Option<Channel>; 4] {
        std::array::from_fn(|i| {
            let (named, _) = f.channels[i].as_ref()?;
            let filter = f.filter[i];
            let wrap = f.wrap[i];
            Some(match named {
                Named::Itself => Channel::Buffer {
                    index: own.unwrap_or(0),
                    filter: filter.unwrap_or(Filter::Linear),
                    wrap: wrap.unwrap_or(Wrap::Clamp),
                },
                Named::Pass(p) => Channel::Buffer {
                    index: index_of(p).unwrap_or(0),
                    filter: filter.unwrap_or(Filter::Linear),
                    wrap: wrap.unwrap_or(Wrap::Clamp),
                },
                Named::Picture(p) => Channel::Texture {
                    file: p.clone(),
                    filter: filter.unwrap_or(Filter::Linear),
                    wrap: wrap.unwrap_or(Wrap::Repeat),
                    vflip: true,
                    stand_in_for: None,
                },
                Named::Music(p) => Channel::Music {
                    file: p.clone(),
                    stand_in_for: None,
                },
            })
        })
    };
    let mut passes = Vec::new();
    for (i, path) in order.iter().enumerate() {
        let file = if *path == entry {
            &image
        } else {
            files.iter().find(|f| f.path == *path).unwrap_or(&image)
        };
        passes.push(PassSpec {
            buffer: Some(i),
            file: path.clone(),
            channels: channels_of(file, Some(i)),
        });
    }
    let mut virtual_files = Vec::new();
    if image_reads_itself {
        let copy = self_copy_path(&entry);
        let mut channels: [Option<Channel>; 4] = Default::default();
        channels[0] = Some(Channel::Buffer {
            index: order.len() - 1,
            filter: Filter::Nearest,
            wrap: Wrap::Clamp,
        });
        passes.push(PassSpec {
            buffer: None,
            file: copy.clone(),
            channels,
        });
        virtual_files.push((copy, SELF_COPY.to_string()));
    } else {
        passes.push(PassSpec {
            buffer: None,
            file: entry.clone(),
            channels: channels_of(&image, None),
        });
    }
    Ok(ProjectSpec {
        dir: entry.parent().unwrap_or(Path::new(".")).to_path_buf(),
        common: None,
        passes,
        vscode: true,
        virtual_files,
    })
}

/// Where the copy pass of an image reading itself lives (never written: its text is
/// handed to the assembler).
pub fn self_copy_path(entry: &Path) -> PathBuf {
    let stem = entry
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    entry.with_file_name(format!(".{stem}.marchlab-shown.glsl"))
}

fn visit(
    file: &File,
    unsaved: &Unsaved,
    visiting: &mut Vec<PathBuf>,
    order: &mut Vec<PathBuf>,
    files: &mut Vec<File>,
) -> Result<(), ProjectError> {
    for (named, line) in file.channels.iter().flatten() {
        let Named::Pass(p) = named else { continue };
        if visiting.first() == Some(p) {
            return Err(error(&file.path, *line, "a buffer pass cannot read the image pass (the file shown); put what both need in a buffer pass of its own".into()));
        }
        if visiting.contains(p) || order.contains(p) {
            continue;
        }
        visiting.push(p.clone());
        let child = read(p, unsaved)?;
        visit(&child, unsaved, visiting, order, files)?;
        order.push(p.clone());
        files.push(child);
    }
    Ok(())
}

#[cfg(test)]
mod tests;
