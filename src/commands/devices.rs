//! `marchlab devices`: the sound devices ALSA knows (for `--audio-in`) and the MIDI sources
//! on the JACK server (for `--midi`). A machine with neither lists none and says why.

/// Print both lists.
pub fn print() {
    match marchlab_stage::devices::pcm_devices() {
        Ok(list) => {
            println!("{:<28} {:<7} description", "name", "in/out");
            for d in list {
                let io = match (d.input, d.output) {
                    (true, true) => "in+out",
                    (true, false) => "in",
                    _ => "out",
                };
                println!("{:<28} {io:<7} {}", d.name, d.description);
            }
        }
        Err(e) => println!("no sound devices: {e}; marchlab runs without sound in or out"),
    }
    println!();
    match marchlab_stage::jack::midi_sources(None) {
        Ok(list) if list.is_empty() => println!("midi: no MIDI sources on the JACK server"),
        Ok(list) => {
            println!("midi source (for --midi PORT)");
            for port in list {
                println!("{port}");
            }
        }
        Err(e) => println!("midi: {e}; marchlab runs without MIDI"),
    }
}
