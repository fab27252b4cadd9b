//! Command-line values that more than one command takes, checked where clap parses them:
//! sizes, frame counts and the numbers in a range. One parser shape ([`number_in`]), so a
//! refusal always says what the value is and what range to use.

use std::ops::RangeInclusive;

use marchlab_scene::scene::{Marcher, Named};

/// Most pixels one image may have (16384x16384), tiled or not.
pub const MAX_IMAGE_PIXELS: u64 = 16384 * 16384;

/// A number of `what` (e.g. "number of seconds") inside `range`; `use_instead` says what to
/// give instead, from the text and the value.
fn number_in<T>(
    s: &str,
    what: &str,
    range: RangeInclusive<T>,
    use_instead: impl Fn(&str, T) -> String,
) -> Result<T, String>
where
    T: std::str::FromStr + PartialOrd + Copy,
{
    let v: T = s.parse().map_err(|_| format!("`{s}` is not {what}"))?;
    if !range.contains(&v) {
        return Err(use_instead(s, v));
    }
    Ok(v)
}

/// A scene time: finite seconds within ±1e7 (float32 still resolves frames there).
pub fn parse_time(s: &str) -> Result<f64, String> {
    number_in(s, "a number of seconds", -1e7..=1e7, |s, _| {
        format!("{s}: use a finite time within ±1e7 seconds")
    })
}

/// Frames per second of a sequence: finite, 0.001..=10000.
pub fn parse_fps(s: &str) -> Result<f64, String> {
    number_in(
        s,
        "a number of frames per second",
        0.001..=10_000.0,
        |s, _| format!("{s}: use 0.001 to 10000 frames per second"),
    )
}

/// A frame budget: finite, 0..=10000 ms.
pub fn parse_budget(s: &str) -> Result<f64, String> {
    number_in(s, "a number of milliseconds", 0.0..=10_000.0, |_, v| {
        format!("{v} ms: use 0 (always full resolution) up to 10000")
    })
}

/// Frames to time or render: 1..=100000.
pub fn frame_count(s: &str) -> Result<usize, String> {
    number_in(s, "a whole number", 1..=100_000, |_, v| {
        format!("{v}: use 1 to 100000")
    })
}

/// A duration in seconds: finite, 0.1..=3600.
pub fn parse_seconds(s: &str) -> Result<f64, String> {
    number_in(s, "a number of seconds", 0.1..=3600.0, |_, v| {
        format!("{v} s: use 0.1 to 3600")
    })
}

/// Parse `WxH`: both at least 1, at most [`MAX_IMAGE_PIXELS`] in all.
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}` is not WxH (e.g. 600x400)"))?;
    let w: u32 = w
        .trim()
        .parse()
        .map_err(|_| format!("`{w}` is not a width"))?;
    let h: u32 = h
        .trim()
        .parse()
        .map_err(|_| format!("`{h}` is not a height"))?;
    if w == 0 || h == 0 {
        return Err(format!("`{s}`: width and height must be at least 1"));
    }
    if u64::from(w) * u64::from(h) > MAX_IMAGE_PIXELS {
        return Err(format!(
            "`{s}` is {} megapixels; marchlab renders at most {} (16384x16384)",
            u64::from(w) * u64::from(h) / 1_000_000,
            MAX_IMAGE_PIXELS / 1_000_000
        ));
    }
    Ok((w, h))
}

/// `--marcher`'s help: every feature, from the one list of them.
pub fn marcher_help() -> String {
    format!(
        "Override the marcher features: comma list of {} (empty = the plain sphere tracer)",
        Marcher::known()
    )
}

/// `--image NAME=FILE`: a sampler bound by name to a picture that exists.
pub fn parse_image(s: &str) -> Result<(String, std::path::PathBuf), String> {
    match s.split_once('=') {
        Some((name, file)) if !name.is_empty() && !file.is_empty() => {
            let path = std::path::PathBuf::from(file);
            if !path.is_file() {
                return Err(format!(
                    "{file}: no such picture; give NAME=FILE with a PNG or JPEG that exists"
                ));
            }
            Ok((name.to_string(), path))
        }
        _ => Err(format!(
            "`{s}`: write NAME=FILE, e.g. --image inputImage=photo.png"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_number_names_what_it_is_and_the_range_to_use() {
        let cases: [(&str, Result<f64, String>); 6] = [
            ("1.5", parse_time("1.5")),
            ("x", parse_time("x")),
            ("1e8", parse_time("1e8")),
            ("nan", parse_time("nan")),
            ("0", parse_fps("0")),
            ("20000", parse_budget("20000")),
        ];
        assert_eq!(cases[0].1, Ok(1.5));
        assert_eq!(cases[1].1, Err("`x` is not a number of seconds".into()));
        assert_eq!(
            cases[2].1,
            Err("1e8: use a finite time within ±1e7 seconds".into())
        );
        assert!(cases[3].1.is_err(), "NaN is outside every range");
        assert_eq!(
            cases[4].1,
            Err("0: use 0.001 to 10000 frames per second".into())
        );
        assert_eq!(
            cases[5].1,
            Err("20000 ms: use 0 (always full resolution) up to 10000".into())
        );
        assert_eq!(frame_count("0"), Err("0: use 1 to 100000".into()));
        assert_eq!(frame_count("-1"), Err("`-1` is not a whole number".into()));
        assert_eq!(parse_seconds("0.05"), Err("0.05 s: use 0.1 to 3600".into()));
        assert_eq!(parse_size("64x48"), Ok((64, 48)));
        assert!(parse_size("0x5").is_err());
        assert!(parse_size("20000x20000").is_err());
    }
}
