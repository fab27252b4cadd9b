//! The arguments console commands share: finite numbers, bounded waits, and paths that are
//! the rest of the line.

use std::path::PathBuf;

/// The longest `wait-reload` / `wait-converged` (an hour).
pub const MAX_WAIT_S: f64 = 3600.0;

/// Why a console line gets `error: …`: what is wrong and the usage to follow.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ConsoleError(pub String);

impl From<String> for ConsoleError {
    fn from(s: String) -> Self {
        Self(s)
    }
}

impl From<&str> for ConsoleError {
    fn from(s: &str) -> Self {
        Self(s.to_string())
    }
}

/// `s` as a finite number.
pub fn num(s: &str) -> Result<f64, ConsoleError> {
    s.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("`{s}` is not a finite number").into())
}

/// A path: the rest of `line` after the command (spaces kept), optionally in double
/// quotes; a folder is refused with the file name to give instead.
pub fn path(line: &str, usage: &str) -> Result<PathBuf, ConsoleError> {
    let rest = line
        .trim()
        .split_once(char::is_whitespace)
        .map_or("", |(_, r)| r)
        .trim();
    let p = match rest.strip_prefix('"') {
        Some(q) => q
            .strip_suffix('"')
            .ok_or_else(|| format!("unclosed quote; usage: {usage}"))?,
        None => rest,
    };
    if p.is_empty() {
        return Err(format!("usage: {usage}").into());
    }
    if p.ends_with('/') || std::path::Path::new(p).is_dir() {
        let ext = if usage.starts_with("save-preset") {
            ".toml"
        } else {
            ".png"
        };
        return Err(format!(
            "{p} is a folder; give a file name in it, e.g. {}/name{ext}",
            p.trim_end_matches('/')
        )
        .into());
    }
    Ok(PathBuf::from(p))
}

/// `[SECONDS]` of a wait: `default` when absent, else 0..[`MAX_WAIT_S`], so a typo cannot
/// block the queue (and `quit`) for ever.
pub fn wait(words: &[&str], usage: &str, default: f64) -> Result<f64, ConsoleError> {
    match words.len() {
        1 => Ok(default),
        2 => seconds(words[0], words[1]),
        _ => Err(format!("usage: {usage}").into()),
    }
}

/// `text` as seconds of `command`'s wait, 0..[`MAX_WAIT_S`].
pub fn seconds(command: &str, text: &str) -> Result<f64, ConsoleError> {
    let v = num(text)?;
    if (0.0..=MAX_WAIT_S).contains(&v) {
        Ok(v)
    } else {
        Err(format!("{command} {text}: use 0 to {MAX_WAIT_S} seconds").into())
    }
}

/// What `record` renders: frames at START + k / FPS for START <= t < END.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordSpec {
    /// The file (.gif, .png, .mp4, .webm, .mkv).
    pub file: PathBuf,
    /// First frame's time.
    pub start: f64,
    /// End time (exclusive).
    pub end: f64,
    /// Frames per second.
    pub fps: f64,
    /// Size (the window's when absent).
    pub size: Option<(u32, u32)>,
    /// Samples per pixel.
    pub samples: u32,
}

impl RecordSpec {
    /// Number of frames.
    pub fn frames(&self) -> u32 {
        (((self.end - self.start) * self.fps).round() as u32).max(1)
    }
}

/// `record FILE START END FPS [WxH] [SAMPLES]`.
pub fn record(words: &[&str]) -> Result<RecordSpec, ConsoleError> {
    let usage = "usage: record FILE START END FPS [WxH] [SAMPLES]";
    if !(5..=7).contains(&words.len()) {
        return Err(usage.into());
    }
    let (start, end, fps) = (num(words[2])?, num(words[3])?, num(words[4])?);
    if end <= start {
        return Err(format!("record: END {end} is not after START {start}").into());
    }
    if !(0.1..=240.0).contains(&fps) {
        return Err(format!("record: FPS {fps}: use 0.1 to 240").into());
    }
    let mut spec = RecordSpec {
        file: PathBuf::from(words[1]),
        start,
        end,
        fps,
        size: None,
        samples: 1,
    };
    if spec.frames() > 100_000 {
        return Err(format!("record: {} frames; record at most 100000", spec.frames()).into());
    }
    for w in &words[5..] {
        if let Some((a, b)) = w.split_once('x') {
            let px = |s: &str| s.parse::<u32>().ok().filter(|v| (1..=16384).contains(v));
            spec.size = Some(
                px(a)
                    .zip(px(b))
                    .ok_or_else(|| format!("`{w}` is not a size WxH (1..16384)"))?,
            );
        } else {
            spec.samples = w
                .parse::<u32>()
                .ok()
                .filter(|n| (1..=4096).contains(n))
                .ok_or_else(|| format!("`{w}` is neither WxH nor SAMPLES (1..4096); {usage}"))?;
        }
    }
    Ok(spec)
}
