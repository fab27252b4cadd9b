//! What a pass's channels read: the types every dialect's passes speak (a Shadertoy
//! project's settings, a VS Code file's directives, a glslCanvas file's buffers).

use std::path::PathBuf;

/// Buffer pass names in run order.
pub const BUFFERS: [&str; 4] = ["buffer_a", "buffer_b", "buffer_c", "buffer_d"];

/// Every pass before the image, in run order: the buffers, then Cube A (Shadertoy's order).
pub const PASSES: [&str; 5] = ["buffer_a", "buffer_b", "buffer_c", "buffer_d", "cube_a"];

/// The Cube A pass's index in [`PASSES`] (a pass's `buffer` field holds it).
pub const CUBE_A: usize = 4;

/// Texture filtering of a channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Filter {
    /// Nearest texel.
    Nearest,
    /// Bilinear.
    #[default]
    Linear,
    /// Trilinear with mipmaps (images; buffers sample linearly).
    Mipmap,
}

/// Texture wrapping of a channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Wrap {
    /// Clamp to the edge.
    #[default]
    Clamp,
    /// Repeat.
    Repeat,
}

/// What one `iChannelN` reads.
#[derive(Clone, Debug, PartialEq)]
pub enum Channel {
    /// Buffer 0..3 (A..D).
    Buffer {
        /// Which buffer.
        index: usize,
        /// Filtering.
        filter: Filter,
        /// Wrapping.
        wrap: Wrap,
    },
    /// An image file in the project folder.
    Texture {
        /// The file (inside the project).
        file: PathBuf,
        /// Filtering.
        filter: Filter,
        /// Wrapping.
        wrap: Wrap,
        /// Flip rows so the image's top is at v = 1.
        vflip: bool,
        /// The Shadertoy media a generated texture stands in for (`import-shadertoy --noise`).
        stand_in_for: Option<String>,
    },
    /// Shadertoy's keyboard texture (256x3: down, pressed this frame, toggled).
    Keyboard,
    /// A cubemap (`samplerCube`): the generated sky or six face images.
    Cubemap {
        /// Which faces.
        source: super::cubemap::CubeSource,
        /// Filtering.
        filter: Filter,
        /// The Shadertoy media the generated sky stands in for (`import-shadertoy --noise`).
        stand_in_for: Option<String>,
    },
    /// Shadertoy's 512x2 audio texture (spectrum, waveform) of a music file as it plays.
    Music {
        /// The music file (WAV, MP3, OGG Vorbis, FLAC; inside the project).
        file: PathBuf,
        /// The Shadertoy input a generated signal stands in for (`import-shadertoy --noise`).
        stand_in_for: Option<String>,
    },
    /// The sound in (Shadertoy's microphone input, `mic = true`): the same 512x2 layout as
    /// music, from the capture device as it is heard; silence without one.
    Mic,
    /// A video file decoded through ffmpeg, or the moving generated pattern.
    Video {
        /// Which video.
        source: super::video::VideoSource,
        /// Filtering (no mipmaps).
        filter: Filter,
        /// Wrapping.
        wrap: Wrap,
        /// Flip rows so the frame's top is at v = 1 (Shadertoy's `vflip`).
        vflip: bool,
        /// The Shadertoy input the pattern stands in for (`import-shadertoy --noise`).
        stand_in_for: Option<String>,
    },
    /// A volume (`sampler3D`): one of Shadertoy's noise volumes, or a `.bin` file.
    Volume {
        /// Which volume.
        source: super::volume::VolumeSource,
        /// Filtering.
        filter: Filter,
        /// Wrapping (all three axes).
        wrap: Wrap,
    },
    /// Nothing (`{ missing = "Buffer C" }`): the imported JSON's input named a pass the JSON
    /// does not have; it reads black, as Shadertoy shows such a channel.
    Empty {
        /// What the JSON named.
        was: String,
    },
}

/// Buffer index of a name as Shadertoy and its users write it: `a`, `B`, `buffer_c`,
/// `Buffer D`, `Buf A`, `BufferA`, `Buf-A`.
pub fn buffer_index(name: &str) -> Option<usize> {
    let n: String = name
        .chars()
        .filter(|c| !matches!(c, ' ' | '_' | '-' | '.'))
        .collect::<String>()
        .to_ascii_lowercase();
    let letter = n
        .strip_prefix("buffer")
        .or_else(|| n.strip_prefix("buf"))
        .unwrap_or(&n);
    ["a", "b", "c", "d"].iter().position(|l| *l == letter)
}
