//! Shadertoy's JSON (its API and export tools: `{"Shader": {"info", "renderpass": [...]}}`)
//! → a project folder. A buffer pass's letter comes from Shadertoy's own output id, else its
//! name (`Buffer A`, `Buf A`, …), never from its place in the list; buffer inputs are bound
//! by output id, else by `src` names such as `buffer00.png`, and must name a buffer the JSON
//! has. Media that are not available offline (Shadertoy's built-in textures) are an error
//! naming the pass, channel and file, unless a file of that name lies next to the JSON, or
//! `noise` asks for a generated stand-in. Everything is checked before anything is written,
//! and no existing file is replaced.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde_json::Value;

use super::import_json::{
    buffer_of_known_id, buffer_of_src, channel_of, flag, id_text, nul_at, InputJson, PassJson,
    ShaderJson,
};
use super::project::SETTINGS;
use crate::channels::{buffer_index, CUBE_A, PASSES};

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
        channel: Option<usize>,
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

impl marchlab_shader::Located for ImportError {}

/// What was written.
#[derive(Debug, Default)]
pub struct Imported {
    /// Files written, relative to the folder.
    pub files: Vec<String>,
    /// Inputs replaced by generated noise.
    pub substituted: Vec<String>,
    /// What was imported differently from the JSON (an input to a pass it lacks).
    pub warnings: Vec<String>,
}

/// What a pass becomes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Role {
    Image,
    Common,
    Buffer(usize),
    Sound,
}

impl Role {
    fn stem(self) -> &'static str {
        match self {
            Self::Image => "image",
            Self::Common => "common",
            Self::Sound => "sound",
            Self::Buffer(b) => PASSES[b],
        }
    }
}

struct Ctx<'a> {
    json_file: &'a Path,
    noise: bool,
}

impl Ctx<'_> {
    fn read_err(&self, what: String) -> ImportError {
        ImportError::Read {
            file: self.json_file.to_path_buf(),
            what,
        }
    }

    fn input_err(&self, pass: &PassJson, channel: Option<usize>, what: String) -> ImportError {
        ImportError::Input {
            file: self.json_file.to_path_buf(),
            pass: if pass.name.is_empty() {
                pass.kind.clone()
            } else {
                pass.name.clone()
            },
            channel,
            what,
        }
    }
}

/// Import `json_file` into `out`; no file in `out` is replaced.
pub fn import(json_file: &Path, out: &Path, noise: bool) -> Result<Imported, ImportError> {
    let ctx = Ctx { json_file, noise };
    let passes = read_passes(&ctx)?;
    let roles = assign_roles(&ctx, &passes)?;
    let buffer_of_id = output_ids(&ctx, &passes, &roles)?;
    let mut imported = Imported::default();
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    let mut settings = String::from(
        "# Written by `marchlab import-shadertoy`; see marchlab's docs/shadertoy.md.\n",
    );
    for (pass, role) in passes.iter().zip(&roles) {
        if let Some((line, col)) = nul_at(&pass.code) {
            return Err(ctx.input_err(pass, None, format!("the code holds a NUL byte at line {line}, column {col}; GLSL cannot contain one: remove it from the JSON")));
        }
        if *role == Role::Sound && !pass.inputs.is_empty() {
            return Err(ctx.input_err(pass, None, format!("the sound pass reads {} channel(s); marchlab's sound pass reads none (it would write a project that does not load): remove the sound pass's inputs from the JSON, or the sound pass itself", pass.inputs.len())));
        }
        files.push((
            format!("{}.glsl", role.stem()),
            pass.code.clone().into_bytes(),
        ));
        let mut lines: BTreeMap<usize, String> = BTreeMap::new();
        for input in &pass.inputs {
            let channel = channel_of(input.channel.as_ref())
                .map_err(|w| ctx.input_err(pass, None, format!("an input {w}")))?;
            let binding = binding(
                &ctx,
                pass,
                input,
                channel,
                &roles,
                &buffer_of_id,
                &mut files,
                &mut imported,
            )?;
            if lines.insert(channel, binding).is_some() {
                return Err(ctx.input_err(pass, Some(channel), "two inputs on one channel; a channel reads one input: fix the JSON's `channel` numbers".into()));
            }
        }
        if !lines.is_empty() {
            let _ = writeln!(settings, "\n[{}]", role.stem());
            for (channel, binding) in lines {
                let _ = writeln!(settings, "iChannel{channel} = {binding}");
            }
        }
    }
    files.push((SETTINGS.into(), settings.into_bytes()));
    let files = check_files(out, files)?;
    write_files(out, files, &mut imported)?;
    Ok(imported)
}

