//! Sound in read from JACK directly (`--audio-in jack:PORT`): a client with one audio input
//! whose process callback appends each cycle's samples to the ring, so an onset reaches the
//! analysis one JACK cycle after it was played — where ALSA's JACK plugin adds a capture
//! period and its rate converter on top. A thread looks four times a second: the source
//! port is connected when it appears; one that disappears, or a server that goes away, is
//! one log line and silence until it comes back.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use super::capture::{say, Shared, KEPT};
use crate::jack::Client;

/// How often the thread looks at the server and the source.
const LOOK_EVERY: Duration = Duration::from_millis(250);

/// Read the JACK port `source` (`""`: none; the input waits to be connected by hand)
/// until stopped.
pub(super) fn run(source: &str, shared: &Arc<Mutex<Shared>>, stop: &AtomicBool) {
    let mut client: Option<Client> = None;
    let mut problem: Option<String> = None;
    let mut look = Look::default();
    while !stop.load(Ordering::Relaxed) {
        if client.as_ref().is_some_and(Client::is_dead) {
            say(
                shared,
                "audio-in: the JACK server went away; the sound in reads silence until it returns"
                    .into(),
            );
            client = None;
            look = Look::default();
            close(shared);
        }
        if client.is_none() {
            match open(shared) {
                Ok(c) => {
                    problem = None;
                    client = Some(c);
                }
                Err(e) => {
                    if problem.as_deref() != Some(e.as_str()) {
                        say(shared, format!("audio-in: {e}; the sound in reads silence (give another with --audio-in NAME; `marchlab devices` lists them)"));
                    }
                    problem = Some(e);
                }
            }
        }
        if let Some(c) = &client {
            follow(c, source, &mut look, shared);
        }
        std::thread::sleep(LOOK_EVERY);
    }
}

/// Open the input; its samples go to the ring from JACK's thread.
fn open(shared: &Arc<Mutex<Shared>>) -> Result<Client, String> {
    let ring = shared.clone();
    let mut held: Vec<f32> = Vec::new();
    let c = Client::audio_input(
        "marchlab-audio",
        None,
        Box::new(move |x: &[f32]| {
            // Never wait on JACK's thread: a cycle that finds the ring taken keeps its
            // samples for the next (at most a ring's worth). Only what the source played
            // counts as captured: nothing while it is not connected.
            held.extend_from_slice(x);
            if let Ok(mut s) = ring.try_lock() {
                if s.open {
                    s.push(held.drain(..));
                } else {
                    held.clear();
                }
            } else {
                let excess = held.len().saturating_sub(KEPT);
                held.drain(..excess);
            }
        }),
    )?;
    if let Ok(mut s) = shared.lock() {
        s.rate = c.rate();
    }
    say(
        shared,
        format!(
            "audio-in: capturing from JACK at {} Hz into {}",
            c.rate(),
            c.port_name
        ),
    );
    Ok(c)
}

/// What the thread knows of the source between looks.
#[derive(Default)]
struct Look {
    connected: bool,
    missing_said: bool,
}

/// Connect `source` when it is there; say once when it is not, and when it goes.
fn follow(c: &Client, source: &str, look: &mut Look, shared: &Mutex<Shared>) {
    if source.is_empty() {
        set_open(shared, true);
        return;
    }
    let there = c.audio_ports(true).iter().any(|p| p == source);
    match (look.connected, there) {
        (false, true) => match c.connect(source, &c.port_name) {
            Ok(()) => {
                say(shared, format!("audio-in: listening to JACK {source}"));
                set_open(shared, true);
                *look = Look {
                    connected: true,
                    missing_said: false,
                };
            }
            Err(e) if !look.missing_said => {
                say(shared, format!("audio-in: {e}; trying again"));
                look.missing_said = true;
            }
            Err(_) => {}
        },
        (true, false) => {
            say(shared, format!("audio-in: JACK {source} went away; the sound in reads silence until it returns"));
            close(shared);
            look.connected = false;
        }
        (false, false) if !look.missing_said => {
            say(shared, format!("audio-in: no JACK port {source}; the sound in reads silence until it appears (`marchlab devices` lists them)"));
            look.missing_said = true;
        }
        _ => {}
    }
}

fn set_open(shared: &Mutex<Shared>, open: bool) {
    if let Ok(mut s) = shared.lock() {
        s.open = open;
    }
}

/// Closed: the ring is emptied, so the analysis reads silence.
fn close(shared: &Mutex<Shared>) {
    if let Ok(mut s) = shared.lock() {
        s.open = false;
        s.samples.clear();
    }
}
