//! A glslCanvas / glslViewer file's buffers as passes: the same file assembled once more
//! per buffer with its define (`BUFFER_0`, `DOUBLE_BUFFER_0`) before it, drawing into buffer
//! slots A..D at the output's size, every program reading every buffer through its sampler
//! (`u_buffer0`, `u_doubleBuffer0`), nearest and clamped as glslCanvas makes them.

use std::path::Path;

use marchlab_shader::dialects::canvas_buffers::{canvas_buffers, BufferKind};
use marchlab_shader::{assemble_traced, AssembleOptions, Reads};

use crate::channels::{Channel, Filter, PassAssembly, Wrap};
use crate::dialects::slots::{Slots, SLOTS};
use crate::error::ProjectError;
use crate::error::SceneError;

/// The passes `text` (the file at `entry`) asks for; None when it asks for none. `opts` are
/// the main program's: each pass adds its define to them.
pub(crate) fn canvas_passes(
    entry: &Path,
    text: &str,
    opts: &AssembleOptions,
    reads: &mut Reads,
) -> Result<Option<Slots>, SceneError> {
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
    let mut out = Slots {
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