/// The JSON's passes (a UTF-8 byte-order mark is skipped).
fn read_passes(ctx: &Ctx) -> Result<Vec<PassJson>, ImportError> {
    let text = std::fs::read_to_string(ctx.json_file)
        .map_err(|e| ctx.read_err(format!("cannot read: {e}")))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let root: Value = serde_json::from_str(text).map_err(|e| {
        ctx.read_err(format!(
            "not JSON (line {}, column {}): {e}",
            e.line(),
            e.column()
        ))
    })?;
    let shader = root.get("Shader").or_else(|| root.get(0)).unwrap_or(&root);
    let shader: ShaderJson = serde_json::from_value(shader.clone())
        .map_err(|e| ctx.read_err(format!("not a Shadertoy shader: {e}")))?;
    let passes = shader.renderpass.ok_or_else(|| {
        ctx.read_err(
            "no `renderpass` list; expected Shadertoy's {\"Shader\": {\"renderpass\": [...]}}"
                .into(),
        )
    })?;
    Ok(passes)
}

/// Each pass's role; buffers by Shadertoy's output id, else by name; one image, at most
/// one common, no letter twice.
fn assign_roles(ctx: &Ctx, passes: &[PassJson]) -> Result<Vec<Role>, ImportError> {
    let mut roles: Vec<Role> = Vec::new();
    for p in passes {
        let role = match p.kind.as_str() {
            "image" => Role::Image,
            "common" => Role::Common,
            "buffer" => {
                let by_id = p
                    .outputs
                    .iter()
                    .find_map(|o| id_text(o.id.as_ref()).and_then(|id| buffer_of_known_id(&id)));
                let b = by_id.or_else(|| buffer_index(&p.name)).ok_or_else(|| {
                    ctx.input_err(p, None, "cannot tell which buffer (A–D) this is: its output id is not one of Shadertoy's and its name is not `Buffer A` … `Buffer D`; rename the pass".into())
                })?;
                Role::Buffer(b)
            }
            // Shadertoy's one cube pass, `Cube A`.
            "cubemap" => Role::Buffer(CUBE_A),
            // Rendered to a WAV by `render --project DIR --sound out.wav`.
            "sound" => Role::Sound,
            other => {
                return Err(ctx.input_err(
                    p,
                    None,
                    format!(
                    "`{other}` passes are not supported (only image, buffer, cubemap, sound and common)"
                ),
                ))
            }
        };
        if let Some(i) = roles.iter().position(|r| *r == role) {
            let first = &passes[i];
            return Err(ctx.input_err(p, None, format!("pass `{}` is {} already; a project has one image, one common and one pass per buffer A–D", first.name, role.stem())));
        }
        roles.push(role);
    }
    if !roles.contains(&Role::Image) {
        return Err(ctx.read_err("no pass of type `image`".into()));
    }
    Ok(roles)
}

/// Output id → buffer; an id two buffers share is an error.
fn output_ids(
    ctx: &Ctx,
    passes: &[PassJson],
    roles: &[Role],
) -> Result<BTreeMap<String, usize>, ImportError> {
    let mut buffer_of_id: BTreeMap<String, usize> = BTreeMap::new();
    for (p, role) in passes.iter().zip(roles) {
        let Role::Buffer(b) = role else { continue };
        for id in p.outputs.iter().filter_map(|o| id_text(o.id.as_ref())) {
            if let Some(other) = buffer_of_id.insert(id.clone(), *b) {
                if other != *b {
                    return Err(ctx.input_err(
                        p,
                        None,
                        format!(
                            "output id {id} is {}'s too; each buffer needs its own id",
                            PASSES[other]
                        ),
                    ));
                }
            }
        }
    }
    Ok(buffer_of_id)
}

