//! Bad input, table-driven: every case runs the real binary in a temp folder of real
//! files and asserts the exit code, that the message names the file and line the user must
//! fix (where there is one), and that nothing panicked or aborted.

#[path = "bad_input/cases.rs"]
mod bad_input_files;
#[path = "bad_input/surfaces.rs"]
mod surface_files;

use std::path::Path;
use std::process::Command;

use bad_input_files::{setup, CASES};

/// One bad input: what to run and what must come out.
pub struct Case {
    /// Label in failure messages.
    pub name: &'static str,
    /// Arguments to `marchlab`, run in the case's folder.
    pub args: &'static [&'static str],
    /// Expected exit code (1: our error, 2: the command line was refused).
    pub rc: i32,
    /// Each must appear in stderr + stdout.
    pub want: &'static [&'static str],
}

fn run_case(dir: &Path, case: &Case) -> Result<(), String> {
    let out = Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .args(case.args)
        .current_dir(dir)
        .env("RUST_BACKTRACE", "0")
        .output()
        .map_err(|e| format!("spawn: {e}"))?;
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let mut problems = Vec::new();
    match out.status.code() {
        Some(c) if c == case.rc => {}
        other => problems.push(format!("exit {other:?}, want {}", case.rc)),
    }
    for bad in [
        "panicked",
        "stack overflow",
        "memory allocation of",
        "RUST_BACKTRACE",
    ] {
        if text.contains(bad) {
            problems.push(format!("output contains `{bad}`"));
        }
    }
    for w in case.want {
        if !text.contains(w) {
            problems.push(format!("missing `{w}`"));
        }
    }
    if text.contains("error: error:") || text.contains("error: ./") {
        problems.push("doubled error prefix".into());
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{}: {}\n  marchlab {}\n  output: {}",
            case.name,
            problems.join("; "),
            case.args.join(" "),
            text.chars().take(600).collect::<String>()
        ))
    }
}

#[test]
fn every_bad_input_gets_a_clear_error_and_no_abort() {
    assert!(CASES.len() >= 60, "{} cases", CASES.len());
    let dir = tempfile::tempdir().expect("temp dir");
    setup(dir.path());
    // Two runners: the machine has two cores, and each case starts its own GL context.
    let a: Vec<&Case> = CASES.iter().step_by(2).collect();
    let b: Vec<&Case> = CASES.iter().skip(1).step_by(2).collect();
    let failures: Vec<String> = std::thread::scope(|s| {
        let handles: Vec<_> = [a, b]
            .into_iter()
            .map(|half| {
                let dir = dir.path();
                s.spawn(move || {
                    half.into_iter()
                        .filter_map(|c| run_case(dir, c).err())
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("runner"))
            .collect()
    });
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        CASES.len(),
        failures.join("\n")
    );
}

#[test]
fn every_bad_input_on_the_shadertoy_export_and_sound_surfaces_is_named() {
    let dir = tempfile::tempdir().expect("temp dir");
    surface_files::setup(dir.path());
    let failures: Vec<String> = surface_files::CASES
        .iter()
        .filter_map(|c| run_case(dir.path(), c).err())
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        surface_files::CASES.len(),
        failures.join("\n")
    );
    for dir_not_written in ["snd_imported", "cube_imported", "music_imported"] {
        assert!(
            !dir.path().join(dir_not_written).exists(),
            "{dir_not_written}"
        );
    }
    for file_not_written in [
        "s.wav",
        "out.mp3",
        "x.txt",
        "snd.glsl",
        "golfed.json",
        "define_main.json",
        "both.json",
    ] {
        assert!(
            !dir.path().join(file_not_written).exists(),
            "{file_not_written}"
        );
    }
    let toml = std::fs::read_to_string(dir.path().join("cube_lost/shadertoy.toml")).expect("toml");
    assert!(toml.contains("cubemap = \"cube_a\""), "{toml}");
}

#[test]
fn case_names_are_unique() {
    let mut names: Vec<&str> = CASES.iter().map(|c| c.name).collect();
    names.sort_unstable();
    let before = names.len();
    names.dedup();
    assert_eq!(before, names.len());
}
