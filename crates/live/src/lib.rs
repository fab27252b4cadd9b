//! The live loop, GL-free: the reload state machine ([`live`]), the directory watcher
//! ([`watch`]), the build queue and editors' save patterns. Every race is a unit test that
//! drives these types step by step on real files.

#![warn(missing_docs)]

pub mod build_queue;
pub mod live;
pub mod watch;
