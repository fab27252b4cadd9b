//! A JACK client with one port: a MIDI input handing each event to a callback on JACK's
//! process thread; an audio input handing each cycle's samples on the same way; a MIDI
//! output writing queued messages and, for tests and benchmarks, a MIDI clock at exact
//! frames; or an audio output playing queued samples or a tone (what a microphone would
//! hear, for tests and benchmarks).

use std::collections::VecDeque;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use super::api::{
    api, Api, AUDIO_TYPE, MIDI_TYPE, NO_START_SERVER, PORT_IS_INPUT, PORT_IS_OUTPUT, SERVER_NAME,
};
use super::process::{on_shutdown, process};

/// What an input hands on: the bytes of one event and when it came.
pub type OnEvent = Box<dyn FnMut(&[u8], Instant) + Send>;

/// What an audio input hands on: one cycle's samples, at the server's rate.
pub type OnSamples = Box<dyn FnMut(&[f32]) + Send>;

/// What an output writes from its next cycle on: MIDI messages and a clock it generates,
/// or audio samples and a tone under them.
#[derive(Default)]
pub(super) struct OutQueue {
    pub(super) pending: VecDeque<Vec<u8>>,
    /// Frames between clock ticks, the frame of the next tick, and the ticks left.
    pub(super) clock: Option<(f64, f64, u64)>,
    pub(super) samples: VecDeque<f32>,
    /// Hz, amplitude and phase (cycles) of a tone played where no samples are queued.
    pub(super) tone: Option<(f64, f32, f64)>,
}

pub(super) enum Role {
    In(OnEvent),
    AudioIn(OnSamples),
    Out(Arc<Mutex<OutQueue>>),
    AudioOut(Arc<Mutex<OutQueue>>),
}

/// What the process callback reads: shared with JACK's thread for the client's life.
pub(super) struct Callback {
    pub(super) api: Arc<Api>,
    pub(super) port: *mut c_void,
    pub(super) rate: f64,
    pub(super) role: Mutex<Role>,
    pub(super) dead: Arc<AtomicBool>,
}

/// An open JACK client with one port.
pub struct Client {
    api: Arc<Api>,
    client: *mut c_void,
    /// The port's full name (`client:port`).
    pub port_name: String,
    queue: Option<Arc<Mutex<OutQueue>>>,
    dead: Arc<AtomicBool>,
    // Freed after the client is closed (JACK's thread reads it until then).
    callback: *mut Callback,
}

// The handle is JACK's: its calls are thread-safe; the callback's state is behind a mutex.
unsafe impl Send for Client {}

impl Client {
    /// A client named `name` on the server `server` (`None`: JACK's default, or
    /// `$JACK_DEFAULT_SERVER`) with a MIDI input; each event goes to `on_event`.
    pub fn input(name: &str, server: Option<&str>, on_event: OnEvent) -> Result<Self, String> {
        Self::open(name, server, Role::In(on_event))
    }

    /// A client named `name` with an audio input; each cycle's samples go to `on_samples`
    /// on JACK's process thread (keep it short: the whole server waits for it).
    pub fn audio_input(
        name: &str,
        server: Option<&str>,
        on_samples: OnSamples,
    ) -> Result<Self, String> {
        Self::open(name, server, Role::AudioIn(on_samples))
    }

    /// A client with a MIDI output (for tests and benchmarks: what a controller sends).
    pub fn output(name: &str, server: Option<&str>) -> Result<Self, String> {
        Self::open(name, server, Role::Out(Arc::default()))
    }

    /// A client with an audio output (for tests and benchmarks: what a microphone hears).
    pub fn audio_output(name: &str, server: Option<&str>) -> Result<Self, String> {
        Self::open(name, server, Role::AudioOut(Arc::default()))
    }

