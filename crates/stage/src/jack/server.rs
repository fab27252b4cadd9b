//! A JACK server of its own for tests and benchmarks: `jackd` with the dummy backend (no
//! sound hardware, no realtime), stopped when dropped.
//!
//! Its name is the caller's, the same in every run: jackd's registry in /dev/shm has room for
//! 8 servers, and a server that had to be killed (one that did not stop on SIGTERM) stays in it
//! until a server of the same name starts and reclaims its slot. Names made unique per run
//! (a process id) filled the registry over repeated test runs. A name held by a live server
//! (another run at the same moment) is retried as `NAME-2`, `NAME-3`, `NAME-4`.

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::jack::Client;

/// A running `jackd -d dummy`.
pub struct DummyServer {
    /// Its name (for `JACK_DEFAULT_SERVER` or a client's server).
    pub name: String,
    child: Child,
}

impl DummyServer {
    /// Start one named `name` for a test (48 kHz, 2048-frame cycles: a cycle of 43 ms gives a
    /// client starved by a loaded machine room to finish it, so what it sends is not dropped)
    /// and wait until a client can open on it (at most 20 s).
    pub fn start(name: &str) -> Result<Self, String> {
        Self::start_with_period(name, 2048)
    }

    /// [`Self::start`] with cycles of `period` frames.
    pub fn start_with_period(name: &str, period: u32) -> Result<Self, String> {
        let mut taken = Vec::new();
        for candidate in
            std::iter::once(name.to_string()).chain((2..=4).map(|n| format!("{name}-{n}")))
        {
            match Self::start_named(&candidate, period) {
                Err(Start::Taken) => taken.push(candidate),
                Err(Start::Failed(why)) => return Err(why),
                Ok(server) => return Ok(server),
            }
        }
        Err(format!(
            "every JACK server name tried is held by a running server: {}",
            taken.join(", ")
        ))
    }

    /// The process id of its `jackd`.
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    fn start_named(name: &str, period: u32) -> Result<Self, Start> {
        // A client that opens on the name before ours runs would take another run's server
        // for ours.
        if Client::output("marchlab-probe", Some(name)).is_ok() {
            return Err(Start::Taken);
        }
        let period = period.to_string();
        // Its words, for the error when it does not start ("Too many servers already active":
        // jackd keeps a registry in /dev/shm that servers killed with SIGKILL stay in).
        let log = std::env::temp_dir().join(format!("marchlab-jackd-{name}.log"));
        let stderr = std::fs::File::create(&log).map_or(Stdio::null(), Stdio::from);
        let child = Command::new("jackd")
            .args([
                "-n",
                name,
                // Without realtime scheduling a client's cycle can be late on a loaded
                // machine (llvmpipe takes every core): jackd then runs the cycle without it,
                // and what it sent in that cycle is lost (bench-latency counts such events).
                // A longer timeout keeps a starved client from being dropped for good.
                // (`--sync` waits for a late client instead; in a run here a client's
                // jack_client_close then hung after another client was killed.)
                "--no-realtime",
                "-t",
                "10000",
                "-d",
                "dummy",
                "-r",
                "48000",
                "-p",
                &period,
            ])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(stderr)
            .spawn()
            .map_err(|e| {
                Start::Failed(format!(
                    "cannot start jackd ({e}); install JACK's server (Debian: jackd2)"
                ))
            })?;
        let mut server = Self {
            name: name.to_string(),
            child,
        };
        let until = Instant::now() + Duration::from_secs(20);
        loop {
            if Client::output("marchlab-probe", Some(name)).is_ok() {
                let _ = std::fs::remove_file(&log);
                return Ok(server);
            }
            if let Ok(Some(status)) = server.child.try_wait() {
                let said = std::fs::read_to_string(&log).unwrap_or_default();
                let _ = std::fs::remove_file(&log);
                let said: Vec<&str> = said
                    .lines()
                    .filter(|l| {
                        !l.is_empty()
                            && !l.starts_with("Copyright")
                            && !l.contains("WARRANTY")
                            && !l.contains("free software")
                            && !l.contains("COPYING")
                    })
                    .collect();
                if said.iter().any(|l| l.contains("server already active")) {
                    return Err(Start::Taken);
                }
                return Err(Start::Failed(format!(
                    "jackd -n {name} exited at start ({status}): {}",
                    said.join("; ")
                )));
            }
            if Instant::now() > until {
                return Err(Start::Failed(format!(
                    "jackd -n {name} did not take clients within 20 s"
                )));
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// Stop it (as a server that goes away), waiting until it has exited.
    pub fn stop(&mut self) {
        if let Ok(Some(_)) = self.child.try_wait() {
            return;
        }
        // SIGTERM lets jackd tell its clients and clean up its files.
        let _ = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status();
        let until = Instant::now() + Duration::from_secs(5);
        while Instant::now() < until {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Why one name did not start.
enum Start {
    /// A live server holds the name.
    Taken,
    /// Anything else, in jackd's words.
    Failed(String),
}

impl Drop for DummyServer {
    fn drop(&mut self) {
        self.stop();
    }
}
