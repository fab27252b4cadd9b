//! Audio devices: ALSA PCMs (`default` or one named), for playback and capture, loaded at
//! run time (`libasound.so.2` through libloading), so the binary builds without ALSA's
//! headers and starts on a machine without ALSA; a machine without either plays and hears
//! no sound and says so in one log line.

use std::ffi::{c_char, c_int, c_long, c_uint, c_ulong, c_void, CStr, CString};

/// Sample format S16_LE, interleaved read/write access, playback.
const FORMAT_S16_LE: c_int = 2;
const ACCESS_RW_INTERLEAVED: c_int = 3;
const STREAM_PLAYBACK: c_int = 0;
const STREAM_CAPTURE: c_int = 1;
/// Open mode: reads return -EAGAIN instead of blocking (a capture device whose source went
/// away would otherwise block its reader for ever: ALSA's JACK plugin does).
const NONBLOCK: c_int = 1;
const EAGAIN: c_long = 11;

type Open = unsafe extern "C" fn(*mut *mut c_void, *const c_char, c_int, c_int) -> c_int;
type SetParams =
    unsafe extern "C" fn(*mut c_void, c_int, c_int, c_uint, c_uint, c_int, c_uint) -> c_int;
type WriteI = unsafe extern "C" fn(*mut c_void, *const c_void, c_ulong) -> c_long;
type ReadI = unsafe extern "C" fn(*mut c_void, *mut c_void, c_ulong) -> c_long;
type Recover = unsafe extern "C" fn(*mut c_void, c_int, c_int) -> c_int;
type Handle = unsafe extern "C" fn(*mut c_void) -> c_int;
type StrError = unsafe extern "C" fn(c_int) -> *const c_char;
type Wait = unsafe extern "C" fn(*mut c_void, c_int) -> c_int;

/// An open device: 16-bit stereo at the rate it was opened with, for playback or capture.
pub struct Pcm {
    pcm: *mut c_void,
    writei: WriteI,
    readi: ReadI,
    recover: Recover,
    drop: Handle,
    prepare: Handle,
    close: Handle,
    strerror: StrError,
    wait: Wait,
    // Last: the functions above live in it.
    _lib: libloading::Library,
}

// The handle is used by one thread at a time (the feeder owns it).
unsafe impl Send for Pcm {}

/// Why a stream did not open: the library or device is not there, or the device refused
/// the parameters (another buffer time may do).
enum OpenError {
    Open(String),
    Params(String),
}

impl From<String> for OpenError {
    fn from(e: String) -> Self {
        Self::Open(e)
    }
}

impl OpenError {
    fn text(self) -> String {
        match self {
            Self::Open(e) | Self::Params(e) => e,
        }
    }
}

impl Pcm {
    /// ALSA's `name` PCM for playback at `rate` Hz stereo, with about `latency_us` of
    /// buffering; the error says why there is none.
    pub fn open(name: &str, rate: u32, latency_us: u32) -> Result<Self, String> {
        Self::open_stream(name, STREAM_PLAYBACK, rate, latency_us).map_err(OpenError::text)
    }

    /// ALSA's `name` PCM for capture at `rate` Hz stereo, with the first of `latencies_us`
    /// the device accepts (ALSA's JACK plugin refuses some buffer times, depending on
    /// JACK's cycle: at 64 frames it takes 15 ms and 30 ms, not 20 ms); the error is the
    /// last refusal's.
    pub fn open_capture(name: &str, rate: u32, latencies_us: &[u32]) -> Result<Self, String> {
        let mut why = format!("no buffer time to try for ALSA {name}");
        for latency_us in latencies_us {
            match Self::open_stream(name, STREAM_CAPTURE, rate, *latency_us) {
                Ok(pcm) => return Ok(pcm),
                Err(OpenError::Params(e)) => why = e,
                Err(OpenError::Open(e)) => return Err(e),
            }
        }
        Err(why)
    }

