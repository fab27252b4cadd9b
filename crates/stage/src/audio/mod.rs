//! Sound in.
