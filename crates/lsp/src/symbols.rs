//! What hover, go-to-definition and completion know: the definitions in a file's include
//! tree (functions, defines, uniforms, structs, constants; a rough line scan, not a parser),
//! its annotated uniforms, the SDF library table and Shadertoy's uniforms.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use marchlab_shader::{
    assemble_traced, parse_uniforms, AssembleOptions, Seen, UniformSpec, Unsaved, Widget,
};
use regex::Regex;

/// What a definition is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DefKind {
    /// A function (its signature in `detail`).
    Function,
    /// `#define NAME`.
    Define,
    /// `uniform TYPE NAME`.
    Uniform,
    /// `struct NAME`.
    Struct,
    /// A global `const`.
    Constant,
}

/// One definition in one file.
#[derive(Clone, Debug, PartialEq)]
pub struct Def {
    /// Its name.
    pub name: String,
    /// What it is.
    pub kind: DefKind,
    /// 1-based line.
    pub line: u32,
    /// 0-based column of the name, in UTF-16 units (as LSP counts them).
    pub column: u32,
    /// The defining line, trimmed (a function's signature).
    pub detail: String,
}

const NOT_TYPES: &[&str] = &[
    "return", "else", "if", "for", "while", "do", "switch", "case", "uniform", "in", "out",
    "inout", "define", "struct", "discard",
];

/// The definitions in `text`, in order.
pub fn definitions(text: &str) -> Vec<Def> {
    static PATTERNS: OnceLock<[(DefKind, Regex); 5]> = OnceLock::new();
    let patterns = PATTERNS.get_or_init(|| {
        let re = |s: &str| Regex::new(s).expect("pattern");
        [
            (DefKind::Define, re(r"^\s*#\s*define\s+(?P<name>[A-Za-z_]\w*)")),
            (DefKind::Uniform, re(r"^\s*uniform\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(?P<name>[A-Za-z_]\w*)")),
            (DefKind::Struct, re(r"^\s*struct\s+(?P<name>[A-Za-z_]\w*)")),
            (DefKind::Constant, re(r"^const\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(?P<name>[A-Za-z_]\w*)\s*(?:\[[^\]]*\])?\s*=")),
            (DefKind::Function, re(r"^\s*(?:(?:highp|mediump|lowp)\s+)?(?P<type>[A-Za-z_]\w*)\s+(?P<name>[A-Za-z_]\w*)\s*\(")),
        ]
    });
    let mut out = Vec::new();
    for (i, raw) in lsp_lines(text).enumerate() {
        let code = raw.split("//").next().unwrap_or("");
        for (kind, re) in patterns {
            let Some(c) = re.captures(code) else { continue };
            if *kind == DefKind::Function
                && (NOT_TYPES.contains(&&c["type"]) || code.trim_end().ends_with(';'))
            {
                continue;
            }
            let name = c.name("name").expect("named group");
            out.push(Def {
                name: name.as_str().to_string(),
                kind: *kind,
                line: i as u32 + 1,
                column: code[..name.start()].encode_utf16().count() as u32,
                detail: code.trim().trim_end_matches('{').trim().to_string(),
            });
            break;
        }
    }
    out
}

/// What a file can see: every file of its include tree (with `common.glsl` first in a
/// Shadertoy project), its annotated uniforms, and whether it is a Shadertoy pass.
pub struct Scope {
    /// Files with their definitions.
    pub files: Vec<(PathBuf, Vec<Def>)>,
    /// Annotated uniforms (file and line where declared).
    pub uniforms: Vec<UniformSpec>,
    /// A Shadertoy pass (`mainImage`, or a file of a project folder).
    pub shadertoy: bool,
    /// The home the file is written for (its source's markers), and its text.
    pub dialect: (marchlab_shader::dialects::Dialect, String),
}

/// The scope of `file` with the shader `roots`, reading `unsaved` texts first.
pub fn scope(file: &Path, roots: &[PathBuf], unsaved: &Unsaved) -> Scope {
    let folder = file.parent().unwrap_or(Path::new("/"));
    let project = folder.join("image.glsl").is_file();
    let common = folder.join("common.glsl");
    let opts = AssembleOptions {
        roots: roots.to_vec(),
        prelude: (project && common.is_file() && common != file).then_some(common),
        unsaved: unsaved.clone(),
        ..Default::default()
    };
    let (assembled, reads) = assemble_traced(file, &opts);
    let mut paths: Vec<PathBuf> = reads
        .files
        .iter()
        .filter(|(_, seen)| matches!(seen, Seen::Content(_)))
        .map(|(p, _)| p.clone())
        .collect();
    if !paths.iter().any(|p| p == file) {
        paths.push(file.to_path_buf());
    }
    let files = paths
        .into_iter()
        .map(|p| {
            let text = unsaved
                .read(&p)
                .map(|b| String::from_utf8_lossy(&b).into_owned())
                .unwrap_or_default();
            let defs = definitions(&text);
            (p, defs)
        })
        .collect();
    let (uniforms, shadertoy) = match &assembled {
        Ok(a) => (
            parse_uniforms(&a.source, &a.source_map).0,
            a.shadertoy || project,
        ),
        Err(_) => (Vec::new(), project),
    };
    let text = unsaved
        .read(file)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    Scope {
        files,
        uniforms,
        shadertoy,
        dialect: (marchlab_shader::dialects::recognise(&text).dialect, text),
    }
}

