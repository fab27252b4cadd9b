//! Sound in: a capture device read on its own thread ([`capture`]) and analysed once a
//! frame ([`analysis`]).

pub mod analysis;
pub mod capture;
