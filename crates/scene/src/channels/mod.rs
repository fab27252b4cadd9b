//! The channels and passes every dialect's programs read, GL-free: what a channel holds
//! (a buffer, a picture, a cubemap, a volume, music, a video, the keyboard), how it is
//! filtered and wrapped, and the sources behind each kind. A Shadertoy project, a VS Code
//! file's directives and a glslCanvas file's buffers all describe their passes in these.

pub mod audio;
mod audio_decode;
mod channel;
pub mod cube_image;
pub mod cubemap;
pub mod date;
pub mod keyboard;
pub mod playhead;
pub mod video;
pub mod volume;

use std::path::PathBuf;

use marchlab_shader::Assembled;

pub use channel::{buffer_index, Channel, Filter, Wrap, BUFFERS, CUBE_A, PASSES};

/// One buffer pass, ready to compile.
#[derive(Clone, Debug)]
pub struct PassAssembly {
    /// Index in `PASSES` (0..3 = A..D, `CUBE_A` the cube pass).
    pub buffer: usize,
    /// Its file.
    pub file: PathBuf,
    /// Source and map.
    pub assembled: Assembled,
    /// `iChannel0..3`.
    pub channels: [Option<Channel>; 4],
}
