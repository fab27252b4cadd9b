//! `--out` patterns for frame sequences: `out/frame_%04d.png` (also `%d`, `%05d`). The one
//! `%…d` must lie in the file name; any other `%` is refused, so a typo never writes frames
//! over each other or into other folders.

use std::path::{Path, PathBuf};

/// Why `--out` is not a frame pattern: the pattern as given and what is wrong with it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "--out {pattern}: {problem}; write one %d or %0Nd in the file name, e.g. out/frame_%04d.png"
)]
pub struct FramePatternError {
    /// The pattern.
    pub pattern: String,
    /// What is wrong.
    pub problem: String,
}

/// A parsed `--out` pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct FramePattern {
    /// The folder and the file name before `%`.
    prefix: String,
    /// Zero-padded width (0: as many digits as needed).
    width: usize,
    /// The file name after `d`.
    suffix: String,
}

impl FramePattern {
    /// Parse `pattern`; the error says what is wrong and what to write instead.
    pub fn parse(pattern: &Path) -> Result<Self, FramePatternError> {
        let s = pattern.to_string_lossy();
        let error = |problem: String| FramePatternError {
            pattern: s.to_string(),
            problem,
        };
        let count = s.matches('%').count();
        if count != 1 {
            return Err(error(format!("{count} `%` signs")));
        }
        let start = s.find('%').unwrap_or(0);
        let name_start = pattern
            .file_name()
            .map_or(s.len(), |n| s.len() - n.to_string_lossy().len());
        if start < name_start {
            return Err(error("the `%` lies in a folder name".into()));
        }
        let rest = &s[start + 1..];
        let digits = rest.chars().take_while(char::is_ascii_digit).count();
        if !rest[digits..].starts_with('d') {
            return Err(error(format!(
                "`%{}` is not a frame number",
                rest.chars().take(digits + 1).collect::<String>()
            )));
        }
        let width: usize = rest[..digits].parse().unwrap_or(0);
        if width > 9 {
            return Err(error(format!("width {width} is over 9 digits")));
        }
        Ok(Self {
            prefix: s[..start].to_string(),
            width,
            suffix: rest[digits + 1..].to_string(),
        })
    }

    /// The pattern as written.
    pub fn text(&self) -> String {
        let digits = if self.width > 0 {
            format!("0{}", self.width)
        } else {
            String::new()
        };
        format!("{}%{digits}d{}", self.prefix, self.suffix)
    }

    /// The file of frame `frame`.
    pub fn path(&self, frame: u32) -> PathBuf {
        PathBuf::from(format!(
            "{}{:0width$}{}",
            self.prefix,
            frame,
            self.suffix,
            width = self.width
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn documented_patterns_number_frames() {
        for (pat, n, want) in [
            ("out/frame_%04d.png", 7, "out/frame_0007.png"),
            ("f%d.png", 12, "f12.png"),
            ("a_%03d_b.png", 5, "a_005_b.png"),
            ("sp ace/f %02d.png", 3, "sp ace/f 03.png"),
        ] {
            let p = FramePattern::parse(Path::new(pat)).expect(pat);
            assert_eq!(p.path(n), PathBuf::from(want));
        }
    }

    #[test]
    fn anything_else_is_refused() {
        for (pat, want) in [
            ("f_%i.png", "`%i` is not a frame number"),
            ("d%x/f_%04d.png", "2 `%` signs"),
            ("d%02d/f.png", "lies in a folder name"),
            ("f.png", "0 `%` signs"),
            ("f_%%d.png", "2 `%` signs"),
            ("f_%4.png", "`%4.` is not a frame number"),
            ("f_%0000000000012d.png", "over 9 digits"),
        ] {
            let e = FramePattern::parse(Path::new(pat)).expect_err(pat);
            let e = e.to_string();
            assert!(e.contains(want), "{pat}: {e}");
        }
    }
}
