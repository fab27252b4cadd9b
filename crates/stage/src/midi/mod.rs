//! MIDI: messages parsed from bytes ([`message`]), what they move ([`map`]: bindings, learn,
//! 14-bit pairs), and the JACK input kept connected ([`input`]).

pub mod input;
pub mod map;
pub mod message;
