//! A JACK server of its own for tests and benchmarks: `jackd` with the dummy backend (no
//! sound hardware, no realtime), under a name no other run uses, stopped when dropped.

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
    /// Start one named `name` and wait until a client can open on it (at most 20 s).
    pub fn start(name: &str) -> Result<Self, String> {
        let child = Command::new("jackd")
            .args([
                "-n",
                name,
                "--no-realtime",
                "-d",
                "dummy",
                "-r",
                "48000",
                "-p",
                "256",
            ])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| {
                format!("cannot start jackd ({e}); install JACK's server (Debian: jackd2)")
            })?;
        let mut server = Self {
            name: name.to_string(),
            child,
        };
        let until = Instant::now() + Duration::from_secs(20);
        loop {
            if Client::output("marchlab-probe", Some(name)).is_ok() {
                return Ok(server);
            }
            if let Ok(Some(status)) = server.child.try_wait() {
                return Err(format!("jackd -n {name} exited at start ({status})"));
            }
            if Instant::now() > until {
                return Err(format!("jackd -n {name} did not take clients within 20 s"));
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// Stop it (as a server that goes away), waiting until it has exited.
    pub fn stop(&mut self) {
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

impl Drop for DummyServer {
    fn drop(&mut self) {
        self.stop();
    }
}
