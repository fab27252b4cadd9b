//! Entry point: parse the command line and dispatch.

mod cli;
mod commands;

use clap::Parser;

fn main() -> std::process::ExitCode {
    // Like other Unix tools, end quietly when stdout is closed (`marchlab presets | head`)
    // instead of panicking on a broken pipe.
    #[cfg(unix)]
    // SAFETY: restoring the default SIGPIPE action before any other thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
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
