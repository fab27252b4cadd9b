//! `marchlab devices` lists the PCMs ALSA knows (its name hints, read through the library
//! loaded at run time): a device defined in the ALSA configuration shows with its
//! description, and `default` always.

use std::process::Command;

#[test]
fn devices_lists_alsas_pcms_with_default_first() {
    let tmp = tempfile::tempdir().expect("tmp");
    let conf = tmp.path().join("asound.conf");
    std::fs::write(
        &conf,
        "pcm.stagemic {\n    type file\n    slave { pcm { type null } }\n    file \"/dev/null\"\n    infile \"/dev/zero\"\n    format \"raw\"\n    hint { show on description \"Stage microphone\" }\n}\n",
    )
    .expect("conf");
    let out = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .arg("devices")
        .env("ALSA_CONFIG_PATH", &conf)
        .output()
        .expect("run");
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{text}");
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert!(
        rows.first().is_some_and(|r| r.starts_with("default ")),
        "{text}"
    );
    assert!(
        rows.iter()
            .any(|r| r.starts_with("stagemic ") && r.contains("Stage microphone")),
        "{text}"
    );
}

#[test]
fn devices_lists_the_jack_sources_on_the_server_or_says_there_is_none() {
    let jack = marchlab_stage::jack::DummyServer::start("marchlab-test-devices")
        .unwrap_or_else(|e| panic!("{e} (.ci/run installs jackd2)"));
    let _knobs = marchlab_stage::jack::Client::output("knobs", Some(&jack.name)).expect("knobs");
    let _mic =
        marchlab_stage::jack::Client::audio_output("stagemic", Some(&jack.name)).expect("mic");
    let run = |server: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_marchlab"))
            .arg("devices")
            .env("JACK_DEFAULT_SERVER", server)
            .output()
            .expect("run");
        assert_eq!(out.status.code(), Some(0));
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let text = run(&jack.name);
    assert!(text.lines().any(|l| l == "knobs:midi_out"), "{text}");
    // The audio source by the name `--audio-in` takes; not among the MIDI sources.
    assert!(
        text.lines().any(|l| l == "jack:stagemic:audio_out"),
        "{text}"
    );
    assert!(!text.lines().any(|l| l == "stagemic:audio_out"), "{text}");
    let text = run("marchlab-no-such-server");
    assert!(text.contains("jack: no JACK server running"), "{text}");
    assert!(text.contains("midi: no JACK server running"), "{text}");
    assert!(text.contains("marchlab runs without MIDI"), "{text}");
}
