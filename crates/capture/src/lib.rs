//! Frames out to files, one rule for the CLI and the window: [`capture`] writes stills
//! (PNG with the render parameters in tEXt chunks, or JPEG), [`export`] encodes animations,
//! [`frame_pattern`] checks `%04d` sequence names, [`frames_out`] decides which of these an
//! `--out` path means, and [`sequence`] renders frame k of a sequence through the engine.

pub mod capture;
pub mod export;
pub mod frame_pattern;
pub mod frames_out;
pub mod sequence;
pub mod wav;
