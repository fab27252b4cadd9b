//! OSC over UDP: the packet codec, the listener thread and what each address asks.

pub mod codec;
pub mod route;
pub mod server;
