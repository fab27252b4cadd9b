//! Entry point: parse the command line and dispatch.

mod cli;
mod commands;

use clap::Parser;

fn main() -> std::process::ExitCode {
    let cli = cli::Cli::parse();
    match commands::dispatch(cli) {
        Ok(code) => code,
        Err(e) => {
            // Library errors already read `file:line: error: ...`; do not prefix twice.
            let text = format!("{e:#}");
            if text.contains("error: ") {
                eprintln!("{text}");
            } else {
                eprintln!("error: {text}");
            }
            std::process::ExitCode::FAILURE
        }
    }
}