/// The `shadertoy.toml` value for one input; textures it needs go into `files`.
#[allow(clippy::too_many_arguments)]
fn binding(
    ctx: &Ctx,
    pass: &PassJson,
    input: &InputJson,
    channel: usize,
    roles: &[Role],
    buffer_of_id: &BTreeMap<String, usize>,
    files: &mut Vec<(String, Vec<u8>)>,
    imported: &mut Imported,
) -> Result<String, ImportError> {
    let err = |what: String| ctx.input_err(pass, Some(channel), what);
    let src = input.src.as_deref().unwrap_or("");
    let sampler = input.sampler.as_ref();
    let filter = sampler
        .and_then(|s| s.filter.as_deref())
        .unwrap_or("linear");
    let filter = if ["nearest", "linear", "mipmap"].contains(&filter) {
        filter
    } else {
        "linear"
    };
    let wrap = match sampler.and_then(|s| s.wrap.as_deref()) {
        Some("repeat") => "repeat",
        _ => "clamp",
    };
    let vflip = flag(sampler.and_then(|s| s.vflip.as_ref())).unwrap_or(true);
    match input.ctype.as_deref().unwrap_or("") {
        "buffer" => {
            let id = id_text(input.id.as_ref());
            let index = id
                .as_ref()
                .and_then(|id| {
                    buffer_of_id
                        .get(id)
                        .copied()
                        .or_else(|| buffer_of_known_id(id))
                })
                .or_else(|| buffer_of_src(src))
                .filter(|b| *b < CUBE_A)
                .ok_or_else(|| {
                    err(format!(
                        "buffer input {} matches no buffer's output",
                        id.clone().unwrap_or_else(|| src.to_string())
                    ))
                })?;
            if !roles.contains(&Role::Buffer(index)) {
                // Shadertoy shows such a channel black: import it empty, and say so.
                let was = format!("Buffer {}", ["A", "B", "C", "D"][index]);
                imported.warnings.push(format!(
                    "{} iChannel{channel} reads {was}, which this JSON has no pass for: imported as an empty channel (black, as Shadertoy shows it)",
                    if pass.name.is_empty() { &pass.kind } else { &pass.name }
                ));
                return Ok(format!("{{ missing = \"{was}\" }}"));
            }
            Ok(format!(
                "{{ buffer = \"{}\", filter = \"{filter}\", wrap = \"{wrap}\" }}",
                ["a", "b", "c", "d"][index]
            ))
        }
        "keyboard" => Ok("{ keyboard = true }".to_string()),
        "cubemap" => {
            let id = id_text(input.id.as_ref());
            let by_id = id.as_ref().and_then(|id| buffer_of_id.get(id).copied()) == Some(CUBE_A);
            // A cube pass whose outputs the JSON lost is still the cubemap its readers name
            // by Shadertoy's Cube A id, or by no media at all.
            let cube_pass = roles.contains(&Role::Buffer(CUBE_A))
                && (id.as_deref() == Some(CUBE_A_ID) || src.is_empty());
            if by_id || cube_pass {
                return Ok("{ cubemap = \"cube_a\" }".to_string());
            }
            if src.is_empty() {
                return Err(err("a cubemap input with neither media (`src`) nor a Cube A pass to read: bind a cubemap in shadertoy.toml after importing, or add the Cube A pass to the JSON".into()));
            }
            if let Some(name) = local_copy(ctx, src, files)? {
                return Ok(format!("{{ cubemap = \"{name}\", filter = \"{filter}\" }}"));
            }
            if !ctx.noise {
                return Err(ctx.input_err(pass, Some(channel), format!("cubemap {src} is Shadertoy media, not available offline; put {} (a 2:1 panorama or a 4:3 / 3:4 cross) next to the JSON, or import with --noise (the generated sky stands in) and then bind your own in shadertoy.toml (cubemap = \"env.png\")", media_name(src))));
            }
            imported.substituted.push(format!(
                "{} iChannel{channel}: {src} -> the generated sky (cubemap)",
                if pass.name.is_empty() {
                    &pass.kind
                } else {
                    &pass.name
                }
            ));
            Ok(format!(
                "{{ cubemap = \"sky\", filter = \"{filter}\", stand_in_for = {} }}",
                toml_string(src)
            ))
        }
        "video" | "webcam" => {
            if let Some(name) = local_copy(ctx, src, files)? {
                return Ok(format!("{{ video = \"{name}\", filter = \"{filter}\", wrap = \"{wrap}\", vflip = {vflip} }}"));
            }
            if !ctx.noise {
                return Err(ctx.input_err(pass, Some(channel), format!("{kind} input {src} is not available offline; {}import with --noise (a moving generated pattern stands in) and then bind your own in shadertoy.toml (video = \"clip.mp4\")", put_next_to(src), kind = input.ctype.as_deref().unwrap_or("video"))));
            }
            imported.substituted.push(format!(
                "{} iChannel{channel}: {src} -> the generated pattern (video)",
                if pass.name.is_empty() {
                    &pass.kind
                } else {
                    &pass.name
                }
            ));
            Ok(format!("{{ video = \"pattern\", filter = \"{filter}\", wrap = \"{wrap}\", vflip = {vflip}, stand_in_for = {} }}", toml_string(src)))
        }
        // The microphone is the sound in, live (silence without a device).
        "mic" => Ok("{ mic = true }".to_string()),
        "music" | "musicstream" => {
            if let Some(name) = local_copy(ctx, src, files)? {
                return Ok(format!("{{ music = \"{name}\" }}"));
            }
            if !ctx.noise {
                return Err(ctx.input_err(pass, Some(channel), format!("{kind} input {src} is not available offline; {}import with --noise (a generated signal stands in) and then bind your own in shadertoy.toml (music = \"song.wav\")", put_next_to(src), kind = input.ctype.as_deref().unwrap_or("music"))));
            }
            let name = "noise_music.wav";
            if !files.iter().any(|(f, _)| f == name) {
                files.push((name.to_string(), generated_music()));
            }
            imported.substituted.push(format!(
                "{} iChannel{channel}: {src} -> {name} (a generated signal)",
                if pass.name.is_empty() {
                    &pass.kind
                } else {
                    &pass.name
                }
            ));
            Ok(format!(
                "{{ music = \"{name}\", stand_in_for = {} }}",
                toml_string(src)
            ))
        }
        "volume" => {
            let name = volume_of_src(src).unwrap_or_else(|| {
                imported.warnings.push(format!(
                    "{} iChannel{channel} reads the volume {src}, which is neither of Shadertoy's noise volumes: RGBA Noise 3D stands in",
                    if pass.name.is_empty() { &pass.kind } else { &pass.name }
                ));
                "noise_rgba"
            });
            Ok(format!(
                "{{ volume = \"{name}\", filter = \"{filter}\", wrap = \"{wrap}\" }}"
            ))
        }
        "texture" => {
            let before = imported.substituted.len();
            let name = texture(ctx, pass, channel, src, files, imported)?;
            // A generated stand-in says what it stands in for (`check --project` lists it).
            let stand_in = if imported.substituted.len() > before {
                format!(", stand_in_for = {}", toml_string(src))
            } else {
                String::new()
            };
            Ok(format!("{{ texture = \"{name}\", filter = \"{filter}\", wrap = \"{wrap}\", vflip = {vflip}{stand_in} }}"))
        }
        other => Err(err(format!(
            "`{other}` inputs are not supported; use a buffer, a texture, a volume or the keyboard"
        ))),
    }
}

