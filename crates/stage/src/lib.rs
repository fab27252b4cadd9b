//! Playing live: what a performer drives the scene with besides the keyboard. GL-free:
//! the tempo clock ([`tempo`]), OSC over UDP ([`osc`]), sound in ([`audio`]: ALSA capture
//! loaded at run time and its analysis) and MIDI messages ([`midi`]). The window applies
//! what these produce; each part is a plain type driven step by step in its tests.

#![cfg_attr(test, allow(clippy::unwrap_used))]

pub mod alsa;
pub mod audio;
pub mod control;
pub mod devices;
pub mod jack;
pub mod midi;
pub mod osc;
pub mod tempo;
