//! MIDI: messages parsed from bytes ([`message`]), what they move ([`map`]: bindings, learn,
//! 14-bit pairs), and JACK's MIDI loaded at run time ([`jack`], kept connected by
//! [`input`]).

pub mod input;
pub mod jack;
pub mod map;
pub mod message;
pub mod server;
