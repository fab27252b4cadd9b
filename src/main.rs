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
    // Every thread that calls the driver's compiler gets a large stack (GLSL front ends
    // recurse on long expressions). The window must stay on the main thread; its compiles
    // run on the worker, which has the same stack.
    let windowed = matches!(cli.command, None | Some(cli::Command::Run(_)));
    let result = if windowed {
        commands::dispatch(cli)
    } else {
        match std::thread::Builder::new()
            .name("marchlab".into())
            .stack_size(marchlab::app::COMPILER_STACK)
            .spawn(move || commands::dispatch(cli))
        {
            Ok(handle) => handle
                .join()
                .unwrap_or_else(|_| Err(anyhow::anyhow!("internal error: the command panicked"))),
            Err(e) => Err(anyhow::anyhow!("cannot start the command thread: {e}")),
        }
    };
    match result {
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
