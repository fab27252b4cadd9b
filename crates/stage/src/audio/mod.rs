//! Sound in: a capture device read on its own thread ([`capture`]; a JACK port through
//! [`jack_in`]) and analysed once a frame ([`analysis`]), and as ISF's sound inputs see it
//! ([`isf`]).

pub mod analysis;
pub mod capture;
pub mod isf;
mod jack_in;
