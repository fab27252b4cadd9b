//! `marchlab devices`: the sound devices ALSA knows and the audio sources on the JACK server
//! (for `--audio-in`), and the MIDI sources on it (for `--midi`). A machine with neither
//! lists none and says why.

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
    print_ports(
        marchlab_stage::jack::audio_sources(None),
        PortList {
            kind: "jack",
            what: "audio sources",
            header: "jack audio source (for --audio-in jack:PORT)",
            prefix: "jack:",
            without: "sound in through ALSA only",
        },
    );
    println!();
    print_ports(
        marchlab_stage::jack::midi_sources(None),
        PortList {
            kind: "midi",
            what: "MIDI sources",
            header: "midi source (for --midi PORT)",
            prefix: "",
            without: "marchlab runs without MIDI",
        },
    );
}

/// How one list of JACK ports is printed.
struct PortList {
    kind: &'static str,
    what: &'static str,
    header: &'static str,
    prefix: &'static str,
    without: &'static str,
}

fn print_ports(ports: Result<Vec<String>, String>, list: PortList) {
    match ports {
        Ok(ports) if ports.is_empty() => {
            println!("{}: no {} on the JACK server", list.kind, list.what)
        }
        Ok(ports) => {
            println!("{}", list.header);
            for port in ports {
                println!("{}{port}", list.prefix);
            }
        }
        Err(e) => println!("{}: {e}; {}", list.kind, list.without),
    }
}
