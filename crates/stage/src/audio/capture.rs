//! A capture device read on its own thread into a ring of its latest samples (mixed to
//! mono): an ALSA device, or a JACK port (`jack:PORT`, read by [`super::jack_in`]). A
//! device that cannot be opened, or stops answering, is one log line and the ring reads
//! silence; the thread tries to open it again every second, so a device that comes back is
//! heard again.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::alsa::Pcm;

/// Samples per second an ALSA device is opened at (a JACK port comes at the server's).
pub const RATE: u32 = 44_100;

/// Samples kept (more than one FFT window).
pub(super) const KEPT: usize = 4096;

/// Frames read at a time (about 6 ms).
const BLOCK: usize = 256;

/// How much buffering the device is opened with, the first it accepts. ALSA hands a
/// capture over a period (a quarter of the buffer) at a time, and through a rate converter
/// (ALSA's `plug`) whole periods only: 5 ms periods reach the analysis each 5 ms, where
/// 50 ms of buffering held an onset up to 12 ms longer on its way to the screen; a reading
/// thread that only copies keeps up with them.
const LATENCIES_US: [u32; 4] = [20_000, 15_000, 30_000, 50_000];

/// How far ahead of real time reading may run before it is paced: a device faster than real
/// time (ALSA's file plugin) is held back, while a live device whose clock runs a little
/// fast is read as it delivers (pacing it would keep a backlog of old samples).
const AHEAD: Duration = Duration::from_millis(50);

/// What the capture thread shares with the window.
#[derive(Debug, Default)]
pub struct Shared {
    /// The latest samples, oldest first.
    pub samples: Vec<f32>,
    /// Samples captured in all.
    pub total: u64,
    /// Whether the device is open now.
    pub open: bool,
    /// Samples per second of `samples` (0 until a device opens).
    pub rate: f64,
    /// Lines for the log (opened, lost, why), taken by the window.
    pub log: Vec<String>,
}

