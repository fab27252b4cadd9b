//! A glslCanvas / glslViewer file's buffers as passes: the same file assembled once more
//! per buffer with its define (`BUFFER_0`, `DOUBLE_BUFFER_0`) before it, drawing into buffer
//! slots A..D at the output's size, every program reading every buffer through its sampler
//! (`u_buffer0`, `u_doubleBuffer0`), nearest and clamped as glslCanvas makes them.

use std::path::Path;

use marchlab_shader::canvas_buffers::{canvas_buffers, BufferKind};
use marchlab_shader::{assemble_traced, AssembleOptions, Reads};

use crate::scene::SceneError;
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
        out.passes.push(PassAssembly {
            buffer: slot,
            file: entry.to_path_buf(),
            assembled: assembled?,
            channels: out.channels.clone(),
        });
    }
    Ok(Some(out))
}
