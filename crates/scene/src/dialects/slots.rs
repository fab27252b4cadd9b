//! The buffer slots A..D a file's program reads: its home's buffer passes first, then a
//! video bound to one of its samplers (a glslCanvas or ISF file's): the frame at scene
//! time, linear, clamped, top row at v = 1, as both hosts upload a picture.

use std::path::Path;

use crate::channels::video::VideoSource;
use crate::channels::{Channel, Filter, PassAssembly, Wrap};
use crate::error::{ProjectError, SceneError};

/// Buffer slots the renderer has (Shadertoy's A..D).
pub(crate) const SLOTS: usize = 4;

/// The passes and what every program binds.
#[derive(Default)]
pub(crate) struct Slots {
    /// One per buffer, in the order the host draws them.
    pub passes: Vec<PassAssembly>,
    /// Slot k's buffer, for the main program (and each pass).
    pub channels: [Option<Channel>; 4],
    /// Slot k's sampler name.
    pub names: [String; 4],
    /// Slot k is read as the last frame left it by every program (glslCanvas's timing).
    pub late: [bool; 4],
}

/// Whether `path` is a video by its extension (what ffmpeg decodes for the video channel).
pub(crate) fn is_video(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| {
        ["mp4", "webm", "mkv", "mov", "m4v", "ogv", "avi"]
            .contains(&e.to_ascii_lowercase().as_str())
    })
}

impl Slots {
    /// Bind the videos among `textures` (sampler → file) to free slots, for the main program
    /// and every buffer pass; the pictures are returned for the texture path.
    pub(crate) fn bind_videos(
        &mut self,
        entry: &Path,
        textures: Vec<(String, std::path::PathBuf)>,
    ) -> Result<Vec<(String, std::path::PathBuf)>, SceneError> {
        let (videos, pictures): (Vec<_>, Vec<_>) =
            textures.into_iter().partition(|(_, p)| is_video(p));
        for (name, file) in videos {
            let Some(slot) = self.channels.iter().position(Option::is_none) else {
                return Err(ProjectError::Syntax {
                    file: entry.to_path_buf(),
                    line: 1,
                    message: format!(
                        "`{name}` reads the video {}: marchlab binds at most {SLOTS} buffers and videos to a file together; use a picture or fewer buffers",
                        marchlab_shader::display_path(&file)
                    ),
                }
                .into());
            };
            let channel = Channel::Video {
                source: VideoSource::File(file),
                filter: Filter::Linear,
                wrap: Wrap::Clamp,
                vflip: true,
                stand_in_for: None,
            };
            for p in &mut self.passes {
                p.channels[slot] = Some(channel.clone());
            }
            self.channels[slot] = Some(channel);
            self.names[slot] = name;
        }
        Ok(pictures)
    }
}
