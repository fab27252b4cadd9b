//! The arguments console commands share: finite numbers, bounded waits, and paths (one rule
//! for every command: quoted when they hold spaces, else a word or the rest of the line).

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

/// The text after the command word of `line`, trimmed.
fn after_command(line: &str) -> &str {
    line.trim()
        .split_once(char::is_whitespace)
        .map_or("", |(_, r)| r)
        .trim()
}

/// The one path rule of every console command: a path in double quotes may hold spaces;
/// without quotes a path that is the last argument is the rest of the line, one followed by
/// more arguments is one word. `(path, the text after it)`.
fn split_path<'a>(
    rest: &'a str,
    last: bool,
    usage: &str,
) -> Result<(&'a str, &'a str), ConsoleError> {
    if let Some(q) = rest.strip_prefix('"') {
        let end = q
            .find('"')
            .ok_or_else(|| format!("unclosed quote; usage: {usage}"))?;
        return Ok((&q[..end], q[end + 1..].trim()));
    }
    if last {
        return Ok((rest, ""));
    }
    Ok(rest
        .split_once(char::is_whitespace)
        .map_or((rest, ""), |(p, r)| (p, r.trim())))
}

/// A path that is a command's only argument (quoted or the rest of the line); a folder
/// is refused with the file name to give instead.
pub fn path(line: &str, usage: &str) -> Result<PathBuf, ConsoleError> {
    let (p, after) = split_path(after_command(line), true, usage)?;
    if !after.is_empty() {
        return Err(format!("`{after}` after the quoted path; usage: {usage}").into());
    }
    checked_file(p, usage)
}

/// One path, or two (`screenshot-output FILE [CONTROL_FILE]`), each quoted or one word
/// (the last may be the rest of the line).
pub fn one_or_two_paths(
    line: &str,
    usage: &str,
) -> Result<(PathBuf, Option<PathBuf>), ConsoleError> {
    let (first, after) = split_path(after_command(line), false, usage)?;
    let first = checked_file(first, usage)?;
    if after.is_empty() {
        return Ok((first, None));
    }
    let (second, rest) = split_path(after, true, usage)?;
    if !rest.is_empty() {
        return Err(format!("`{rest}` after the second path; usage: {usage}").into());
    }
    Ok((first, Some(checked_file(second, usage)?)))
}

/// A path, then optionally `flag` (`export-shadertoy FILE --force`).
pub fn path_then_flag(
    line: &str,
    flag: &str,
    usage: &str,
) -> Result<(PathBuf, bool), ConsoleError> {
    let rest = after_command(line);
    // Unquoted, the path is the rest of the line but a trailing flag.
    let (rest, trailing) = match rest.strip_suffix(flag) {
        Some(r) if !rest.starts_with('"') && r.ends_with(char::is_whitespace) => {
            (r.trim_end(), true)
        }
        _ => (rest, false),
    };
    let (p, after) = split_path(rest, true, usage)?;
    if trailing {
        if !after.is_empty() {
            return Err(format!("`{after}` after the quoted path; usage: {usage}").into());
        }
        return Ok((checked_file(p, usage)?, true));
    }
    let set = match after.trim() {
        "" => false,
        f if f == flag => true,
        other => return Err(format!("`{other}` after the path; usage: {usage}").into()),
    };
    Ok((checked_file(p, usage)?, set))
}

/// `p` as an output file: not empty, not a folder.
fn checked_file(p: &str, usage: &str) -> Result<PathBuf, ConsoleError> {
    if p.is_empty() {
        return Err(format!("usage: {usage}").into());
    }
    if p.ends_with('/') || std::path::Path::new(p).is_dir() {
        if usage.starts_with("export-shadertoy") {
            return Err(format!("{p} is a folder; give FILE.glsl or FILE.json").into());
        }
        let ext = if usage.starts_with("save-preset") {
            ".toml"
        } else if usage.starts_with("record") {
            ".gif"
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

/// `COMMAND VALUE [SECONDS]` of a wait for a value (`wait-frames N`, `wait-osc N`,
/// `wait-level LEVEL`…): the value where `fits` takes it (else `usage: USAGE (WHAT)`), and the
/// seconds (default 30).
pub fn value_then_wait<T: std::str::FromStr>(
    words: &[&str],
    usage: &str,
    what: &str,
    fits: impl Fn(&T) -> bool,
) -> Result<(T, f64), ConsoleError> {
    let value = words
        .get(1)
        .and_then(|v| v.parse::<T>().ok())
        .filter(|v| fits(v))
        .ok_or_else(|| format!("usage: {usage} ({what})"))?;
    let secs = match words.get(2..).unwrap_or_default() {
        [] => 30.0,
        [s] => seconds(words[0], s)?,
        _ => return Err(format!("usage: {usage}").into()),
    };
    Ok((value, secs))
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

/// `record FILE START END FPS [WxH] [SAMPLES]` (FILE quoted when it holds spaces).
pub fn record(line: &str) -> Result<RecordSpec, ConsoleError> {
    let usage = "usage: record FILE START END FPS [WxH] [SAMPLES]";
    let form = "record FILE START END FPS [WxH] [SAMPLES]";
    let (file, rest) = split_path(after_command(line), false, form)?;
    let file = checked_file(file, form)?;
    let mut words = vec!["record", ""];
    words.extend(rest.split_whitespace());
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
        file,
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
