//! Every file marchlab writes goes through [`Staged`]: the bytes go to a hidden part file
//! beside the asked one (`.NAME.PID.part.EXT`, same folder so the rename is atomic) and are
//! renamed over the asked name only when whole. A full disk, an encoder error or an
//! interrupt leaves the old file as it was; part files are removed on drop, on SIGINT /
//! SIGTERM ([`install_interrupt_cleanup`]) and, when a process died before it could, by the
//! next write into the same folder ([`remove_stale_parts`]).

mod error;
mod parts;
mod set;
mod staged;

pub use error::OutputError;
pub use parts::{install_interrupt_cleanup, part_path, remove_stale_parts};
pub use set::{write_set, Replaced};
pub use staged::{write, Staged};