/// Shadertoy's output id of the Cube A pass.
const CUBE_A_ID: &str = "4dX3Rr";

/// Which of Shadertoy's two volumes a media path names (its file's hash), as
/// `shadertoy.toml` spells it.
fn volume_of_src(src: &str) -> Option<&'static str> {
    const GRAY: &str = "27012b4eadd0c3ce12498b867058e4f717ce79e460c92fb3a5ab4ffb20e9dd34";
    const RGBA: &str = "aea6b99da1d53055107966b59ac5444fc8bc7b3ce2d0bbb6a4a3cbae1d97f3aa";
    if src.contains(GRAY) {
        Some("noise_gray")
    } else if src.contains(RGBA) {
        Some("noise_rgba")
    } else {
        None
    }
}

/// `s` as a TOML basic string.
fn toml_string(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

/// Where to put the media file an input names: `put x.mp3 next to the JSON, or ` (nothing
/// for an input without a media path).
fn put_next_to(src: &str) -> String {
    match Path::new(src).file_name().and_then(|n| n.to_str()) {
        Some(n) if !n.is_empty() => format!("put {n} next to the JSON, or "),
        _ => String::new(),
    }
}

/// The file name a media path ends in (`/media/a/x.mp3` → `x.mp3`).
fn media_name(src: &str) -> String {
    Path::new(src)
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("")
        .to_string()
}

/// A file of the media's name next to the JSON, copied into the project: its name there.
fn local_copy(
    ctx: &Ctx,
    src: &str,
    files: &mut Vec<(String, Vec<u8>)>,
) -> Result<Option<String>, ImportError> {
    let name = media_name(src);
    let local = ctx.json_file.parent().unwrap_or(Path::new(".")).join(&name);
    if src.is_empty() || !local.is_file() {
        return Ok(None);
    }
    let bytes =
        std::fs::read(&local).map_err(|e| ctx.read_err(format!("{}: {e}", local.display())))?;
    if !files.iter().any(|(f, _)| *f == name) {
        files.push((name.clone(), bytes));
    }
    Ok(Some(name))
}

/// The project file a texture input reads: the file next to the JSON, else generated noise.
fn texture(
    ctx: &Ctx,
    pass: &PassJson,
    channel: usize,
    src: &str,
    files: &mut Vec<(String, Vec<u8>)>,
    imported: &mut Imported,
) -> Result<String, ImportError> {
    let base = Path::new(src)
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("texture.png")
        .to_string();
    let local = ctx.json_file.parent().unwrap_or(Path::new(".")).join(&base);
    if local.is_file() {
        let bytes =
            std::fs::read(&local).map_err(|e| ctx.read_err(format!("{}: {e}", local.display())))?;
        files.push((base.clone(), bytes));
        return Ok(base);
    }
    if src.is_empty() && !ctx.noise {
        return Err(ctx.input_err(pass, Some(channel), "a texture input with no media path (`src`): give it one, or pass --noise to substitute a generated noise texture".into()));
    }
    if !ctx.noise {
        return Err(ctx.input_err(pass, Some(channel), format!("texture {src} is Shadertoy media, not available offline; put {base} next to the JSON, or pass --noise to substitute a generated {NOISE_SIZE}x{NOISE_SIZE} noise texture")));
    }
    let stem = Path::new(&base)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("tex");
    let name = format!("noise_{stem}.png");
    let seed = stem
        .bytes()
        .fold(1u32, |h, b| h.wrapping_mul(31).wrapping_add(b as u32));
    files.push((name.clone(), noise_png(NOISE_SIZE, seed | 1)));
    imported.substituted.push(format!(
        "{} iChannel{channel}: {src} -> {name} ({NOISE_SIZE}x{NOISE_SIZE} noise)",
        pass.name
    ));
    Ok(name)
}

/// The files to write, each name once: two different contents under one name, or a file in
/// `out` that differs from what would be written, is an error (nothing is written).
fn check_files(
    out: &Path,
    files: Vec<(String, Vec<u8>)>,
) -> Result<Vec<(String, Vec<u8>)>, ImportError> {
    let out_err = |what: String| ImportError::Out {
        dir: out.to_path_buf(),
        what,
    };
    let mut unique: Vec<(String, Vec<u8>)> = Vec::new();
    for (name, bytes) in files {
        match unique.iter().find(|(n, _)| *n == name) {
            Some((_, b)) if *b == bytes => continue,
            Some(_) => {
                return Err(out_err(format!("two different files would be written as {name} (a texture named like a pass file, or two textures of one name); rename one next to the JSON (nothing was written)")))
            }
            None => unique.push((name, bytes)),
        }
    }
    for (name, bytes) in &unique {
        let path = out.join(name);
        let same = std::fs::read(&path).is_ok_and(|b| b == *bytes);
        let project_file = name.ends_with(".glsl") || name == SETTINGS;
        if path.exists() && (project_file || !same) {
            return Err(out_err(format!(
                "{name} exists; import into a new folder (nothing was written)"
            )));
        }
    }
    Ok(unique)
}

fn write_files(
    out: &Path,
    files: Vec<(String, Vec<u8>)>,
    imported: &mut Imported,
) -> Result<(), ImportError> {
    let out_err = |what: String| ImportError::Out {
        dir: out.to_path_buf(),
        what,
    };
    std::fs::create_dir_all(out).map_err(|e| out_err(format!("cannot create: {e}")))?;
    for (name, bytes) in files {
        let path = out.join(&name);
        if !path.exists() {
            // Each file whole or not at all (marchlab_output: a part file, then a rename).
            marchlab_output::write(&path, &bytes)
                .map_err(|e| out_err(format!("cannot write {name}: {e}")))?;
        }
        imported.files.push(name);
    }
    Ok(())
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

#[cfg(test)]
#[path = "import_tests.rs"]
mod tests;

/// The WAV of `Audio::generated` (30 s, 16-bit mono), written for a music input with
/// `--noise`.
fn generated_music() -> Vec<u8> {
    let audio = crate::channels::audio::Audio::generated(30.0);
    let spec = hound::WavSpec {
        channels: 1,
        sample_rate: audio.rate,
        bits_per_sample: 16,
        sample_format: hound::SampleFormat::Int,
    };
    let mut bytes = std::io::Cursor::new(Vec::new());
    if let Ok(mut w) = hound::WavWriter::new(&mut bytes, spec) {
        for v in &audio.samples {
            let _ = w.write_sample((v.clamp(-1.0, 1.0) * 32767.0) as i16);
        }
        let _ = w.finalize();
    }
    bytes.into_inner()
}