/// A running capture.
pub struct Capture {
    /// The device's name.
    pub device: String,
    /// Shared with the thread.
    pub shared: Arc<Mutex<Shared>>,
    stop: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Capture {
    /// Capture from ALSA's `device` (`default`: the system's), or from the JACK port
    /// `jack:PORT` (`jack`: an input nothing is connected to, for connecting by hand).
    pub fn start(device: &str) -> Self {
        let shared = Arc::new(Mutex::new(Shared::default()));
        let stop = Arc::new(AtomicBool::new(false));
        let thread = {
            let (shared, stop, device) = (shared.clone(), stop.clone(), device.to_string());
            std::thread::Builder::new()
                .name("audio-in".into())
                .spawn(move || match jack_port(&device) {
                    Some(port) => super::jack_in::run(port, &shared, &stop),
                    None => run(&device, &shared, &stop),
                })
                .ok()
        };
        Self {
            device: device.to_string(),
            shared,
            stop,
            thread,
        }
    }

    /// The latest samples (up to 4096, oldest first) and the count captured in all.
    pub fn latest(&self) -> (Vec<f32>, u64, bool) {
        match self.shared.lock() {
            Ok(s) => (s.samples.clone(), s.total, s.open),
            Err(_) => (Vec::new(), 0, false),
        }
    }

    /// Samples per second of what [`Self::latest`] returns.
    pub fn rate(&self) -> f64 {
        match self.shared.lock() {
            Ok(s) if s.rate > 0.0 => s.rate,
            _ => f64::from(RATE),
        }
    }

    /// Log lines the thread left.
    pub fn take_log(&self) -> Vec<String> {
        self.shared
            .lock()
            .map(|mut s| std::mem::take(&mut s.log))
            .unwrap_or_default()
    }
}

impl Drop for Capture {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The JACK port a device name asks for: `jack:PORT`, or `jack` alone (`""`: none).
pub fn jack_port(device: &str) -> Option<&str> {
    if device == "jack" {
        Some("")
    } else {
        device.strip_prefix("jack:")
    }
}

pub(super) fn say(shared: &Mutex<Shared>, line: String) {
    if let Ok(mut s) = shared.lock() {
        s.log.push(line);
    }
}

impl Shared {
    /// Keep `mono` as the newest samples (the oldest beyond [`KEPT`] dropped).
    pub(super) fn push(&mut self, mono: impl Iterator<Item = f32>) {
        let before = self.samples.len();
        self.samples.extend(mono);
        self.total += (self.samples.len() - before) as u64;
        let excess = self.samples.len().saturating_sub(KEPT);
        self.samples.drain(..excess);
    }
}

fn run(device: &str, shared: &Mutex<Shared>, stop: &AtomicBool) {
    let mut said_missing = false;
    while !stop.load(Ordering::Relaxed) {
        match Pcm::open_capture(device, RATE, &LATENCIES_US) {
            Ok(mut pcm) => {
                say(
                    shared,
                    format!("audio-in: capturing from ALSA {device} at {RATE} Hz"),
                );
                said_missing = false;
                if let Ok(mut s) = shared.lock() {
                    s.open = true;
                    s.rate = f64::from(RATE);
                }
                let why = read_until_stopped(&mut pcm, shared, stop);
                if let Ok(mut s) = shared.lock() {
                    s.open = false;
                    s.samples.clear();
                }
                if let Some(why) = why {
                    say(shared, format!("audio-in: ALSA {device} went away ({why}); the sound in reads silence until it returns"));
                }
            }
            Err(e) if !said_missing => {
                say(shared, format!("audio-in: {e}; the sound in reads silence (give another with --audio-in NAME; `marchlab devices` lists them)"));
                said_missing = true;
            }
            Err(_) => {}
        }
        // Try again in a second (the device may be plugged in later).
        for _ in 0..10 {
            if stop.load(Ordering::Relaxed) {
                return;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }
}

/// A device that hands out nothing for this long has gone (a live input never pauses).
const SILENT_FOR: Duration = Duration::from_secs(1);

/// Read blocks until stopped (`None`) or the device fails or goes quiet for a second (why).
/// A device that hands samples out faster than real time (ALSA's file plugin) is paced to
/// real time, as a microphone is, once it is more than [`AHEAD`] in front.
fn read_until_stopped(pcm: &mut Pcm, shared: &Mutex<Shared>, stop: &AtomicBool) -> Option<String> {
    let mut block = vec![[0i16; 2]; BLOCK];
    let started = Instant::now();
    let mut read: u64 = 0;
    let mut last_data = Instant::now();
    while !stop.load(Ordering::Relaxed) {
        let n = match pcm.read(&mut block) {
            Ok(0) if last_data.elapsed() >= SILENT_FOR => {
                return Some(format!("no samples for {} s", SILENT_FOR.as_secs()))
            }
            Ok(0) => continue,
            Ok(n) => n,
            Err(e) => return Some(e),
        };
        last_data = Instant::now();
        read += n as u64;
        let due = Duration::from_secs_f64(read as f64 / f64::from(RATE));
        if let Some(wait) = due.checked_sub(started.elapsed() + AHEAD) {
            std::thread::sleep(wait);
        }
        let Ok(mut s) = shared.lock() else {
            return None;
        };
        s.push(
            block[..n]
                .iter()
                .map(|[l, r]| (f32::from(*l) + f32::from(*r)) / 65_536.0),
        );
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_device_name_names_a_jack_port_only_with_its_prefix() {
        for (name, port) in [
            ("jack:room:audio_out", Some("room:audio_out")),
            ("jack:system:capture_1", Some("system:capture_1")),
            ("jack", Some("")),
            ("jack:", Some("")),
            ("default", None),
            ("jackin", None),
            ("plughw:0,0", None),
        ] {
            assert_eq!(jack_port(name), port, "{name}");
        }
    }

    #[test]
    fn the_ring_keeps_the_newest_samples_and_counts_them_all() {
        let mut s = Shared::default();
        s.push((0..3000).map(|i| i as f32));
        s.push((3000..5000).map(|i| i as f32));
        assert_eq!(s.total, 5000);
        assert_eq!(s.samples.len(), KEPT);
        assert_eq!(s.samples[0], (5000 - KEPT) as f32);
        assert_eq!(s.samples.last(), Some(&4999.0));
    }
}
