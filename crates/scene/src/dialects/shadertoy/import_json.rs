//! Shadertoy's JSON as typed values (its API's `ctype`/`src` and the export tools'
//! `type`/`filepath` spellings both), and the rules that tell which buffer a pass or an
//! input is: Shadertoy's own output ids first, then its pass names.

use serde::Deserialize;
use serde_json::Value;

/// Shadertoy's output ids of Buffer A–D, as the site's API (strings) and older exports
/// (numbers 257–260) write them.
const BUFFER_IDS: [(&str, u64); 4] = [
    ("4dXGR8", 257),
    ("XsXGR8", 258),
    ("4sXGR8", 259),
    ("XdfGR8", 260),
];

/// `{"Shader": {...}}`, `[{...}]` or the shader object itself.
#[derive(Debug, Deserialize)]
pub struct ShaderJson {
    /// The passes, in the JSON's order (not the run order).
    pub renderpass: Option<Vec<PassJson>>,
}

/// One render pass.
#[derive(Debug, Deserialize)]
pub struct PassJson {
    /// `Image`, `Buffer A`, `Buf B`, `Common`, …
    #[serde(default)]
    pub name: String,
    /// `image`, `buffer`, `common`, `sound`, `cubemap`.
    #[serde(default, rename = "type")]
    pub kind: String,
    /// GLSL.
    #[serde(default)]
    pub code: String,
    /// What the pass reads.
    #[serde(default)]
    pub inputs: Vec<InputJson>,
    /// What the pass writes (buffers: one output with the buffer's id).
    #[serde(default)]
    pub outputs: Vec<OutputJson>,
}

/// One `iChannelN` input.
#[derive(Debug, Deserialize)]
pub struct InputJson {
    /// The id of the buffer output (or asset) it reads.
    pub id: Option<Value>,
    /// The channel, 0..3.
    pub channel: Option<Value>,
    /// `buffer`, `texture`, `keyboard`, `cubemap`, …
    #[serde(alias = "type")]
    pub ctype: Option<String>,
    /// Media path (`/media/a/….png`, `/media/previz/buffer01.png`).
    #[serde(alias = "filepath")]
    pub src: Option<String>,
    /// Filtering, wrapping and flipping.
    pub sampler: Option<SamplerJson>,
}

/// An output of a pass.
#[derive(Debug, Deserialize)]
pub struct OutputJson {
    /// Its id (a buffer's is what readers name).
    pub id: Option<Value>,
}

/// A channel's sampler.
#[derive(Debug, Default, Deserialize)]
pub struct SamplerJson {
    /// `nearest`, `linear`, `mipmap`.
    pub filter: Option<String>,
    /// `clamp`, `repeat`.
    pub wrap: Option<String>,
    /// `true`/`false`, as a boolean or a string.
    pub vflip: Option<Value>,
}

/// An id as text (`"4dXGR8"`, `257`); `None` when absent or empty.
pub fn id_text(v: Option<&Value>) -> Option<String> {
    match v? {
        Value::String(s) if !s.is_empty() => Some(s.clone()),
        Value::Number(n) => Some(n.to_string()),
        _ => None,
    }
}

/// Buffer 0..3 of one of Shadertoy's own output ids.
pub fn buffer_of_known_id(id: &str) -> Option<usize> {
    BUFFER_IDS
        .iter()
        .position(|(s, n)| *s == id || n.to_string() == id)
}

/// Buffer 0..3 of a `src` such as `/media/previz/buffer01.png`.
pub fn buffer_of_src(src: &str) -> Option<usize> {
    std::path::Path::new(src)
        .file_stem()?
        .to_str()?
        .strip_prefix("buffer")?
        .parse::<usize>()
        .ok()
        .filter(|b| *b < 4)
}

/// What is wrong with an input's `channel`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChannelError {
    /// No `channel` key.
    #[error("has no `channel`; add \"channel\": 0 … 3")]
    Missing,
    /// Not 0..3.
    #[error("`channel` is {0}; use 0, 1, 2 or 3")]
    OutOfRange(String),
}

/// The channel of an input: a number 0..3 (or a string of one).
pub fn channel_of(v: Option<&Value>) -> Result<usize, ChannelError> {
    let text = match v {
        None => return Err(ChannelError::Missing),
        Some(Value::Number(n)) => n.to_string(),
        Some(Value::String(s)) => s.trim().to_string(),
        Some(other) => other.to_string(),
    };
    text.parse::<usize>()
        .ok()
        .filter(|c| *c < 4)
        .ok_or(ChannelError::OutOfRange(text))
}

/// A sampler flag given as a boolean or `"true"`/`"false"`.
pub fn flag(v: Option<&Value>) -> Option<bool> {
    match v? {
        Value::Bool(b) => Some(*b),
        Value::String(s) => Some(s == "true"),
        _ => None,
    }
}

/// 1-based line and column of the first NUL in `code`.
pub fn nul_at(code: &str) -> Option<(usize, usize)> {
    code.lines()
        .enumerate()
        .find_map(|(i, l)| l.find('\0').map(|c| (i + 1, l[..c].chars().count() + 1)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn buffer_letters_from_names_ids_and_srcs() {
        let names = [
            ("Buffer A", Some(0)),
            ("Buf B", Some(1)),
            ("BufferC", Some(2)),
            ("buffer_d", Some(3)),
            ("Buf-A", Some(0)),
            ("b", Some(1)),
            ("Buffer E", None),
            ("Image", None),
            ("", None),
        ];
        for (n, want) in names {
            assert_eq!(crate::channels::buffer_index(n), want, "{n}");
        }
        for (id, want) in [
            ("4dXGR8", Some(0)),
            ("XsXGR8", Some(1)),
            ("259", Some(2)),
            ("XdfGR8", Some(3)),
            ("4dfGRr", None),
        ] {
            assert_eq!(buffer_of_known_id(id), want, "{id}");
        }
        assert_eq!(buffer_of_src("/media/previz/buffer01.png"), Some(1));
        assert_eq!(buffer_of_src("/media/previz/buffer07.png"), None);
    }

    #[test]
    fn channels_are_0_to_3_and_never_guessed() {
        let ok = [(serde_json::json!(2), 2), (serde_json::json!("3"), 3)];
        for (v, want) in ok {
            assert_eq!(channel_of(Some(&v)), Ok(want), "{v}");
        }
        for v in [
            serde_json::json!(-1),
            serde_json::json!(4),
            serde_json::json!("x"),
            serde_json::json!(1.5),
        ] {
            assert!(channel_of(Some(&v)).is_err(), "{v}");
        }
        assert_eq!(channel_of(None), Err(ChannelError::Missing));
    }
}