    fn open_stream(
        name: &str,
        stream: c_int,
        rate: u32,
        latency_us: u32,
    ) -> Result<Self, OpenError> {
        // SAFETY: loading libasound runs its initialisers, which have no preconditions.
        let lib = unsafe { libloading::Library::new("libasound.so.2") }
            .map_err(|e| format!("no ALSA library ({e})"))?;
        // SAFETY: each symbol is declared with its C signature from alsa/pcm.h.
        let (open, set_params, writei, readi, recover, drop, prepare, close, strerror, wait) = unsafe {
            let sym = |name: &[u8]| -> Result<*mut c_void, String> {
                lib.get::<*mut c_void>(name)
                    .map(|s| *s)
                    .map_err(|e| format!("ALSA lacks {}: {e}", String::from_utf8_lossy(name)))
            };
            (
                std::mem::transmute::<*mut c_void, Open>(sym(b"snd_pcm_open\0")?),
                std::mem::transmute::<*mut c_void, SetParams>(sym(b"snd_pcm_set_params\0")?),
                std::mem::transmute::<*mut c_void, WriteI>(sym(b"snd_pcm_writei\0")?),
                std::mem::transmute::<*mut c_void, ReadI>(sym(b"snd_pcm_readi\0")?),
                std::mem::transmute::<*mut c_void, Recover>(sym(b"snd_pcm_recover\0")?),
                std::mem::transmute::<*mut c_void, Handle>(sym(b"snd_pcm_drop\0")?),
                std::mem::transmute::<*mut c_void, Handle>(sym(b"snd_pcm_prepare\0")?),
                std::mem::transmute::<*mut c_void, Handle>(sym(b"snd_pcm_close\0")?),
                std::mem::transmute::<*mut c_void, StrError>(sym(b"snd_strerror\0")?),
                std::mem::transmute::<*mut c_void, Wait>(sym(b"snd_pcm_wait\0")?),
            )
        };
        let cname = CString::new(name).map_err(|e| e.to_string())?;
        let mut pcm = std::ptr::null_mut();
        let why = |code: c_int| error_text(strerror, code);
        // SAFETY: `pcm` receives the handle; the name outlives the call.
        let mode = if stream == STREAM_CAPTURE {
            NONBLOCK
        } else {
            0
        };
        let code = unsafe { open(&mut pcm, cname.as_ptr(), stream, mode) };
        if code < 0 || pcm.is_null() {
            return Err(OpenError::Open(format!(
                "cannot open ALSA {name}: {}",
                why(code)
            )));
        }
        // SAFETY: `pcm` is the open handle.
        let code = unsafe {
            set_params(
                pcm,
                FORMAT_S16_LE,
                ACCESS_RW_INTERLEAVED,
                2,
                rate,
                1,
                latency_us,
            )
        };
        if code < 0 {
            // SAFETY: closing the handle just opened.
            unsafe { close(pcm) };
            return Err(OpenError::Params(format!(
                "ALSA {name} refuses {rate} Hz stereo with {} ms of buffering: {}",
                latency_us / 1000,
                why(code)
            )));
        }
        Ok(Self {
            pcm,
            writei,
            readi,
            recover,
            drop,
            prepare,
            close,
            strerror,
            wait,
            _lib: lib,
        })
    }

    /// Queue interleaved stereo `frames` (blocks while the device's buffer is full); an
    /// underrun is recovered from, as players do.
    pub fn write(&mut self, frames: &[[i16; 2]]) -> Result<(), String> {
        let mut rest = frames;
        while !rest.is_empty() {
            // SAFETY: `rest` holds rest.len() interleaved stereo frames.
            let n = unsafe { (self.writei)(self.pcm, rest.as_ptr().cast(), rest.len() as c_ulong) };
            if n < 0 {
                // SAFETY: the handle is open; recover prepares it again after an underrun.
                let code = unsafe { (self.recover)(self.pcm, n as c_int, 1) };
                if code < 0 {
                    return Err(self.why(code));
                }
                continue;
            }
            rest = &rest[(n as usize).min(rest.len())..];
        }
        Ok(())
    }

    /// Read up to `frames.len()` interleaved stereo frames, waiting up to 100 ms for some to
    /// arrive (0: none came); an overrun is recovered from. Returns how many were read.
    pub fn read(&mut self, frames: &mut [[i16; 2]]) -> Result<usize, String> {
        let mut waited = false;
        loop {
            // SAFETY: `frames` has room for frames.len() interleaved stereo frames.
            let n = unsafe {
                (self.readi)(
                    self.pcm,
                    frames.as_mut_ptr().cast(),
                    frames.len() as c_ulong,
                )
            };
            if n >= 0 {
                return Ok((n as usize).min(frames.len()));
            }
            if n == -EAGAIN {
                if waited {
                    return Ok(0);
                }
                // SAFETY: the handle is open; waits at most 100 ms.
                unsafe { (self.wait)(self.pcm, 100) };
                waited = true;
                continue;
            }
            // SAFETY: the handle is open; recover prepares it again after an overrun.
            let code = unsafe { (self.recover)(self.pcm, n as c_int, 1) };
            if code < 0 {
                return Err(self.why(code));
            }
        }
    }

    /// Drop what the device still holds and make it ready for new samples.
    pub fn restart(&mut self) {
        // SAFETY: the handle is open.
        unsafe {
            (self.drop)(self.pcm);
            (self.prepare)(self.pcm);
        }
    }

    fn why(&self, code: c_int) -> String {
        error_text(self.strerror, code)
    }
}

/// ALSA's words for error `code`.
fn error_text(strerror: StrError, code: c_int) -> String {
    // SAFETY: snd_strerror returns a static string for any code.
    unsafe { CStr::from_ptr(strerror(code)) }
        .to_string_lossy()
        .into_owned()
}

impl Drop for Pcm {
    fn drop(&mut self) {
        // SAFETY: the handle is open and closed once, here.
        unsafe { (self.close)(self.pcm) };
    }
}
