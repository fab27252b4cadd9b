//! The sound devices ALSA knows (its name hints), for `marchlab devices`: loaded at run
//! time like the devices themselves, so a machine without ALSA lists none and says why.

use std::ffi::{c_char, c_int, c_void, CStr};

type NameHint = unsafe extern "C" fn(c_int, *const c_char, *mut *mut *mut c_void) -> c_int;
type GetHint = unsafe extern "C" fn(*const c_void, *const c_char) -> *mut c_char;
type FreeHint = unsafe extern "C" fn(*mut *mut c_void) -> c_int;

/// One PCM device.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Device {
    /// The name `--audio-in` takes.
    pub name: String,
    /// ALSA's description (one line).
    pub description: String,
    /// Whether it can capture.
    pub input: bool,
    /// Whether it can play.
    pub output: bool,
}

/// ALSA's PCM devices; the error says why there are none.
pub fn pcm_devices() -> Result<Vec<Device>, String> {
    // SAFETY: loading libasound runs its initialisers, which have no preconditions.
    let lib = unsafe { libloading::Library::new("libasound.so.2") }
        .map_err(|e| format!("no ALSA library ({e})"))?;
    // SAFETY: the symbols are declared with their C signatures from alsa/control.h.
    let (name_hint, get_hint, free_hint) = unsafe {
        (
            *lib.get::<NameHint>(b"snd_device_name_hint\0")
                .map_err(|e| e.to_string())?,
            *lib.get::<GetHint>(b"snd_device_name_get_hint\0")
                .map_err(|e| e.to_string())?,
            *lib.get::<FreeHint>(b"snd_device_name_free_hint\0")
                .map_err(|e| e.to_string())?,
        )
    };
    let mut hints: *mut *mut c_void = std::ptr::null_mut();
    // SAFETY: card -1 is every card; `hints` receives a NULL-terminated array.
    let code = unsafe { name_hint(-1, c"pcm".as_ptr(), &mut hints) };
    if code < 0 || hints.is_null() {
        return Err(format!("ALSA lists no devices (error {code})"));
    }
    let mut out = Vec::new();
    let mut at = hints;
    // SAFETY: walking the array ALSA returned up to its NULL; each string returned by
    // get_hint is malloc'd and freed here.
    unsafe {
        while !(*at).is_null() {
            let take = |key: &CStr| -> Option<String> {
                let p = get_hint(*at, key.as_ptr());
                if p.is_null() {
                    return None;
                }
                let s = CStr::from_ptr(p).to_string_lossy().into_owned();
                libc::free(p.cast());
                Some(s)
            };
            if let Some(name) = take(c"NAME") {
                let ioid = take(c"IOID");
                let description = take(c"DESC").unwrap_or_default().replace('\n', " — ");
                out.push(Device {
                    name,
                    description,
                    input: ioid.as_deref() != Some("Output"),
                    output: ioid.as_deref() != Some("Input"),
                });
            }
            at = at.add(1);
        }
        free_hint(hints);
    }
    // `default` is always there, hinted or not: what --audio-in and playback use unasked.
    if !out.iter().any(|d| d.name == "default") {
        out.insert(
            0,
            Device {
                name: "default".into(),
                description: "the system's default device".into(),
                input: true,
                output: true,
            },
        );
    }
    Ok(out)
}