    fn open(name: &str, server: Option<&str>, role: Role) -> Result<Self, String> {
        let api = api()?;
        let cname = CString::new(name).map_err(|e| e.to_string())?;
        let cserver = server
            .map(CString::new)
            .transpose()
            .map_err(|e| e.to_string())?;
        let mut status: c_int = 0;
        // SAFETY: names outlive the call; the server name is passed only with its option.
        let client = unsafe {
            match &cserver {
                Some(s) => (api.client_open)(
                    cname.as_ptr(),
                    NO_START_SERVER | SERVER_NAME,
                    &mut status,
                    s.as_ptr(),
                ),
                None => (api.client_open)(cname.as_ptr(), NO_START_SERVER, &mut status),
            }
        };
        if client.is_null() {
            return Err(format!(
                "no JACK server running{} (status {status:#x}); start one (jackd -d alsa, or jackd -d dummy without sound hardware)",
                server.map(|s| format!(" named `{s}`")).unwrap_or_default()
            ));
        }
        let (flags, port, kind) = match role {
            Role::In(_) => (PORT_IS_INPUT, c"midi_in", MIDI_TYPE),
            Role::AudioIn(_) => (PORT_IS_INPUT, c"audio_in", AUDIO_TYPE),
            Role::Out(_) => (PORT_IS_OUTPUT, c"midi_out", MIDI_TYPE),
            Role::AudioOut(_) => (PORT_IS_OUTPUT, c"audio_out", AUDIO_TYPE),
        };
        let close = |why: String| {
            // SAFETY: the client was opened above and is not used after this.
            unsafe { (api.client_close)(client) };
            Err(why)
        };
        // SAFETY: the client is open; the names are NUL-terminated.
        let port = unsafe { (api.port_register)(client, port.as_ptr(), kind.as_ptr(), flags, 0) };
        if port.is_null() {
            return close("JACK refused the port".into());
        }
        // SAFETY: the port belongs to the open client.
        let port_name = unsafe { text((api.port_name)(port)) };
        let queue = match &role {
            Role::Out(q) | Role::AudioOut(q) => Some(q.clone()),
            Role::In(_) | Role::AudioIn(_) => None,
        };
        let dead = Arc::new(AtomicBool::new(false));
        let callback = Box::into_raw(Box::new(Callback {
            api: api.clone(),
            port,
            // SAFETY: the client is open.
            rate: f64::from(unsafe { (api.sample_rate)(client) }.max(1)),
            role: Mutex::new(role),
            dead: dead.clone(),
        }));
        // SAFETY: `callback` stays valid until the client is closed (Drop closes first).
        let code = unsafe {
            (api.on_shutdown)(client, on_shutdown, callback.cast());
            let code = (api.set_process)(client, process, callback.cast());
            if code == 0 {
                (api.activate)(client)
            } else {
                code
            }
        };
        let this = Self {
            api,
            client,
            port_name,
            queue,
            dead,
            callback,
        };
        if code != 0 {
            return Err(format!("JACK would not start the client (code {code})"));
        }
        Ok(this)
    }

    /// Whether the server has gone away (the client is then useless).
    pub fn is_dead(&self) -> bool {
        self.dead.load(Ordering::Relaxed)
    }

    /// The server's MIDI ports that send (`outputs`) or receive, by full name.
    pub fn ports(&self, outputs: bool) -> Vec<String> {
        self.ports_of(MIDI_TYPE, outputs)
    }

    /// The server's audio ports that send (`outputs`: what an input can listen to) or
    /// receive, by full name.
    pub fn audio_ports(&self, outputs: bool) -> Vec<String> {
        self.ports_of(AUDIO_TYPE, outputs)
    }

    fn ports_of(&self, kind: &CStr, outputs: bool) -> Vec<String> {
        let flags = if outputs {
            PORT_IS_OUTPUT
        } else {
            PORT_IS_INPUT
        };
        // SAFETY: the client is open; the list is freed with jack_free as documented.
        unsafe {
            let list = (self.api.get_ports)(self.client, std::ptr::null(), kind.as_ptr(), flags);
            if list.is_null() {
                return Vec::new();
            }
            let mut out = Vec::new();
            let mut i = 0;
            while !(*list.add(i)).is_null() {
                out.push(text(*list.add(i)));
                i += 1;
            }
            (self.api.free)(list.cast());
            out
        }
    }

