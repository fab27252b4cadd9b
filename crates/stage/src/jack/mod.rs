//! JACK, the userspace audio and MIDI system marchlab reaches MIDI through (and, in tests
//! and benchmarks, what a controller or microphone would send): the library loaded at run
//! time ([`api`]), clients with one port ([`client`]), a private dummy server ([`server`]).

mod api;
pub mod client;
mod process;
pub mod server;

pub use client::{audio_sources, midi_sources, Client};
pub use server::DummyServer;
