//! A project's sound pass, GL-free: `sound.glsl` with Shadertoy's `vec2 mainSound(int samp,
//! float time)` (or the older `vec2 mainSound(float time)`), `common.glsl` before it, wrapped
//! so that each texel of a block computes one stereo sample.

use std::path::{Path, PathBuf};

use marchlab_shader::{assemble, AssembleOptions, Assembled, Unsaved};

use crate::error::SceneError;

/// The sound pass's file in a project.
pub const SOUND: &str = "sound.glsl";

/// Samples per second, as Shadertoy renders sound.
pub const SAMPLE_RATE: u32 = 44_100;

/// The project's sound pass assembled, or `None` when it has no `sound.glsl`.
pub fn assemble_sound(dir: &Path, roots: &[PathBuf]) -> Result<Option<Assembled>, SceneError> {
    assemble_sound_unsaved(dir, roots, &Unsaved::default())
}

/// Like [`assemble_sound`], reading an editor's `unsaved` texts first (the LSP).
pub fn assemble_sound_unsaved(
    dir: &Path,
    roots: &[PathBuf],
    unsaved: &Unsaved,
) -> Result<Option<Assembled>, SceneError> {
    let file = dir.join(SOUND);
    let text = match unsaved.read(&file) {
        Ok(bytes) => String::from_utf8_lossy(&bytes).into_owned(),
        Err(_) if !file.exists() => return Ok(None),
        Err(_) => String::new(),
    };
    super::entry::check_entry(&file, &text, super::entry::EntryKind::Sound)?;
    let mut defines = vec![("MARCHLAB_SOUND_PASS".to_string(), "1".to_string())];
    if by_time(&text) {
        defines.push(("MARCHLAB_SOUND_BY_TIME".into(), "1".into()));
    }
    let common = dir.join("common.glsl");
    let opts = AssembleOptions {
        roots: std::iter::once(dir.to_path_buf())
            .chain(roots.iter().cloned())
            .collect(),
        defines,
        prelude: common.is_file().then_some(common),
        unsaved: unsaved.clone(),
        ..Default::default()
    };
    Ok(Some(assemble(&file, &opts)?))
}

/// A sample as 16-bit PCM, as the WAV and the audio device get it: clipped to [-1, 1],
/// NaN and Inf as silence.
pub fn pcm16(v: f32) -> i16 {
    let v = if v.is_finite() {
        v.clamp(-1.0, 1.0)
    } else {
        0.0
    };
    (v * 32767.0).round() as i16
}

/// Whether the pass is the older `mainSound(float time)`.
pub fn by_time(text: &str) -> bool {
    let Some(at) = text.find("mainSound") else {
        return false;
    };
    let args = text[at..].split_once('(').map_or("", |(_, rest)| rest);
    let first = args.trim_start().trim_start_matches("in ").trim_start();
    first.starts_with("float")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_of_shadertoys_signatures_are_told_apart() {
        let cases = [
            (
                "vec2 mainSound(int samp, float time) { return vec2(0.0); }",
                false,
            ),
            (
                "vec2 mainSound( in int s, float t ) { return vec2(0.0); }",
                false,
            ),
            (
                "vec2 mainSound(float time) { return vec2(sin(time)); }",
                true,
            ),
            ("vec2 mainSound( in float t ) { return vec2(0.0); }", true),
        ];
        for (text, want) in cases {
            assert_eq!(by_time(text), want, "{text}");
        }
    }

    #[test]
    fn samples_clip_and_what_is_not_a_number_is_silence() {
        let cases = [
            (0.0, 0),
            (0.5, 16384),
            (-1.0, -32767),
            (2.0, 32767),
            (-7.0, -32767),
            (f32::NAN, 0),
            (f32::INFINITY, 0),
            (f32::NEG_INFINITY, 0),
        ];
        for (v, want) in cases {
            assert_eq!(pcm16(v), want, "{v}");
        }
    }
}
