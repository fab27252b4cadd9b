//! libjack, loaded at run time (`libjack.so.0` through libloading): the build needs no
//! JACK headers and a machine without JACK runs without it. Loaded once and never unloaded.

use std::ffi::{c_char, c_int, c_ulong, c_void, CStr};
use std::sync::Arc;

pub(super) const NO_START_SERVER: c_int = 0x01;
pub(super) const SERVER_NAME: c_int = 0x04;
pub(super) const PORT_IS_INPUT: c_ulong = 0x1;
pub(super) const PORT_IS_OUTPUT: c_ulong = 0x2;
pub(super) const MIDI_TYPE: &CStr = c"8 bit raw midi";
pub(super) const AUDIO_TYPE: &CStr = c"32 bit float mono audio";

pub(super) type ClientOpen =
    unsafe extern "C" fn(*const c_char, c_int, *mut c_int, ...) -> *mut c_void;
pub(super) type ClientFn = unsafe extern "C" fn(*mut c_void) -> c_int;
pub(super) type Process = unsafe extern "C" fn(u32, *mut c_void) -> c_int;
pub(super) type Shutdown = unsafe extern "C" fn(*mut c_void);
type SetProcess = unsafe extern "C" fn(*mut c_void, Process, *mut c_void) -> c_int;
type OnShutdown = unsafe extern "C" fn(*mut c_void, Shutdown, *mut c_void);
type PortRegister = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    *const c_char,
    c_ulong,
    c_ulong,
) -> *mut c_void;
type PortGetBuffer = unsafe extern "C" fn(*mut c_void, u32) -> *mut c_void;
type GetPorts =
    unsafe extern "C" fn(*mut c_void, *const c_char, *const c_char, c_ulong) -> *mut *const c_char;
type Free = unsafe extern "C" fn(*mut c_void);
type Connect = unsafe extern "C" fn(*mut c_void, *const c_char, *const c_char) -> c_int;
type PortName = unsafe extern "C" fn(*mut c_void) -> *const c_char;
type EventCount = unsafe extern "C" fn(*mut c_void) -> u32;
type EventGet = unsafe extern "C" fn(*mut MidiEvent, *mut c_void, u32) -> c_int;
type ClearBuffer = unsafe extern "C" fn(*mut c_void);
type EventWrite = unsafe extern "C" fn(*mut c_void, u32, *const u8, usize) -> c_int;
type SampleRate = unsafe extern "C" fn(*mut c_void) -> u32;
type ErrorFunction = unsafe extern "C" fn(*const c_char);
type SetErrorFunction = unsafe extern "C" fn(ErrorFunction);

/// `jack_midi_event_t`.
#[repr(C)]
pub(super) struct MidiEvent {
    pub(super) time: u32,
    pub(super) size: usize,
    pub(super) buffer: *mut u8,
}

/// The functions of libjack marchlab calls.
pub(super) struct Api {
    pub(super) client_open: ClientOpen,
    pub(super) client_close: ClientFn,
    pub(super) activate: ClientFn,
    pub(super) set_process: SetProcess,
    pub(super) on_shutdown: OnShutdown,
    pub(super) port_register: PortRegister,
    pub(super) port_get_buffer: PortGetBuffer,
    pub(super) get_ports: GetPorts,
    pub(super) free: Free,
    pub(super) connect: Connect,
    pub(super) port_name: PortName,
    pub(super) event_count: EventCount,
    pub(super) event_get: EventGet,
    pub(super) clear_buffer: ClearBuffer,
    pub(super) event_write: EventWrite,
    pub(super) sample_rate: SampleRate,
    // Last: the functions above live in it.
    _lib: libloading::Library,
}

/// libjack's own messages ("cannot connect to server socket") would go to stderr on every
/// retry; the errors marchlab reports are its own.
unsafe extern "C" fn quiet(_: *const c_char) {}

/// libjack, loaded once and never unloaded: it keeps threads and global state of its own
/// that outlive any one client (unloading it under them crashes).
pub(super) fn api() -> Result<Arc<Api>, String> {
    static API: std::sync::OnceLock<Result<Arc<Api>, String>> = std::sync::OnceLock::new();
    API.get_or_init(|| Api::load().map(Arc::new)).clone()
}

impl Api {
    fn load() -> Result<Self, String> {
        // SAFETY: loading libjack runs its initialisers, which have no preconditions.
        let lib = unsafe { libloading::Library::new("libjack.so.0") }.map_err(|e| {
            format!("no JACK library ({e}); install JACK (Debian: jackd2) for MIDI")
        })?;
        // SAFETY: each symbol is declared with its C signature from jack/jack.h and
        // jack/midiport.h.
        unsafe {
            let set_error: SetErrorFunction = sym(&lib, b"jack_set_error_function\0")?;
            set_error(quiet);
            let set_info: SetErrorFunction = sym(&lib, b"jack_set_info_function\0")?;
            set_info(quiet);
            Ok(Self {
                client_open: sym(&lib, b"jack_client_open\0")?,
                client_close: sym(&lib, b"jack_client_close\0")?,
                activate: sym(&lib, b"jack_activate\0")?,
                set_process: sym(&lib, b"jack_set_process_callback\0")?,
                on_shutdown: sym(&lib, b"jack_on_shutdown\0")?,
                port_register: sym(&lib, b"jack_port_register\0")?,
                port_get_buffer: sym(&lib, b"jack_port_get_buffer\0")?,
                get_ports: sym(&lib, b"jack_get_ports\0")?,
                free: sym(&lib, b"jack_free\0")?,
                connect: sym(&lib, b"jack_connect\0")?,
                port_name: sym(&lib, b"jack_port_name\0")?,
                event_count: sym(&lib, b"jack_midi_get_event_count\0")?,
                event_get: sym(&lib, b"jack_midi_event_get\0")?,
                clear_buffer: sym(&lib, b"jack_midi_clear_buffer\0")?,
                event_write: sym(&lib, b"jack_midi_event_write\0")?,
                sample_rate: sym(&lib, b"jack_get_sample_rate\0")?,
                _lib: lib,
            })
        }
    }
}

/// # Safety
/// `T` is the C signature of the symbol `name`.
unsafe fn sym<T: Copy>(lib: &libloading::Library, name: &[u8]) -> Result<T, String> {
    // SAFETY: the caller's promise.
    unsafe { lib.get::<T>(name) }
        .map(|s| *s)
        .map_err(|e| format!("JACK lacks {}: {e}", String::from_utf8_lossy(name)))
}