    /// Connect `from` to `to` (full port names); connected already counts as done.
    pub fn connect(&self, from: &str, to: &str) -> Result<(), String> {
        let (a, b) = (
            CString::new(from).map_err(|e| e.to_string())?,
            CString::new(to).map_err(|e| e.to_string())?,
        );
        // SAFETY: the client is open; the names outlive the call.
        let code = unsafe { (self.api.connect)(self.client, a.as_ptr(), b.as_ptr()) };
        const EEXIST: c_int = 17;
        match code {
            0 | EEXIST => Ok(()),
            c => Err(format!("JACK could not connect {from} to {to} (code {c})")),
        }
    }

    /// An output's messages for its next cycle.
    pub fn send(&self, bytes: &[u8]) {
        if let Some(q) = &self.queue {
            if let Ok(mut q) = q.lock() {
                q.pending.push_back(bytes.to_vec());
            }
        }
    }

    /// An output sends `ticks` MIDI clock ticks at `bpm` (24 a quarter), each at its exact
    /// frame, starting at its next cycle.
    pub fn send_clock(&self, bpm: f64, ticks: u64) {
        // SAFETY: the callback lives as long as the client.
        let rate = unsafe { (*self.callback).rate };
        if let Some(q) = &self.queue {
            if let Ok(mut q) = q.lock() {
                q.clock = Some((rate * 60.0 / (bpm * 24.0), 0.0, ticks));
            }
        }
    }

    /// An audio output plays `samples` (at the server's rate) from its next cycle, before
    /// its tone.
    pub fn play(&self, samples: &[f32]) {
        if let Some(Ok(mut q)) = self.queue.as_ref().map(|q| q.lock()) {
            q.samples.extend(samples);
        }
    }

    /// An audio output plays a sine of `hz` at `amplitude` where nothing is queued
    /// (`None`: silence).
    pub fn tone(&self, tone: Option<(f64, f32)>) {
        if let Some(Ok(mut q)) = self.queue.as_ref().map(|q| q.lock()) {
            q.tone = tone.map(|(hz, amp)| (hz, amp, 0.0));
        }
    }

    /// The server's sample rate.
    pub fn rate(&self) -> f64 {
        // SAFETY: the callback lives as long as the client.
        unsafe { (*self.callback).rate }
    }

    /// Whether an output has written everything it was given.
    pub fn sent(&self) -> bool {
        self.queue.as_ref().is_none_or(|q| {
            q.lock()
                .map(|q| q.pending.is_empty() && q.clock.is_none() && q.samples.is_empty())
                .unwrap_or(true)
        })
    }

    /// Wait until an output has written what it was given (at most `limit`).
    pub fn flush(&self, limit: Duration) -> bool {
        let until = Instant::now() + limit;
        while !self.sent() {
            if Instant::now() > until || self.is_dead() {
                return false;
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        true
    }
}

/// The MIDI sources (ports that send) on the server (`None`: the default), for
/// `marchlab devices`; the error says why there are none.
pub fn midi_sources(server: Option<&str>) -> Result<Vec<String>, String> {
    let probe = Client::input("marchlab-devices", server, Box::new(|_, _| {}))?;
    Ok(probe.ports(true))
}

/// The audio sources (ports that send: capture ports, other programs' outputs) on the
/// server, for `marchlab devices`; the error says why there are none.
pub fn audio_sources(server: Option<&str>) -> Result<Vec<String>, String> {
    let probe = Client::input("marchlab-devices", server, Box::new(|_, _| {}))?;
    Ok(probe.audio_ports(true))
}

impl Drop for Client {
    fn drop(&mut self) {
        // SAFETY: closing stops JACK's thread; only then is the callback's state freed.
        unsafe {
            (self.api.client_close)(self.client);
            drop(Box::from_raw(self.callback));
        }
    }
}

/// # Safety
/// `p` is null or a NUL-terminated string.
unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the caller's promise.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}
