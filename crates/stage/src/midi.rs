//! MIDI messages.
