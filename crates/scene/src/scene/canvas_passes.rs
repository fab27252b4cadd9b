//! A glslCanvas / glslViewer file's buffers as passes: the same file assembled once more
//! per buffer with its define (`BUFFER_0`, `DOUBLE_BUFFER_0`) before it, drawing into buffer
//! slots A..D at the output's size, every program reading every buffer through its sampler
//! (`u_buffer0`, `u_doubleBuffer0`), nearest and clamped as glslCanvas makes them. A video
//! bound to a sampler of a glslCanvas or ISF file takes a slot too: the frame at scene time,
//! linear, clamped, top row at v = 1 (as both hosts upload a picture).

use std::path::Path;

use marchlab_shader::canvas_buffers::{canvas_buffers, BufferKind};
use marchlab_shader::{assemble_traced, AssembleOptions, Reads};

use crate::scene::SceneError;
use crate::shadertoy::video::VideoSource;
use crate::shadertoy::{Channel, Filter, PassAssembly, ProjectError, Wrap};

/// Buffer slots the renderer has (Shadertoy's A..D).
const SLOTS: usize = 4;

/// The passes and what every program binds.
#[derive(Default)]
pub(super) struct CanvasPasses {
    /// One per buffer, in the order the host draws them.
    pub passes: Vec<PassAssembly>,
    /// Slot k's buffer, for the main program (and each pass).
    pub channels: [Option<Channel>; 4],
    /// Slot k's sampler name.
    pub names: [String; 4],
    /// Slot k is read as the last frame left it by every program (glslCanvas's timing).
    pub late: [bool; 4],
}

/// The passes `text` (the file at `entry`) asks for; None when it asks for none. `opts` are
/// the main program's: each pass adds its define to them.
pub(super) fn canvas_passes(
    entry: &Path,
    text: &str,
    opts: &AssembleOptions,
    reads: &mut Reads,
) -> Result<Option<CanvasPasses>, SceneError> {
    let buffers = canvas_buffers(text);
    if buffers.is_empty() {
        return Ok(None);
    }
    if let Some(extra) = buffers.get(SLOTS) {
        return Err(ProjectError::Syntax {
            file: entry.to_path_buf(),
            line: extra.line,
            message: format!(
                "`{}` is buffer {} of this file; marchlab draws at most {SLOTS} buffers (BUFFER_N and DOUBLE_BUFFER_N together): merge two of them",
                extra.define(),
                SLOTS + 1
            ),
        }
        .into());
    }
    let mut out = CanvasPasses {
        names: std::array::from_fn(|k| format!("iChannel{k}")),
        ..Default::default()
    };
    for (slot, b) in buffers.iter().enumerate() {
        out.channels[slot] = Some(Channel::Buffer {
            index: slot,
            filter: Filter::Nearest,
            wrap: Wrap::Clamp,
        });
        out.names[slot] = b.sampler();
        out.late[slot] = b.kind == BufferKind::Buffer;
    }
    for (slot, b) in buffers.iter().enumerate() {
        let mut pass_opts = opts.clone();
        pass_opts.defines.push((b.define(), String::new()));
        let (assembled, pass_reads) = assemble_traced(entry, &pass_opts);
        reads.merge(pass_reads);
        let assembled = assembled?;
        let active = marchlab_shader::preprocess::active_lines(&assembled.source);
        if !marchlab_shader::glsl_scan::defines_fn(&active, "main") {
            return Err(ProjectError::Syntax {
                file: entry.to_path_buf(),
                line: b.line,
                message: format!(
                    "with `#define {}` the file has no `void main()`: the host draws it that way into `{}`; give that branch a main",
                    b.define(),
                    b.sampler()
                ),
            }
            .into());
        }
        out.passes.push(PassAssembly {
            buffer: slot,
            file: entry.to_path_buf(),
            assembled,
            channels: out.channels.clone(),
        });
    }
    Ok(Some(out))
}

/// Whether `path` is a video by its extension (what ffmpeg decodes for the video channel).
pub(super) fn is_video(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| {
        ["mp4", "webm", "mkv", "mov", "m4v", "ogv", "avi"]
            .contains(&e.to_ascii_lowercase().as_str())
    })
}

impl CanvasPasses {
    /// Bind the videos among `textures` (sampler → file) to free slots, for the main program
    /// and every buffer pass; the pictures are returned for the texture path.
    pub(super) fn bind_videos(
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
