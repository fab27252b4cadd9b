//! Video channels, GL-free: a user's video file decoded once through `ffmpeg` (its frames as
//! RGBA, top row first, at the file's own size and rate, at most [`MAX_FRAMES`]) or a moving
//! generated pattern standing in for Shadertoy's videos and webcam; the frame shown at a
//! playback time (the video loops).

use std::path::{Path, PathBuf};
use std::process::Command;

/// Frames decoded from a file at most (the first ones; the video loops over them).
pub const MAX_FRAMES: usize = 600;

/// Most pixels a decoded frame may have (1920x1080).
pub const MAX_PIXELS: u64 = 1920 * 1080;

/// The generated pattern's size and rate.
pub const PATTERN_SIZE: [u32; 2] = [160, 90];
const PATTERN_FPS: f64 = 30.0;

/// What a video channel reads.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum VideoSource {
    /// A video file in the project (`video = "clip.mp4"`).
    File(PathBuf),
    /// The moving generated pattern (`video = "pattern"`).
    Pattern,
}

/// A video in memory.
#[derive(Clone, Debug, PartialEq)]
pub struct Video {
    /// Width and height.
    pub size: [u32; 2],
    /// Frames a second.
    pub fps: f64,
    /// RGBA frames, top row first (empty for the pattern, drawn on demand).
    frames: Vec<Vec<u8>>,
}

/// Why a video cannot be used; each names the file and what to do.
#[derive(Debug, thiserror::Error)]
#[error("{}: error: cannot read the video: {cause}", file.display())]
pub struct VideoError {
    /// The file.
    pub file: PathBuf,
    /// What went wrong and what to do.
    pub cause: String,
}

impl marchlab_shader::Located for VideoError {
    fn is_located(&self) -> bool {
        true
    }
}

impl Video {
    /// The video `source` names.
    pub fn load(source: &VideoSource) -> Result<Self, VideoError> {
        match source {
            VideoSource::Pattern => Ok(Self {
                size: PATTERN_SIZE,
                fps: PATTERN_FPS,
                frames: Vec::new(),
            }),
            VideoSource::File(f) => Self::decode(f),
        }
    }

    /// Decode `file` with `ffprobe` (size and rate) and `ffmpeg` (the frames).
    pub fn decode(file: &Path) -> Result<Self, VideoError> {
        let err = |cause: String| VideoError {
            file: file.to_path_buf(),
            cause,
        };
        let probe = Command::new("ffprobe")
            .args(["-v", "error", "-select_streams", "v:0", "-show_entries"])
            .args(["stream=width,height,r_frame_rate", "-of", "csv=p=0"])
            .arg(file)
            .output()
            .map_err(|e| err(format!("ffprobe: {e}; install ffmpeg (it brings ffprobe)")))?;
        let text = String::from_utf8_lossy(&probe.stdout);
        let fields: Vec<&str> = text.trim().split(',').collect();
        let [w, h, rate] = fields[..] else {
            // ffprobe's own reason (invalid data, a truncated file) says more than ours.
            let why = String::from_utf8_lossy(&probe.stderr).trim().to_string();
            let why = why.lines().last().unwrap_or("").trim();
            return Err(err(if why.is_empty() {
                "no video stream; give a video file ffmpeg reads (MP4, WebM, MKV, …)".into()
            } else {
                format!("ffprobe cannot read it ({why}); give a whole video file ffmpeg reads (MP4, WebM, MKV, …)")
            }));
        };
        let (w, h): (u32, u32) = match (w.parse(), h.parse()) {
            (Ok(w), Ok(h)) if w > 0 && h > 0 => (w, h),
            _ => return Err(err(format!("ffprobe gave the size `{w}x{h}`"))),
        };
        if u64::from(w) * u64::from(h) > MAX_PIXELS {
            return Err(err(format!(
                "{w}x{h}; scale it to at most 1920x1080 pixels"
            )));
        }
        let fps = match rate.split_once('/') {
            Some((n, d)) => n.parse::<f64>().unwrap_or(0.0) / d.parse::<f64>().unwrap_or(1.0),
            None => rate.parse().unwrap_or(0.0),
        };
        let fps = if fps.is_finite() && fps > 0.0 {
            fps
        } else {
            30.0
        };
        let out = Command::new("ffmpeg")
            .args(["-v", "error", "-i"])
            .arg(file)
            .args([
                "-frames:v",
                &MAX_FRAMES.to_string(),
                "-f",
                "rawvideo",
                "-pix_fmt",
                "rgba",
                "-",
            ])
            .output()
            .map_err(|e| err(format!("ffmpeg: {e}; install ffmpeg")))?;
        let frame = (w * h * 4) as usize;
        if !out.status.success() || out.stdout.len() < frame {
            let why = String::from_utf8_lossy(&out.stderr).trim().to_string();
            return Err(err(format!("ffmpeg decoded no frame ({why})")));
        }
        let frames = out.stdout.chunks_exact(frame).map(<[u8]>::to_vec).collect();
        Ok(Self {
            size: [w, h],
            fps,
            frames,
        })
    }

    /// Frames decoded (0 for the pattern).
    pub fn frame_count(&self) -> usize {
        self.frames.len()
    }

    /// The frame shown at `time` (the video loops), RGBA, top row first: a decoded frame
    /// borrowed, or the pattern drawn for it.
    pub fn frame_at(&self, time: f64) -> std::borrow::Cow<'_, [u8]> {
        let k = (time.max(0.0) * self.fps) as usize;
        if self.frames.is_empty() {
            return pattern(self.size, k as f64 / self.fps).into();
        }
        self.frames[k % self.frames.len()].as_slice().into()
    }
}

/// The generated pattern at `time`: colour bars drifting right, a bright disc circling.
fn pattern([w, h]: [u32; 2], time: f64) -> Vec<u8> {
    let mut px = Vec::with_capacity((w * h * 4) as usize);
    let (cx, cy) = (
        0.5 + 0.3 * (time * 1.3).cos(),
        0.5 + 0.3 * (time * 1.3).sin(),
    );
    for y in 0..h {
        for x in 0..w {
            let (u, v) = (f64::from(x) / f64::from(w), f64::from(y) / f64::from(h));
            let bar = ((u * 8.0 + time * 0.5).floor() as i64).rem_euclid(6) as f64;
            let base = [
                bar / 5.0,
                1.0 - bar / 5.0,
                0.5 + 0.5 * (v * 6.0 + time).sin(),
            ];
            let disc = (((u - cx) * 16.0 / 9.0).hypot(v - cy) < 0.12) as u8 as f64;
            for c in base {
                px.push(((c * (1.0 - disc) + disc) * 255.0) as u8);
            }
            px.push(255);
        }
    }
    px
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pattern_moves_and_is_the_same_every_time() {
        let v = Video::load(&VideoSource::Pattern).expect("pattern");
        assert_eq!(v.frame_at(1.0), v.frame_at(1.0));
        assert_ne!(v.frame_at(0.0), v.frame_at(1.0), "it moves");
        assert_eq!(v.frame_at(0.5).len(), (160 * 90 * 4) as usize);
    }
}
