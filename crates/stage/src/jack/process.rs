//! What runs on JACK's process thread each cycle for a [`super::Client`]: its port's buffer
//! handed to the input's callback, or filled from the output's queue.

use std::ffi::{c_int, c_void};
use std::sync::atomic::Ordering;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use super::api::MidiEvent;
use super::client::{Callback, OnEvent, OutQueue, Role};

/// JACK's shutdown callback: the client is useless from now on.
///
/// # Safety
/// `arg` is the client's [`Callback`].
pub(super) unsafe extern "C" fn on_shutdown(arg: *mut c_void) {
    // SAFETY: `arg` is the client's Callback, alive until the client is closed.
    let cb = unsafe { &*(arg as *const Callback) };
    cb.dead.store(true, Ordering::Relaxed);
}

/// JACK's process callback: one cycle of the client's port.
///
/// # Safety
/// `arg` is the client's [`Callback`].
pub(super) unsafe extern "C" fn process(nframes: u32, arg: *mut c_void) -> c_int {
    // SAFETY: `arg` is the client's Callback, alive until the client is closed; the
    // buffer is JACK's for this cycle, of the port's type.
    unsafe {
        let cb = &*(arg as *const Callback);
        let buffer = (cb.api.port_get_buffer)(cb.port, nframes);
        if buffer.is_null() {
            return 0;
        }
        let Ok(mut role) = cb.role.lock() else {
            return 0;
        };
        match &mut *role {
            Role::In(on_event) => midi_in(cb, buffer, nframes, on_event),
            Role::AudioIn(on_samples) => {
                on_samples(std::slice::from_raw_parts(
                    buffer.cast::<f32>(),
                    nframes as usize,
                ));
            }
            Role::Out(queue) => midi_out(cb, buffer, nframes, queue),
            Role::AudioOut(queue) => {
                let out = std::slice::from_raw_parts_mut(buffer.cast::<f32>(), nframes as usize);
                audio_out(cb.rate, out, queue);
            }
        }
    }
    0
}

/// # Safety
/// `buffer` is this cycle's MIDI input buffer.
unsafe fn midi_in(cb: &Callback, buffer: *mut c_void, nframes: u32, on_event: &mut OnEvent) {
    let now = Instant::now();
    // SAFETY: the caller's promise; each event's bytes are JACK's for this cycle.
    unsafe {
        for i in 0..(cb.api.event_count)(buffer) {
            let mut ev = MidiEvent {
                time: 0,
                size: 0,
                buffer: std::ptr::null_mut(),
            };
            if (cb.api.event_get)(&mut ev, buffer, i) != 0 || ev.buffer.is_null() {
                continue;
            }
            let bytes = std::slice::from_raw_parts(ev.buffer, ev.size);
            // The event's frame in this cycle, from the cycle's end (about now).
            let ago = f64::from(nframes.saturating_sub(ev.time)) / cb.rate;
            let at = now.checked_sub(Duration::from_secs_f64(ago)).unwrap_or(now);
            on_event(bytes, at);
        }
    }
}

/// # Safety
/// `buffer` is this cycle's MIDI output buffer.
unsafe fn midi_out(cb: &Callback, buffer: *mut c_void, nframes: u32, queue: &Mutex<OutQueue>) {
    // SAFETY: the caller's promise; the bytes written are ours, copied by JACK.
    unsafe {
        (cb.api.clear_buffer)(buffer);
        let Ok(mut q) = queue.lock() else { return };
        while let Some(bytes) = q.pending.pop_front() {
            (cb.api.event_write)(buffer, 0, bytes.as_ptr(), bytes.len());
        }
        if let Some((every, mut next, mut left)) = q.clock.take() {
            let end = f64::from(nframes);
            while left > 0 && next < end {
                (cb.api.event_write)(buffer, next as u32, [0xF8u8].as_ptr(), 1);
                next += every;
                left -= 1;
            }
            if left > 0 {
                q.clock = Some((every, next - end, left));
            }
        }
    }
}

/// Queued samples first, then the tone, else silence.
fn audio_out(rate: f64, out: &mut [f32], queue: &Mutex<OutQueue>) {
    let Ok(mut q) = queue.lock() else { return };
    for x in out.iter_mut() {
        *x = match q.samples.pop_front() {
            Some(v) => v,
            None => match &mut q.tone {
                Some((hz, amp, phase)) => {
                    *phase = (*phase + *hz / rate).fract();
                    *amp * (std::f64::consts::TAU * *phase).sin() as f32
                }
                None => 0.0,
            },
        };
    }
}