/// The lines of `text` as LSP counts them: `\r\n`, `\n` and a lone `\r` each end one.
pub fn lsp_lines(text: &str) -> impl Iterator<Item = &str> {
    let mut rest = Some(text);
    std::iter::from_fn(move || {
        let t = rest?;
        match t.find(['\r', '\n']) {
            Some(i) => {
                let skip = if t[i..].starts_with("\r\n") { 2 } else { 1 };
                rest = Some(&t[i + skip..]).filter(|r| !r.is_empty());
                Some(&t[..i])
            }
            None => {
                rest = None;
                (!t.is_empty()).then_some(t)
            }
        }
    })
}

/// The byte offset in `line` of a UTF-16 column: the char boundary at or before it (a
/// column inside a surrogate pair is the character's start), the line's end past it.
pub fn byte_of_utf16(line: &str, utf16_col: u32) -> usize {
    let mut units = 0u32;
    for (i, ch) in line.char_indices() {
        let next = units + ch.len_utf16() as u32;
        if next > utf16_col {
            return i;
        }
        units = next;
    }
    line.len()
}

/// The identifier under a 0-based line and UTF-16 column of `text`.
pub fn word_at(text: &str, line: u32, utf16_col: u32) -> Option<String> {
    let content = lsp_lines(text).nth(line as usize)?;
    let at = byte_of_utf16(content, utf16_col);
    let is_ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let start = content[..at]
        .char_indices()
        .rfind(|(_, c)| !is_ident(*c))
        .map_or(0, |(i, c)| i + c.len_utf8());
    let end = content[at..]
        .find(|c: char| !is_ident(c))
        .map_or(content.len(), |i| at + i);
    let word = &content[start..end];
    (!word.is_empty() && !word.starts_with(|c: char| c.is_ascii_digit())).then(|| word.to_string())
}

/// The sampler type each `iChannelN` of `file` is declared with, from its project's
/// `shadertoy.toml` (a cubemap is a `samplerCube`, a volume a `sampler3D`).
pub fn channel_samplers(file: &Path, unsaved: &Unsaved) -> [&'static str; 4] {
    use marchlab_scene::{
        channels::Channel,
        dialects::shadertoy::{ProjectSpec, SETTINGS},
    };
    let mut out = ["sampler2D"; 4];
    let Some(dir) = file.parent().filter(|d| d.join("image.glsl").is_file()) else {
        return out;
    };
    let settings = unsaved
        .read(&dir.join(SETTINGS))
        .ok()
        .map(|b| String::from_utf8_lossy(&b).into_owned());
    let Ok(spec) = ProjectSpec::parse(dir, settings.as_deref()) else {
        return out;
    };
    let same = |a: &Path| a.canonicalize().ok() == file.canonicalize().ok();
    let Some(pass) = spec.passes.iter().find(|p| same(&p.file)) else {
        return out;
    };
    for (slot, c) in out.iter_mut().zip(&pass.channels) {
        *slot = match c {
            Some(Channel::Cubemap { .. }) => "samplerCube",
            Some(Channel::Volume { .. }) => "sampler3D",
            _ => "sampler2D",
        };
    }
    out
}

/// Shadertoy's uniforms and what each holds.
pub const SHADERTOY_UNIFORMS: &[(&str, &str, &str)] = &[
    ("iResolution", "vec3", "the viewport in pixels (z: pixel aspect ratio, 1)"),
    ("iTime", "float", "seconds since the shader started (marchlab: the scene time)"),
    ("iTimeDelta", "float", "seconds the last frame took"),
    ("iFrameRate", "float", "frames per second"),
    ("iFrame", "int", "frames drawn since the start (0 first)"),
    ("iMouse", "vec4", "xy: the mouse while a button is down, zw: where it was pressed (negative while up), in pixels"),
    ("iDate", "vec4", "year, month (0-based), day, seconds since midnight"),
    ("iChannelTime", "float[4]", "each channel's playback time in seconds"),
    ("iChannelResolution", "vec3[4]", "each channel's size in pixels"),
    ("iSampleRate", "float", "the sound output's sample rate (44100)"),
    ("iChannel0", "sampler2D", "input channel 0 (a buffer, texture or keyboard, as shadertoy.toml binds it)"),
    ("iChannel1", "sampler2D", "input channel 1 (as shadertoy.toml binds it)"),
    ("iChannel2", "sampler2D", "input channel 2 (as shadertoy.toml binds it)"),
    ("iChannel3", "sampler2D", "input channel 3 (as shadertoy.toml binds it)"),
];

