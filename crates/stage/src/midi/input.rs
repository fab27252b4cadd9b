//! The MIDI input the window keeps: a JACK client with one input port, connected to every
//! MIDI source whose name matches (`--midi NAME`; all of them without a name). A thread
//! looks four times a second: a source that appears is connected, one that disappears (a
//! controller unplugged) is a log line and is connected again when it comes back; a server
//! that goes away (or is not there yet) is one log line, and the client is opened again
//! once it is.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::jack::Client;

/// What the console's `midi` answer shows of the input.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Status {
    /// Our input port (`marchlab:midi_in`), while a server is up.
    pub port: Option<String>,
    /// The sources connected to it.
    pub connected: Vec<String>,
    /// Why there is no input, when there is none.
    pub problem: Option<String>,
}

/// Where the input's events go.
type Forward = Arc<dyn Fn(&[u8], Instant) + Send + Sync>;

struct Shared {
    status: Mutex<Status>,
    log: Mutex<Vec<String>>,
    events: AtomicU64,
    stop: AtomicBool,
}

/// A running MIDI input.
pub struct Input {
    shared: Arc<Shared>,
    /// The sources it connects (`None`: every one).
    pub wanted: Option<String>,
    thread: Option<std::thread::JoinHandle<()>>,
}

/// Whether source port `name` is one `wanted` asks for (its full name, or a part of it).
pub fn wants(wanted: Option<&str>, name: &str) -> bool {
    wanted.is_none_or(|w| name == w || name.contains(w))
}

impl Input {
    /// Start the input on the JACK server `server` (`None`: the default, or
    /// `$JACK_DEFAULT_SERVER`); each event's bytes go to `on_event` with when they came.
    pub fn start(
        server: Option<String>,
        wanted: Option<String>,
        on_event: impl Fn(&[u8], Instant) + Send + Sync + 'static,
    ) -> Self {
        let shared = Arc::new(Shared {
            status: Mutex::new(Status::default()),
            log: Mutex::new(Vec::new()),
            events: AtomicU64::new(0),
            stop: AtomicBool::new(false),
        });
        let on_event: Forward = Arc::new(on_event);
        let thread = {
            let (shared, wanted) = (shared.clone(), wanted.clone());
            std::thread::Builder::new()
                .name("midi".into())
                .spawn(move || supervise(&shared, server.as_deref(), wanted.as_deref(), &on_event))
                .ok()
        };
        Self {
            shared,
            wanted,
            thread,
        }
    }

    /// The input's state now.
    pub fn status(&self) -> Status {
        self.shared
            .status
            .lock()
            .map(|s| s.clone())
            .unwrap_or_default()
    }

    /// Events received in all.
    pub fn events(&self) -> u64 {
        self.shared.events.load(Ordering::Relaxed)
    }

    /// Log lines since the last call.
    pub fn take_log(&self) -> Vec<String> {
        self.shared
            .log
            .lock()
            .map(|mut l| std::mem::take(&mut *l))
            .unwrap_or_default()
    }
}

impl Drop for Input {
    fn drop(&mut self) {
        self.shared.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

fn supervise(shared: &Arc<Shared>, server: Option<&str>, wanted: Option<&str>, on_event: &Forward) {
    let log = |line: String| {
        if let Ok(mut l) = shared.log.lock() {
            l.push(line);
        }
    };
    let mut client: Option<Client> = None;
    let mut connected: Vec<String> = Vec::new();
    let mut problem: Option<String> = None;
    let mut missing_said = false;
    while !shared.stop.load(Ordering::Relaxed) {
        if client.as_ref().is_some_and(Client::is_dead) {
            log("midi: the JACK server went away; MIDI comes back when it does".into());
            client = None;
            connected.clear();
        }
        if client.is_none() {
            let (shared2, on_event2) = (shared.clone(), on_event.clone());
            let forward = Box::new(move |bytes: &[u8], at: Instant| {
                shared2.events.fetch_add(1, Ordering::Relaxed);
                on_event2(bytes, at);
            });
            match Client::input("marchlab", server, forward) {
                Ok(c) => {
                    log(format!("midi: input {} on JACK", c.port_name));
                    problem = None;
                    missing_said = false;
                    client = Some(c);
                }
                Err(e) => {
                    if problem.as_deref() != Some(e.as_str()) {
                        log(format!("midi: {e}; MIDI is off until then"));
                    }
                    problem = Some(e);
                }
            }
        }
        if let Some(c) = &client {
            let sources = c.ports(true);
            for gone in connected.iter().filter(|p| !sources.contains(p)) {
                log(format!(
                    "midi: {gone} went away; it is connected again when it comes back"
                ));
            }
            connected.retain(|p| sources.contains(p));
            let new: Vec<String> = sources
                .iter()
                .filter(|s| wants(wanted, s) && !connected.contains(s))
                .cloned()
                .collect();
            for s in new {
                match c.connect(&s, &c.port_name) {
                    Ok(()) => {
                        log(format!("midi: connected {s}"));
                        connected.push(s);
                    }
                    Err(e) => log(format!("midi: {e}")),
                }
            }
            if connected.is_empty() && !missing_said {
                let what = wanted.map_or("any MIDI source".to_string(), |w| {
                    format!("a MIDI source named like `{w}`")
                });
                log(format!(
                    "midi: waiting for {what} (sources now: {})",
                    if sources.is_empty() {
                        "none".to_string()
                    } else {
                        sources.join(", ")
                    }
                ));
                missing_said = true;
            }
        }
        if let Ok(mut s) = shared.status.lock() {
            *s = Status {
                port: client.as_ref().map(|c| c.port_name.clone()),
                connected: connected.clone(),
                problem: problem.clone(),
            };
        }
        std::thread::sleep(Duration::from_millis(250));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sources_are_chosen_by_full_name_or_a_part_of_it() {
        let cases = [
            (
                None,
                "a2j:nanoKONTROL2 [20] (capture): nanoKONTROL2 MIDI 1",
                true,
            ),
            (
                Some("nanoKONTROL2"),
                "a2j:nanoKONTROL2 [20] (capture): nanoKONTROL2 MIDI 1",
                true,
            ),
            (Some("system:midi_capture_1"), "system:midi_capture_1", true),
            (Some("LPD8"), "system:midi_capture_1", false),
        ];
        for (wanted, name, want) in cases {
            assert_eq!(wants(wanted, name), want, "{wanted:?} {name}");
        }
    }
}
