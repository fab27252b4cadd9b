//! A preset's text checked: toml's syntax errors made to point where the mistake is, and the
//! values toml accepts but marchlab cannot use (NaN, a field of view of 0, …) refused at
//! their key's line.

use std::path::Path;

use super::text::{key_line, line_col, unclosed_bracket};
use super::{Preset, PresetError};
use crate::camera_path::{CameraPath, PathError};
use marchlab_shader::UniformValue;

/// toml's error `e` in `text`, at the line and column of the mistake, with what to do.
pub(super) fn syntax_error(text: &str, file: &Path, e: &toml::de::Error) -> PresetError {
    let start = e.span().map(|s| s.start).unwrap_or(0);
    let mut message = e.message().trim().to_string();
    // An unclosed `[` is only noticed at the next key: point at the bracket.
    let start = match unclosed_bracket(text, start) {
        Some(open) if message.contains("expected `]`") || message.contains("invalid array") => {
            message = "this `[` is never closed; add the missing `]`".into();
            open
        }
        _ => start,
    };
    if message.contains("untagged enum UniformValue") {
        message =
            "a uniform value is a number, true/false, or an array of 2 to 4 numbers (vec2..vec4)"
                .into();
    }
    let (line, column) = line_col(text, start);
    if let Some(key) = text
        .lines()
        .nth(line - 1)
        .and_then(|l| l.split_once('='))
        .map(|(k, _)| k.trim())
    {
        if !message.contains(key) && !message.starts_with("missing field") {
            message = format!("key `{key}`: {message}");
        }
    }
    PresetError::Syntax {
        file: file.to_path_buf(),
        line,
        column,
        message,
    }
}

/// Every value of `preset` (the text `text` of `file`) is one marchlab can use.
pub(super) fn check_values(preset: &Preset, text: &str, file: &Path) -> Result<(), PresetError> {
    let invalid = |key: &str, message: String| PresetError::Invalid {
        file: file.to_path_buf(),
        line: key_line(text, key.rsplit('.').next().unwrap_or(key)),
        key: key.to_string(),
        message,
    };
    let cam = &preset.camera;
    if !cam
        .position
        .iter()
        .chain([&cam.yaw, &cam.pitch, &cam.fov])
        .all(|v| v.is_finite())
    {
        return Err(invalid(
            "position",
            "camera numbers must be finite (no nan or inf)".into(),
        ));
    }
    if !preset.time.is_finite() {
        return Err(invalid("time", "must be a finite number of seconds".into()));
    }
    for (name, value) in &preset.uniforms {
        let finite = match value {
            UniformValue::Float(f) => f.is_finite() && f.abs() <= f64::from(f32::MAX),
            UniformValue::Vec(v) => v
                .iter()
                .all(|f| f.is_finite() && f.abs() <= f64::from(f32::MAX)),
            _ => true,
        };
        if !finite {
            return Err(invalid(
                name,
                format!("`{name}` must be finite and within float range (no nan, inf or 1e300)"),
            ));
        }
    }
    if preset.period.is_some_and(|p| !(p > 0.0 && p.is_finite())) {
        return Err(invalid(
            "period",
            "must be a positive number of world units".into(),
        ));
    }
    if !(1.0..=179.0).contains(&preset.camera.fov) {
        return Err(invalid(
            "camera.fov",
            format!(
                "{} is not a field of view; use 1..179 degrees",
                preset.camera.fov
            ),
        ));
    }
    if preset.samples.is_some_and(|n| !(1..=4096).contains(&n)) {
        return Err(invalid(
            "samples",
            "must be 1..4096 samples per pixel".into(),
        ));
    }
    if !preset.camera.keys.is_empty() {
        if let Err(e) = CameraPath::new(preset.camera.keys.clone(), preset.camera.easing) {
            return Err(PresetError::Invalid {
                file: file.to_path_buf(),
                line: key_table_line(text, path_error_key(&e)),
                key: "camera.keys".into(),
                message: e.to_string(),
            });
        }
    }
    Ok(())
}

/// Which key (0-based) a path error names.
fn path_error_key(e: &PathError) -> usize {
    match e {
        PathError::NoKeys | PathError::OneKey => 0,
        PathError::Order { key, .. }
        | PathError::NotFinite { key, .. }
        | PathError::FovMixed { key, .. }
        | PathError::Fov { key, .. } => *key,
    }
}

/// 1-based line of the `n`th `[[camera.keys]]` header (1 when not found).
fn key_table_line(text: &str, n: usize) -> usize {
    text.lines()
        .enumerate()
        .filter(|(_, l)| {
            let l: String = l.chars().filter(|c| !c.is_whitespace()).collect();
            l.starts_with("[[camera.keys]]")
        })
        .nth(n)
        .map_or(1, |(i, _)| i + 1)
}
