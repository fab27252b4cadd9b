//! Where rendered frames go, decided once for `render --out` and the window's `record`: one
//! still (.png with its parameters, or .jpg), a numbered sequence of stills (`%04d` in the
//! name), or one animation (.gif, .png as APNG, .mp4, .webm, .mkv). Every file is staged and
//! renamed into place ([`marchlab_output`]), so the CLI and the window follow one rule.

use std::path::{Path, PathBuf};

use anyhow::{bail, Result};

use crate::capture::{write_still, StillFormat};
use crate::export::{AnimationWriter, Container};
use crate::frame_pattern::FramePattern;

/// What an output path names for `frames` frames.
#[derive(Clone, Debug, PartialEq)]
pub enum FramesOut {
    /// One image.
    Still(PathBuf),
    /// One image per frame, numbered from 0.
    Pattern(FramePattern),
    /// One animation file.
    Animation(PathBuf),
}

impl FramesOut {
    /// Decide what `out` names; the error says what to write instead, naming `--out` and
    /// `--frames` for the CLI (`cli`), the file and its frame count for the console.
    pub fn of(out: &Path, frames: u32, cli: bool) -> Result<Self> {
        let text = if cli {
            format!("--out {}", out.display())
        } else {
            out.display().to_string()
        };
        let count = if cli {
            format!("--frames {frames}")
        } else {
            format!("{frames} frames")
        };
        if out.is_dir() || text.ends_with('/') {
            bail!(
                "{text}: is a folder; give a file in it, e.g. {}/out.png",
                text.trim_end_matches('/')
            );
        }
        if text.contains('%') {
            let pattern = FramePattern::parse(out)?;
            if StillFormat::of(out).is_err() {
                bail!("{text}: a %d pattern writes one image per frame: name .png or .jpg frames, or drop the %d for one animation file (.gif, .png, .mp4, .webm, .mkv)");
            }
            return Ok(Self::Pattern(pattern));
        }
        match Container::of(out, frames) {
            Some(_) => Ok(Self::Animation(out.into())),
            None if frames > 1 => bail!("{text}: not an animation format for {count}; write .gif, .png (APNG), .mp4, .webm, .mkv or a pattern like out/frame_%04d.png"),
            None => {
                StillFormat::of(out)?;
                Ok(Self::Still(out.into()))
            }
        }
    }
}

/// Frames being written to a [`FramesOut`].
pub struct FrameWriter {
    out: FramesOut,
    animation: Option<AnimationWriter>,
    next: u32,
}

impl FrameWriter {
    /// Start writing `frames` frames of `size` at `fps` to `out` (`text`: the parameters an
    /// APNG carries; stills get theirs per frame; `cli`: as for [`FramesOut::of`]).
    pub fn create(
        out: &Path,
        (size, fps, frames): ((u32, u32), f64, u32),
        text: &[(String, String)],
        cli: bool,
    ) -> Result<Self> {
        let out = FramesOut::of(out, frames, cli)?;
        let animation = match &out {
            FramesOut::Animation(p) => Some(AnimationWriter::create(p, size, fps, frames, text)?),
            _ => None,
        };
        Ok(Self {
            out,
            animation,
            next: 0,
        })
    }

    /// What it writes to.
    pub fn out(&self) -> &FramesOut {
        &self.out
    }

    /// What the file cannot show as asked (an animation's clamped delays, …).
    pub fn warnings(&self) -> &[String] {
        self.animation.as_ref().map_or(&[], |a| a.warnings())
    }

    /// Add the next frame (RGBA8, top row first); a still's file when one was written.
    pub fn push(
        &mut self,
        rgba: &[u8],
        size: (u32, u32),
        text: &[(String, String)],
    ) -> Result<Option<PathBuf>> {
        let k = self.next;
        self.next += 1;
        if let Some(a) = self.animation.as_mut() {
            a.push(rgba)?;
            return Ok(None);
        }
        let file = match &self.out {
            FramesOut::Pattern(p) => p.path(k),
            FramesOut::Still(p) | FramesOut::Animation(p) => p.clone(),
        };
        write_still(&file, size, rgba, text)?;
        Ok(Some(file))
    }

    /// Close an animation (move it into place); the path to report.
    pub fn finish(self) -> Result<PathBuf> {
        match (self.animation, self.out) {
            (Some(a), _) => Ok(a.finish()?),
            (None, FramesOut::Pattern(p)) => Ok(p.text().into()),
            (None, FramesOut::Still(p) | FramesOut::Animation(p)) => Ok(p),
        }
    }
}

/// "1 frame", "3 frames".
pub fn frames_word(n: u32) -> String {
    if n == 1 {
        "1 frame".into()
    } else {
        format!("{n} frames")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_rule_for_every_output_name() {
        for (out, frames, want) in [
            ("a.png", 1, Ok("still")),
            ("a.JPG", 1, Ok("still")),
            ("a.jpeg", 1, Ok("still")),
            ("a.gif", 1, Ok("animation")),
            ("a.gif", 5, Ok("animation")),
            ("a.png", 5, Ok("animation")),
            ("a.mp4", 5, Ok("animation")),
            ("f_%03d.png", 5, Ok("pattern")),
            ("f_%d.jpg", 1, Ok("pattern")),
            ("y.webp", 1, Err("not an image format")),
            ("y.txt", 1, Err("not an image format")),
            ("y", 1, Err("has no image extension")),
            ("x_%d.gif", 2, Err("one image per frame")),
            ("a.jpg", 5, Err("not an animation format")),
            ("a_%i.png", 5, Err("not a frame number")),
        ] {
            let got = FramesOut::of(Path::new(out), frames, true).map_err(|e| e.to_string());
            match (got, want) {
                (Ok(FramesOut::Still(_)), Ok("still"))
                | (Ok(FramesOut::Animation(_)), Ok("animation"))
                | (Ok(FramesOut::Pattern(_)), Ok("pattern")) => {}
                (Err(e), Err(w)) => assert!(e.contains(w), "{out}: {e}"),
                (got, want) => panic!("{out} x{frames}: {got:?}, want {want:?}"),
            }
        }
    }

    #[test]
    fn frames_are_counted_in_words() {
        assert_eq!(frames_word(1), "1 frame");
        assert_eq!(frames_word(0), "0 frames");
        assert_eq!(frames_word(12), "12 frames");
    }
}
