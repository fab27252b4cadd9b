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
    // SIGINT / SIGTERM remove the part files of outputs being written, then exit.
    marchlab_output::install_interrupt_cleanup();
    // Every thread that calls the driver's compiler gets a large stack (GLSL front ends
    // recurse on long expressions). The window must stay on the main thread; its compiles
    // run on the worker, which has the same stack.
    let windowed = matches!(cli.command, None | Some(cli::Command::Run(_)));
    let result = if windowed {
        commands::dispatch(cli)
    } else {
        match std::thread::Builder::new()
            .name("marchlab".into())
            .stack_size(marchlab_gpu::COMPILER_STACK)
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
            if std::env::var_os("MARCHLAB_DRIVER_LOG").is_some() {
                let logs = e.chain().filter_map(|c| {
                    c.downcast_ref::<marchlab_render::engine::BuildError>()
                        .and_then(|b| b.driver_log())
                });
                for log in logs {
                    eprintln!("driver log:\n{log}");
                }
            }
            // Errors that carry a location print as `file:line: error: ...` themselves.
            if located(&e) {
                eprintln!("{e:#}");
            } else {
                eprintln!("error: {e:#}");
            }
            std::process::ExitCode::FAILURE
        }
    }
}

/// Whether the error's cause is a library error that names its file and severity.
fn located(e: &anyhow::Error) -> bool {
    marchlab::error_chain::in_chain(e)
}
