//! MIDI through a real JACK server (jackd's dummy backend, no hardware): bytes sent by one
//! client reach another's input; the input connects sources as they appear, says when one
//! goes away and connects it again when it comes back, and outlives its server.
#![allow(clippy::unwrap_used)]

use std::sync::mpsc;
use std::time::{Duration, Instant};

use marchlab_stage::jack::Client;
use marchlab_stage::jack::DummyServer;
use marchlab_stage::midi::input::Input;

/// libjack does not take two servers in one process at once: the tests take turns.
static ONE_SERVER: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn server(test: &str) -> DummyServer {
    let name = format!("marchlab-test-{test}");
    DummyServer::start(&name).unwrap_or_else(|e| panic!("{e} (.ci/run installs jackd2)"))
}

/// Wait for log lines until one contains `want` (the input's own acknowledgement).
fn wait_log(input: &Input, want: &str, seen: &mut Vec<String>) {
    let until = Instant::now() + Duration::from_secs(20);
    while Instant::now() < until {
        seen.extend(input.take_log());
        if seen.iter().any(|l| l.contains(want)) {
            return;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    panic!("no log line with `{want}`; got {seen:#?}");
}

#[test]
fn bytes_and_clock_ticks_reach_a_connected_input() {
    let _turn = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let jack = server("bytes");
    let (tx, rx) = mpsc::channel();
    let input = Client::input(
        "in",
        Some(&jack.name),
        Box::new(move |b: &[u8], _| {
            let _ = tx.send(b.to_vec());
        }),
    )
    .unwrap();
    let out = Client::output("out", Some(&jack.name)).unwrap();
    assert!(
        out.ports(true).contains(&out.port_name),
        "{:?}",
        out.ports(true)
    );
    out.connect(&out.port_name, &input.port_name).unwrap();
    // Connecting twice is not an error.
    out.connect(&out.port_name, &input.port_name).unwrap();
    out.send(&[0xB0, 1, 64]);
    assert_eq!(
        rx.recv_timeout(Duration::from_secs(10)).unwrap(),
        vec![0xB0, 1, 64]
    );
    out.send_clock(120.0, 48);
    assert!(out.flush(Duration::from_secs(10)));
    let ticks: Vec<Vec<u8>> = (0..48)
        .map(|_| rx.recv_timeout(Duration::from_secs(10)).unwrap())
        .collect();
    assert!(ticks.iter().all(|t| t == &[0xF8]), "{ticks:?}");
}

#[test]
fn the_input_follows_sources_and_servers_that_come_and_go() {
    let _turn = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let mut jack = server("hotplug");
    let (tx, rx) = mpsc::channel();
    let input = Input::start(
        Some(jack.name.clone()),
        Some("knobs".into()),
        move |b, _| {
            let _ = tx.send(b.to_vec());
        },
    );
    let mut seen = Vec::new();
    wait_log(
        &input,
        "waiting for a MIDI source named like `knobs`",
        &mut seen,
    );
    let knobs = Client::output("knobs", Some(&jack.name)).unwrap();
    wait_log(&input, "connected knobs:midi_out", &mut seen);
    knobs.send(&[0xB0, 7, 100]);
    assert_eq!(
        rx.recv_timeout(Duration::from_secs(10)).unwrap(),
        vec![0xB0, 7, 100]
    );
    assert_eq!(input.status().connected, vec!["knobs:midi_out".to_string()]);

    // Unplugged, then plugged in again.
    drop(knobs);
    wait_log(&input, "knobs:midi_out went away", &mut seen);
    let knobs = Client::output("knobs", Some(&jack.name)).unwrap();
    seen.clear();
    wait_log(&input, "connected knobs:midi_out", &mut seen);
    knobs.send(&[0xB0, 7, 1]);
    assert_eq!(
        rx.recv_timeout(Duration::from_secs(10)).unwrap(),
        vec![0xB0, 7, 1]
    );
    drop(knobs);

    // The server goes away and comes back under the same name.
    jack.stop();
    wait_log(&input, "the JACK server went away", &mut seen);
    let jack = DummyServer::start(&jack.name).unwrap();
    seen.clear();
    wait_log(&input, "midi: input", &mut seen);
    let knobs = Client::output("knobs", Some(&jack.name)).unwrap();
    wait_log(&input, "connected knobs:midi_out", &mut seen);
    knobs.send(&[0x90, 60, 90]);
    assert_eq!(
        rx.recv_timeout(Duration::from_secs(10)).unwrap(),
        vec![0x90, 60, 90]
    );
    assert!(input.events() >= 3);
}

#[test]
fn servers_killed_hard_do_not_fill_jacks_registry() {
    // jackd's registry holds 8 servers; one killed with SIGKILL stays registered until a
    // server of the same name starts. Ten in turn would fill it if each needed a new slot.
    let _turn = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    for _ in 0..10 {
        let jack = server("killed");
        let status = std::process::Command::new("kill")
            .args(["-KILL", &jack.pid().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
    }
    // A clean stop takes the last registration away again.
    drop(server("killed"));
}