/// A uniform's annotation in words: `slider 0 … 2 (log), default 1`.
pub fn uniform_words(u: &UniformSpec) -> String {
    let widget = match &u.widget {
        Widget::Slider { min, max, log } => {
            format!("slider {min} … {max}{}", if *log { " (log)" } else { "" })
        }
        Widget::Color => "colour picker".into(),
        Widget::Checkbox => "checkbox".into(),
        Widget::Event => "button (true for one frame)".into(),
        Widget::Field => "number field".into(),
        Widget::Audio(a) => format!(
            "{}, attack {} s, release {} s",
            audio_words(a.feature),
            a.attack_s,
            a.release_s
        ),
    };
    format!("{widget}, default {}", u.default)
}

/// An `@audio` feature in words.
fn audio_words(f: marchlab_shader::AudioFeature) -> String {
    match f {
        marchlab_shader::AudioFeature::Level => "follows the sound in's level".into(),
        marchlab_shader::AudioFeature::Beat => {
            "follows the sound in's beat (low-end onsets)".into()
        }
        marchlab_shader::AudioFeature::Band { low_hz, high_hz } => {
            format!("follows the sound in's band {low_hz}–{high_hz} Hz")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn definitions_find_functions_defines_uniforms_structs_and_constants_not_calls_or_prototypes() {
        let text = "#define STEPS 64\nuniform float uScale; // @slider 0 2\nstruct Hit { float t; };\nconst float PI2 = 6.28;\nfloat sdBox(vec3 p, vec3 b) {\n    float d = sdBox(p, b);\n    return d;\n}\nfloat proto(vec3 p);\nvec3 shade(\n    vec3 p)\n{\n  if (x) {}\n}\n";
        let defs = definitions(text);
        let got: Vec<(&str, DefKind, u32, u32)> = defs
            .iter()
            .map(|d| (d.name.as_str(), d.kind, d.line, d.column))
            .collect();
        assert_eq!(
            got,
            vec![
                ("STEPS", DefKind::Define, 1, 8),
                ("uScale", DefKind::Uniform, 2, 14),
                ("Hit", DefKind::Struct, 3, 7),
                ("PI2", DefKind::Constant, 4, 12),
                ("sdBox", DefKind::Function, 5, 6),
                ("shade", DefKind::Function, 10, 5),
            ]
        );
        assert_eq!(defs[4].detail, "float sdBox(vec3 p, vec3 b)");
    }

    #[test]
    fn the_word_at_a_position_is_the_identifier_around_it() {
        let text = "x\n  float d = sdBox(p, vec3(1.0));\n";
        assert_eq!(word_at(text, 1, 14).as_deref(), Some("sdBox"));
        assert_eq!(word_at(text, 1, 12).as_deref(), Some("sdBox"));
        assert_eq!(word_at(text, 1, 17).as_deref(), Some("sdBox"));
        assert_eq!(word_at(text, 1, 0), None);
        assert_eq!(word_at(text, 9, 0), None);
        let astral = "// 😀 sdSphere\r\nx\ry";
        assert_eq!(word_at(astral, 0, 4), None);
        assert_eq!(word_at(astral, 0, 7).as_deref(), Some("sdSphere"));
        assert_eq!(word_at(astral, 2, 0).as_deref(), Some("y"));
    }

    #[test]
    fn every_utf16_position_maps_to_a_char_boundary_in_text_with_astral_characters() {
        // A deterministic sweep over mixed text stands in for random positions: every line,
        // every column up to past the end, in text of 1-, 2-, 3- and 4-byte characters.
        let pieces = [
            "a", "_b1", " ", "é", "€", "😀", "𝄞x", "\t", "\r\n", "\r", "\n",
        ];
        let mut seed = 0x2545_f491_u32;
        for _ in 0..200 {
            let mut text = String::new();
            for _ in 0..12 {
                seed ^= seed << 13;
                seed ^= seed >> 17;
                seed ^= seed << 5;
                text.push_str(pieces[seed as usize % pieces.len()]);
            }
            for (n, line) in lsp_lines(&text).enumerate() {
                let units = line.encode_utf16().count() as u32;
                for col in 0..units + 3 {
                    let b = byte_of_utf16(line, col);
                    assert!(line.is_char_boundary(b), "{text:?} line {n} col {col}");
                    let w = word_at(&text, n as u32, col);
                    assert!(w.is_none_or(|w| line.contains(&w)), "{text:?}");
                }
            }
            let _ = definitions(&text);
        }
    }

    #[test]
    fn lines_end_at_crlf_lf_and_a_lone_cr() {
        let got: Vec<&str> = lsp_lines("a\r\nb\rc\nd").collect();
        assert_eq!(got, ["a", "b", "c", "d"]);
        assert_eq!(lsp_lines("a\n").count(), 1);
        assert_eq!(lsp_lines("").count(), 0);
    }
}
